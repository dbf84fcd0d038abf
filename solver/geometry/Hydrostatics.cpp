// Hydrostatics in a flat free surface: each hull-fixed station's section, clipped by the
// waterplane, integrated by Green's theorem; Simpson's rule along the hull axis.
#include "solver/geometry/Hydrostatics.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "solver/core/Scales.hpp"

namespace sailtank {

namespace {

constexpr int kSubCells = 8;         // sub-cell clipping of wetted quads cut by the waterplane
constexpr int kTipBisections = 32;   // ends of the wetted range along the axis
constexpr int kCrossingIterations = 30;  // waterline crossing between two girth points

// The heading-aligned horizontal axes: hydrostatic levers are measured along and across the boat.
struct Horizontal {
    Vec3 along, across;
    explicit Horizontal(double heading)
        : along(std::cos(heading), std::sin(heading), 0.0),
          across(-std::sin(heading), std::cos(heading), 0.0) {}
};

// Area of the part of triangle (a, b, c) with depth d < 0 (ground z).
double wetTriangleArea(const Vec3* p, const double* d) {
    Vec3 out[4];
    int n = 0;
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3;
        if (d[i] < 0.0) out[n++] = p[i];
        if ((d[i] < 0.0) != (d[j] < 0.0)) out[n++] = p[i] + (p[j] - p[i]) * (d[i] / (d[i] - d[j]));
    }
    double area = 0.0;
    for (int k = 1; k + 1 < n; ++k) area += 0.5 * (out[k] - out[0]).cross(out[k + 1] - out[0]).norm();
    return area;
}

// Root of f in [a, b] with f(a), f(b) of opposite signs: regula falsi with the Illinois
// modification (superlinear, and never leaves the bracket).
template <class F>
double illinoisRoot(F&& f, double a, double b, double fa, double fb, int iterations, double tol) {
    int side = 0;
    double t = a;
    for (int it = 0; it < iterations && std::abs(b - a) > tol; ++it) {
        t = (a * fb - b * fa) / (fb - fa);
        const double ft = f(t);
        if (ft == 0.0) break;
        if ((ft < 0.0) == (fa < 0.0)) {
            a = t, fa = ft;
            if (side == -1) fb *= 0.5;
            side = -1;
        } else {
            b = t, fb = ft;
            if (side == 1) fa *= 0.5;
            side = 1;
        }
    }
    return t;
}

// Simpson weights on n (odd) equally spaced points over [a, b].
std::vector<double> simpsonWeights(int n, double a, double b) {
    std::vector<double> w(n, 0.0);
    if (b <= a) return w;
    const double h = (b - a) / (n - 1);
    for (int i = 0; i < n; ++i) w[i] = h / 3.0 * ((i == 0 || i == n - 1) ? 1.0 : (i % 2 ? 4.0 : 2.0));
    return w;
}

}  // namespace

Hydrostatics::Hydrostatics(const HullSurface& hull, HydrostaticsOptions options)
    : hull_(&hull), options_(options) {
    if (options_.stations < 3 || options_.girthPoints < 8 || !(options_.waterDensity > 0.0)) {
        std::ostringstream m;
        m << "Hydrostatics options: stations = " << options_.stations << " (>= 3 expected), "
          << "girthPoints = " << options_.girthPoints << " (>= 8 expected), waterDensity = "
          << options_.waterDensity << " kg/m^3 (> 0 expected)";
        throw std::runtime_error(m.str());
    }
    if (options_.stations % 2 == 0) ++options_.stations;  // Simpson's rule wants an odd count
    // Girth intervals a multiple of 4, so that port, keel, starboard and deck centre are vertices.
    options_.girthPoints = 4 * ((options_.girthPoints + 2) / 4) + 1;
}

double Hydrostatics::girthTheta(int k) const {
    return kThetaDeckStart + 2.0 * kPi * k / (options_.girthPoints - 1);
}

bool Hydrostatics::stationWet(const Attitude& attitude, double xs) const {
    for (int k = 0; k + 1 < options_.girthPoints; ++k)
        if (attitude.toGround(hull_->point(xs, girthTheta(k))).z() < 0.0) return true;
    return false;
}

