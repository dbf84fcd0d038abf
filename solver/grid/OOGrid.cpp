#include "solver/grid/OOGrid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>

#include "solver/core/Scales.hpp"

namespace sailtank {

double firstCellHeightForYPlus(double yPlus, double reynolds) {
    if (!(yPlus > 0.0) || !(reynolds > 0.0))
        throw std::invalid_argument("firstCellHeightForYPlus: y+ and Re must be positive");
    return yPlus / (reynolds * std::sqrt(0.5 * ittc1957Cf(reynolds)));
}

void splitCellCount(int cells, OOGridOptions& options) {
    if (cells < 1000)
        throw std::invalid_argument("splitCellCount: cells = " + std::to_string(cells) +
                                    ", at least 1000 expected");
    const double f = std::cbrt(cells / 45000.0);
    options.ni = std::max(4, int(std::lround(60.0 * f)));
    options.nj = std::max(2, int(std::lround(25.0 * f)));
    options.nk = std::max(2, int(std::lround(30.0 * f)));
}

namespace {

// Vinokur's one-sided tanh stretching s(zeta) = 1 + tanh(B (zeta - 1)) / tanh(B) on [0, 1],
// clustered at zeta = 0; B = 0 stands for the uniform distribution. In exponentials,
//   s = 2 (E - F) / ((1 + E) (1 - F)),  E = exp(-2 B (1 - zeta)),  F = exp(-2 B),
// with E - F = F expm1(2 B zeta): no cancellation at the wall, where s ~ 1e-5.
// The B whose first interval s(1/n) is `first` (0 if the uniform spacing 1/n is already as
// fine): Newton on phi(B) = ln s(1/n, B) - ln first, which falls with B and is nearly linear in
// it (ln s ~ ln 2 - 2 B (1 - 1/n) for large B, the start), kept inside the bracket its iterates
// establish: about 4 evaluations to 1e-14 where bracketing takes 18 (one root per k-line).
double oneSidedStretchingFor(int n, double first) {
    const double z = 1.0 / n;
    if (first >= z) return 0.0;
    double lo = 0.0, hi = std::numeric_limits<double>::infinity();
    double B = std::max(-std::log(first / (2.0 - first)) / (2.0 * (1.0 - z)), 1e-3);
    for (int it = 0; it < 100; ++it) {
        const double F = std::exp(-2.0 * B), oneMinusF = -std::expm1(-2.0 * B);
        const double d = std::expm1(2.0 * B * z), E = F * (1.0 + d);
        const double phi = std::log(2.0 * F * d / ((1.0 + E) * oneMinusF) / first);
        (phi > 0.0 ? lo : hi) = B;
        const double slope = -2.0 + 2.0 * z * (1.0 + d) / d + 2.0 * (1.0 - z) * E / (1.0 + E) - 2.0 * F / oneMinusF;
        const double step = phi / slope;
        if (std::abs(step) <= 1e-14 * B) return B - step;
        B -= step;
        if (!(B > lo && B < hi)) B = std::isinf(hi) ? 2.0 * std::max(lo, 1e-3) : 0.5 * (lo + hi);
    }
    return B;
}

// The same at the nodes zeta_k = k / n of a line, s[0] = 0 ... s[n] = 1. There E_k = F q^k with
// q = exp(2 B / n), and q^k - 1 = q (q^(k-1) - 1) + (q - 1) accumulates from one expm1: two
// exponentials a line instead of a tanh a node (the round-off grows by an ulp a node).
void oneSidedStretchNodes(int n, double B, std::vector<double>& s) {
    s.resize(n + 1);
    s[0] = 0.0;
    s[n] = 1.0;
    if (B == 0.0) {
        for (int k = 1; k < n; ++k) s[k] = double(k) / n;
        return;
    }
    const double F = std::exp(-2.0 * B), oneMinusF = -std::expm1(-2.0 * B);
    const double qMinus1 = std::expm1(2.0 * B / n), q = 1.0 + qMinus1;
    double d = 0.0;  // q^k - 1
    for (int k = 1; k < n; ++k) {
        d = d * q + qMinus1;
        s[k] = 2.0 * F * d / ((1.0 + F * (1.0 + d)) * oneMinusF);
    }
}

// Symmetric two-sided tanh stretching, clustered at both ends.
double twoSidedStretch(double u, double B) {
    return B == 0.0 ? u : 0.5 * (1.0 + std::tanh(B * (u - 0.5)) / std::tanh(0.5 * B));
}

// The B for which stretch(1/n, B) = first; 0 if the uniform spacing 1/n is already as fine.
// The stretch at 1/n falls monotonically with B: the root is bracketed by doubling and then
// found by the Illinois variant of regula falsi, which keeps it bracketed and converges
// superlinearly (about 10 evaluations to 1e-14 where bisection takes 50).
template <class Stretch>
double stretchingFor(int n, double first, Stretch stretch) {
    const double z1 = 1.0 / n;
    if (first >= z1) return 0.0;
    double lo = 0.0, hi = 1.0;
    double gLo = z1 - first, gHi = stretch(z1, hi) - first;  // g(B) = stretch(z1, B) - first
    while (gHi > 0.0) {
        lo = hi, gLo = gHi;
        hi *= 2.0;
        gHi = stretch(z1, hi) - first;
    }
    int kept = 0;  // the end kept by the last step: +1 lo, -1 hi
    for (int it = 0; it < 200 && hi - lo > 1e-14 * hi; ++it) {
        double mid = (lo * gHi - hi * gLo) / (gHi - gLo);
        if (!(mid > lo && mid < hi)) mid = 0.5 * (lo + hi);
        const double g = stretch(z1, mid) - first;
        if (g == 0.0) return mid;
        if (g > 0.0) {
            lo = mid, gLo = g;
            if (kept == -1) gHi *= 0.5;  // hi kept twice: halve its weight (Illinois)
            kept = -1;
        } else {
            hi = mid, gHi = g;
            if (kept == +1) gLo *= 0.5;
            kept = +1;
        }
    }
    return 0.5 * (lo + hi);
}

Vec3 horizontal(const Vec3& v) { return Vec3(v.x(), v.y(), 0.0); }

// Unit vector along v, or along `fallback` when v is (nearly) zero.
Vec3 unitOr(const Vec3& v, const Vec3& fallback) {
    const double n = v.norm();
    return n > 1e-12 ? Vec3(v / n) : Vec3(fallback.normalized());
}

// Node along the k-line from hull node p0 to outer node p1 = p0 + D c (c the unit chord) at
// stretched parameter s: it leaves p0 along the unit departure direction d and turns to the
// chord over the distance `extent`, by the weight decay = exp(-s D / extent). Exactly p0 at
// s = 0 and p1 at s = 1; the first cell height is s_1 D.
Vec3 linePoint(const Vec3& p0, double D, const Vec3& c, const Vec3& d, double s, double decay) {
    const double w = (1.0 - s) * decay;
    return p0 + s * D * (c + w * (d - c));
}

std::string attitudeText(const Attitude& a) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "heel %.3f deg, trim %.3f deg, heading %.3f deg, sinkage %.4g m",
                  radToDeg(a.heel_rad), radToDeg(a.trim_rad), radToDeg(a.heading_rad),
                  a.sinkage());
    return buf;
}

}  // namespace

