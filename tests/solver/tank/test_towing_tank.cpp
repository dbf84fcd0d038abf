// The towing tank (TowingTank): still-water acceptance test of the coupled hull, grid, flow and
// free surface, and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "solver/geometry/HullFile.hpp"
#include "solver/geometry/Hydrostatics.hpp"
#include "solver/tank/TowingTank.hpp"
#include "CoarseWigleyTank.hpp"

namespace sailtank {
namespace {

using tanktest::coarseWigleyTank;
using tanktest::kLength;
using tanktest::wigley;

struct StillWaterRun {
    double lift = 0.0, weight = 0.0, maxVelocity = 0.0, maxHeight = 0.0, wall = 0.0, time = 0.0;
    long steps = 0;
    TankPhaseTimings seconds;
};

// The Wigley hull at zero tow speed (U of Fn 0.316 as the unit) floating at the draft where
// buoyancy balances the weight of (4/9) L B T of water, for `steps` steps of dt = 0.01 L/U.
StillWaterRun runStillWater(int ni, int nj, int nk, int steps) {
    const HullSurface hull = wigley();
    const Hydrostatics hydro(hull);
    const double rho = 1025.0, B = 0.1 * kLength, T = kLength / 16.0;
    const EquilibriumResult eq = hydro.equilibrium(rho * 4.0 / 9.0 * kLength * B * T, Vec3::Zero());
    if (!eq.converged) throw std::runtime_error("equilibrium: " + eq.message);
    TankModel model = coarseWigleyTank(hull, 0.316, 0.0, ni, nj, nk);
    model.attitude = Attitude::fromHeelTrimSinkage(0.0, eq.trim_rad, eq.sinkage_m);
    model.scales.constants.water_density = rho;
    const double g = model.scales.constants.gravity;
    TowingTank tank(model);
    TankState state = tank.initialState();
    StillWaterRun r;
    r.weight = rho * g * hydro.compute(model.attitude, Vec3::Zero()).volume_m3;
    const auto start = std::chrono::steady_clock::now();
    TankStepReport last;
    for (int n = 0; n < steps; ++n) {
        last = tank.step(state, 0.01);
        r.maxVelocity = std::max(r.maxVelocity, last.maxVelocity * model.scales.speed_mps / std::sqrt(g * kLength));
        r.maxHeight = std::max(r.maxHeight, last.maxSurfaceHeight);
        r.seconds.regenerateGrid += last.seconds.regenerateGrid;
        r.seconds.flowStep += last.seconds.flowStep;
        r.seconds.updateFreeSurface += last.seconds.updateFreeSurface;
        r.seconds.computeForces += last.seconds.computeForces;
    }
    r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.lift = last.forces.force_n.z();
    r.time = state.time;
    r.steps = state.step;
    return r;
}

TEST(TowingTank, StillWaterBuoyancyConvergesToRhoGV) {
    // Vertical pressure force of Eqs. 14-15 after one step against rho g V of Hydrostatics: the
    // discrete hull faces converge at second order.
    std::printf("%10s %14s %14s %12s %8s\n", "grid", "Fz [N]", "rho g V [N]", "rel error", "order");
    double previous = 0.0, error48 = 1.0, error96 = 1.0;
    for (int level = 0; level < 3; ++level) {
        const int ni = 24 << level, nj = 10 << level;
        const StillWaterRun r = runStillWater(ni, nj, 6, 1);
        const double err = std::abs(r.lift - r.weight) / r.weight;
        char grid[32];
        std::snprintf(grid, sizeof grid, "%dx%dx6", ni, nj);
        std::printf("%10s %14.5f %14.5f %12.3e %8s\n", grid, r.lift, r.weight, err,
                    level ? std::to_string(std::log(previous / err) / std::log(2.0)).substr(0, 5).c_str() : "-");
        previous = err;
        if (level == 1) error48 = err;
        if (level == 2) error96 = err;
    }
    EXPECT_LT(error48, 5e-3);
    EXPECT_LT(error96, error48);
}

TEST(TowingTank, StillWaterStaysAtRest) {
    // The acceptance run: buoyancy within 0.5 % of rho g V and |u| < 1e-4 sqrt(g L) on every
    // step. 200 steps here (the loaded test machine); validation/still_water.sh runs the issue's
    // 1000 through SAILTANK_STILL_WATER_STEPS.
    const char* env = std::getenv("SAILTANK_STILL_WATER_STEPS");
    const int steps = env ? std::atoi(env) : 200;
    ASSERT_GT(steps, 0) << "SAILTANK_STILL_WATER_STEPS must be a positive integer, got '" << env << "'";
    const StillWaterRun r = runStillWater(48, 20, 8, steps);
    const double err = std::abs(r.lift - r.weight) / r.weight;
    std::printf("after %ld steps (t = %.2f L/U, 48 x 20 x 8 cells, %.1f s): Fz %.5f N, rho g V %.5f N, "
                "rel error %.3e\n",
                r.steps, r.time, r.wall, r.lift, r.weight, err);
    std::printf("max |u| %.3e sqrt(gL) (limit 1e-4), max |h| %.3e L\n", r.maxVelocity, r.maxHeight);
    std::printf("phase seconds: grid %.2f, flow %.2f, free surface %.2f, forces %.2f\n", r.seconds.regenerateGrid,
                r.seconds.flowStep, r.seconds.updateFreeSurface, r.seconds.computeForces);
    EXPECT_LT(err, 5e-3);
    EXPECT_LT(r.maxVelocity, 1e-4);
    EXPECT_EQ(r.steps, steps);
}

// The Wigley at rest in still water with the whole surface raised by `rise`, no damping zone, the
// outlet restoring the mean level at `rate` (U / L): the mean level at t = 1, 2, 3 L/U, the lowest
// one on the way, and the largest difference between the net flux out through the outer
// hemisphere and the one the outlet was set to (rate times the surface's volume above z = 0).
struct LevelHistory {
    std::array<double, 3> at{};
    double lowest = 0.0, fluxError = 0.0;
};
LevelHistory levelAfterARise(double rate, double rise) {
    TankModel model = coarseWigleyTank(wigley(), 0.316, 0.0, 24, 10, 8);
    model.freeSurface.dampingStrength = 0.0;
    model.freeSurface.levelRelaxationRate = rate;
    TowingTank tank(model);
    TankState state = tank.initialState();
    for (FreeSurfaceSheet* s : {&state.starboard, &state.port}) std::fill(s->h.begin(), s->h.end(), rise);
    LevelHistory h;
    h.lowest = rise;
    for (int n = 1; n <= 300; ++n) {
        double volume = 0.0;
        for (const FreeSurfaceSheet* s : {&state.starboard, &state.port}) volume += sheetLevel(*s).volume;
        const double level = tank.step(state, 0.01).meanSurfaceLevel;
        const StructuredGrid& g = state.flow.grid;
        double outflow = 0.0;
        for (int j = 0; j < g.nj(); ++j)
            for (int i = 0; i < g.ni(); ++i) outflow += state.flow.faceFlux[2][g.faceIndex(2, i, j, g.nk())];
        h.fluxError = std::max(h.fluxError, std::abs(outflow - rate * volume));
        h.lowest = std::min(h.lowest, level);
        if (n % 100 == 0) h.at[std::size_t(n / 100 - 1)] = level;
    }
    return h;
}

TEST(TowingTank, TheOutletRestoresTheBasinsLevelWithoutASwing) {
    // The outlet lets out kappa A_s eta per unit time, so a raised basin's mean level eta decays
    // as e^(-kappa t), without the swing of the outlet held at P = 0 that this one replaced (its
    // level fell through zero to half the rise below it in 1.1 L/U). With kappa = 0 the outlet
    // lets nothing out; what the level still loses is the kinematic condition's conservation
    // error, while the uniform rise breaks up into the basin's sloshing.
    const double rise = 1e-3;
    const LevelHistory closed = levelAfterARise(0.0, rise);
    const LevelHistory relaxed = levelAfterARise(1.0, rise);  // kappa = 1 to see e^-t over 3 L/U
    std::printf("kappa = 0: mean level at t = 1, 2, 3 L/U: %.4f %.4f %.4f of the rise; net outflow off its "
                "target by %.2e at most\n",
                closed.at[0] / rise, closed.at[1] / rise, closed.at[2] / rise, closed.fluxError);
    std::printf("kappa = 1: %.4f %.4f %.4f (e^-t: %.4f %.4f %.4f), lowest %.4f; outflow off by %.2e\n",
                relaxed.at[0] / rise, relaxed.at[1] / rise, relaxed.at[2] / rise, std::exp(-1.0), std::exp(-2.0),
                std::exp(-3.0), relaxed.lowest / rise, relaxed.fluxError);
    EXPECT_LT(closed.fluxError, 1e-15);
    EXPECT_LT(relaxed.fluxError, 1e-15);
    for (int n = 0; n < 3; ++n) EXPECT_NEAR(relaxed.at[std::size_t(n)], rise * std::exp(-(n + 1.0)), 0.1 * rise);
    EXPECT_GT(relaxed.lowest, 0.0);
}

TEST(TowingTank, TheDoubleBodyFlowHasASymmetryPlaneAtTheWaterline) {
    // With the free surface off, z = 0 is a slip wall: no flux through it, the surface stays flat,
    // and with no pressure prescribed anywhere the outlet balances the inflow and the hull exactly.
    TankModel model = coarseWigleyTank(wigley(), 0.316, 1.0);
    model.freeSurface.enabled = false;
    TowingTank tank(model);
    TankState state = tank.initialState();
    double planeFlux = 0.0, netFlux = 0.0, level = 0.0;
    for (int n = 0; n < 20; ++n) {
        level = std::max(level, std::abs(tank.step(state, 0.01).meanSurfaceLevel));
        const StructuredGrid& g = state.flow.grid;
        double net = 0.0;
        for (int k = 0; k < g.nk(); ++k)
            for (int i = 0; i < g.ni(); ++i)
                for (int j : {0, g.nj()}) {
                    const double f = state.flow.faceFlux[1][g.faceIndex(1, i, j, k)];
                    planeFlux = std::max(planeFlux, std::abs(f));
                    net += j == 0 ? -f : f;
                }
        for (int j = 0; j < g.nj(); ++j)
            for (int i = 0; i < g.ni(); ++i)
                net += state.flow.faceFlux[2][g.faceIndex(2, i, j, g.nk())] - state.flow.faceFlux[2][g.faceIndex(2, i, j, 0)];
        netFlux = std::max(netFlux, std::abs(net));
    }
    const TankForces f = tank.computeForces(state);
    std::printf("double body after 20 steps: largest flux through z = 0 %.2e, net flux out %.2e, mean level %.2e; "
                "Ct %.4e Cf %.4e Cp %.4e\n",
                planeFlux, netFlux, level, f.ct, f.cf, f.cp);
    EXPECT_LT(planeFlux, 1e-15);
    EXPECT_LT(netFlux, 1e-12);
    EXPECT_EQ(level, 0.0);
}

TEST(TowingTank, BadModelNamesTheField) {
    TankModel model = coarseWigleyTank(wigley(), 0.316, 1.0);
    model.towSpeed = -1.0;
    try {
        TowingTank tank(model);
        FAIL() << "negative tow speed accepted";
    } catch (const std::invalid_argument& e) {
        std::printf("negative tow speed: %s\n", e.what());
        EXPECT_NE(std::string(e.what()).find("towSpeed"), std::string::npos);
    }
    model = coarseWigleyTank(wigley(), 0.316, 1.0);
    model.freeSurface.dampingStart = 1.5;
    EXPECT_THROW(TowingTank{model}, std::invalid_argument);
}

// The surface the grid generator and the waterline search read inside the waterplane between the
// last station and AP, on a sheet whose heights rise linearly with x: at an overhang (the IACC's
// counter, AP on the bottom line) the pole's own height over the half of the segment next to AP,
// at a stem (the Wigley's) the linear ramp between the waterline nodes. Returns the worst
// difference from each expectation over points at fractions f of the way from AP to the station.
struct EndSegmentHeights {
    double flatHalf = 0.0, rampHalf = 0.0, linear = 0.0;
};
EndSegmentHeights endSegmentHeights(const TankModel& model) {
    const TowingTank tank(model);
    TankState state = tank.initialState();
    const double L = model.scales.length_m, slope = 0.02;
    for (FreeSurfaceSheet* sheet : {&state.starboard, &state.port})
        for (std::size_t n = 0; n < sheet->h.size(); ++n) sheet->h[n] = slope * sheet->x[n];
    const FreeSurfaceSheet& st = state.starboard;
    const FreeSurfaceSheet& po = state.port;
    const int nb = st.nb;
    const Eigen::Vector2d ap(st.x[st.index(0, nb)], st.y[st.index(0, nb)]);
    const Eigen::Vector2d last = 0.5 * (Eigen::Vector2d(st.x[st.index(0, nb - 1)], st.y[st.index(0, nb - 1)]) +
                                        Eigen::Vector2d(po.x[po.index(0, nb - 1)], po.y[po.index(0, nb - 1)]));
    const double hAp = st.h[st.index(0, nb)];
    const double hLast = 0.5 * (st.h[st.index(0, nb - 1)] + po.h[po.index(0, nb - 1)]);
    const FreeSurfaceHeight h = tank.surfaceHeight(state);
    EndSegmentHeights worst;
    for (double f : {0.1, 0.2, 0.3, 0.4, 0.6, 0.7, 0.8, 0.9}) {
        const Eigen::Vector2d p = ap + f * (last - ap);
        const double got = h(L * p.x(), L * p.y()) / L;
        const double ramp = f <= 0.5 ? hAp : hAp + (2.0 * f - 1.0) * (hLast - hAp);
        (f <= 0.5 ? worst.flatHalf : worst.rampHalf) =
            std::max(f <= 0.5 ? worst.flatHalf : worst.rampHalf, std::abs(got - ramp) / std::abs(hLast - hAp));
        worst.linear = std::max(worst.linear, std::abs(got - (hAp + f * (hLast - hAp))) / std::abs(hLast - hAp));
    }
    std::printf("AP h %.6e, last station %.6e: relative to the step, worst off flat-then-ramp %.2e / %.2e, "
                "off linear %.2e\n", hAp, hLast, worst.flatHalf, worst.rampHalf, worst.linear);
    return worst;
}

TEST(TowingTank, WaterplaneHeightIsFlatNextToAnOverhangsEndPoint) {
    // Where the waterlines converge onto an overhang's bottom line their heights are the bottom's,
    // so a ramp from the last station to AP ran parallel to it and left AP undetermined.
    TankModel iacc = coarseWigleyTank(loadHullFile(std::string(SAILTANK_SOURCE_DIR) + "/hulls/iacc.hull"), 0.35, 1.0,
                                      24, 10, 8);
    iacc.scales.length_m = 17.8;
    iacc.scales.speed_mps = 0.35 * std::sqrt(iacc.scales.constants.gravity * 17.8);
    iacc.attitude = Attitude::fromHeelTrimSinkage(0.0, 0.0, 0.0318);
    const EndSegmentHeights overhang = endSegmentHeights(iacc);
    EXPECT_LT(overhang.flatHalf, 1e-9);
    EXPECT_LT(overhang.rampHalf, 1e-9);
    EXPECT_GT(overhang.linear, 0.1);
    const EndSegmentHeights stem = endSegmentHeights(coarseWigleyTank(wigley(), 0.316, 1.0, 24, 10, 8));
    EXPECT_LT(stem.linear, 1e-9);
}

TEST(TowingTank, TheNextGridTakesTheSurfaceFollowingTheHull) {
    // The sheets' h follows their nodes, which travel with the hull. The grid of the next step
    // reads the surface where each node will be: with the hull moved by 0.37 m and turned by
    // 0.02 rad, surfaceHeightFollowingHull at a node's new place gives the node's own h, where the
    // surface read at that fixed ground point (surfaceHeight) is another part of the wave.
    const TankModel model = coarseWigleyTank(wigley(), 0.316, 1.0, 24, 10, 8);
    const TowingTank tank(model);
    TankState state = tank.initialState();
    const double L = model.scales.length_m;
    double largest = 0.0;
    for (FreeSurfaceSheet* s : {&state.starboard, &state.port})
        for (std::size_t m = 0; m < s->nodeCount(); ++m) {
            s->h[m] = 0.01 * std::sin(7.0 * s->x[m] + 1.0) * std::cos(5.0 * s->y[m]);
            largest = std::max(largest, std::abs(s->h[m]));
        }
    Attitude next = state.attitude;
    next.origin += Vec3(0.37, -0.05, 0.0);
    next.heading_rad += 0.02;
    const FreeSurfaceHeight following = tank.surfaceHeightFollowingHull(state, next), fixed = tank.surfaceHeight(state);
    double worstFollowing = 0.0, worstFixed = 0.0;
    for (const FreeSurfaceSheet* s : {&state.starboard, &state.port})
        for (int b = 1; b < s->nb; ++b)  // not the pole lines, nor the outer rim (h = 0 beyond it)
            for (int a = 0; a < s->na; ++a) {
                const std::size_t m = s->index(a, b);
                const Vec3 there = next.toGround(state.attitude.toHull(L * Vec3(s->x[m], s->y[m], 0.0)));
                worstFollowing = std::max(worstFollowing, std::abs(following(there.x(), there.y()) / L - s->h[m]));
                worstFixed = std::max(worstFixed, std::abs(fixed(there.x(), there.y()) / L - s->h[m]));
            }
    std::printf("largest |h| %.4f L; at the nodes' next places, following the hull: worst off the node's h %.2e L; "
                "read at the ground point: %.2e L\n", largest, worstFollowing, worstFixed);
    EXPECT_LT(worstFollowing, 1e-9 * largest);
    EXPECT_GT(worstFixed, 0.1 * largest);
}

}  // namespace
}  // namespace sailtank