std::pair<double, double> Hydrostatics::wettedRange(const Attitude& attitude) const {
    // Coarse scan for wet stations, then bisection for where the wetted range ends.
    constexpr int kScan = 100;
    const double a = hull_->xsMin(), b = hull_->xsMax();
    int first = -1, last = -1;
    for (int i = 0; i <= kScan; ++i) {
        if (stationWet(attitude, a + (b - a) * i / kScan)) {
            if (first < 0) first = i;
            last = i;
        }
    }
    if (first < 0) return {0.0, 0.0};
    auto tip = [&](double wet, double dry) {
        for (int it = 0; it < kTipBisections; ++it) {
            const double m = 0.5 * (wet + dry);
            (stationWet(attitude, m) ? wet : dry) = m;
        }
        return wet;
    };
    const double xa = first == 0 ? a : tip(a + (b - a) * first / kScan, a + (b - a) * (first - 1) / kScan);
    const double xf = last == kScan ? b : tip(a + (b - a) * last / kScan, a + (b - a) * (last + 1) / kScan);
    return {xa, xf};
}

Vec3 Hydrostatics::waterlineCrossing(const Attitude& attitude, double xs, int k, double dk,
                                     double dj) const {
    // The section's crossing of z = 0 between girth points k and k + 1, on the surface itself
    // (not the chord), so that the waterplane and the clipped section end on the true waterline.
    const double t = illinoisRoot(
        [&](double th) { return attitude.toGround(hull_->point(xs, th)).z(); }, girthTheta(k),
        girthTheta(k + 1), dk, dj, kCrossingIterations, 1e-13);
    return hull_->point(xs, t);
}

