// Rigid body (paper Eqs. 12-13): torque-free conservation and order of accuracy; constrained and
// forced DOFs against analytic solutions.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "solver/motion/RigidBody.hpp"

using namespace sailtank;

namespace {

MassProperties asymmetricBody() {
    MassProperties m;
    m.mass_kg = 2.0;
    m.inertia_kgm2 = Vec3(1.0, 2.0, 3.0).asDiagonal();
    return m;
}

RigidBodyState spinning() {
    RigidBodyState s;
    s.angularVelocity = Vec3(0.3, 0.2, 1.0);
    s.orientation = quaternionFromEuler(0.1, -0.2, 0.3);
    s.velocity = Vec3(0.5, -0.1, 0.2);
    return s;
}

const LoadFunction kNoLoad = [](const RigidBodyState&) { return Wrench{}; };

RigidBodyState integrate(const MassProperties& m, RigidBodyState s, const MotionConstraints& c,
                         const LoadFunction& f, double dt, int steps) {
    for (int i = 0; i < steps; ++i) s = step(m, s, c, f, dt);
    return s;
}

double stateError(const RigidBodyState& a, const RigidBodyState& b) {
    return std::max({a.orientation.angularDistance(b.orientation),
                     (a.angularVelocity - b.angularVelocity).norm(),
                     (a.position - b.position).norm()});
}

}  // namespace

TEST(RigidBody, TorqueFreeConservesEnergyAndAngularMomentum) {
    const MassProperties m = asymmetricBody();
    const RigidBodyState s0 = spinning();
    const double period = 2.0 * kPi / s0.angularVelocity.norm();
    const int stepsPerPeriod = 1000, periods = 1000;
    const double e0 = kineticEnergy(m, s0);
    const Vec3 h0 = angularMomentum(m, s0);
    const RigidBodyState s1 = integrate(m, s0, MotionConstraints{}, kNoLoad,
                                        period / stepsPerPeriod, stepsPerPeriod * periods);
    const double eErr = std::abs(kineticEnergy(m, s1) - e0) / e0;
    const double hErr = (angularMomentum(m, s1) - h0).norm() / h0.norm();
    std::printf("torque-free, %d periods at T/%d: |dE|/E = %.3e, |dH|/|H| = %.3e, |q| - 1 = %.1e\n",
                periods, stepsPerPeriod, eErr, hErr, s1.orientation.norm() - 1.0);
    EXPECT_LT(eErr, 1e-8);
    EXPECT_LT(hErr, 1e-8);
}

TEST(RigidBody, ObservedOrderOfAccuracy) {
    const MassProperties m = asymmetricBody();
    const RigidBodyState s0 = spinning();
    const double tEnd = 5.0 * 2.0 * kPi / s0.angularVelocity.norm();
    const RigidBodyState ref = integrate(m, s0, MotionConstraints{}, kNoLoad, tEnd / 12800, 12800);
    std::printf("%8s %12s %12s %8s\n", "steps", "dt", "error", "order");
    double prev = 0.0;
    for (int n = 100; n <= 1600; n *= 2) {
        const double err = stateError(integrate(m, s0, MotionConstraints{}, kNoLoad, tEnd / n, n), ref);
        const double order = prev > 0.0 ? std::log2(prev / err) : 0.0;
        std::printf("%8d %12.4e %12.4e %8.3f\n", n, tEnd / n, err, order);
        if (prev > 0.0) {
            EXPECT_GT(order, 2.0);
        }
        prev = err;
    }
}

TEST(RigidBody, FixedHeelYawUnderMomentMatchesLagrange) {
    // Heel fixed at phi, trim fixed at 0, yaw free under a ground moment Mz:
    // psi'' = Mz / (Iyy sin^2 phi + Izz cos^2 phi); the heel constraint holds against the
    // gyroscopic moment psi'^2 sin phi cos phi (Izz - Iyy).
    const MassProperties m = asymmetricBody();
    const double phi = degToRad(25.0), mz = 0.7;
    RigidBodyState s;
    s.orientation = quaternionFromEuler(phi, 0.0, 0.0);
    MotionConstraints c;
    c.settings = allFree();
    c.settings[3] = DofSetting::fixed();
    c.settings[4] = DofSetting::fixed();
    c.anchor.q0 = generalisedCoordinates(s);
    const LoadFunction f = [&](const RigidBodyState&) { return Wrench{Vec3::Zero(), Vec3(0, 0, mz)}; };
    const double tEnd = 2.0, dt = 1e-3;
    s = integrate(m, s, c, f, dt, 2000);
    const double alpha = mz / (2.0 * std::pow(std::sin(phi), 2) + 3.0 * std::pow(std::cos(phi), 2));
    const DofVector q = generalisedCoordinates(s), r = generalisedRates(s);
    const double qcExpected = std::pow(alpha * tEnd, 2) * std::sin(phi) * std::cos(phi) * (3.0 - 2.0);
    const RigidBodyAcceleration acc = accelerations(m, s, c, f(s));
    // The heel reaction about the body X axis (T^T M_body = Q with Q on heel only).
    const double qHeel = (s.rotation().transpose() * acc.constraintMoment).x();
    std::printf("heading %.10f (exact %.10f), heel %.12f (fixed %.12f), constraint moment %.8f "
                "(exact %.8f)\n", q(5), 0.5 * alpha * tEnd * tEnd, q(3), phi,
                qHeel, qcExpected);
    EXPECT_NEAR(q(5), 0.5 * alpha * tEnd * tEnd, 1e-9);
    EXPECT_NEAR(r(5), alpha * tEnd, 1e-9);
    EXPECT_DOUBLE_EQ(q(3), phi);
    EXPECT_NEAR(qHeel, qcExpected, 1e-9);
}

