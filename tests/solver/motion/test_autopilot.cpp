// Autopilot (paper Eq. 23) on a first-order Nomoto yaw model T r' + r = K delta: the closed-loop
// step response against the analytic solution of the linear system, and the rudder limits.
#include <cmath>
#include <complex>
#include <cstdio>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "solver/motion/Autopilot.hpp"

using namespace sailtank;

namespace {

struct Nomoto {
    double K = 0.2;  // 1/s per rad of rudder
    double T = 3.0;  // s
    // Exact over dt with the rudder held.
    void advance(double& psi, double& r, double delta, double dt) const {
        const double rs = K * delta, e = std::exp(-dt / T);
        psi += rs * dt + (r - rs) * T * (1.0 - e);
        r = rs + (r - rs) * e;
    }
};

AutopilotState engaged(double gp, double gd, double targetDeg) {
    AutopilotState pilot;
    pilot.engaged = true;
    pilot.gains = {gp, gd};
    pilot.targetHeading_rad = degToRad(targetDeg);
    return pilot;
}

}  // namespace

TEST(Autopilot, NomotoStepResponseMatchesAnalytic) {
    const Nomoto plant;
    AutopilotState pilot = engaged(0.5, 3.0, 4.0);
    RudderLimits unlimited{1e3, 1e6};
    // Closed loop x = (psi, r, delta): psi' = r, r' = (K delta - r)/T, delta' = Gp (psi_t - psi) - Gd r.
    Eigen::Matrix3d a;
    a << 0.0, 1.0, 0.0,
         0.0, -1.0 / plant.T, plant.K / plant.T,
         -pilot.gains.proportional_per_s, -pilot.gains.derivative, 0.0;
    const Eigen::EigenSolver<Eigen::Matrix3d> eig(a);
    const Eigen::Matrix3cd v = eig.eigenvectors();
    const Eigen::Vector3cd lambda = eig.eigenvalues();
    const Eigen::Vector3d xEq(pilot.targetHeading_rad, 0.0, 0.0);
    const Eigen::Vector3cd c = v.inverse() * (Eigen::Vector3d::Zero() - xEq).cast<std::complex<double>>();
    auto exact = [&](double t) {
        Eigen::Vector3cd e;
        for (int i = 0; i < 3; ++i) e(i) = c(i) * std::exp(lambda(i) * t);
        return Eigen::Vector3d((v * e).real() + xEq);
    };
    std::printf("closed-loop poles: %.4f%+.4fi, %.4f%+.4fi, %.4f%+.4fi\n", lambda(0).real(), lambda(0).imag(),
                lambda(1).real(), lambda(1).imag(), lambda(2).real(), lambda(2).imag());
    const double dt = 0.005;
    double psi = 0.0, r = 0.0, delta = 0.0, worst = 0.0;
    std::printf("%8s %12s %12s %12s\n", "t", "psi [deg]", "exact", "rudder [deg]");
    for (int n = 1; n <= 24000; ++n) {
        const double e0 = headingError(pilot.targetHeading_rad, psi);
        plant.advance(psi, r, delta, dt);
        delta = updateRudder(pilot, unlimited, delta, e0, headingError(pilot.targetHeading_rad, psi), dt);
        const Eigen::Vector3d x = exact(n * dt);
        worst = std::max(worst, std::abs(psi - x(0)));
        if (n % 2000 == 0)
            std::printf("%8.1f %12.6f %12.6f %12.6f\n", n * dt, radToDeg(psi), radToDeg(x(0)), radToDeg(delta));
    }
    std::printf("max |psi - exact| / step = %.3e\n", worst / pilot.targetHeading_rad);
    EXPECT_LT(worst / pilot.targetHeading_rad, 0.01);
    EXPECT_NEAR(psi, pilot.targetHeading_rad, 1e-3 * pilot.targetHeading_rad);
}

TEST(Autopilot, RudderAngleAndRateLimits) {
    const Nomoto plant;
    AutopilotState pilot = engaged(2.0, 6.0, 30.0);
    const RudderLimits limits{degToRad(10.0), degToRad(5.0)};
    const double dt = 0.01;
    double psi = 0.0, r = 0.0, delta = 0.0, maxRate = 0.0, maxAngle = 0.0;
    for (int n = 0; n < 3000; ++n) {
        const double e0 = headingError(pilot.targetHeading_rad, psi);
        plant.advance(psi, r, delta, dt);
        const double next = updateRudder(pilot, limits, delta, e0, headingError(pilot.targetHeading_rad, psi), dt);
        maxRate = std::max(maxRate, std::abs(next - delta) / dt);
        maxAngle = std::max(maxAngle, std::abs(next));
        delta = next;
    }
    std::printf("max rudder rate %.4f deg/s (limit 5), max angle %.4f deg (limit 10)\n",
                radToDeg(maxRate), radToDeg(maxAngle));
    EXPECT_LE(maxRate, degToRad(5.0) * (1.0 + 1e-12));
    EXPECT_LE(maxAngle, degToRad(10.0) * (1.0 + 1e-12));
    EXPECT_NEAR(maxAngle, degToRad(10.0), 1e-12);
    pilot.engaged = false;
    EXPECT_EQ(updateRudder(pilot, limits, 0.1, 0.2, 0.3, dt), 0.1);
}

TEST(Autopilot, NonDimensionalGains) {
    ReferenceScales s;
    s.length_m = 17.8;
    s.speed_mps = knotsToMps(9.0);
    const AutopilotGains g = AutopilotGains::fromNonDimensionalGains(3.75, 3.0, s);
    std::printf("Gp' = 3.75, Gd' = 3.0 at L = 17.8 m, U = 9 kn: Gp = %.5f 1/s, Gd = %.3f\n",
                g.proportional_per_s, g.derivative);
    EXPECT_NEAR(g.proportional_per_s, 3.75 * s.speed_mps / s.length_m, 1e-12);
    EXPECT_EQ(g.derivative, 3.0);
}

TEST(Autopilot, TargetStepKicksTheCommandAndTheGearFollowsAtItsRate) {
    // A 4 deg step of the target with Gd = 3: the command jumps 12 deg; the rudder follows at
    // 15 deg/s whatever the time step (heading held still here).
    for (double dt : {0.01, 0.001}) {
        AutopilotState pilot = engaged(0.0, 3.0, 0.0);
        const RudderLimits limits{degToRad(30.0), degToRad(15.0)};
        double delta = 0.0;
        const double step = degToRad(4.0);
        delta = updateRudder(pilot, limits, delta, 0.0, step, dt);
        const int n = static_cast<int>(std::lround(0.5 / dt));
        for (int i = 1; i < n; ++i) delta = updateRudder(pilot, limits, delta, step, step, dt);
        std::printf("dt %.3f: command %.4f deg, rudder after 0.5 s %.6f deg (15 deg/s x 0.5 s = 7.5)\n", dt,
                    radToDeg(pilot.commandedRudder_rad), radToDeg(delta));
        EXPECT_NEAR(radToDeg(pilot.commandedRudder_rad), 12.0, 1e-9);
        EXPECT_NEAR(radToDeg(delta), 7.5, 1e-9);
    }
}
