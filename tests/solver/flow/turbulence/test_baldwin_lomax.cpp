// Baldwin-Lomax (1978) on an analytic turbulent boundary layer: Spalding's law of the wall plus
// Coles' wake, u+ = u+_Spalding(y+) + (Pi/kappa_w) (1 - cos(pi y/delta)), Pi = 0.55, sampled at
// cell centres of a wall-normal line stretched by 5 % from y+ = 0.5. Checks the inner layer
// against the damped mixing length, the log layer against nu_t+ = kappa y+, the outer layer
// against the F_max found on the continuous profile and against Clauser's 0.0168 U_e delta*, the
// crossover, the first-peak search, and the same numbers through computeEddyViscosity on a grid.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "solver/flow/turbulence/EddyViscosity.hpp"

using namespace sailtank;
using namespace sailtank::turbulence;

namespace {

constexpr double kRe = 1e7;  // Re = U L / nu of the non-dimensional units; U_e = 1

struct TurbulentBoundaryLayer {
    SpaldingLaw law{};
    double pi = 0.55;
    double deltaPlus = 0.0, uTau = 0.0, delta = 0.0;

    explicit TurbulentBoundaryLayer(double dPlus) : deltaPlus(dPlus) {
        uTau = 1.0 / (law.uPlus(deltaPlus) + 2.0 * pi / law.kappa);
        delta = deltaPlus / (uTau * kRe);
    }
    double u(double y) const {
        if (y >= delta) return 1.0;
        return uTau * (law.uPlus(y * uTau * kRe) + pi / law.kappa * (1.0 - std::cos(kPi * y / delta)));
    }
    double dudy(double y) const {
        if (y >= delta) return 0.0;
        const double inner = uTau * uTau * kRe / law.dyPlusDuPlus(law.uPlus(y * uTau * kRe));
        return inner + uTau * pi / law.kappa * kPi / delta * std::sin(kPi * y / delta);
    }
    // int_0^delta g(u) dy with y = delta t^2 (Simpson), resolving the sublayer.
    template <class G>
    double integral(G g) const {
        const int n = 20000;
        double sum = 0.0;
        for (int s = 0; s <= n; ++s) {
            const double t = double(s) / n, w = (s == 0 || s == n) ? 1.0 : (s % 2 ? 4.0 : 2.0);
            sum += w * g(u(delta * t * t)) * 2.0 * t * delta;
        }
        return sum / (3.0 * n);
    }
    double displacementThickness() const { return integral([](double v) { return 1.0 - v; }); }
    double momentumThickness() const { return integral([](double v) { return v * (1.0 - v); }); }

    static TurbulentBoundaryLayer forReTheta(double reTheta) {
        double lo = std::log(50.0), hi = std::log(1e6);
        for (int it = 0; it < 60; ++it) {
            const double mid = 0.5 * (lo + hi);
            if (TurbulentBoundaryLayer(std::exp(mid)).momentumThickness() * kRe < reTheta) lo = mid;
            else hi = mid;
        }
        return TurbulentBoundaryLayer(std::exp(0.5 * (lo + hi)));
    }
};

struct Line {
    std::vector<double> y, vort, speed;
};

Line sampleLine(const TurbulentBoundaryLayer& bl, double extent) {
    Line line;
    const double first = 1.0 / (bl.uTau * kRe);  // y+ = 1 cell height, centre at y+ = 0.5
    double lo = 0.0, h = first;
    while (lo < extent) {
        const double yc = lo + 0.5 * h;
        line.y.push_back(yc);
        line.vort.push_back(bl.dudy(yc));
        line.speed.push_back(bl.u(yc));
        lo += h;
        h *= 1.05;
    }
    return line;
}

// F(y) = y |omega| (1 - exp(-y+/A+)) of the continuous profile, and its maximum by golden section.
struct Peak {
    double y, f;
};
Peak continuousPeak(const TurbulentBoundaryLayer& bl, const BaldwinLomaxConstants& c) {
    auto f = [&](double y) { return y * bl.dudy(y) * vanDriestDamping(y * bl.uTau * kRe, c.aPlus); };
    double a = 50.0 / (bl.uTau * kRe), b = bl.delta * (1 - 1e-12);
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int it = 0; it < 200; ++it) {
        const double x1 = b - g * (b - a), x2 = a + g * (b - a);
        if (f(x1) > f(x2)) b = x2;
        else a = x1;
    }
    return {0.5 * (a + b), f(0.5 * (a + b))};
}

double analyticInner(const TurbulentBoundaryLayer& bl, const BaldwinLomaxConstants& c, double y) {
    const double l = c.kappa * y * vanDriestDamping(y * bl.uTau * kRe, c.aPlus);
    return l * l * bl.dudy(y);
}

}  // namespace

