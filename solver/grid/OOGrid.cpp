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

namespace {

// Vinokur's one-sided tanh stretching s(zeta) = 1 + tanh(B (zeta - 1)) / tanh(B) on [0, 1],
// clustered at zeta = 0. B = 0 stands for the uniform distribution.
double oneSidedStretch(double zeta, double B) {
    return B == 0.0 ? zeta : 1.0 + std::tanh(B * (zeta - 1.0)) / std::tanh(B);
}

// Symmetric two-sided tanh stretching, clustered at both ends.
double twoSidedStretch(double u, double B) {
    return B == 0.0 ? u : 0.5 * (1.0 + std::tanh(B * (u - 0.5)) / std::tanh(0.5 * B));
}

// The B for which stretch(1/n, B) = first; 0 if the uniform spacing 1/n is already as fine.
// The stretch at 1/n falls monotonically with B, so bisection is safe.
template <class Stretch>
double stretchingFor(int n, double first, Stretch stretch) {
    const double z1 = 1.0 / n;
    if (first >= z1) return 0.0;
    double lo = 0.0, hi = 1.0;
    while (stretch(z1, hi) > first) hi *= 2.0;
    for (int it = 0; it < 200 && hi - lo > 1e-14 * hi; ++it) {
        const double mid = 0.5 * (lo + hi);
        (stretch(z1, mid) > first ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

Vec3 horizontal(const Vec3& v) { return Vec3(v.x(), v.y(), 0.0); }

// Unit vector along v, or along `fallback` when v is (nearly) zero.
Vec3 unitOr(const Vec3& v, const Vec3& fallback) {
    const double n = v.norm();
    return n > 1e-12 ? Vec3(v / n) : Vec3(fallback.normalized());
}

// Node along the k-line from hull node p0 to outer node p1 at stretched parameter s: it leaves
// p0 along the unit departure direction d and turns to the chord over the distance `extent`.
// Exactly p0 at s = 0 and p1 at s = 1; the first cell height is s_1 |p1 - p0|.
Vec3 linePoint(const Vec3& p0, const Vec3& chord, const Vec3& d, double s, double extent) {
    const double D = chord.norm();
    const Vec3 c = chord / D;
    const double w = (1.0 - s) * std::exp(-s * D / extent);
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
}

OOGrid OOGridGenerator::generate(const Attitude& attitude, const FreeSurfaceHeight& h) const {
    const OOGridOptions& o = options_;
    const int ni = o.ni, nj = o.nj, nk = o.nk;
    const double L = o.referenceLength_m;
    const PlacedHull placed{hull_, attitude};
    WaterlineOptions waterlineOptions = o.waterline;
    waterlineOptions.stations = ni + 1;  // the grid's stations, see step 2
    const WaterlineSearch search(placed, h, waterlineOptions);

    OOGrid out;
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
    std::vector<double> tau(nj + 1);
    const double girthB = stretchingFor(nj, o.waterlineSpacing / nj, twoSidedStretch);
    for (int j = 0; j <= nj; ++j) tau[j] = twoSidedStretch(double(j) / nj, girthB);
    tau[0] = 0.0;
    tau[nj] = 1.0;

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
    // mapped by z = zeta + h(x, y) (1 + zeta / R), which keeps z = -R and puts the sheets, the
    // pole lines and the rim of the hemisphere exactly on z = h; it is monotone in zeta, so a node
    // below zeta = 0 stays under the free surface however steep the wave.
    auto toFlat = [&](const Vec3& p) {
        const double hz = h(p.x(), p.y());
        return Vec3(p.x(), p.y(), (p.z() - hz) / (1.0 + hz / R));
    };
    auto fromFlat = [&](Vec3& p) { p.z() += h(p.x(), p.y()) * (1.0 + p.z() / R); };

    const double dAlpha = kPi / ni;
    // Outer nodes (flattened space) at R (1 + (dalpha^2 + sin^2 alpha dbeta^2) / 12): bilinear
    // faces between nodes on a sphere fall short of it by that mean depth, so the outer faces
    // then enclose the hemisphere's volume (an inscribed polyhedron would be 0.3 % short on the
    // default grid).
    auto outerNode = [&](int i, int j) {
        const double sa = (i == 0 || i == ni) ? 0.0 : std::sin(dAlpha * i);
        const double ca = i == ni ? -1.0 : std::cos(dAlpha * i);
        const double beta = kPi * tau[j];
        const double dBeta = kPi * (j == 0 ? tau[1] : j == nj ? 1.0 - tau[nj - 1]
                                                                : 0.5 * (tau[j + 1] - tau[j - 1]));
        const double r = R * (1.0 + (dAlpha * dAlpha + sa * sa * dBeta * dBeta) / 12.0);
        Vec3 p = centre + r * (ca * axis + sa * (std::cos(beta) * starboard - std::sin(beta) * Vec3::UnitZ()));
        if (sa == 0.0 || j == 0 || j == nj) p.z() = 0.0;
        return p;
    };

    StructuredGrid& g = out.grid;
    g = StructuredGrid(ni, nj, nk);
    const double h1 = o.firstCellHeight * L;
    const double extent = o.normalExtent * L;
    // One k-line (flattened space): nodes from p0 to p1 with departure d, first cell height h1;
    // on a free-surface sheet or pole line (inSurface) its interior nodes get zeta = 0.
    auto fillLine = [&](int i, int j, const Vec3& p0, const Vec3& p1, const Vec3& d, bool inSurface) {
        const Vec3 chord = p1 - p0;
        const double B = stretchingFor(nk, h1 / chord.norm(), oneSidedStretch);
        for (int k = 1; k < nk; ++k) {
            g.node(i, j, k) = linePoint(p0, chord, d, oneSidedStretch(double(k) / nk, B), extent);
            if (inSurface) g.node(i, j, k).z() = 0.0;
        }
        g.node(i, j, nk) = p1;
    };
    auto at = [ni](int i, int j) { return i + std::size_t(ni + 1) * j; };
    std::vector<Vec3> hullFlat(out.hullNodes.size());
#pragma omp parallel for schedule(static)
    for (std::size_t n = 0; n < hullFlat.size(); ++n) hullFlat[n] = toFlat(out.hullNodes[n].x);

    // Pole lines: straight along the axis from FP (AP) to the sphere's pole, in the free surface.
    std::vector<Vec3> dir(std::size_t(ni + 1) * (nj + 1));
    for (int i : {0, ni}) {
        const Vec3 p0 = hullFlat[at(i, 0)], p1 = outerNode(i, 0);
        fillLine(i, 0, p0, p1, (p1 - p0).normalized(), true);
        for (int j = 0; j <= nj; ++j) dir[at(i, j)] = (p1 - p0).normalized();
    }

    // Departure directions of the k-lines at every other hull node, in the flattened space.
    const int blend = o.waterlineBlendCells;
    const double eps = 1e-7 * L;
#pragma omp parallel for schedule(static)
    for (int i = 1; i < ni; ++i) {
        // Outward normals of the surface grid (right-handed (i, j, k): t_i x t_j points out),
        // carried into the flattened space so that the mapped line leaves along them.
        std::vector<Vec3> normal(nj + 1);
        for (int j = 0; j <= nj; ++j) {
            const Vec3 ti = hullNode(i + 1, j).x - hullNode(i - 1, j).x;
            const Vec3 tj = hullNode(i, std::min(j + 1, nj)).x - hullNode(i, std::max(j - 1, 0)).x;
            const Vec3 n = ti.cross(tj).normalized();
            const Vec3& x = hullNode(i, j).x;
            const double hx = (h(x.x() + eps, x.y()) - h(x.x() - eps, x.y())) / (2.0 * eps);
            const double hy = (h(x.x(), x.y() + eps) - h(x.x(), x.y() - eps)) / (2.0 * eps);
            const double hz = h(x.x(), x.y()), shear = 1.0 + hullFlat[at(i, j)].z() / R;
            normal[j] = Vec3(n.x(), n.y(), (n.z() - shear * (hx * n.x() + hy * n.y())) / (1.0 + hz / R)).normalized();
        }
        // The free-surface sheets leave the waterline along the normal's horizontal part.
        for (int j : {0, nj})
            dir[at(i, j)] = unitOr(horizontal(normal[j]), horizontal(outerNode(i, j) - hullFlat[at(i, j)]));
        for (int j = 1; j < nj; ++j) {
            const Vec3 chord = outerNode(i, j) - hullFlat[at(i, j)];
            // Near the waterline the direction turns into the sheet's.
            Vec3 d = normal[j];
            const int fromWaterline = std::min(j, nj - j);
            if (fromWaterline < blend) {
                const double w = std::pow(1.0 - double(fromWaterline) / blend, 2);
                d = unitOr((1.0 - w) * d + w * dir[at(i, j <= nj - j ? 0 : nj)], chord);
            }
            dir[at(i, j)] = d;
        }
    }
    // Jacobi smoothing of the interior directions: across a sharp keel or stem the normals of
    // neighbouring nodes differ by up to 180 degrees, and lines that leave along them would twist
    // the cells between; smoothed, they fan out over a few cells instead.
    for (int pass = 0; pass < o.directionSmoothing; ++pass) {
        std::vector<Vec3> next = dir;
#pragma omp parallel for schedule(static)
        for (int i = 1; i < ni; ++i)
            for (int j = 1; j < nj; ++j) {
                const Vec3 mean = 0.25 * (dir[at(i - 1, j)] + dir[at(i + 1, j)] + dir[at(i, j - 1)] + dir[at(i, j + 1)]);
                next[at(i, j)] = unitOr(0.5 * (dir[at(i, j)] + mean), dir[at(i, j)]);
            }
        dir.swap(next);
    }
    // A line that leaves upward (the raised side of a heeled hull) rises at most about
    // d_z extent / e before it turns to the chord; capping d_z at 1.2 depth / extent keeps it
    // below half its starting depth, under the free surface and in order with its neighbours.
#pragma omp parallel for schedule(static)
    for (int i = 1; i < ni; ++i)
        for (int j = 1; j < nj; ++j) {
            Vec3& d = dir[at(i, j)];
            d.z() = std::min(d.z(), 1.2 * std::max(-hullFlat[at(i, j)].z(), 0.0) / extent);
            d = unitOr(d, outerNode(i, j) - hullFlat[at(i, j)]);
        }

    // Steps 3 and 4: free-surface sheets and volume lines of the stations.
#pragma omp parallel for schedule(dynamic)
    for (int i = 1; i < ni; ++i)
        for (int j = 0; j <= nj; ++j)
            fillLine(i, j, hullFlat[at(i, j)], outerNode(i, j), dir[at(i, j)], j == 0 || j == nj);
    // Back to the physical space; the hull nodes exactly as found on the hull.
#pragma omp parallel for collapse(2) schedule(static)
    for (int k = 1; k <= nk; ++k)
        for (int j = 0; j <= nj; ++j)
            for (int i = 0; i <= ni; ++i) {
                if ((i == 0 || i == ni) && j > 0) continue;
                fromFlat(g.node(i, j, k));
            }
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
    return out;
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

GridMotion gridMotion(const StructuredGrid& before, const StructuredGrid& after, double dt) {
    if (!(dt > 0.0)) throw std::invalid_argument("gridMotion: dt must be > 0");
    GridMotion m;
    m.swept = sweptVolumes(before, after);  // checks the sizes
    m.nodeVelocity.resize(before.nodeCount());
    for (std::size_t n = 0; n < m.nodeVelocity.size(); ++n)
        m.nodeVelocity[n] = (after.nodes()[n] - before.nodes()[n]) / dt;
    return m;
}

GridQuality measureGridQuality(const OOGrid& og) {
    const StructuredGrid& g = og.grid;
    const int ni = g.ni(), nj = g.nj(), nk = g.nk();
    GridQuality q;
    q.cells = g.cellCount();
    double minV = std::numeric_limits<double>::max(), maxV = 0.0, skew = 0.0, skewSum = 0.0,
           aspect = 0.0, closure = 0.0, total = 0.0;
#pragma omp parallel for collapse(2) reduction(min : minV) \
    reduction(max : maxV, skew, aspect, closure) reduction(+ : skewSum, total)
    for (int k = 0; k < nk; ++k)
        for (int j = 0; j < nj; ++j)
            for (int i = 0; i < ni; ++i) {
                const double v = g.volume(i, j, k);
                minV = std::min(minV, v);
                maxV = std::max(maxV, v);
                total += v;
                // Mean edge vectors along i, j, k.
                std::array<Vec3, 3> e{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
                for (int a = 0; a < 2; ++a)
                    for (int b = 0; b < 2; ++b) {
                        e[0] += g.node(i + 1, j + a, k + b) - g.node(i, j + a, k + b);
                        e[1] += g.node(i + a, j + 1, k + b) - g.node(i + a, j, k + b);
                        e[2] += g.node(i + a, j + b, k + 1) - g.node(i + a, j + b, k);
                    }
                double cellSkew = 0.0;
                for (int d = 0; d < 3; ++d) {
                    const Vec3& u = e[d];
                    const Vec3& w = e[(d + 1) % 3];
                    const double angle = std::acos(std::clamp(u.dot(w) / (u.norm() * w.norm()), -1.0, 1.0));
                    cellSkew = std::max(cellSkew, std::abs(radToDeg(angle) - 90.0));
                }
                skew = std::max(skew, cellSkew);
                skewSum += cellSkew;
                const double lmax = std::max({e[0].norm(), e[1].norm(), e[2].norm()});
                const double lmin = std::min({e[0].norm(), e[1].norm(), e[2].norm()});
                aspect = std::max(aspect, lmax / lmin);
                const Vec3 sum = g.faceArea(0, i + 1, j, k) - g.faceArea(0, i, j, k) +
                                 g.faceArea(1, i, j + 1, k) - g.faceArea(1, i, j, k) +
                                 g.faceArea(2, i, j, k + 1) - g.faceArea(2, i, j, k);
                const double scale = g.faceArea(0, i + 1, j, k).norm() + g.faceArea(0, i, j, k).norm() +
                                     g.faceArea(1, i, j + 1, k).norm() + g.faceArea(1, i, j, k).norm() +
                                     g.faceArea(2, i, j, k + 1).norm() + g.faceArea(2, i, j, k).norm();
                closure = std::max(closure, sum.norm() / scale);
            }
    double wall = 0.0, wallSum = 0.0;
#pragma omp parallel for collapse(2) reduction(max : wall) reduction(+ : wallSum)
    for (int j = 0; j < nj; ++j)
        for (int i = 0; i < ni; ++i) {
            const Vec3& S = g.faceArea(2, i, j, 0);
            Vec3 ek = Vec3::Zero();
            for (int a = 0; a < 2; ++a)
                for (int b = 0; b < 2; ++b) ek += g.node(i + a, j + b, 1) - g.node(i + a, j + b, 0);
            const double angle =
                radToDeg(std::acos(std::clamp(S.dot(ek) / (S.norm() * ek.norm()), -1.0, 1.0)));
            wall = std::max(wall, angle);
            wallSum += angle;
        }
    q.minVolume = minV;
    q.maxVolume = maxV;
    q.maxSkew_deg = skew;
    q.meanSkew_deg = skewSum / double(q.cells);
    q.maxAspect = aspect;
    q.maxClosure = closure;
    q.totalVolume = total;
    q.maxWallNonOrthogonality_deg = wall;
    q.meanWallNonOrthogonality_deg = wallSum / (double(ni) * nj);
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
