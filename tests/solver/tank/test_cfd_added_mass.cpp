// The added-mass instability of explicit fluid-body coupling and its stabilisation (coupledStep,
// CfdHullForces::addedMass) with the CFD hull forces: a Wigley hull on the coarse O-O grid in
// still water, heave free, released 0.01 L above its draft. The body is four times lighter than
// the water it displaces (a constant downward force makes up the rest of its weight, so it floats
// at the Wigley's draft), lighter than its added mass: forces at n moving it to n+1 overshoot
// more every step. Compared:
//   explicit                    diverges;
//   3 solves a step, estimate M (m + M) a = F^n + M a^n, M the CFD's own answer to a unit wall
//                               acceleration (CfdHullForces::addedMass), then two sub-iterations
//                               with the trials' secants;
//   sub-iterated to 1e-6        the trapezoidal coupling converged in every step (the reference);
// periods against 2 pi sqrt((m + a33) / (rho g A_wp)) with a33 = M_33 of the probe.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/geometry/Hydrostatics.hpp"
#include "solver/tank/CfdHullForces.hpp"
#include "CoarseWigleyTank.hpp"

namespace sailtank {
namespace {

using tanktest::kLength;
constexpr double kRho = 1025.0, kLightness = 0.25;

TankModel stillWaterTank() {
    TankModel m = tanktest::coarseWigleyTank(tanktest::wigley(), 0.316, 0.0, 24, 10, 6);
    m.scales.constants.water_density = kRho;
    return m;
}

struct LightWigley {
    HullSurface hull = tanktest::wigley();
    Hydrostatics hydro{hull};
    double displacement_kg = kRho * 4.0 / 9.0 * kLength * 0.1 * kLength * kLength / 16.0;
    Vec3 cg = Vec3(0.0, 0.0, -kLength / 32.0);
    EquilibriumResult eq = hydro.equilibrium(displacement_kg, cg);
    MassProperties mass() const {
        MassProperties m;
        m.mass_kg = kLightness * displacement_kg;
        const double kxx = 0.04 * kLength, kyy = 0.25 * kLength;
        m.inertia_kgm2 = Mat3(Vec3(kxx * kxx, kyy * kyy, kyy * kyy).asDiagonal()) * m.mass_kg;
        m.centreOfGravity = cg;
        return m;
    }
    RigidBodyState released() const {
        const Attitude a = Attitude::fromHeelTrimSinkage(0.0, eq.trim_rad, eq.sinkage_m - 0.01 * kLength);
        RigidBodyState s;
        s.position = a.toGround(cg);
        s.orientation = quaternionFromEuler(0.0, eq.trim_rad, 0.0);
        return s;
    }
};

struct HeaveRun {
    std::vector<double> t, z;
    bool diverged = false;
    std::string why;
    double wall = 0.0, iterations = 0.0;
    AddedMass added = AddedMass::Zero();
};

HeaveRun release(const LightWigley& w, const CouplingOptions& options, double dt, int steps) {
    const MassProperties mass = w.mass();
    RigidBodyState body = w.released();
    CfdHullForces cfd(stillWaterTank(), mass, body);
    const double g = PhysicalConstants{}.gravity;
    // Weight of the light body and the constant force that makes it float at the Wigley's draft.
    const Wrench applied{Vec3(0.0, 0.0, -w.displacement_kg * g), Vec3::Zero()};
    const CoupledLoads loads = [&](const RigidBodyState&, const HullLoad& h) {
        Wrench total = h.total;
        total += applied;
        return total;
    };
    MotionConstraints c;
    for (auto& d : c.settings) d = DofSetting::fixed();
    c.settings[int(Dof::Heave)] = DofSetting::free();
    c.anchor = {generalisedCoordinates(body), generalisedRates(body), 0.0};
    HeaveRun run;
    run.added = cfd.addedMass();
    const double z0 = body.position.z();
    const auto start = std::chrono::steady_clock::now();
    for (int n = 0; n < steps; ++n) {
        CouplingReport report;
        try {
            body = coupledStep(cfd, mass, body, c, loads, dt, options, &report);
        } catch (const std::exception& e) {
            run.diverged = true;
            run.why = e.what();
            break;
        }
        run.iterations += report.iterations;
        run.t.push_back(body.time_s);
        run.z.push_back(body.position.z());
        if (!std::isfinite(body.position.z()) || std::abs(body.position.z() - z0) > 0.05 * kLength) {
            run.diverged = true;
            run.why = "|z - z_0| > 0.05 L at t = " + std::to_string(body.time_s) + " s";
            break;
        }
    }
    run.iterations /= std::max<std::size_t>(run.t.size(), 1);
    run.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return run;
}

// Extremes (parabolic vertices) of z(t), the first the release.
std::vector<std::pair<double, double>> extremes(const HeaveRun& r, double z0) {
    std::vector<std::pair<double, double>> e{{0.0, z0}};
    for (std::size_t n = 1; n + 1 < r.z.size(); ++n)
        if ((r.z[n] - r.z[n - 1]) * (r.z[n + 1] - r.z[n]) < 0.0) {
            const double h = r.t[n + 1] - r.t[n], a = 0.5 * (r.z[n + 1] - 2.0 * r.z[n] + r.z[n - 1]) / (h * h),
                         b = 0.5 * (r.z[n + 1] - r.z[n - 1]) / h, s = -b / (2.0 * a);
            e.push_back({r.t[n] + s, r.z[n] + b * s + a * s * s});
        }
    return e;
}

struct Oscillation {
    double period = 0.0;  // mean over the first two periods
    double decay = 0.0;   // ratio of the swings between extremes 3-4 and 1-2, one period apart
};
Oscillation oscillation(const HeaveRun& r, double z0) {
    const auto e = extremes(r, z0);
    Oscillation o;
    if (e.size() < 5) return o;
    o.period = 0.5 * (e[4].first - e[0].first);
    o.decay = std::abs((e[4].second - e[3].second) / (e[2].second - e[1].second));
    return o;
}

TEST(CfdAddedMassCoupling, LightHullExplicitDivergesStabilisedMatchesIterated) {
    const LightWigley w;
    ASSERT_TRUE(w.eq.converged) << w.eq.message;
    const MassProperties mass = w.mass();
    const double g = PhysicalConstants{}.gravity;
    const Attitude rest = Attitude::fromHeelTrimSinkage(0.0, w.eq.trim_rad, w.eq.sinkage_m);
    const double awp = w.hydro.compute(rest, w.cg).waterplaneArea_m2;
    const double z0 = w.released().position.z();
    const double T = stillWaterTank().scales.timeScale_s(), dt = 0.015 * T;

    CouplingOptions explicitOptions;
    explicitOptions.addedMassStabilisation = false;
    const HeaveRun unstable = release(w, explicitOptions, dt, 40);
    std::printf("body %.3f kg (%.2f of the displacement), added-mass estimate of the CFD (probe): surge %.3f, sway "
                "%.3f, heave %.3f kg; roll %.4f, pitch %.4f, yaw %.4f kg m^2\n",
                mass.mass_kg, kLightness, unstable.added(0), unstable.added(1), unstable.added(2), unstable.added(3),
                unstable.added(4), unstable.added(5));
    const double a33 = unstable.added(2);
    const double periodRef = 2.0 * kPi * std::sqrt((mass.mass_kg + a33) / (kRho * g * awp));
    std::printf("a33 / m = %.3f; heave period 2 pi sqrt((m + a33) / (rho g A_wp)) = %.4f s (A_wp %.5f m^2), "
                "dt = %.4f s (%.1f steps a period)\n",
                a33 / mass.mass_kg, periodRef, awp, dt, periodRef / dt);
    std::printf("explicit: %s after %zu steps (%s)\n", unstable.diverged ? "diverged" : "bounded", unstable.t.size(),
                unstable.why.c_str());
    for (std::size_t n = 0; n < std::min<std::size_t>(unstable.z.size(), 12); ++n)
        std::printf("  t %.4f s  z - z_0 %+.4e L\n", unstable.t[n], (unstable.z[n] - z0) / kLength);
    EXPECT_TRUE(unstable.diverged);

    const int steps = int(std::lround(2.6 * periodRef / dt));
    CouplingOptions three;
    three.subIterations = 3;
    const HeaveRun stabilised = release(w, three, dt, steps);
    CouplingOptions tight;
    tight.subIterations = 12;
    tight.tolerance = 1e-6;
    const HeaveRun iterated = release(w, tight, dt, steps);
    std::printf("%-28s %10s %10s %12s %12s %10s\n", "coupling", "period [s]", "vs ref", "decay/period",
                "iterations", "wall [s]");
    const Oscillation os = oscillation(stabilised, z0), oi = oscillation(iterated, z0);
    for (const auto& [name, r, o] :
         {std::tuple{"3 solves, estimate M", &stabilised, os}, std::tuple{"sub-iterated to 1e-6", &iterated, oi}})
        std::printf("%-28s %10.4f %10.3e %12.4f %12.2f %10.1f%s\n", name, o.period,
                    std::abs(o.period - periodRef) / periodRef, o.decay, r->iterations, r->wall,
                    r->diverged ? (" DIVERGED: " + r->why).c_str() : "");
    double diff = 0.0;
    for (std::size_t n = 0; n < std::min(stabilised.z.size(), iterated.z.size()); ++n)
        diff = std::max(diff, std::abs(stabilised.z[n] - iterated.z[n]));
    std::printf("max |z_3 - z_iterated| = %.3e L (release 0.01 L)\n", diff / kLength);
    ASSERT_FALSE(stabilised.diverged) << stabilised.why;
    ASSERT_FALSE(iterated.diverged) << iterated.why;
    ASSERT_GT(os.period, 0.0);
    ASSERT_GT(oi.period, 0.0);
    // The three-solve coupling (two sub-iterations, not converged) on the converged one at 25
    // steps a period: period within 6 % and amplitude ratio a period within 0.15 (measured 4.5 %,
    // 0.10), the histories within 3e-3 L of the 0.01 L release (2.2e-3); the converged period
    // within 15 % of the probe's (measured 9.7 %: the coupled step meets more added mass than one
    // probe step shows, the grid's motion over the step).
    EXPECT_LT(std::abs(os.period - oi.period) / oi.period, 0.06);
    EXPECT_LT(std::abs(os.decay - oi.decay), 0.15);
    EXPECT_LT(diff, 3e-3 * kLength);
    EXPECT_LT(std::abs(oi.period - periodRef) / periodRef, 0.15);
}

}  // namespace
}  // namespace sailtank
