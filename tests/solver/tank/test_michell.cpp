// Michell's thin-ship wave resistance of the Wigley hull: the general quadrature against the
// closed-form x and z integrals, convergence in the wave-angle cut-off, and the shape of the
// Cw(Fn) curve (hollow and hump between Fn 0.25 and 0.35).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "solver/tank/MichellWaveResistance.hpp"

using namespace sailtank;

namespace {
constexpr double L = 1.0, B = 0.1, T = 0.0625, rho = 1000.0, g = 9.80665;
// Wetted surface of the Wigley hull, the usual reference value 0.1488 L^2 (shared/reference).
constexpr double S = 0.1488;

ThinShip wigley() {
    ThinShip s;
    s.halfBreadth = [](double x, double z) {
        const double xi = 2.0 * x / L, zeta = z / T;
        return 0.5 * B * (1.0 - xi * xi) * (1.0 - zeta * zeta);
    };
    s.xAft = -0.5 * L;
    s.xFore = 0.5 * L;
    s.draft = T;
    return s;
}

double cw(double resistance, double U) { return resistance / (0.5 * rho * U * U * S); }
}  // namespace

TEST(Michell, QuadratureMatchesClosedFormForWigley) {
    std::printf("%6s %14s %14s %10s\n", "Fn", "Cw quadrature", "Cw closed", "rel diff");
    for (double fn : {0.20, 0.25, 0.267, 0.289, 0.316, 0.35, 0.40, 0.50}) {
        const double U = fn * std::sqrt(g * L);
        const double numeric = cw(michellWaveResistance(wigley(), U, rho), U);
        const double closed = cw(michellWaveResistanceWigley(L, B, T, U, rho), U);
        const double rel = std::abs(numeric - closed) / closed;
        std::printf("%6.3f %14.6e %14.6e %10.2e\n", fn, numeric, closed, rel);
        EXPECT_LT(rel, 2e-5) << "Fn " << fn;  // far below the CFD comparison (percent level)
    }
}

TEST(Michell, ConvergedInWaveAngleCutoff) {
    const double U = 0.316 * std::sqrt(g * L);
    MichellOptions coarse, fine;
    fine.lambdaMax = 240.0;
    fine.lambdaPanels = 192;
    const double a = michellWaveResistanceWigley(L, B, T, U, rho, coarse);
    const double b = michellWaveResistanceWigley(L, B, T, U, rho, fine);
    std::printf("Fn 0.316: R(lambda<=60) %.8e N, R(lambda<=240) %.8e N, rel %.2e\n", a, b,
                std::abs(a - b) / b);
    EXPECT_LT(std::abs(a - b) / b, 1e-4);
}

TEST(Michell, WigleyCurveHasHollowAndHump) {
    // The thin-ship curve oscillates through the interference of bow and stern wave systems:
    // a local minimum (hollow) followed by a local maximum (hump) between Fn 0.25 and 0.35.
    std::vector<double> fns, cws;
    for (double fn = 0.22; fn <= 0.4001; fn += 0.005) {
        const double U = fn * std::sqrt(g * L);
        fns.push_back(fn);
        cws.push_back(cw(michellWaveResistanceWigley(L, B, T, U, rho), U));
    }
    int hollow = -1, hump = -1;
    for (std::size_t n = 1; n + 1 < cws.size(); ++n) {
        if (cws[n] < cws[n - 1] && cws[n] < cws[n + 1] && hollow < 0) hollow = int(n);
        if (hollow >= 0 && cws[n] > cws[n - 1] && cws[n] > cws[n + 1] && hump < 0) hump = int(n);
    }
    ASSERT_GE(hollow, 0) << "no hollow found";
    ASSERT_GE(hump, 0) << "no hump found after the hollow";
    std::printf("hollow at Fn %.3f (Cw %.4e), hump at Fn %.3f (Cw %.4e)\n", fns[hollow],
                cws[hollow], fns[hump], cws[hump]);
    EXPECT_GT(fns[hollow], 0.24);
    EXPECT_LT(fns[hump], 0.36);
    EXPECT_GT(cws[hump], cws[hollow]);
}
