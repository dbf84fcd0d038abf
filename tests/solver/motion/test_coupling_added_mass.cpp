// The added-mass stabilisation of coupledStep (HullForces.hpp) on a flow stand-in whose loads
// answer the wall acceleration of the step the way the CFD's pressure does (Eq. 8): heave and
// pitch of a linear oscillator,
//   F_z = -k_z (z - z_0) - M_33 a_z,   M_y = -k_th theta - M_55 alpha_y,
// the accelerations those of the flow's last step, (v^{n+1} - v^n) / dt. Exact solution:
// undamped, periods 2 pi sqrt((m + M_33) / k_z) and 2 pi sqrt((I_yy + M_55) / k_th).
// Body three times lighter than its added mass: the explicit coupling diverges; with the estimate
// M on both sides it is stable for M within +-30 % of the true added mass; sub-iterated to a
// tolerance it converges to one solution whatever M (first order in dt).
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "solver/motion/HullForces.hpp"

using namespace sailtank;

namespace {

constexpr double kMass = 1000.0, kPitchInertia = 4000.0, kRatio = 3.0;
constexpr double kHeaveStiffness = 2.0e5, kPitchStiffness = 6.0e5, kZ0 = -0.5;

MassProperties bodyMass() {
    MassProperties m;
    m.mass_kg = kMass;
    m.inertia_kgm2 = Vec3(1500.0, kPitchInertia, 4500.0).asDiagonal();
    return m;
}

double heavePeriod() { return 2.0 * kPi * std::sqrt((1.0 + kRatio) * kMass / kHeaveStiffness); }
double pitchPeriod() { return 2.0 * kPi * std::sqrt((1.0 + kRatio) * kPitchInertia / kPitchStiffness); }

// The stand-in: loads only at the accepted flow and at the trial it was advanced to, with the
// added-mass reaction to the acceleration of that advance.
class AcceleratedFlowStandIn final : public HullForces {
public:
    AcceleratedFlowStandIn(const RigidBodyState& initial, AddedMass estimate) : estimate_(estimate) {
        accepted_ = loadAt(initial, DofVector::Zero());
    }
    std::string name() const override { return "flow stand-in with added mass (test)"; }
    bool evaluatesTrialStates() const override { return false; }
    HullLoad forces(const RigidBodyState&) override { return hasTrial_ ? trial_ : accepted_; }
    void advance(const RigidBodyState& from, const RigidBodyState& to, double dt) override {
        DofVector a;
        a << (to.velocity - from.velocity) / dt, (to.angularVelocityGround() - from.angularVelocityGround()) / dt;
        trial_ = loadAt(to, a);
        hasTrial_ = true;
        ++advances;
    }
    void accept() override {
        accepted_ = trial_;
        hasTrial_ = false;
    }
    AddedMass addedMass() const override { return estimate_; }
    int advances = 0;

private:
    static HullLoad loadAt(const RigidBodyState& s, const DofVector& a) {
        HullLoad h;
        const double trim = eulerAngles(s.orientation).y();
        h.total.force.z() = -kHeaveStiffness * (s.position.z() - kZ0) - kRatio * kMass * a(2);
        h.total.moment.y() = -kPitchStiffness * trim - kRatio * kPitchInertia * a(4);
        h.bodyAcceleration = a;
        return h;
    }
    AddedMass estimate_;
    HullLoad accepted_, trial_;
    bool hasTrial_ = false;
};

struct Decay {
    std::vector<double> t, z, trim;
    int advances = 0;
    bool finite = true;
};

// Heave and pitch free from z_0 + 0.01 m and 0.01 rad, `periods` heave periods at `stepsPerPeriod`.
Decay run(double estimateFactor, bool stabilise, int subIterations, double tolerance, int stepsPerPeriod,
          double periods) {
    const MassProperties mass = bodyMass();
    RigidBodyState s;
    s.position.z() = kZ0 + 0.01;
    s.orientation = quaternionFromEuler(0.0, 0.01, 0.0);
    AddedMass estimate = AddedMass::Zero();
    estimate(2) = estimateFactor * kRatio * kMass;
    estimate(4) = estimateFactor * kRatio * kPitchInertia;
    AcceleratedFlowStandIn hull(s, estimate);
    MotionConstraints c;
    for (auto& d : c.settings) d = DofSetting::fixed();
    c.settings[2] = c.settings[4] = DofSetting::free();
    c.anchor.q0 = generalisedCoordinates(s);
    CouplingOptions options;
    options.addedMassStabilisation = stabilise;
    options.subIterations = subIterations;
    options.stabilisedSubIterations = 1;  // the solves as asked
    options.tolerance = tolerance;
    const CoupledLoads loads = [](const RigidBodyState&, const HullLoad& h) { return h.total; };
    const double dt = heavePeriod() / stepsPerPeriod;
    Decay d;
    for (int n = 0; n < int(std::lround(periods * stepsPerPeriod)); ++n) {
        s = coupledStep(hull, mass, s, c, loads, dt, options);
        d.t.push_back(s.time_s);
        d.z.push_back(s.position.z() - kZ0);
        d.trim.push_back(eulerAngles(s.orientation).y());
        if (!std::isfinite(d.z.back()) || std::abs(d.z.back()) > 1e3) {
            d.finite = false;
            break;
        }
    }
    d.advances = hull.advances;
    return d;
}

// Mean period from the downward zero crossings.
double period(const std::vector<double>& t, const std::vector<double>& x) {
    std::vector<double> crossings;
    for (std::size_t i = 1; i < x.size(); ++i)
        if (x[i - 1] > 0.0 && x[i] <= 0.0) crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * x[i - 1] / (x[i - 1] - x[i]));
    if (crossings.size() < 2) return 0.0;
    return (crossings.back() - crossings.front()) / double(crossings.size() - 1);
}