HydrostaticResult Hydrostatics::integrate(const Attitude& attitude, const Vec3& cg,
                                          bool surfaceTerms) const {
    HydrostaticResult r;
    const auto [xa, xf] = wettedRange(attitude);
    if (!(xf > xa)) return r;
    const int ns = options_.stations, ng = options_.girthPoints;
    const Mat3 R = attitude.rotation();
    const Horizontal hz(attitude.heading_rad);
    const std::vector<double> wx = simpsonWeights(ns, xa, xf);
    const double dx = (xf - xa) / (ns - 1);
    // Hull-fixed points and their ground depths on the station x girth grid.
    std::vector<Vec3> P(static_cast<size_t>(ns) * ng);
    std::vector<double> D(P.size());
    // Threads only pay off on fine tables; the coarse ones of the fast motion model stay serial.
#pragma omp parallel for schedule(static) if (P.size() > 20000)
    for (int i = 0; i < ns; ++i)
        for (int k = 0; k < ng; ++k) {
            const size_t id = static_cast<size_t>(i) * ng + k;
            P[id] = hull_->point(xa + dx * i, girthTheta(k));
            D[id] = attitude.toGround(P[id]).z();
        }
    // Waterplane strips between stations: chord length times dX / sqrt(1 - N_X^2), where N is
    // the waterplane normal in the hull frame.
    const double stripScale = 1.0 / std::sqrt(std::max(1e-12, 1.0 - R(2, 0) * R(2, 0)));
    const Vec3 chordDir = (R * Vec3::UnitX()).cross(Vec3::UnitZ());
    double vol = 0.0, mX = 0.0, mY = 0.0, mZ = 0.0, endFaces = 0.0;
    double aw = 0.0, ax = 0.0, ay = 0.0, axx = 0.0, ayy = 0.0;
    double xMin = 1e300, xMax = -1e300, yMin = 1e300, yMax = -1e300;
    std::vector<Eigen::Vector2d> poly;
    std::vector<Vec3> crossings;
    for (int i = 0; i < ns; ++i) {
        const Vec3* p = &P[static_cast<size_t>(i) * ng];
        const double* d = &D[static_cast<size_t>(i) * ng];
        // The section (last girth point = first) clipped to the wet side, Sutherland-Hodgman.
        poly.clear();
        crossings.clear();
        for (int k = 0; k + 1 < ng; ++k) {
            const int j = k + 1;
            if (d[k] < 0.0) poly.emplace_back(p[k].y(), p[k].z());
            if ((d[k] < 0.0) != (d[j] < 0.0)) {
                const Vec3 c = waterlineCrossing(attitude, xa + dx * i, k, d[k], d[j]);
                poly.emplace_back(c.y(), c.z());
                crossings.push_back(R * c + attitude.origin);
            }
        }
        // Green's theorem: area and first moments (the girth runs clockwise in (Y, Z)).
        double a = 0.0, sy = 0.0, sz = 0.0;
        for (size_t k = 0; k < poly.size(); ++k) {
            const auto& u = poly[k];
            const auto& v = poly[(k + 1) % poly.size()];
            const double c = u.x() * v.y() - v.x() * u.y();
            a -= 0.5 * c;
            sy -= (u.x() + v.x()) * c / 6.0;
            sz -= (u.y() + v.y()) * c / 6.0;
        }
        const double xs = xa + dx * i;
        // An end section under water is an immersed end face (a transom): it is wetted too.
        if ((i == 0 && xa <= hull_->xsMin()) || (i == ns - 1 && xf >= hull_->xsMax())) endFaces += a;
        vol += wx[i] * a;
        mX += wx[i] * a * xs;
        mY += wx[i] * sy;
        mZ += wx[i] * sz;
        if (!surfaceTerms) continue;
        // Waterplane chords: the crossings sorted along the line, taken in pairs.
        std::sort(crossings.begin(), crossings.end(),
                  [&](const Vec3& u, const Vec3& v) { return u.dot(chordDir) < v.dot(chordDir); });
        for (size_t k = 0; k + 1 < crossings.size(); k += 2) {
            const Vec3 &u = crossings[k], &v = crossings[k + 1];
            const double len = (v - u).norm();
            const double ux = u.dot(hz.along), vx = v.dot(hz.along);
            const double uy = u.dot(hz.across), vy = v.dot(hz.across);
            const double w = wx[i] * stripScale;
            aw += w * len;
            ax += w * len * 0.5 * (ux + vx);
            ay += w * len * 0.5 * (uy + vy);
            axx += w * len * (ux * ux + ux * vx + vx * vx) / 3.0;
            ayy += w * len * (uy * uy + uy * vy + vy * vy) / 3.0;
            xMin = std::min({xMin, ux, vx}), xMax = std::max({xMax, ux, vx});
            yMin = std::min({yMin, uy, vy}), yMax = std::max({yMax, uy, vy});
        }
    }
    const double rho = options_.waterDensity;
    r.volume_m3 = vol;
    r.displacement_kg = rho * vol;
    if (vol > 0.0) {
        const Vec3 cbHull(mX / vol, mY / vol, mZ / vol);
        r.lcb_m = cbHull.x();
        r.vcb_m = cbHull.z();
        r.centreOfBuoyancy = attitude.toGround(cbHull);
    }
    if (!surfaceTerms) return r;

    // Wetted area: quads of the station x girth grid; those the waterplane cuts are refined
    // into sub-cells whose triangles are clipped exactly.
    double wetted = endFaces;
    for (int i = 0; i + 1 < ns; ++i)
        for (int k = 0; k + 1 < ng; ++k) {
            const size_t c0 = static_cast<size_t>(i) * ng + k, c1 = c0 + ng;
            const double d4[4] = {D[c0], D[c1], D[c1 + 1], D[c0 + 1]};
            const int wetCorners = (d4[0] < 0) + (d4[1] < 0) + (d4[2] < 0) + (d4[3] < 0);
            if (wetCorners == 4) {
                wetted += 0.5 * (P[c1 + 1] - P[c0]).cross(P[c0 + 1] - P[c1]).norm();
            } else if (wetCorners > 0) {
                const double x0 = xa + dx * i, t0 = girthTheta(k), t1 = girthTheta(k + 1);
                Vec3 q[kSubCells + 1][kSubCells + 1];
                double e[kSubCells + 1][kSubCells + 1];
                for (int a = 0; a <= kSubCells; ++a)
                    for (int b = 0; b <= kSubCells; ++b) {
                        q[a][b] = hull_->point(x0 + dx * a / kSubCells,
                                               t0 + (t1 - t0) * b / kSubCells);
                        e[a][b] = (R * q[a][b] + attitude.origin).z();
                    }
                for (int a = 0; a < kSubCells; ++a)
                    for (int b = 0; b < kSubCells; ++b) {
                        const Vec3 t1p[3] = {q[a][b], q[a + 1][b], q[a + 1][b + 1]};
                        const double t1d[3] = {e[a][b], e[a + 1][b], e[a + 1][b + 1]};
                        const Vec3 t2p[3] = {q[a][b], q[a + 1][b + 1], q[a][b + 1]};
                        const double t2d[3] = {e[a][b], e[a + 1][b + 1], e[a][b + 1]};
                        wetted += wetTriangleArea(t1p, t1d) + wetTriangleArea(t2p, t2d);
                    }
            }
        }
    r.wettedArea_m2 = wetted;
    r.waterplaneArea_m2 = aw;
    if (aw > 0.0) {
        const double cx = ax / aw, cy = ay / aw;
        r.waterplaneCentroid = cx * hz.along + cy * hz.across;
        r.lwl_m = xMax - xMin;
        r.bwl_m = yMax - yMin;
        if (vol > 0.0) {
            // GM = KB + BM - KG with BM = I / V about the waterplane's centroidal axes.
            const double iT = ayy - aw * cy * cy, iL = axx - aw * cx * cx;
            const double zbg = r.centreOfBuoyancy.z() - attitude.toGround(cg).z();
            r.gmTransverse_m = zbg + iT / vol;
            r.gmLongitudinal_m = zbg + iL / vol;
        }
    }
    return r;
}