TEST(BaldwinLomax, FlatPlateBoundaryLayerProfile) {
    const BaldwinLomaxConstants c;
    // Clauser-type expectation of this profile: on a pure log law + Coles wake, F = (u_tau/kappa_w)
    // (1 + Pi pi eta sin(pi eta)) (eta = y/delta, damping ~1), maximal at tan(pi eta) = -pi eta,
    // eta_m = 0.6461; and U_e delta* = u_tau delta (1 + Pi)/kappa_w. So
    //   K C_cp y_max F_max / (0.0168 U_e delta*) = C_cp eta_m (1 + Pi pi eta_m sin(pi eta_m)) / (1 + Pi),
    // independent of Re_theta.
    double etaM = 0.6;
    for (int it = 0; it < 50; ++it) {  // Newton on tan(pi eta) + pi eta = 0
        const double f = std::tan(kPi * etaM) + kPi * etaM;
        const double df = kPi / std::pow(std::cos(kPi * etaM), 2) + kPi;
        etaM -= f / df;
    }
    const double piW = 0.55;
    const double clauserExpected = c.cCp * etaM * (1 + piW * kPi * etaM * std::sin(kPi * etaM)) / (1 + piW);
    std::printf("Clauser-type expectation: eta_m = %.5f, BL outer / (0.0168 U_e delta*) = %.4f\n", etaM,
                clauserExpected);

    for (double reTheta : {2000.0, 5000.0, 20000.0}) {
        const TurbulentBoundaryLayer bl = TurbulentBoundaryLayer::forReTheta(reTheta);
        const double dStar = bl.displacementThickness();
        std::printf("\nRe_theta %.0f: delta+ %.1f, u_tau %.6f, delta %.4e, delta* %.4e, H %.3f\n",
                    bl.momentumThickness() * kRe, bl.deltaPlus, bl.uTau, bl.delta, dStar,
                    dStar / bl.momentumThickness());
        const Line line = sampleLine(bl, 3.0 * bl.delta);
        const std::size_t n = line.y.size();
        const double uTau = frictionVelocity(line.speed[0], line.y[0], kRe);
        std::printf("samples %zu; u_tau from the first cell %.8f (exact %.8f)\n", n, uTau, bl.uTau);
        EXPECT_NEAR(uTau / bl.uTau, 1.0, 1e-5);

        std::vector<double> nuT(n);
        const BaldwinLomaxScales s = baldwinLomax(line.y, line.vort, line.speed, uTau, kRe, c, nuT);
        ASSERT_LT(s.crossover, n) << "no crossover";
        const double ycPlus = line.y[s.crossover] * bl.uTau * kRe;

        // Inner layer: the damped mixing length of the analytic profile.
        std::printf("      y+     nu_t/nu    mixing length   nu_t+/(kappa y+)\n");
        double worstInner = 0.0, logLo = 2.0, logHi = 0.0;
        for (std::size_t m = 0; m < s.crossover; ++m) {
            const double yp = line.y[m] * bl.uTau * kRe;
            const double expected = analyticInner(bl, c, line.y[m]);
            worstInner = std::max(worstInner, std::abs(nuT[m] - expected) / expected);
            const double logRatio = nuT[m] * kRe / (c.kappa * yp);
            if (m % 12 == 0 || m + 1 == s.crossover)
                std::printf("%9.2f  %10.4e  %10.4e   %.4f\n", yp, nuT[m] * kRe, expected * kRe, logRatio);
            if (yp >= 100.0 && yp <= 0.1 * bl.deltaPlus) {
                logLo = std::min(logLo, logRatio);
                logHi = std::max(logHi, logRatio);
            }
        }
        std::printf("inner layer: worst relative error vs damped mixing length %.2e\n", worstInner);
        EXPECT_LT(worstInner, 2e-5);
        // Log layer 100 <= y+ <= 0.1 delta+: nu_t+ = kappa^2/kappa_w y+ D^2 (1 + wake slope), i.e.
        // kappa y+ times 0.976 (kappa_w = 0.41 of the profile), 0.96-1 (damping), 1-1.05 (wake).
        // At Re_theta 2000 (delta+ ~ 730) there is no such window: the wake starts before y+ 100.
        if (reTheta >= 5000.0) {
            std::printf("log layer nu_t+/(kappa y+) in [%.4f, %.4f] (expected within 0.90-1.10)\n", logLo, logHi);
            EXPECT_GT(logLo, 0.90);
            EXPECT_LT(logHi, 1.10);
        }

        // Outer layer: the scales of the continuous profile.
        const Peak p = continuousPeak(bl, c);
        std::printf("y_max/delta %.5f (continuous %.5f), F_max %.6e (continuous %.6e), U_dif %.6f\n",
                    s.yMax / bl.delta, p.y / bl.delta, s.fMax, p.f, s.uDif);
        EXPECT_NEAR(s.yMax / p.y, 1.0, 0.01);
        EXPECT_NEAR(s.fMax / p.f, 1.0, 1e-3);
        EXPECT_DOUBLE_EQ(s.uDif, 1.0);
        // C_wk: the wake branch C_wk y_max U_dif^2 / F_max is the smaller only for C_wk below
        // F_max^2 / U_dif^2; on this boundary layer F_wake = y_max F_max.
        std::printf("F_wake = y_max F_max unless C_wk < F_max^2/U_dif^2 = %.4f (C_wk = %.2f)\n",
                    s.fMax * s.fMax / (s.uDif * s.uDif), c.cWk);
        EXPECT_LT(s.fMax * s.fMax / (s.uDif * s.uDif), 0.05);
        EXPECT_DOUBLE_EQ(s.fWake, s.yMax * s.fMax);
        double worstOuter = 0.0;
        for (std::size_t m = s.crossover; m < n && line.y[m] < bl.delta; ++m) {
            const double expected =
                c.k * c.cCp * p.y * p.f / (1.0 + 5.5 * std::pow(c.cKleb * line.y[m] / p.y, 6));
            worstOuter = std::max(worstOuter, std::abs(nuT[m] - expected) / expected);
        }
        std::printf("outer layer: worst relative error vs continuous-profile value %.2e\n", worstOuter);
        EXPECT_LT(worstOuter, 0.01);
        const double clauser = c.k * c.cCp * s.fWake / (0.0168 * 1.0 * dStar);
        std::printf("outer nu_t/nu %.2f; / Clauser 0.0168 U_e delta* = %.4f (expected %.4f)\n",
                    c.k * c.cCp * s.fWake * kRe, clauser, clauserExpected);
        // The expectation leaves out the viscous sublayer's share of delta* (the profile lags the
        // log law below y+ ~ 30 by ~4 wall units of displacement): 3 % at Re_theta 2000, 0.5 % at
        // 20000.
        EXPECT_NEAR(clauser / clauserExpected, 1.0, 0.04);

        // Crossover: the first sample where the mixing length exceeds the outer value.
        const double innerBefore = analyticInner(bl, c, line.y[s.crossover - 1]);
        const double innerAt = analyticInner(bl, c, line.y[s.crossover]);
        std::printf("crossover at y+ %.1f (y/delta %.4f): inner %.4e -> %.4e, outer %.4e -> %.4e\n",
                    ycPlus, line.y[s.crossover] / bl.delta, innerBefore * kRe, innerAt * kRe,
                    nuT[s.crossover - 1] * kRe, nuT[s.crossover] * kRe);
        EXPECT_GT(ycPlus, 30.0);
        EXPECT_LT(line.y[s.crossover] / bl.delta, 0.3);
        EXPECT_LT(innerBefore, c.k * c.cCp * s.fWake);
        EXPECT_GE(innerAt, nuT[s.crossover] * (1 - 1e-5));
        // nu_t is continuous at the crossover to within one cell's growth of the mixing length.
        EXPECT_NEAR(nuT[s.crossover] / nuT[s.crossover - 1], 1.0, 0.11);
    }
}