std::vector<double> wallNormalNodeDistances(const OOGridOptions& options, double lineLength) {
    if (!(lineLength > options.firstCellHeight))
        throw std::invalid_argument("wallNormalNodeDistances: lineLength must exceed firstCellHeight");
    std::vector<double> s;
    oneSidedStretchNodes(options.nk, oneSidedStretchingFor(options.nk, options.firstCellHeight / lineLength), s);
    for (double& d : s) d *= lineLength;
    return s;
}

OOGridGenerator::OOGridGenerator(const HullSurface& hull, OOGridOptions options)
    : hull_(&hull), options_(options) {
    const auto& o = options_;
    auto require = [](bool ok, const char* what) {
        if (!ok) throw std::invalid_argument(std::string("OOGridOptions: ") + what);
    };
    require(o.ni >= 4, "ni must be >= 4");
    require(o.nj >= 2, "nj must be >= 2");
    require(o.nk >= 2, "nk must be >= 2");
    require(o.referenceLength_m > 0.0, "referenceLength_m must be > 0 (the session's L)");
    require(o.outerRadius >= 1.0, "outerRadius must be >= 1 (R / L)");
    require(o.firstCellHeight > 0.0 && o.firstCellHeight < 0.1,
            "firstCellHeight must be in (0, 0.1) (fraction of L)");
    require(o.waterlineSpacing > 0.0 && o.waterlineSpacing <= 1.0,
            "waterlineSpacing must be in (0, 1] (fraction of 1/nj)");
    require(o.normalExtent > 0.0, "normalExtent must be > 0 (fraction of L)");
    require(o.waterlineBlendCells >= 1, "waterlineBlendCells must be >= 1");
    require(o.sectionSamples >= 0, "sectionSamples must be >= 0");
    require(o.directionSmoothing >= 0, "directionSmoothing must be >= 0");
    require(o.maxEndHalfAngle_deg > 0.0 && o.maxEndHalfAngle_deg < 90.0,
            "maxEndHalfAngle_deg must be in (0, 90)");

    const int ni = o.ni, nj = o.nj;
    girthFraction_.resize(nj + 1);
    const double girthB = stretchingFor(nj, o.waterlineSpacing / nj, twoSidedStretch);
    for (int j = 0; j <= nj; ++j) girthFraction_[j] = twoSidedStretch(double(j) / nj, girthB);
    girthFraction_[0] = 0.0;
    girthFraction_[nj] = 1.0;
    const std::vector<double>& tau = girthFraction_;

    // Polar angle of station i: cos(alpha_i) = 1 - 2 u_i for the station fractions u_i of the
    // waterline search (alpha_i = pi i / ni for cosine spacing).
    std::vector<double> alpha(ni + 1);
    for (int i = 0; i <= ni; ++i)
        alpha[i] = std::acos(std::clamp(1.0 - 2.0 * stationFraction(i, ni + 1, o.waterline.endStationSpacing),
                                        -1.0, 1.0));
    // Outer nodes (flattened space) at R (1 + (dalpha^2 + sin^2 alpha dbeta^2) / 12): bilinear
    // faces between nodes on a sphere fall short of it by that mean depth, so the outer faces
    // then enclose the hemisphere's volume (an inscribed polyhedron is 0.57 % short on the
    // default grid, this 5e-5).
    const double R = o.outerRadius * o.referenceLength_m;
    outerDirection_.resize(std::size_t(ni + 1) * (nj + 1));
    for (int j = 0; j <= nj; ++j)
        for (int i = 0; i <= ni; ++i) {
            OuterNodeDirection& n = outerDirection_[i + std::size_t(ni + 1) * j];
            n.sinAlpha = (i == 0 || i == ni) ? 0.0 : std::sin(alpha[i]);
            n.cosAlpha = i == ni ? -1.0 : std::cos(alpha[i]);
            const double dAlpha = i == 0 ? alpha[1] : i == ni ? kPi - alpha[ni - 1] : 0.5 * (alpha[i + 1] - alpha[i - 1]);
            const double beta = kPi * tau[j];
            const double dBeta = kPi * (j == 0 ? tau[1] : j == nj ? 1.0 - tau[nj - 1]
                                                                  : 0.5 * (tau[j + 1] - tau[j - 1]));
            n.cosBeta = std::cos(beta);
            n.sinBeta = std::sin(beta);
            n.radius = R * (1.0 + (dAlpha * dAlpha + n.sinAlpha * n.sinAlpha * dBeta * dBeta) / 12.0);
        }
}