HydrostaticResult Hydrostatics::compute(const Attitude& attitude, const Vec3& centreOfGravity) const {
    return integrate(attitude, centreOfGravity, true);
}

double Hydrostatics::totalVolume() const {
    // Sunk far below the surface, every station is wet.
    const double depth = 10.0 * (hull_->xsMax() - hull_->xsMin()) + 1.0;
    return integrate(Attitude::fromHeelTrimSinkage(0.0, 0.0, depth), Vec3::Zero(), false).volume_m3;
}

EquilibriumResult Hydrostatics::equilibrium(double mass_kg, const Vec3& cg, double heelingMoment_nm,
                                            std::optional<double> fixedHeel_rad) const {
    return balance(mass_kg, cg, heelingMoment_nm, fixedHeel_rad, std::nullopt);
}

EquilibriumResult Hydrostatics::balance(double mass_kg, const Vec3& cg, double heelingMoment_nm,
                                        std::optional<double> fixedHeel_rad,
                                        std::optional<Eigen::Vector2d> start) const {
    EquilibriumResult res;
    const double rho = options_.waterDensity, g = PhysicalConstants{}.gravity;
    const double span = hull_->xsMax() - hull_->xsMin();
    if (!(mass_kg > 0.0) || !cg.allFinite()) {
        std::ostringstream m;
        m << "no equilibrium: mass " << mass_kg << " kg (> 0 expected) or a non-finite CG";
        res.message = m.str();
        return res;
    }
    const double buoyancyMax = rho * totalVolume();
    if (mass_kg >= buoyancyMax) {
        std::ostringstream m;
        m << "no equilibrium: mass " << mass_kg << " kg is not less than the buoyancy of the fully "
          << "submerged hull, " << buoyancyMax << " kg (volume " << buoyancyMax / rho << " m^3, water "
          << rho << " kg/m^3)";
        res.message = m.str();
        return res;
    }
    const bool freeHeel = !fixedHeel_rad.has_value();
    const double heel0 = fixedHeel_rad.value_or(0.0);
    // Upright start: the sinkage that floats the mass, by bisection between dry and sunk.
    double zLow = 1e300, zHigh = -1e300;
    for (int i = 0; i <= 50; ++i)
        for (int k = 0; k < 72; ++k) {
            const Vec3 p = hull_->point(hull_->xsMin() + span * i / 50.0, 2.0 * kPi * k / 72.0);
            zLow = std::min(zLow, p.z()), zHigh = std::max(zHigh, p.z());
        }
    auto displaced = [&](double s, double t, double h) {
        return rho * integrate(Attitude::fromHeelTrimSinkage(h, t, s), cg, false).volume_m3;
    };
    double sLo = zLow, sHi = zHigh + (zHigh - zLow);
    Eigen::Vector3d u(0.0, 0.0, heel0);  // sinkage, trim, heel
    if (start) {
        u.head(2) = *start;
    } else {
        // Close enough for Newton: the floating sinkage at the start heel, to a millionth of L.
        u[0] = illinoisRoot([&](double s) { return displaced(s, 0.0, heel0) - mass_kg; }, sLo, sHi,
                            -mass_kg, displaced(sHi, 0.0, heel0) - mass_kg, 40, 1e-6 * span);
    }
    const int nu = freeHeel ? 3 : 2;
    auto residual = [&](const Eigen::Vector3d& v) {
        const Attitude a = Attitude::fromHeelTrimSinkage(v[2], v[1], v[0]);
        const HydrostaticResult h = integrate(a, cg, false);
        const Vec3 gg = a.toGround(cg);
        const Vec3 lever = h.centreOfBuoyancy - gg;
        Eigen::Vector3d f;
        f[0] = (rho * h.volume_m3 - mass_kg) / mass_kg;
        f[1] = lever.x() * rho * h.volume_m3 / (mass_kg * span);
        f[2] = (lever.y() * rho * g * h.volume_m3 + heelingMoment_nm) / (mass_kg * g * span);
        return f;
    };
    Eigen::Vector3d f = residual(u);
    auto norm = [&](const Eigen::Vector3d& v) { return v.head(nu).norm(); };
    constexpr int kMaxNewton = 60;
    for (res.iterations = 0; res.iterations < kMaxNewton; ++res.iterations) {
        if (norm(f) < 1e-11) break;
        // Finite-difference Jacobian.
        Eigen::MatrixXd J(nu, nu);
        const double steps[3] = {1e-7 * span, 1e-7, 1e-7};
        for (int c = 0; c < nu; ++c) {
            Eigen::Vector3d v = u;
            v[c] += steps[c];
            J.col(c) = (residual(v) - f).head(nu) / steps[c];
        }
        Eigen::VectorXd du = J.fullPivLu().solve(-f.head(nu));
        // Limit the step (sinkage to a tenth of the length, angles to 0.2 rad), then backtrack.
        const double limit = std::max({std::abs(du[0]) / (0.1 * span), std::abs(du[1]) / 0.2,
                                       nu == 3 ? std::abs(du[2]) / 0.2 : 0.0, 1.0});
        du /= limit;
        double lambda = 1.0;
        Eigen::Vector3d trial = u, ft = f;
        for (int ls = 0; ls < 30; ++ls, lambda *= 0.5) {
            trial = u;
            trial.head(nu) += lambda * du;
            ft = residual(trial);
            if (norm(ft) < (1.0 - 1e-4 * lambda) * norm(f)) break;
        }
        if (!(norm(ft) < norm(f))) break;  // no descent: stuck
        u = trial;
        f = ft;
    }
    res.sinkage_m = u[0];
    res.trim_rad = u[1];
    res.heel_rad = u[2];
    res.converged = norm(f) < 1e-9;
    if (!res.converged) {
        std::ostringstream m;
        m << "no equilibrium found after " << res.iterations << " Newton iterations: residual "
          << "(buoyancy - mass)/mass = " << f[0] << ", trim moment " << f[1]
          << (freeHeel ? ", heel moment " + std::to_string(f[2]) : std::string())
          << " (the heeling moment may exceed the largest righting moment, or the CG be too high)";
        res.message = m.str();
    } else if (freeHeel && std::abs(u[2]) > kPi / 2.0) {
        res.converged = false;
        res.message = "no upright equilibrium: the boat floats capsized (heel " +
                      std::to_string(radToDeg(u[2])) + " deg)";
    }
    return res;
}

