// The towing tank (TowingTank): still-water acceptance test of the coupled hull, grid, flow and
// free surface, and bad input.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "solver/geometry/Hydrostatics.hpp"
#include "solver/tank/TowingTank.hpp"

namespace sailtank {
namespace {

// Wigley model L = 2 m, B/L = 0.1, T/L = 1/16, freeboard 0.1 L.
constexpr double kLength = 2.0;
HullSurface wigley() { return HullSurface::wigley(kLength, 0.1 * kLength, kLength / 16.0, 0.1 * kLength); }

TankModel coarseWigleyTank(const HullSurface& hull, double froude, double towSpeed) {
    TankModel m;
    m.hull = hull;
    m.scales.length_m = kLength;
    m.scales.speed_mps = froude * std::sqrt(m.scales.constants.gravity * kLength);
    m.towSpeed = towSpeed;
    m.grid.ni = 24;
    m.grid.nj = 10;
    m.grid.nk = 12;
    m.grid.outerRadius = 2.0;
    m.grid.firstCellHeight = 5e-3;
    return m;
}

TEST(TowingTank, StillWaterHoldsTheWigleyHullAtItsEquilibriumDraft) {
    // Zero tow speed, U of Fn 0.316 as the unit: the hull floats at the draft where buoyancy
    // balances the weight of (4/9) L B T of water. The vertical pressure force of Eqs. 14-15
    // must equal rho g V and the water must stay at rest (|u| < 1e-4 sqrt(g L)).
    const HullSurface hull = wigley();
    const Hydrostatics hydro(hull);
    const double rho = 1025.0, B = 0.1 * kLength, T = kLength / 16.0;
    const double mass = rho * 4.0 / 9.0 * kLength * B * T;
    const EquilibriumResult eq = hydro.equilibrium(mass, Vec3(0.0, 0.0, 0.0));
    ASSERT_TRUE(eq.converged) << eq.message;
    TankModel model = coarseWigleyTank(hull, 0.316, 0.0);
    model.attitude = Attitude::fromHeelTrimSinkage(0.0, eq.trim_rad, eq.sinkage_m);
    model.scales.constants.water_density = rho;
    const double volume = hydro.compute(model.attitude, Vec3::Zero()).volume_m3;

    TowingTank tank(model);
    TankState state = tank.initialState();
    const int steps = 1000;
    const double dt = 0.01;  // t U / L
    const double g = model.scales.constants.gravity;
    const double velocityLimit = 1e-4 * std::sqrt(g * kLength) / model.scales.speed_mps;  // in U
    double maxVelocity = 0.0, maxHeight = 0.0;
    TankStepReport last;
    TankPhaseTimings total;
    const auto start = std::chrono::steady_clock::now();
    for (int n = 0; n < steps; ++n) {
        last = tank.step(state, dt);
        maxVelocity = std::max(maxVelocity, last.maxVelocity);
        maxHeight = std::max(maxHeight, last.maxSurfaceHeight);
        total.regenerateGrid += last.seconds.regenerateGrid;
        total.flowStep += last.seconds.flowStep;
        total.updateFreeSurface += last.seconds.updateFreeSurface;
        total.computeForces += last.seconds.computeForces;
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double weight = rho * g * volume;
    const double lift = last.forces.force_n.z();
    std::printf("equilibrium sinkage %.4e m, trim %.3e rad (converged in %d)\n", eq.sinkage_m, eq.trim_rad,
                eq.iterations);
    std::printf("after %d steps (t = %.2f L/U, %d x %d x %d cells, %.1f s): vertical force %.5f N, "
                "rho g V %.5f N, rel error %.3e\n",
                steps, state.time, model.grid.ni, model.grid.nj, model.grid.nk, wall, lift, weight,
                std::abs(lift - weight) / weight);
    std::printf("max |u| %.3e sqrt(gL) (limit 1e-4), max |h| %.3e L, horizontal force %.3e N, %.3e N\n",
                maxVelocity * model.scales.speed_mps / std::sqrt(g * kLength), maxHeight,
                last.forces.force_n.x(), last.forces.force_n.y());
    std::printf("phase seconds: grid %.2f, flow %.2f, free surface %.2f, forces %.2f\n", total.regenerateGrid,
                total.flowStep, total.updateFreeSurface, total.computeForces);
    EXPECT_LT(std::abs(lift - weight) / weight, 5e-3);
    EXPECT_LT(maxVelocity, velocityLimit);
    EXPECT_EQ(state.step, steps);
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

}  // namespace
}  // namespace sailtank
