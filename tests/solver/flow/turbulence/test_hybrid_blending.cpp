// The hybrid eddy viscosity of the paper's Eq. 11 on a Wigley hull, whose sectional area is
// s(x) = (2/3) B T (1 - (2x/L)^2): regions, b(x) = sqrt(s(x)/s(x_MID)) = sqrt(1 - (2x/L)^2) aft of
// midship, continuity at x_MID and x_AP with the rates the curve implies, either orientation of
// the stations, bad stations, and the blend of the two models through computeEddyViscosity.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/flow/turbulence/EddyViscosity.hpp"

using namespace sailtank;
using namespace sailtank::turbulence;

namespace {

// Hull frame of solver/core/Attitude.hpp: x forward, so FP at x = +L/2 and AP at -L/2 (L = 1).
HullStations wigleyStations() {
    HullStations st;
    st.xFP = 0.5;
    st.xMID = 0.0;
    st.xAP = -0.5;
    const double b = 0.1, t = 0.0625;
    st.sectionalArea = [=](double x) { return 2.0 / 3.0 * b * t * (1.0 - 4.0 * x * x); };
    return st;
}

}  // namespace

TEST(HybridBlending, WigleyRegionsAndBlendFactor) {
    const HullStations st = wigleyStations();
    st.validate();
    EXPECT_EQ(st.region(0.6), HybridRegion::Upstream);
    EXPECT_EQ(st.region(0.3), HybridRegion::BaldwinLomax);
    EXPECT_EQ(st.region(-0.2), HybridRegion::Blend);
    EXPECT_EQ(st.region(-0.7), HybridRegion::Subgrid);
    const double nuBL = 3e-4, nuSGS = 1e-4;
    std::printf("     x      region  b(x)       sqrt(1-4x^2)  nu_t\n");
    for (double x : {0.7, 0.5, 0.25, 0.0, -0.1, -0.25, -0.4, -0.49, -0.5, -0.8}) {
        const double b = st.blendFactor(x);
        const double expected = x >= 0.0 ? 1.0 : (x > -0.5 ? std::sqrt(1.0 - 4 * x * x) : 0.0);
        const double nu = st.eddyViscosity(x, nuBL, nuSGS);
        std::printf("%7.3f  %d       %.10f  %.10f  %.6e\n", x, int(st.region(x)), b, expected, nu);
        EXPECT_NEAR(b, expected, 1e-15);
        if (x > 0.5) {
            EXPECT_EQ(nu, 0.0);
        } else {
            EXPECT_NEAR(nu, expected * nuBL + (1 - expected) * nuSGS, 1e-18);
        }
    }
    EXPECT_EQ(st.blendFactor(0.0), 1.0);
    EXPECT_EQ(st.blendFactor(-0.5), 0.0);
    EXPECT_EQ(st.eddyViscosity(0.5, nuBL, nuSGS), nuBL);  // turbulent from x_FP on
}

TEST(HybridBlending, ContinuityAtMidshipAndAftEnd) {
    // Across x_MID the jump is (1 - b(-e)) dnu = 2 e^2 dnu; across x_AP, b(-L/2 + e) = 2 sqrt(e - e^2),
    // so nu_t reaches nu_SGS continuously, as sqrt(e).
    const HullStations st = wigleyStations();
    const double nuBL = 3e-4, nuSGS = 1e-4, dnu = nuBL - nuSGS;
    std::printf("    eps        jump at MID / (2 eps^2 dnu)   jump at AP / (2 sqrt(eps) dnu)\n");
    for (double e : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5}) {
        const double jumpMid = st.eddyViscosity(e, nuBL, nuSGS) - st.eddyViscosity(-e, nuBL, nuSGS);
        const double jumpAp = st.eddyViscosity(-0.5 + e, nuBL, nuSGS) - st.eddyViscosity(-0.5 - e, nuBL, nuSGS);
        const double rMid = jumpMid / (2 * e * e * dnu), rAp = jumpAp / (2 * std::sqrt(e) * dnu);
        std::printf("%9.0e   %.8f                    %.8f\n", e, rMid, rAp);
        EXPECT_NEAR(rMid, 1.0, 2 * e * e + 1e-6);
        EXPECT_NEAR(rAp, std::sqrt(1.0 - e), 1e-6);
    }
}

TEST(HybridBlending, StationsRunningAftAreTheSame) {
    // The paper's x: from FP = 0 aft to AP = 1.
    HullStations paper;
    paper.xFP = 0.0;
    paper.xMID = 0.5;
    paper.xAP = 1.0;
    paper.sectionalArea = [](double x) { return 1.0 - 4.0 * (x - 0.5) * (x - 0.5); };
    const HullStations hull = wigleyStations();
    for (double xp : {-0.2, 0.1, 0.5, 0.6, 0.9, 1.0, 1.3}) {
        const double xh = 0.5 - xp;
        EXPECT_EQ(paper.region(xp), hull.region(xh)) << xp;
        EXPECT_NEAR(paper.blendFactor(xp), hull.blendFactor(xh), 1e-15) << xp;
    }
}