TEST(BaldwinLomax, FirstPeakIgnoresFarFieldVorticity) {
    // A shear layer at 4 delta (a wave or a neighbouring wake) with F twice the boundary layer's.
    const TurbulentBoundaryLayer bl = TurbulentBoundaryLayer::forReTheta(5000.0);
    Line line = sampleLine(bl, 6.0 * bl.delta);
    std::vector<double> nuT(line.y.size());
    BaldwinLomaxConstants c;
    const BaldwinLomaxScales own = baldwinLomax(line.y, line.vort, line.speed, bl.uTau, kRe, c, nuT);
    for (std::size_t m = 0; m < line.y.size(); ++m) {
        const double z = (line.y[m] - 4.0 * bl.delta) / (0.3 * bl.delta);
        line.vort[m] += 2.0 * own.fMax / (4.0 * bl.delta) * std::exp(-z * z);
    }
    const BaldwinLomaxScales first = baldwinLomax(line.y, line.vort, line.speed, bl.uTau, kRe, c, nuT);
    c.peakCutoff = 0.0;
    const BaldwinLomaxScales global = baldwinLomax(line.y, line.vort, line.speed, bl.uTau, kRe, c, nuT);
    std::printf("y_max/delta: boundary layer alone %.4f, with far-field shear: first peak %.4f, "
                "whole-line search %.4f\n",
                own.yMax / bl.delta, first.yMax / bl.delta, global.yMax / bl.delta);
    EXPECT_DOUBLE_EQ(first.yMax, own.yMax);
    EXPECT_DOUBLE_EQ(first.fMax, own.fMax);
    EXPECT_NEAR(global.yMax / bl.delta, 4.0, 0.2);
}