OOGrid OOGridGenerator::generate(const Attitude& attitude, const FreeSurfaceHeight& h,
                                 const SurfaceHeightRange& range) const {
    OOGrid out;
    generate(attitude, h, out, range);
    return out;
}

void OOGridGenerator::generate(const Attitude& attitude, const FreeSurfaceHeight& h, OOGrid& out,
                               const SurfaceHeightRange& range) const {
    const OOGridOptions& o = options_;
    const int ni = o.ni, nj = o.nj, nk = o.nk;
    const double L = o.referenceLength_m;
    const PlacedHull placed{hull_, attitude};
    WaterlineOptions waterlineOptions = o.waterline;
    waterlineOptions.stations = ni + 1;  // the grid's stations, see step 2
    const WaterlineSearch search(placed, h, waterlineOptions, range);

    try {
        out.waterlines = search.search();  // step 1: FP, AP (Fig. 9) and the waterlines (Fig. 8)
    } catch (const std::exception& e) {
        throw std::runtime_error("OOGridGenerator: no wetted surface to grid at " +
                                 attitudeText(attitude) + ": " + e.what());
    }
    const HullPoint& fp = out.waterlines.fore;
    const HullPoint& ap = out.waterlines.aft;
    if (!(fp.xs > ap.xs))
        throw std::runtime_error("OOGridGenerator: fore end point is not ahead of the aft end point at " +
                                 attitudeText(attitude));

    // Girth fractions, shared by the hull (arc length) and the outer sphere (azimuth / pi).
    const std::vector<double>& tau = girthFraction_;

    // Step 2: body surface grid. The stations are the waterline search's, ni + 1 of them at
    // Xs = Xs_mid + Xs_half cos(alpha_i): station i belongs to polar angle alpha_i = pi i / ni of
    // the outer sphere, which makes the lines from hull to sphere nest (for a slender hull the
    // surfaces of constant line parameter are then confocal-like ellipsoids).
    const int samples = o.sectionSamples > 0 ? o.sectionSamples : 6 * nj;  // per side of the keel
    out.hullNodes.assign(std::size_t(ni + 1) * (nj + 1), HullPoint{});
    auto hullNode = [&](int i, int j) -> HullPoint& { return out.hullNodes[i + std::size_t(ni + 1) * j]; };
    for (int j = 0; j <= nj; ++j) {
        hullNode(0, j) = fp;
        hullNode(ni, j) = ap;
    }
    for (int i = 1; i < ni; ++i) {
        const HullPoint& stbd = out.waterlines.starboard[i];
        const HullPoint& port = out.waterlines.port[i];
        if (!(port.theta < stbd.theta))
            throw std::runtime_error("OOGridGenerator: the wetted arc of the section at Xs = " +
                                     std::to_string(stbd.xs) + " m does not run from the port to "
                                     "the starboard waterline under the keel at " + attitudeText(attitude));
        hullNode(i, 0) = stbd;
        hullNode(i, nj) = port;
    }
    // A pole needs the waterlines to close to a point. Where FP (AP) lies on a blunt end section
    // of the hull (a transom, or a bow face, under water) they run across it instead: refuse.
    for (const int i : {1, ni - 1}) {
        const HullPoint& end = i == 1 ? fp : ap;
        const double xsEnd = i == 1 ? hull_->xsMax() : hull_->xsMin();
        if (std::abs(end.xs - xsEnd) > 1e-6 * (hull_->xsMax() - hull_->xsMin())) continue;
        const Vec3 mid = 0.5 * (hullNode(i, 0).x + hullNode(i, nj).x);
        const double halfAngle = radToDeg(std::atan2(0.5 * (hullNode(i, 0).x - hullNode(i, nj).x).norm(),
                                                     (mid - end.x).norm()));
        if (halfAngle > o.maxEndHalfAngle_deg)
            throw std::runtime_error(std::string("OOGridGenerator: the ") + (i == 1 ? "fore" : "aft") +
                                     " end face of the hull (its " + (i == 1 ? "bow" : "transom") +
                                     ") is under water: the waterlines meet it at a half angle of " +
                                     std::to_string(halfAngle) + " deg (at most " +
                                     std::to_string(o.maxEndHalfAngle_deg) + " for a pole) at " +
                                     attitudeText(attitude));
    }
#pragma omp parallel for schedule(dynamic)
    for (int i = 1; i < ni; ++i) {
        // Girth nodes at the fractions tau of the wetted arc length, starboard to port. Near a
        // fine stem the section is a narrow V that spans only a sliver of theta round the keel
        // (theta = pi/2), so the samples crowd there: theta = keel + (end - keel) u^3 each way.
        const double xs = hullNode(i, 0).xs;
        const double thetaStbd = hullNode(i, 0).theta, thetaPort = hullNode(i, nj).theta;
        const double thetaKeel = std::clamp(kPi / 2.0, thetaPort, thetaStbd);
        std::vector<double> theta(2 * samples + 1), arc(2 * samples + 1, 0.0);
        for (int m = 0; m <= 2 * samples; ++m) {
            const double u = double(std::abs(m - samples)) / samples;
            theta[m] = thetaKeel + ((m < samples ? thetaStbd : thetaPort) - thetaKeel) * u * u * u;
        }
        Vec3 prev = hull_->point(xs, theta[0]);
        for (int m = 1; m <= 2 * samples; ++m) {
            const Vec3 p = hull_->point(xs, theta[m]);
            arc[m] = arc[m - 1] + (p - prev).norm();
            prev = p;
        }
        int m = 0;
        for (int j = 1; j < nj; ++j) {
            const double target = tau[j] * arc[2 * samples];
            while (m < 2 * samples - 1 && arc[m + 1] < target) ++m;
            const double f = (target - arc[m]) / std::max(arc[m + 1] - arc[m], 1e-300);
            HullPoint& hp = hullNode(i, j);
            hp.xs = xs;
            hp.theta = theta[m] + f * (theta[m + 1] - theta[m]);
            hp.x = placed.point(hp.xs, hp.theta);
        }
    }

    // Outer hemisphere: centred (z = 0) below the middle of the hull's axis, polar axis along the
    // heading; it follows the boat's horizontal position and heading only, not heel or trim.
    const double psi = attitude.heading_rad;
    const Vec3 axis(std::cos(psi), std::sin(psi), 0.0);
    const Vec3 starboard(std::sin(psi), -std::cos(psi), 0.0);
    const Vec3 centre = horizontal(attitude.origin + 0.5 * (hull_->xsMin() + hull_->xsMax()) * axis);
    const double R = o.outerRadius * L;

    // The volume grid is built in a flattened space where the free surface is zeta = 0 and then
    // mapped by z = zeta + eta (1 + zeta / R), which keeps z = -R. On the sheets, the pole lines,
    // the hull and the outer hemisphere eta = h(x, y) at the node, so the sheets lie exactly on
    // z = h. Inside, eta is h at the node too (AtNode: every node below zeta = 0 is under the free
    // surface however steep the wave), or the transfinite interpolation of those edge values over
    // the station's (j, k) plane (Transfinite, steps 3 and 4 below), which costs no evaluation of
    // h and is as smooth as they are; near the sheets it follows h at the sheet node above, so
    // the nodes below zeta = 0 stay under the free surface there too. The map is monotone in zeta.
    auto toFlat = [&](const Vec3& p, double hz) { return Vec3(p.x(), p.y(), (p.z() - hz) / (1.0 + hz / R)); };
    auto fromFlat = [&](Vec3& p, double eta) { p.z() += eta * (1.0 + p.z() / R); };

    auto outerNode = [&](int i, int j) {
        const OuterNodeDirection& n = outerDirection_[i + std::size_t(ni + 1) * j];
        Vec3 p = centre + n.radius * (n.cosAlpha * axis + n.sinAlpha * (n.cosBeta * starboard - n.sinBeta * Vec3::UnitZ()));
        if (n.sinAlpha == 0.0 || j == 0 || j == nj) p.z() = 0.0;
        return p;
    };

    StructuredGrid& g = out.grid;
    if (g.ni() != ni || g.nj() != nj || g.nk() != nk) g = StructuredGrid(ni, nj, nk);
    const double h1 = o.firstCellHeight * L;
    const double extent = o.normalExtent * L;
    // One k-line in the flattened space: nodes from p0 to p1 with departure d and first cell
    // height h1, on a free-surface sheet or pole line (inSurface) with zeta = 0. Per node k it
    // leaves the stretched line parameter line.s[k] (0 at the hull, 1 at the outer node) and the
    // weight line.decay[k] = exp(-s D / extent) of the part near the hull.
    struct LineParameters {
        std::vector<double> s, decay;
    };
    auto flatLine = [&](int i, int j, const Vec3& p0, const Vec3& p1, const Vec3& d, bool inSurface,
                        LineParameters& line) {
        const Vec3 chord = p1 - p0;
        const double D = chord.norm();
        const Vec3 c = chord / D;
        oneSidedStretchNodes(nk, oneSidedStretchingFor(nk, h1 / D), line.s);
        line.decay.resize(nk + 1);
        line.decay[0] = 1.0;
        for (int k = 1; k <= nk; ++k) {
            line.decay[k] = std::exp(-line.s[k] * D / extent);
            Vec3& x = g.node(i, j, k);
            x = k == nk ? p1 : linePoint(p0, D, c, d, line.s[k], line.decay[k]);
            if (inSurface && k < nk) x.z() = 0.0;
        }
    };
    // A sheet or pole line: every node mapped with h at the node; heights[k] = h there
    // (heights[0] = h at the hull node).
    auto surfaceLine = [&](int i, int j, const Vec3& p0, const Vec3& p1, const Vec3& d, double h0,
                           LineParameters& line, std::vector<double>& heights) {
        flatLine(i, j, p0, p1, d, true, line);
        heights.resize(nk + 1);
        heights[0] = h0;
        for (int k = 1; k <= nk; ++k) {
            Vec3& x = g.node(i, j, k);
            heights[k] = h(x.x(), x.y());
            fromFlat(x, heights[k]);
        }
    };
    auto at = [ni](int i, int j) { return i + std::size_t(ni + 1) * j; };
    std::vector<Vec3> hullFlat(out.hullNodes.size());
    std::vector<double> hullHeight(out.hullNodes.size());  // h at the hull nodes
    for (std::size_t n = 0; n < hullFlat.size(); ++n) {
        const Vec3& x = out.hullNodes[n].x;
        hullHeight[n] = h(x.x(), x.y());
        hullFlat[n] = toFlat(x, hullHeight[n]);
    }

    // Pole lines: straight along the axis from FP (AP) to the sphere's pole, in the free surface.
    std::vector<Vec3> dir(std::size_t(ni + 1) * (nj + 1));
    for (int i : {0, ni}) {
        const Vec3 p0 = hullFlat[at(i, 0)], p1 = outerNode(i, 0);
        LineParameters line;
        std::vector<double> heights;
        surfaceLine(i, 0, p0, p1, (p1 - p0).normalized(), hullHeight[at(i, 0)], line, heights);
        for (int j = 0; j <= nj; ++j) dir[at(i, j)] = (p1 - p0).normalized();
    }

    // Departure directions of the k-lines at every other hull node, in the flattened space.
    // The surface slope at a hull node by central differences over 0.005 L: wider than the
    // free-surface cells next to the hull (a y+ ~ 1 first cell is 1e-5 L), whose height
    // differences, divided by their own width, would tilt the lines from step to step.
    const double eps = 5e-3 * L;
    // (h_x, h_y) at the hull nodes, for the transfinite map's tangent planes
    std::vector<Eigen::Vector2d> hullSlope(hullFlat.size(), Eigen::Vector2d::Zero());
#pragma omp parallel for schedule(static)
    for (int i = 1; i < ni; ++i) {
        // Outward normals of the surface grid: the mean of the unit normals of the faces round
        // the node (right-handed (i, j, k): the face area vectors point out of the hull). Unit,
        // not area, weights: across a knife-edge keel the narrow face spanning it counts as
        // much as the sides, so the node's line leaves between them.
        std::vector<Vec3> normal(nj + 1);
        for (int j = 0; j <= nj; ++j) {
            Vec3 n = Vec3::Zero();
            for (int a = i - 1; a <= i; ++a)
                for (int b = std::max(j - 1, 0); b <= std::min(j, nj - 1); ++b) {
                    const Vec3 s = quadArea(hullNode(a, b).x, hullNode(a + 1, b).x,
                                            hullNode(a + 1, b + 1).x, hullNode(a, b + 1).x);
                    if (s.norm() > 0.0) n += s.normalized();
                }
            n.normalize();
            const Vec3& x = hullNode(i, j).x;
            const double hx = (h(x.x() + eps, x.y()) - h(x.x() - eps, x.y())) / (2.0 * eps);
            const double hy = (h(x.x(), x.y() + eps) - h(x.x(), x.y() - eps)) / (2.0 * eps);
            hullSlope[at(i, j)] = Eigen::Vector2d(hx, hy);
            const double hz = hullHeight[at(i, j)], shear = 1.0 + hullFlat[at(i, j)].z() / R;
            normal[j] = Vec3(n.x(), n.y(), (n.z() - shear * (hx * n.x() + hy * n.y())) / (1.0 + hz / R)).normalized();
        }
        // The free-surface sheets leave the waterline along the normal's horizontal part.
        for (int j : {0, nj})
            dir[at(i, j)] = unitOr(horizontal(normal[j]), horizontal(outerNode(i, j) - hullFlat[at(i, j)]));
        for (int j = 1; j < nj; ++j) dir[at(i, j)] = normal[j];
        // The transfinite map's tangent plane at a waterline node takes the slope of the node
        // under it. Its own central difference straddles the waterline, half of it inside the
        // waterplane: next to a trough that falls steeply away from the hull the two planes,
        // extrapolated over normalExtent, differed by more than the first girth row's depth and
        // lifted that row out through the sheet (the IACC's forced roll, OOGrid test). The sheet
        // itself is mapped with h at its nodes, so its plane enters only the difference that
        // the rows next to it take from it.
        hullSlope[at(i, 0)] = hullSlope[at(i, 1)];
        hullSlope[at(i, nj)] = hullSlope[at(i, nj - 1)];
    }
    // Jacobi smoothing of the directions (the sheets' along the waterline, horizontal), with the
    // pole lines' fixed: across a sharp keel or stem the normals of neighbouring nodes differ by
    // up to 180 degrees, and lines that leave along them would twist the cells between;
    // smoothed, they fan out over a few cells instead. The passes are given for the default
    // resolution and scale with the square of the refinement, so that the smoothing spans the
    // same part of the hull on any grid.
    const double refinement = std::max(double(ni) / 60.0, double(nj) / 25.0);
    const int passes = int(std::lround(o.directionSmoothing * std::max(1.0, refinement * refinement)));
    for (int pass = 0; pass < passes; ++pass) {
        std::vector<Vec3> next = dir;
        for (int i = 1; i < ni; ++i)
            for (int j = 0; j <= nj; ++j) {
                const Vec3& d = dir[at(i, j)];
                if (j == 0 || j == nj) {
                    const Vec3 mean = 0.5 * (dir[at(i - 1, j)] + dir[at(i + 1, j)]);
                    next[at(i, j)] = unitOr(horizontal(0.5 * (d + mean)), d);
                } else {
                    const Vec3 mean = 0.25 * (dir[at(i - 1, j)] + dir[at(i + 1, j)] + dir[at(i, j - 1)] + dir[at(i, j + 1)]);
                    next[at(i, j)] = unitOr(0.5 * (d + mean), d);
                }
            }
        dir.swap(next);
    }
    const int blend = o.waterlineBlendCells;
    for (int i = 1; i < ni; ++i)
        for (int j = 1; j < nj; ++j) {
            const Vec3 chord = outerNode(i, j) - hullFlat[at(i, j)];
            Vec3& d = dir[at(i, j)];
            // Near the waterline the lines run under the sheet's: turn them into its direction.
            const int fromWaterline = std::min(j, nj - j);
            if (fromWaterline < blend) {
                const double w = 1.0 - double(fromWaterline) / blend;
                d = unitOr((1.0 - w) * d + w * dir[at(i, j <= nj - j ? 0 : nj)], chord);
            }
            // A line that left upward (the raised side of a heeled hull) would rise towards the
            // free surface and close on the shallower lines above it: those lines leave
            // horizontally instead, parallel to each other and to the sheet.
            d.z() = std::min(d.z(), 0.0);
            d = unitOr(d, chord);
        }

    // Steps 3 and 4: free-surface sheets and volume lines of the stations. The sheets' nodes are
    // mapped with h at the node (they lie on z = h), and so are the outer nodes. A volume node
    // (j, k) inside is mapped with h at the node (VolumeSurfaceMap::AtNode) or with the
    // transfinite interpolation (Boolean sum) of the edge heights of its station's (j, k)
    // plane (Transfinite), which asks for no h of its own: the sheets' S0(k)
    // (j = 0) and S1(k) (j = nj), the outer sphere's Hn(j) (k = nk), and at the hull the tangent
    // plane of h at the hull node, T(j, k) = H0(j) + decay (grad h)(j) . (x_k - x_0), blended
    // by the girth fraction w = tau_j and by the line's own stretched parameter u = s_k:
    //   eta = (1 - u) (T - Tw) + u (Hn - Cn) + (1 - w) S0 + w S1,
    //   Tw = (1 - w) T(0, k) + w T(nj, k),  Cn = (1 - w) S0(nk) + w S1(nk).
    // It equals h on every edge. Near the hull it is h to first order at the line's nodes (the
    // sheets' terms cancel against their tangent planes there), so the first cells keep the
    // height and wall angle of the exact map (the departure directions above assume it); the
    // decay of the line (over normalExtent) keeps the tangent plane from growing with the
    // distance. Near a sheet eta follows S0 (S1), h at the sheet node a small step above.
    // A station asks for h at 2 nk + nj - 1 points instead of (nj + 1) nk.
    const bool transfinite = o.volumeSurfaceMap == VolumeSurfaceMap::Transfinite;
#pragma omp parallel for schedule(dynamic)
    for (int i = 1; i < ni; ++i) {
        LineParameters line, line0, line1;
        std::vector<double> sheet0, sheet1, tangent0(nk + 1), tangent1(nk + 1);
        // The tangent plane of h at hull node (i, j), at node k of its line.
        auto tangent = [&](int j, int k, const LineParameters& l) {
            const Vec3& x0 = hullFlat[at(i, j)];
            const Vec3& x = g.node(i, j, k);
            return hullHeight[at(i, j)] +
                   l.decay[k] * hullSlope[at(i, j)].dot(Eigen::Vector2d(x.x() - x0.x(), x.y() - x0.y()));
        };
        surfaceLine(i, 0, hullFlat[at(i, 0)], outerNode(i, 0), dir[at(i, 0)], hullHeight[at(i, 0)], line0, sheet0);
        surfaceLine(i, nj, hullFlat[at(i, nj)], outerNode(i, nj), dir[at(i, nj)], hullHeight[at(i, nj)], line1, sheet1);
        if (transfinite)
            for (int k = 1; k <= nk; ++k) tangent0[k] = tangent(0, k, line0), tangent1[k] = tangent(nj, k, line1);
        for (int j = 1; j < nj; ++j) {
            const Vec3 p1 = outerNode(i, j);
            flatLine(i, j, hullFlat[at(i, j)], p1, dir[at(i, j)], false, line);
            if (!transfinite) {
                for (int k = 1; k <= nk; ++k) {
                    Vec3& x = g.node(i, j, k);
                    fromFlat(x, h(x.x(), x.y()));
                }
                continue;
            }
            const double w = tau[j];
            const double outer = h(p1.x(), p1.y());
            const double outerDeviation = outer - ((1.0 - w) * sheet0[nk] + w * sheet1[nk]);
            for (int k = 1; k < nk; ++k) {
                const double u = line.s[k];
                const double hullDeviation = tangent(j, k, line) - ((1.0 - w) * tangent0[k] + w * tangent1[k]);
                const double eta = (1.0 - u) * hullDeviation + u * outerDeviation + (1.0 - w) * sheet0[k] + w * sheet1[k];
                fromFlat(g.node(i, j, k), eta);
            }
            fromFlat(g.node(i, j, nk), outer);
        }
    }
    // The hull nodes exactly as found on the hull; the pole lines' copies.
    for (int j = 0; j <= nj; ++j)
        for (int i = 0; i <= ni; ++i) {
            g.node(i, j, 0) = hullNode(i, j).x;
            if ((i == 0 || i == ni) && j > 0)
                for (int k = 1; k <= nk; ++k) g.node(i, j, k) = g.node(i, 0, k);
        }

    out.outerRadius = R;
    out.centre = centre;
    if (o.nondimensional) {
        for (Vec3& x : g.nodes()) x /= L;
        out.outerRadius /= L;
        out.centre /= L;
    }
    g.computeMetrics();

    // A grid with a folded cell is unusable: say where instead of handing it on.
    const auto& vol = g.volumes();
    const auto worst = std::min_element(vol.begin(), vol.end()) - vol.begin();
    if (!(vol[worst] > 0.0)) {
        const int wi = int(worst % ni), wj = int(worst / ni % nj), wk = int(worst / (std::size_t(ni) * nj));
        throw std::runtime_error("OOGridGenerator: cell (" + std::to_string(wi) + ", " +
                                 std::to_string(wj) + ", " + std::to_string(wk) +
                                 ") has non-positive volume " + std::to_string(vol[worst]) +
                                 " at " + attitudeText(attitude));
    }
}