TEST(RigidBody, ForcedAndDampedDofs) {
    MassProperties m = asymmetricBody();
    RigidBodyState s;
    s.velocity = Vec3(0.0, 1.5, 0.0);
    MotionConstraints c;
    const double rollRate = degToRad(30.0), c_sway = 0.8;
    c.settings = allFree();
    c.settings[0] = DofSetting::forcedBy({ForcedMotion::Kind::Rate, 0.0, 2.0, 1.0});
    c.settings[1] = DofSetting::free(c_sway);
    c.settings[2] = DofSetting::forcedBy({ForcedMotion::Kind::RampTo, -0.3, 0.0, 2.0});
    c.settings[3] = DofSetting::forcedBy({ForcedMotion::Kind::Rate, 0.0, rollRate, 0.0});
    c.settings[4] = DofSetting::fixed();
    c.settings[5] = DofSetting::forcedBy({ForcedMotion::Kind::Harmonic, 0.0, 0.0, 0.0, 0.1, 4.0});
    c.anchor.q0 = generalisedCoordinates(s);
    c.anchor.qdot0 = generalisedRates(s);
    const double dt = 1e-3;
    s = integrate(m, s, c, kNoLoad, dt, 3000);
    const DofVector q = generalisedCoordinates(s), r = generalisedRates(s);
    // surge: rate ramp 0 -> 2 m/s in 1 s then constant: x = 2 * 0.5 + 2 * 2 = 5 m
    const double swayExact = 1.5 * (m.mass_kg / c_sway) * (1.0 - std::exp(-c_sway * 3.0 / m.mass_kg));
    std::printf("surge %.9f (5), sway %.9f (%.9f), heave %.9f (-0.3), roll %.9f (%.9f), "
                "pitch %.3e, yaw %.9f (%.9f)\n", q(0), q(1), swayExact, q(2), q(3), 3.0 * rollRate,
                q(4), q(5), 0.1 * std::sin(2.0 * kPi * 3.0 / 4.0));
    EXPECT_NEAR(q(0), 5.0, 1e-12);
    EXPECT_NEAR(r(0), 2.0, 1e-12);
    EXPECT_NEAR(q(1), swayExact, 1e-10);
    EXPECT_NEAR(q(2), -0.3, 1e-12);
    EXPECT_NEAR(r(2), 0.0, 1e-12);
    EXPECT_NEAR(q(3), 3.0 * rollRate, 1e-12);
    EXPECT_NEAR(q(4), 0.0, 1e-12);
    EXPECT_NEAR(q(5), 0.1 * std::sin(2.0 * kPi * 3.0 / 4.0), 1e-12);
}

TEST(RigidBody, TowingForceIsTheConstraintReaction) {
    // A body towed at a prescribed speed ramp against a linear resistance: the constraint force
    // equals m a + R.
    const MassProperties m = asymmetricBody();
    RigidBodyState s;
    MotionConstraints c;
    for (int i = 0; i < kDofCount; ++i) c.settings[i] = DofSetting::fixed();
    c.settings[0] = DofSetting::forcedBy({ForcedMotion::Kind::Rate, 0.0, 3.0, 2.0});
    const LoadFunction drag = [](const RigidBodyState& st) {
        return Wrench{Vec3(-4.0 * st.velocity.x(), 0, 0), Vec3::Zero()};
    };
    s = integrate(m, s, c, drag, 1e-3, 1000);
    const RigidBodyAcceleration acc = accelerations(m, s, c, drag(s));
    const DofKinematics k = prescribedKinematics(c.settings[0], 0, c.anchor, s.time_s);
    std::printf("towing force %.9f N, m a + R = %.9f N\n", acc.constraintForce.x(),
                m.mass_kg * k.accel + 4.0 * k.rate);
    EXPECT_NEAR(acc.constraintForce.x(), m.mass_kg * k.accel + 4.0 * k.rate, 1e-9);
}