TEST(BaldwinLomax, GridLinesMatchTheLineModel) {
    // The profile on a grid whose wall is the top side j = nj, moving with U_w along x: the field
    // through computeEddyViscosity equals the line model on the same samples.
    const TurbulentBoundaryLayer bl = TurbulentBoundaryLayer::forReTheta(5000.0);
    const Line line = sampleLine(bl, 2.0 * bl.delta);
    const int nj = int(line.y.size());
    std::vector<double> faces(nj + 1, 0.0);  // distances of node planes from the wall
    for (int m = 0; m < nj; ++m) faces[m + 1] = 2.0 * line.y[m] - faces[m];
    StructuredGrid g(3, nj, 2);
    for (int k = 0; k <= 2; ++k)
        for (int j = 0; j <= nj; ++j)
            for (int i = 0; i <= 3; ++i) g.node(i, j, k) = Vec3(0.01 * i, 1.0 - faces[nj - j], 0.01 * k);
    g.computeMetrics();
    const Vec3 uWall(0.2, 0.0, 0.0);
    std::vector<Mat3> grad(g.cellCount(), Mat3::Zero());
    std::vector<Vec3> u(g.cellCount());
    for (std::size_t c = 0; c < g.cellCount(); ++c) {
        const double y = 1.0 - g.centres()[c].y();
        grad[c](0, 1) = -bl.dudy(y);
        u[c] = uWall + Vec3(bl.u(y), 0.0, 0.0);
    }
    const WallSide wall{1, true, {}};
    TurbulenceOptions opt;
    opt.model = TurbulenceModel::BaldwinLomax;
    const auto field = computeEddyViscosity(g, wall, grad, u, std::vector<Vec3>(wall.faceCount(g), uWall), kRe, opt);

    std::vector<double> y(nj), vort(nj), speed(nj), nuT(nj);
    for (int m = 0; m < nj; ++m) {
        y[m] = 1.0 - g.centres()[g.cellIndex(1, nj - 1 - m, 1)].y();
        vort[m] = bl.dudy(y[m]);
        speed[m] = bl.u(y[m]);
    }
    const double uTau = frictionVelocity(speed[0], y[0], kRe);
    baldwinLomax(y, vort, speed, uTau, kRe, BaldwinLomaxConstants{}, nuT);
    double worst = 0.0;
    for (int k = 0; k < 2; ++k)
        for (int i = 0; i < 3; ++i)
            for (int m = 0; m < nj; ++m) {
                const std::size_t c = g.cellIndex(i, nj - 1 - m, k);
                worst = std::max(worst, std::abs(field.nuT[c] - nuT[m]) / std::max(nuT[m], 1e-300));
                EXPECT_NEAR(field.wallDistance[c], y[m], 1e-12);
            }
    std::printf("grid (wall j = nj, moving) vs line model: u_tau %.8f vs %.8f, worst relative "
                "difference of nu_t %.2e; y+ of the first cell %.3f\n",
                field.frictionVelocity[0], uTau, worst, field.yPlus[g.cellIndex(0, nj - 1, 0)]);
    EXPECT_NEAR(field.frictionVelocity[0] / uTau, 1.0, 1e-12);
    EXPECT_LT(worst, 1e-9);

    // A face marked as not a wall (a slip part of the side) carries no boundary layer.
    WallSide partial = wall;
    partial.isWall.assign(wall.faceCount(g), 1);
    partial.isWall[0] = 0;  // face (i, k) = (0, 0)
    const auto masked = computeEddyViscosity(g, partial, grad, u, std::vector<Vec3>(wall.faceCount(g), uWall), kRe, opt);
    double maskedMax = 0.0, otherDiff = 0.0;
    for (int m = 0; m < nj; ++m) {
        maskedMax = std::max(maskedMax, masked.nuT[g.cellIndex(0, nj - 1 - m, 0)]);
        otherDiff = std::max(otherDiff, std::abs(masked.nuT[g.cellIndex(1, nj - 1 - m, 0)] - nuT[m]));
    }
    std::printf("non-wall face: largest nu_t on its line %.1e, other lines unchanged to %.1e\n", maskedMax, otherDiff);
    EXPECT_EQ(maskedMax, 0.0);
    EXPECT_EQ(otherDiff, 0.0);
    EXPECT_EQ(masked.frictionVelocity[0], 0.0);
    EXPECT_TRUE(std::isinf(masked.yPlus[g.cellIndex(0, nj - 1, 0)]));
}