FaceBlock OOGrid::hullFaces() const { return {2, {0, 0, 0}, {grid.ni(), grid.nj(), 1}}; }
FaceBlock OOGrid::outerFaces() const {
    return {2, {0, 0, grid.nk()}, {grid.ni(), grid.nj(), grid.nk() + 1}};
}
FaceBlock OOGrid::starboardSurfaceFaces() const { return {1, {0, 0, 0}, {grid.ni(), 1, grid.nk()}}; }
FaceBlock OOGrid::portSurfaceFaces() const {
    return {1, {0, grid.nj(), 0}, {grid.ni(), grid.nj() + 1, grid.nk()}};
}
FaceBlock OOGrid::forePoleFaces() const { return {0, {0, 0, 0}, {1, grid.nj(), grid.nk()}}; }
FaceBlock OOGrid::aftPoleFaces() const {
    return {0, {grid.ni(), 0, 0}, {grid.ni() + 1, grid.nj(), grid.nk()}};
}

GridNodeMotion gridMotion(const StructuredGrid& before, const StructuredGrid& after, double dt) {
    if (!(dt > 0.0)) throw std::invalid_argument("gridMotion: dt must be > 0");
    GridNodeMotion m;
    m.swept = sweptVolumes(before, after);  // checks the sizes
    m.nodeVelocity.resize(before.nodeCount());
    for (std::size_t n = 0; n < m.nodeVelocity.size(); ++n)
        m.nodeVelocity[n] = (after.nodes()[n] - before.nodes()[n]) / dt;
    return m;
}