double maxAbs(const std::vector<double>& x, std::size_t from) {
    double m = 0.0;
    for (std::size_t i = from; i < x.size(); ++i) m = std::max(m, std::abs(x[i]));
    return m;
}

}  // namespace

TEST(AddedMassCoupling, ExplicitDivergesStabilisedKeepsThePeriod) {
    std::printf("m = %.0f kg, M_33 = %.0f kg; I_yy = %.0f kg m^2, M_55 = %.0f kg m^2 (added mass / mass = %.1f)\n",
                kMass, kRatio * kMass, kPitchInertia, kRatio * kPitchInertia, kRatio);
    std::printf("heave period 2 pi sqrt((m + M_33) / k) = %.5f s, pitch 2 pi sqrt((I + M_55) / k) = %.5f s\n",
                heavePeriod(), pitchPeriod());
    const Decay explicitRun = run(1.0, false, 1, 0.0, 50, 1.0);
    std::printf("explicit, no estimate: |z| %.3e m after %zu steps (released at 0.01 m): diverged = %s\n",
                explicitRun.z.empty() ? 0.0 : std::abs(explicitRun.z.back()), explicitRun.z.size(),
                explicitRun.finite ? "no" : "yes");
    EXPECT_FALSE(explicitRun.finite);

    std::printf("%10s %12s %12s %10s %12s %12s %10s\n", "M / M_true", "T_heave [s]", "rel err", "|z| max",
                "T_pitch [s]", "rel err", "|th| max");
    for (double factor : {0.7, 1.0, 1.3}) {
        const Decay d = run(factor, true, 1, 0.0, 100, 4.0);
        ASSERT_TRUE(d.finite);
        const double th = period(d.t, d.z), tp = period(d.t, d.trim);
        const double eh = std::abs(th - heavePeriod()) / heavePeriod(), ep = std::abs(tp - pitchPeriod()) / pitchPeriod();
        const double zmax = maxAbs(d.z, d.z.size() * 3 / 4), thmax = maxAbs(d.trim, d.trim.size() * 3 / 4);
        std::printf("%10.2f %12.5f %12.3e %10.5f %12.5f %12.3e %10.5f\n", factor, th, eh, zmax, tp, ep, thmax);
        // Stable: the period within 1 %, the amplitude of the undamped oscillator (0.01) below
        // twice the release after four periods.
        EXPECT_LT(eh, 0.01);
        EXPECT_LT(ep, 0.01);
        EXPECT_LT(zmax, 0.02);
        EXPECT_LT(thmax, 0.02);
        // With the exact estimate the scheme is that of a body of mass m + M_33 under its
        // restoring force held over each step (v += h a^n, z += h v^n + h^2/2 a^n), whose
        // amplitude grows by (1 + (omega h)^2 / 2)^(1/2) a step: 0.01 exp(4 pi^2 / N) after four
        // periods of N steps.
        if (factor == 1.0) {
            const double predicted = 0.01 * std::exp(4.0 * kPi * kPi / 100.0);
            std::printf("exact estimate: |z| max %.5f m, held-force scheme %.5f m\n", zmax, predicted);
            EXPECT_NEAR(zmax, predicted, 0.02 * predicted);
        }
    }
}

TEST(AddedMassCoupling, SubIterationsConvergeToOneSolutionWhateverTheEstimate) {
    // Exact: z = 0.01 cos(omega t); trim the same with the pitch frequency.
    const double wz = 2.0 * kPi / heavePeriod(), wp = 2.0 * kPi / pitchPeriod();
    std::printf("%6s %12s %12s %8s %14s %10s\n", "steps", "err (0.7 M)", "err (1.3 M)", "order", "|0.7 - 1.3|",
                "advances/step");
    double previous = 0.0;
    for (int n : {25, 50, 100}) {
        const Decay a = run(0.7, true, 40, 1e-12, n, 1.0), b = run(1.3, true, 40, 1e-12, n, 1.0);
        ASSERT_TRUE(a.finite && b.finite);
        double errA = 0.0, errB = 0.0, diff = 0.0;
        for (std::size_t i = 0; i < a.z.size(); ++i) {
            const double exactZ = 0.01 * std::cos(wz * a.t[i]), exactTrim = 0.01 * std::cos(wp * a.t[i]);
            errA = std::max({errA, std::abs(a.z[i] - exactZ), std::abs(a.trim[i] - exactTrim)});
            errB = std::max({errB, std::abs(b.z[i] - exactZ), std::abs(b.trim[i] - exactTrim)});
            diff = std::max({diff, std::abs(a.z[i] - b.z[i]), std::abs(a.trim[i] - b.trim[i])});
        }
        const double order = previous > 0.0 ? std::log2(previous / errA) : 0.0;
        std::printf("%6d %12.4e %12.4e %8.3f %14.3e %10.2f\n", n, errA, errB, order, diff, double(a.advances) / n);
        // The fixed point does not depend on the estimate (the added mass counted once). First
        // order: the loads answer the mean acceleration of their flow step, and the mean of the
        // loads at n and n+1 carries half the reaction to the step before.
        EXPECT_LT(diff, 1e-9);
        if (previous > 0.0) {
            EXPECT_GT(order, 0.85);
        }
        previous = errA;
    }
}
