// The CFD hull forces coupled to the rigid body (paper Fig. 2, CfdHullForces + coupledStep) on a
// coarse O-O grid around a Wigley hull in still water:
//   1. released 0.01 L above its equilibrium draft, heave free: the CFD's equilibrium against
//      Hydrostatics and the heave period against the hydrostatic period with and without
//      added mass;
//   2. heeled by a forced roll to +25 and -25 deg at a small speed: the CFD roll moment against
//      the hydrostatic righting moment rho g V GZ(phi) of Hydrostatics.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include "solver/flow/FlowSolver.hpp"
#include "solver/geometry/Hydrostatics.hpp"
#include "solver/tank/CfdHullForces.hpp"
#include "CoarseWigleyTank.hpp"

namespace sailtank {
namespace {

using tanktest::kLength;
using tanktest::wigley;
constexpr double kBeam = 0.1 * kLength, kDraft = kLength / 16.0, kRho = 1025.0;

// U of Fn 0.316 as the unit: the hull only heaves, heels and creeps.
TankModel coarseTank() {
    TankModel m = tanktest::coarseWigleyTank(wigley(), 0.316, 0.0, 24, 10, 6);
    m.scales.constants.water_density = kRho;
    return m;
}

// Displacement (4/9) L B T of water, CG amidships T / 2 below the waterline (KB = 5/8 T and
// BM = 0.22 T of the parabolic sections: GM = 0.34 T > 0), radii of gyration 0.4 B (roll) and
// 0.25 L (pitch, yaw).
MassProperties wigleyMass() {
    MassProperties m;
    m.mass_kg = kRho * 4.0 / 9.0 * kLength * kBeam * kDraft;
    const double kxx = 0.4 * kBeam, kyy = 0.25 * kLength;
    m.inertia_kgm2 = Mat3(Vec3(kxx * kxx, kyy * kyy, kyy * kyy).asDiagonal()) * m.mass_kg;
    m.centreOfGravity = Vec3(0.0, 0.0, -0.5 * kDraft);
    return m;
}

// The Wigley hull floating freely at wigleyMass(): Hydrostatics' equilibrium.
struct FloatingWigley {
    HullSurface hull = wigley();
    Hydrostatics hydro{hull};
    MassProperties mass = wigleyMass();
    EquilibriumResult eq = hydro.equilibrium(mass.mass_kg, mass.centreOfGravity);
    Attitude atRest() const { return Attitude::fromHeelTrimSinkage(0.0, eq.trim_rad, eq.sinkage_m); }
};

RigidBodyState bodyAt(const Attitude& a, const MassProperties& mass) {
    RigidBodyState s;
    s.position = a.toGround(mass.centreOfGravity);
    s.orientation = quaternionFromEuler(a.heel_rad, a.trim_rad, a.heading_rad);
    return s;
}

struct Sample {
    double time_s;
    RigidBodyState body;
    HullLoad hull;
};

// Wall seconds of the flow's phases over a run (the last flow step of each advance).
TankPhaseTimings gSeconds;

// Steps the body coupled to the CFD hull forces (hull + gravity), `steps` steps of dt [s].
std::vector<Sample> runCoupled(CfdHullForces& hull, const MassProperties& mass, RigidBodyState body,
                               const std::function<MotionConstraints(const RigidBodyState&)>& constraints,
                               double dt, int steps, int subIterations = 1) {
    const Wrench weight{Vec3(0.0, 0.0, -mass.mass_kg * PhysicalConstants{}.gravity), Vec3::Zero()};
    const CoupledLoads loads = [&](const RigidBodyState&, const HullLoad& h) {
        Wrench w = h.total;
        w += weight;
        return w;
    };
    std::vector<Sample> out{{body.time_s, body, hull.forces(body)}};
    for (int n = 0; n < steps; ++n) {
        body = coupledStep(hull, mass, body, constraints(body), loads, dt, subIterations);
        const TankPhaseTimings& p = hull.lastFlowStep().seconds;
        gSeconds.regenerateGrid += p.regenerateGrid, gSeconds.flowStep += p.flowStep;
        gSeconds.updateFreeSurface += p.updateFreeSurface, gSeconds.computeForces += p.computeForces;
        out.push_back({body.time_s, body, hull.forces(body)});
    }
    return out;
}

MotionConstraints onlyFree(std::initializer_list<Dof> free, const RigidBodyState& s) {
    MotionConstraints c;
    c.settings.fill(DofSetting::fixed());
    for (Dof d : free) c.settings[int(d)] = DofSetting::free();
    c.anchor = {generalisedCoordinates(s), generalisedRates(s), s.time_s};
    return c;
}

// Extremum of a sampled signal at interior sample n: the vertex of the parabola through n-1, n, n+1.
std::pair<double, double> parabolicVertex(const std::vector<double>& t, const std::vector<double>& z, std::size_t n) {
    const double h = t[n + 1] - t[n], a = 0.5 * (z[n + 1] - 2.0 * z[n] + z[n - 1]) / (h * h),
                 b = 0.5 * (z[n + 1] - z[n - 1]) / h;
    const double dt = a != 0.0 ? -b / (2.0 * a) : 0.0;
    return {t[n] + dt, z[n] + b * dt + a * dt * dt};
}

TEST(CfdHullForces, MotionTimeStepLeavesOutTheImplicitWallNormalFaces) {
    // A cube of n^3 cells of side h, the body moving at w along k, the water with it from the
    // third layer of cells out and at rest in the first two. The relative flux through a k-face
    // is w h^2 where the cell below it is at rest: both faces of the first layer, the upper face
    // of the second. Counted, the first layer gives dt = C 2 h^3 / (2 w h^2) = C h / w; with the
    // first m k-faces of each line implicit: m = 1 leaves the second layer's two faces, C h / w;
    // m = 2 leaves its upper face, 2 C h / w; m = 3 no explicit face with a flux, no bound.
    const int n = 6;
    const double h = 1.0 / n, w = 0.8, C = 0.5;
    StructuredGrid g(n, n, n);
    for (int k = 0; k <= n; ++k)
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) g.node(i, j, k) = Vec3(i * h, j * h, k * h);
    g.computeMetrics();
    RigidBodyMotion body;
    body.velocity = Vec3(0.0, 0.0, w);
    std::vector<Vec3> u(g.cellCount(), Vec3::Zero());
    for (int k = 2; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) u[g.cellIndex(i, j, k)] = body.velocity;
    const double expected[] = {C * h / w, C * h / w, 2.0 * C * h / w, std::numeric_limits<double>::infinity()};
    for (int m = 0; m <= 3; ++m) {
        FlowModel model;
        model.ni = model.nj = model.nk = n;
        model.scheme.implicitViscousDirection = 2;
        model.scheme.implicitConvectionFaces = m;
        for (int side = 0; side < 6; ++side) {
            BoundaryPatch wall;
            wall.side = GridSide(side);
            wall.condition = std::make_shared<NoSlipWall>(0);
            model.patches.push_back(wall);
        }
        const FlowSolver flow(model);
        const double dt = motionTimeStep(g, u, body, C, flow);
        std::printf("implicit k-faces %d: motion time step %.6g, expected %.6g\n", m, dt, expected[m]);
        if (std::isinf(expected[m])) EXPECT_TRUE(std::isinf(dt));
        else EXPECT_NEAR(dt, expected[m], 1e-12 * expected[m]);
    }
}

TEST(CfdHullForces, HeaveReleasedAboveDraftSettlesToHydrostaticEquilibrium) {
    const FloatingWigley floating;
    const Hydrostatics& hydro = floating.hydro;
    const MassProperties& mass = floating.mass;
    const EquilibriumResult& eq = floating.eq;
    const double g = PhysicalConstants{}.gravity;
    ASSERT_TRUE(eq.converged) << eq.message;
    const Attitude atRest = floating.atRest();
    const HydrostaticResult rest = hydro.compute(atRest, mass.centreOfGravity);
    const double stiffness = kRho * g * rest.waterplaneArea_m2;  // N/m
    const double zEquilibrium = bodyAt(atRest, mass).position.z();

    // The grid's own equilibrium differs from the exact hull's by the faceted hull's volume
    // error: the CFD buoyancy at rest at the Hydrostatics draft, over the heave stiffness.
    const TankModel model = coarseTank();
    CfdHullForces atEquilibrium(model, mass, bodyAt(atRest, mass));
    const double buoyancyError = atEquilibrium.forces(bodyAt(atRest, mass)).total.force.z() - mass.mass_kg * g;
    const double gridOffset = buoyancyError / stiffness;

    Attitude raised = atRest;
    raised.origin.z() += 0.01 * kLength;
    CfdHullForces cfd(model, mass, bodyAt(raised, mass));
    // Explicit coupling (forces at n move the body to n+1), 25 steps a heave period.
    const double dt = 0.02 * model.scales.timeScale_s();
    const auto start = std::chrono::steady_clock::now();
    const std::vector<Sample> run = runCoupled(
        cfd, mass, bodyAt(raised, mass), [](const RigidBodyState& s) { return onlyFree({Dof::Heave}, s); }, dt, 64);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::vector<double> t, z;
    for (const Sample& s : run) t.push_back(s.time_s), z.push_back(s.body.position.z());
    std::vector<std::pair<double, double>> extremes{{t[0], z[0]}};  // released from rest: a crest
    for (std::size_t n = 1; n + 1 < z.size(); ++n)
        if ((z[n] - z[n - 1]) * (z[n + 1] - z[n]) < 0.0) extremes.push_back(parabolicVertex(t, z, n));
    std::printf("%d steps of %.4f s (%.1f s wall, %d flow steps in the last), z_eq Hydrostatics %.6f m\n",
                int(run.size()) - 1, dt, wall, cfd.flowStepsOfLastAdvance(), zEquilibrium);
    std::printf("phase seconds: grid %.2f, flow %.2f, free surface %.2f, forces %.2f\n", gSeconds.regenerateGrid,
                gSeconds.flowStep, gSeconds.updateFreeSurface, gSeconds.computeForces);
    std::printf("%12s %14s %14s\n", "t [s]", "z_CG [m]", "z - z_eq [L]");
    for (const auto& [te, ze] : extremes) std::printf("%12.4f %14.6f %14.6f\n", te, ze, (ze - zEquilibrium) / kLength);
    ASSERT_GE(extremes.size(), 4u) << "fewer than two heave periods";

    // A damped linear oscillator's extremes close on the equilibrium geometrically: Aitken's
    // extrapolation of three successive extremes (the last three recorded) gives it.
    const std::size_t k = extremes.size() - 3;
    const double e1 = extremes[k].second, e2 = extremes[k + 1].second, e3 = extremes[k + 2].second;
    const double zCfd = (e1 * e3 - e2 * e2) / (e1 + e3 - 2.0 * e2);
    const double period = extremes[k + 2].first - extremes[k].first;
    const double periodDry = 2.0 * kPi * std::sqrt(mass.mass_kg / stiffness);
    const double addedMass = (period * period / (periodDry * periodDry) - 1.0);
    const double decay = std::abs((e3 - zCfd) / (e1 - zCfd));
    std::printf("grid volume offset %.6f m (buoyancy error %.3f N of %.3f N)\n", gridOffset, buoyancyError,
                mass.mass_kg * g);
    std::printf("z_eq CFD %.6f m, Hydrostatics %.6f m, + grid offset %.6f m: error %.3e L (%.3e L with the offset)\n",
                zCfd, zEquilibrium, zEquilibrium + gridOffset, (zCfd - zEquilibrium) / kLength,
                (zCfd - zEquilibrium - gridOffset) / kLength);
    std::printf("heave period %.4f s, without added mass 2 pi sqrt(m / rho g Aw) = %.4f s: a33 / m = %.3f, "
                "amplitude ratio per period %.3f\n",
                period, periodDry, addedMass, decay);
    // The equilibrium: Hydrostatics' draft moved by the faceted hull's volume error, within 3 %
    // of the 0.01 L release (the mean of the oscillation shifts with the waterplane's change
    // over its amplitude, the Wigley's flare). Measured 2.5-2.6e-4 L for releases of 0.0098 to
    // 0.0102 L and either volume map since the body step is split into equal flow sub-steps;
    // the 1.5e-4 L before came with a short last sub-step that kicked the flow.
    EXPECT_LT(std::abs(zCfd - zEquilibrium - gridOffset), 3e-4 * kLength);
    // The pressure integral carries the added mass: the period is longer than the dry period
    // by a33 / m between 0.2 and 2 (strip-theory values of slender hulls at omega sqrt(L/g) ~ 4).
    EXPECT_GT(addedMass, 0.2);
    EXPECT_LT(addedMass, 2.0);
    // Not asserted: the heave's decay. Six cells from the hull to R = 2 L do not carry the
    // radiated waves (0.4 L long) away, so the oscillation keeps about half the release.
}

TEST(CfdHullForces, ForcedRollMomentMatchesHydrostaticRighting) {
    const FloatingWigley floating;
    const Hydrostatics& hydro = floating.hydro;
    const MassProperties& mass = floating.mass;
    const EquilibriumResult& eq = floating.eq;
    const double g = PhysicalConstants{}.gravity;
    ASSERT_TRUE(eq.converged) << eq.message;
    const RigidBodyState upright = bodyAt(floating.atRest(), mass);
    const TankModel model = coarseTank();
    CfdHullForces cfd(model, mass, upright);

    // Creeping ahead at Fn 0.05 (reached in 0.5 s), heave, pitch, sway and yaw held, the heel
    // ramped smoothly to +25 deg over 0.6 s, held 0.3 s, ramped to -25 deg over 1.2 s, held 0.3 s.
    const double speed = 0.05 * std::sqrt(g * kLength), ramp = 0.6, hold = 0.3, dt = 0.02 * model.scales.timeScale_s();
    auto phaseOf = [&](double t) { return t < ramp + hold ? 0 : 1; };
    MotionConstraints phase = onlyFree({}, upright);
    int current = -1;
    auto constraints = [&](const RigidBodyState& s) {
        const int p = phaseOf(s.time_s + 1e-9);
        if (p != current) {
            current = p;
            phase.anchor = {generalisedCoordinates(s), generalisedRates(s), s.time_s};
            ForcedMotion surge{ForcedMotion::Kind::Rate};
            surge.rate = speed;
            surge.duration = p == 0 ? 0.5 : 1e-3;
            phase.settings[int(Dof::Surge)] = DofSetting::forcedBy(surge);
            ForcedMotion roll{ForcedMotion::Kind::RampTo};
            roll.target = degToRad(p == 0 ? 25.0 : -25.0);
            roll.duration = p == 0 ? ramp : 2.0 * ramp;
            phase.settings[int(Dof::Roll)] = DofSetting::forcedBy(roll);
        }
        return phase;
    };
    const int steps = int(std::lround((3.0 * ramp + 2.0 * hold) / dt));
    const auto start = std::chrono::steady_clock::now();
    const std::vector<Sample> run = runCoupled(cfd, mass, upright, constraints, dt, steps);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::printf("%d steps of %.4f s (%.1f s wall)\n", steps, dt, wall);
    std::printf("%8s %9s %14s %14s %10s %12s\n", "t [s]", "heel", "Mx CFD [Nm]", "Mx hydro [Nm]", "GZ [m]",
                "rel diff");
    // Over the last half of each hold: heel steady, the sloshing averaged out.
    double cfdHold[2] = {0.0, 0.0}, hydroHold[2] = {0.0, 0.0};
    int count[2] = {0, 0};
    const double holdEnd[2] = {ramp + hold, 3.0 * ramp + 2.0 * hold};
    for (std::size_t n = 0; n < run.size(); ++n) {
        const Sample& s = run[n];
        const double heel = eulerAngles(s.body.orientation).x();
        const double mCfd = s.hull.total.moment.x(), mHydro = s.hull.hydrostatic.moment.x();
        const double volume = hydro.compute(s.body.attitude(mass), mass.centreOfGravity).volume_m3;
        if (n % 10 == 0)
            std::printf("%8.3f %9.3f %14.5f %14.5f %10.6f %12.3e\n", s.time_s, radToDeg(heel), mCfd, mHydro,
                        -mHydro / (kRho * g * volume), std::abs(mCfd - mHydro) / std::max(std::abs(mHydro), 1e-12));
        for (int p = 0; p < 2; ++p)
            if (s.time_s > holdEnd[p] - 0.5 * hold - 1e-9 && s.time_s < holdEnd[p] + 1e-9) {
                cfdHold[p] += mCfd, hydroHold[p] += mHydro, ++count[p];
            }
    }
    for (int p = 0; p < 2; ++p) {
        cfdHold[p] /= count[p], hydroHold[p] /= count[p];
        // The same grid at rest at this heel: its pressure integral is the faceted hull's
        // hydrostatic moment, whose difference from Hydrostatics is the discretisation error.
        RigidBodyState at = upright;
        at.orientation = quaternionFromEuler(degToRad(p ? -25.0 : 25.0), eq.trim_rad, 0.0);
        CfdHullForces still(model, mass, at);
        const double grid = still.forces(at).total.moment.x();
        const double gridError = std::abs(grid - hydroHold[p]) / std::abs(hydroHold[p]);
        const double dynamic = std::abs(cfdHold[p] - grid) / std::abs(grid);
        const double rel = std::abs(cfdHold[p] - hydroHold[p]) / std::abs(hydroHold[p]);
        std::printf("heel %+.0f deg held: Mx CFD %.5f N m, rho g V GZ %.5f N m (rel diff %.3e); the grid at rest "
                    "%.5f N m (%.3e from rho g V GZ, CFD %.3e from it)\n",
                    p ? -25.0 : 25.0, cfdHold[p], hydroHold[p], rel, grid, gridError, dynamic);
        // After the roll the flow's moment is the grid's hydrostatic one within 5 % (sloshing
        // left from the roll, the creeping speed's dynamic pressure), and Hydrostatics' within
        // the grid's discretisation error and those 5 %.
        EXPECT_LT(dynamic, 0.05);
        EXPECT_LT(rel, gridError + 0.05);
    }
    EXPECT_LT(hydroHold[0], 0.0);  // righting: against a starboard-down heel
    EXPECT_GT(hydroHold[1], 0.0);
}

TEST(CfdHullForces, ForcesAnswerOnlyAtTheFlowsStates) {
    const MassProperties mass = wigleyMass();
    CfdHullForces cfd(coarseTank(), mass, bodyAt(Attitude::fromHeelTrimSinkage(0.0, 0.0, 0.0), mass));
    RigidBodyState later;
    later.time_s = 1.0;
    EXPECT_THROW(cfd.forces(later), std::logic_error);
    EXPECT_THROW(cfd.accept(), std::logic_error);
    std::printf("%s\n", cfd.name().c_str());
}

}  // namespace
}  // namespace sailtank
