// A body that starts at speed (CfdStartOptions): CfdHullForces tows the hull from rest to the
// body's initial velocity before t = 0, so that the first rigid-body step meets a started flow.
// The Wigley on the coarse O-O grid at Fn 0.316: the started flow's loads at t = 0 against the
// towing tank's own towed run (TowingTank::step, the same half-cosine start) after the same time.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/tank/CfdHullForces.hpp"
#include "CoarseWigleyTank.hpp"

namespace sailtank {
namespace {

using tanktest::kLength;

TEST(CfdStart, HullStartedAtSpeedMeetsTheTowedFlow) {
    constexpr double kRamp = 1.0, kHold = 1.5;  // L / U
    TankModel model = tanktest::coarseWigleyTank(tanktest::wigley(), 0.316, 1.0, 24, 10, 6);
    model.startupTime = kRamp;
    model.grid.waterline.endStationSpacing = 0.02;  // towing: the stem cells no thinner than the tank's
    TowingTank towed(model);
    TankState state = towed.initialState();
    TankStepReport last;
    while (state.time < kRamp + kHold - 1e-9) {
        // The rest in equal steps, as CfdHullForces sub-steps: a last step cut short after long
        // ones meets the divergence their velocity correction left in the face fluxes, divided by
        // its own length, and its pressure force jumps (here by 20 % in Cp).
        const double rest = kRamp + kHold - state.time;
        const double dt = rest / std::max(1.0, std::ceil(rest / towed.stableTimeStep(state) - 1e-9));
        last = towed.step(state, dt);
    }

    MassProperties mass;
    mass.mass_kg = 1025.0 * 4.0 / 9.0 * kLength * 0.1 * kLength * kLength / 16.0;
    mass.inertia_kgm2 = Mat3::Identity() * mass.mass_kg;
    mass.centreOfGravity = Vec3(0.0, 0.0, -kLength / 32.0);
    RigidBodyState body;
    body.position = model.attitude.toGround(mass.centreOfGravity);
    body.velocity = Vec3(model.scales.speed_mps, 0.0, 0.0);
    CfdHullForces started(model, mass, body, CfdStartOptions{kRamp, kHold});
    const TankForces f = started.tank().computeForces(started.flow());
    const HullLoad h = started.forces(body);
    std::printf("towed (half-cosine start over %.1f L/U, then %.1f L/U): Ct %.5f, Fz %.3f N, My %.4f N m, %ld steps\n",
                kRamp, kHold, last.forces.ct, last.forces.force_n.z(), last.forces.moment_nm.y(), state.step);
    std::printf("started body (the same start, driven by the body):      Ct %.5f, Fz %.3f N, My %.4f N m, %ld steps\n",
                f.ct, f.force_n.z(), f.moment_nm.y(), started.flow().step);
    std::printf("resistance of the started flow's load %.4f N (towed %.4f N); body acceleration in it %.3e m/s^2\n",
                h.frictionalResistance_n + h.residuaryResistance_n, -last.forces.force_n.x(), h.bodyAcceleration.head<3>().norm());
    // The same hull, grid, speed and start, the flow steps chosen apart (694 against 696: the
    // body's sub-steps also bounded by the hull's motion) 1.5 L / U after the ramp, when the
    // start's waves have mostly passed: the resistance within 5 % (measured 1.1 %), the vertical
    // force within 0.5 % (0.09 %). Half an L / U after the ramp, with the waves still sloshing, they
    // were 15-20 % and 2 % apart; the rigid body's smooth rate ramp instead of the tank's start
    // gave 43 % and 5.6 % there. (Before the grid took its surface following the hull, the two
    // agreed to 6 % and 0.3 %.)
    EXPECT_NEAR(f.ct, last.forces.ct, 0.05 * last.forces.ct);
    EXPECT_NEAR(f.force_n.z(), last.forces.force_n.z(), 0.005 * std::abs(last.forces.force_n.z()));
    // At speed at t = 0: the wall no longer accelerates.
    EXPECT_LT(h.bodyAcceleration.head<3>().norm(), 1e-6);
}

}  // namespace
}  // namespace sailtank