std::vector<double> Hydrostatics::gzCurve(const std::vector<double>& heel_rad, double mass_kg,
                                          const Vec3& centreOfGravity) const {
    std::vector<double> gz;
    gz.reserve(heel_rad.size());
    std::optional<Eigen::Vector2d> start;  // each heel starts from the previous one's float
    for (double heel : heel_rad) {
        const EquilibriumResult e = balance(mass_kg, centreOfGravity, 0.0, heel, start);
        if (!e.converged) {
            std::ostringstream m;
            m << "GZ at heel " << radToDeg(heel) << " deg: " << e.message;
            throw std::runtime_error(m.str());
        }
        start = Eigen::Vector2d(e.sinkage_m, e.trim_rad);
        const Attitude a = Attitude::fromHeelTrimSinkage(heel, e.trim_rad, e.sinkage_m);
        const HydrostaticResult h = integrate(a, centreOfGravity, false);
        // Righting arm: the weight's lever across the boat minus the buoyancy's (Attitude.hpp:
        // positive heel puts starboard, -y, down, and the CB moves that way).
        gz.push_back((a.toGround(centreOfGravity) - h.centreOfBuoyancy).dot(
            Horizontal(a.heading_rad).across));
    }
    return gz;
}

EquilibriumResult solveEquilibrium(const HullSurface& hull, double mass_kg,
                                   const Vec3& centreOfGravity, double heelingMoment_nm,
                                   std::optional<double> fixedHeel_rad, HydrostaticsOptions options) {
    return Hydrostatics(hull, options).equilibrium(mass_kg, centreOfGravity, heelingMoment_nm,
                                                    fixedHeel_rad);
}

}  // namespace sailtank