namespace {

double percentile95(std::vector<double>& v) {
    const auto at = v.begin() + std::ptrdiff_t(0.95 * double(v.size() - 1));
    std::nth_element(v.begin(), at, v.end());
    return *at;
}

double angle_deg(const Vec3& a, const Vec3& b) {
    return radToDeg(std::acos(std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0)));
}

}  // namespace

GridQuality measureGridQuality(const OOGrid& og, int waterlineBand) {
    const StructuredGrid& g = og.grid;
    const int ni = g.ni(), nj = g.nj(), nk = g.nk();
    GridQuality q;
    q.cells = g.cellCount();
    std::vector<double> skew(q.cells), aspect(q.cells), closure(q.cells);
#pragma omp parallel for collapse(2) schedule(static)
    for (int k = 0; k < nk; ++k)
        for (int j = 0; j < nj; ++j)
            for (int i = 0; i < ni; ++i) {
                const std::size_t c = g.cellIndex(i, j, k);
                // Mean edge vectors along i, j, k.
                std::array<Vec3, 3> e{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
                for (int a = 0; a < 2; ++a)
                    for (int b = 0; b < 2; ++b) {
                        e[0] += g.node(i + 1, j + a, k + b) - g.node(i, j + a, k + b);
                        e[1] += g.node(i + a, j + 1, k + b) - g.node(i + a, j, k + b);
                        e[2] += g.node(i + a, j + b, k + 1) - g.node(i + a, j + b, k);
                    }
                skew[c] = 0.0;
                for (int d = 0; d < 3; ++d)
                    skew[c] = std::max(skew[c], std::abs(angle_deg(e[d], e[(d + 1) % 3]) - 90.0));
                const double lmax = std::max({e[0].norm(), e[1].norm(), e[2].norm()});
                const double lmin = std::min({e[0].norm(), e[1].norm(), e[2].norm()});
                aspect[c] = lmax / lmin;
                const std::array<Vec3, 6> faces{g.faceArea(0, i + 1, j, k), -g.faceArea(0, i, j, k),
                                                g.faceArea(1, i, j + 1, k), -g.faceArea(1, i, j, k),
                                                g.faceArea(2, i, j, k + 1), -g.faceArea(2, i, j, k)};
                Vec3 sum = Vec3::Zero();
                double scale = 0.0;
                for (const Vec3& f : faces) {
                    sum += f;
                    scale += f.norm();
                }
                closure[c] = sum.norm() / scale;
            }
    const auto& vol = g.volumes();
    const auto [minV, maxV] = std::minmax_element(vol.begin(), vol.end());
    q.minVolume = *minV;
    q.maxVolume = *maxV;
    q.totalVolume = 0.0;
    for (double v : vol) q.totalVolume += v;
    q.maxSkew_deg = *std::max_element(skew.begin(), skew.end());
    for (double s : skew) q.meanSkew_deg += s / double(q.cells);
    q.p95Skew_deg = percentile95(skew);
    q.maxAspect = *std::max_element(aspect.begin(), aspect.end());
    q.maxClosure = *std::max_element(closure.begin(), closure.end());

    std::vector<double> wall, offPoles;
    for (int j = 0; j < nj; ++j)
        for (int i = 0; i < ni; ++i) {
            Vec3 ek = Vec3::Zero();
            for (int a = 0; a < 2; ++a)
                for (int b = 0; b < 2; ++b) ek += g.node(i + a, j + b, 1) - g.node(i + a, j + b, 0);
            wall.push_back(angle_deg(g.faceArea(2, i, j, 0), ek));
            if (i > 0 && i < ni - 1 && j >= waterlineBand && j < nj - waterlineBand)
                offPoles.push_back(wall.back());
        }
    q.maxWallNonOrthogonality_deg = *std::max_element(wall.begin(), wall.end());
    for (double w : wall) q.meanWallNonOrthogonality_deg += w / double(wall.size());
    q.p95WallNonOrthogonality_deg = offPoles.empty() ? 0.0 : percentile95(offPoles);
    return q;
}

void writeVtkStructuredGrid(const StructuredGrid& g, const std::string& path) {
    std::ofstream f(path);
    if (!f) throw std::runtime_error("writeVtkStructuredGrid: cannot open '" + path + "' for writing");
    const std::string extent = "0 " + std::to_string(g.ni()) + " 0 " + std::to_string(g.nj()) + " 0 " +
                               std::to_string(g.nk());
    f.precision(12);
    f << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"StructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<StructuredGrid WholeExtent=\"" << extent << "\">\n"
      << "<Piece Extent=\"" << extent << "\">\n"
      << "<CellData Scalars=\"volume\">\n"
      << "<DataArray type=\"Float64\" Name=\"volume\" format=\"ascii\">\n";
    // Both VTK and StructuredGrid run i fastest, then j, then k.
    for (double v : g.volumes()) f << v << '\n';
    f << "</DataArray>\n</CellData>\n<Points>\n"
      << "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const Vec3& x : g.nodes()) f << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
    f << "</DataArray>\n</Points>\n</Piece>\n</StructuredGrid>\n</VTKFile>\n";
    if (!f) throw std::runtime_error("writeVtkStructuredGrid: writing '" + path + "' failed");
}

}  // namespace sailtank