TEST(HybridBlending, BadStationsAreRejected) {
    HullStations st = wigleyStations();
    st.xMID = 0.7;
    try {
        st.validate();
        FAIL() << "x_MID outside x_FP..x_AP accepted";
    } catch (const std::invalid_argument& e) {
        std::printf("error: %s\n", e.what());
    }
    st = wigleyStations();
    st.sectionalArea = [](double) { return 0.0; };
    EXPECT_THROW(st.validate(), std::invalid_argument);
    st.sectionalArea = nullptr;
    EXPECT_THROW(st.validate(), std::invalid_argument);
    // A largest section aft of midship would give b > 1: clipped, never a negative SGS weight.
    st = wigleyStations();
    st.sectionalArea = [](double x) { return 1.0 - 4.0 * (x + 0.1) * (x + 0.1); };
    EXPECT_EQ(st.blendFactor(-0.1), 1.0);
}

TEST(HybridBlending, GridFieldBlendsTheTwoModels) {
    // A box from x = -0.8 to 0.8 along a Wigley hull's stations with a wall at k = 0 and a shear
    // profile on it: the hybrid field is, cell by cell, Eq. 11 of the BL and SGS fields.
    const int ni = 32, nj = 2, nk = 24;
    StructuredGrid g(ni, nj, nk);
    const double re = 1e6;
    for (int k = 0; k <= nk; ++k)
        for (int j = 0; j <= nj; ++j)
            for (int i = 0; i <= ni; ++i)
                g.node(i, j, k) = Vec3(-0.8 + 1.6 * i / ni, 0.02 * j, 2e-5 * (std::pow(1.3, k) - 1.0));
    g.computeMetrics();
    std::vector<Mat3> grad(g.cellCount(), Mat3::Zero());
    std::vector<Vec3> u(g.cellCount());
    for (std::size_t c = 0; c < g.cellCount(); ++c) {
        const double z = g.centres()[c].z(), d = 0.01;  // a tanh shear layer of thickness d
        u[c] = Vec3(std::tanh(z / d), 0.0, 0.0);
        grad[c](0, 2) = 1.0 / (d * std::pow(std::cosh(z / d), 2));
    }
    const WallSide wall{2, false, {}};
    const std::vector<Vec3> uWall(wall.faceCount(g), Vec3::Zero());
    TurbulenceOptions opt;
    opt.stations = wigleyStations();
    opt.model = TurbulenceModel::BaldwinLomax;
    const auto bl = computeEddyViscosity(g, wall, grad, u, uWall, re, opt);
    opt.model = TurbulenceModel::Smagorinsky;
    const auto sgs = computeEddyViscosity(g, wall, grad, u, uWall, re, opt);
    opt.model = TurbulenceModel::Hybrid;
    const auto hyb = computeEddyViscosity(g, wall, grad, u, uWall, re, opt);
    double worst = 0.0;
    int counts[4] = {0, 0, 0, 0};
    std::printf("   x_c      region   nu_BL        nu_SGS       nu_hybrid  (k = 8)\n");
    for (int i = 0; i < ni; ++i)
        for (int k = 0; k < nk; ++k)
            for (int j = 0; j < nj; ++j) {
                const std::size_t c = g.cellIndex(i, j, k);
                const double x = g.centres()[c].x();
                const double expected = opt.stations.eddyViscosity(x, bl.nuT[c], sgs.nuT[c]);
                worst = std::max(worst, std::abs(hyb.nuT[c] - expected));
                if (j == 0 && k == 8) {
                    ++counts[int(opt.stations.region(x))];
                    if (i % 4 == 1)
                        std::printf("%7.3f   %d       %.4e   %.4e   %.4e\n", x, int(opt.stations.region(x)),
                                    bl.nuT[c], sgs.nuT[c], hyb.nuT[c]);
                }
            }
    std::printf("cells per region (upstream, BL, blend, SGS) along i: %d %d %d %d; worst difference %.2e\n",
                counts[0], counts[1], counts[2], counts[3], worst);
    EXPECT_EQ(worst, 0.0);
    for (int r = 0; r < 4; ++r) EXPECT_GT(counts[r], 0);
    EXPECT_GT(bl.nuT[g.cellIndex(ni / 2, 0, 8)], 0.0);
    EXPECT_GT(sgs.nuT[g.cellIndex(ni / 2, 0, 8)], 0.0);
}
