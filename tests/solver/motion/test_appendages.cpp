// Lifting surfaces (paper Eqs. 17-21): lift slope against lifting-line theory, lift reversal,
// stall, yaw-rate inflow (Eq. 17), trim tab (thin-aerofoil flap) and keel downwash at the rudder.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "solver/motion/LiftingSurface.hpp"

using namespace sailtank;

namespace {

constexpr double kRho = 1025.0, kNu = 1.19e-6, kSpeed = 4.0;

LiftingSurface testRudder() {
    LiftingSurface r;
    r.name = "rudder";
    r.planform.span_m = 1.6;
    r.planform.rootChord_m = 0.8;
    r.planform.tipChord_m = 0.5;
    r.root = Vec3(-8.0, 0.0, -0.4);
    r.sectionSlopeFactor = 1.0;  // thin-aerofoil 2 pi: compare with the lifting-line value
    return r;
}

MassProperties pointMass() {
    MassProperties m;
    m.mass_kg = 1000.0;
    return m;
}

RigidBodyState towed(double yawRate = 0.0) {
    RigidBodyState s;
    s.velocity = Vec3(kSpeed, 0.0, 0.0);
    s.angularVelocity = Vec3(0.0, 0.0, yawRate);
    return s;
}

SurfaceLoad rudderAt(const LiftingSurface& r, double deflection, double yawRate = 0.0) {
    FlowAtSurface f;
    f.deflection_rad = deflection;
    return surfaceLoad(r, pointMass(), towed(yawRate), f, kRho, kNu);
}

double dynamicPressureArea(const LiftingSurface& r) { return 0.5 * kRho * kSpeed * kSpeed * r.planform.area(); }

}  // namespace

TEST(LiftingSurface, RudderLiftSlopeMatchesLiftingLine) {
    const LiftingSurface r = testRudder();
    const double da = degToRad(1.0);
    // Positive rudder (turns the bow to port) gives lift to starboard (-y).
    const double slope = (rudderAt(r, -da).wrench.force.y() - rudderAt(r, da).wrench.force.y()) /
                         (2.0 * da * dynamicPressureArea(r));
    const double a = 2.0 * r.planform.span_m * r.planform.span_m / r.planform.area();
    const double helmbold = 2.0 * kPi * a / (2.0 + std::sqrt(a * a + 4.0));
    const double classical = 2.0 * kPi * a / (a + 2.0);
    std::printf("rudder effective A = %.4f: measured dCL/dalpha = %.5f /rad, lifting-line "
                "(Helmbold) %.5f, classical 2 pi A/(A+2) %.5f, rel. diff %.2e\n",
                a, slope, helmbold, classical, std::abs(slope - helmbold) / helmbold);
    EXPECT_NEAR(slope, helmbold, 0.02 * helmbold);
}

TEST(LiftingSurface, LiftReversesWithAngleOfAttackAndStalls) {
    const LiftingSurface r = testRudder();
    std::printf("%8s %10s %10s %8s\n", "alpha", "C_L", "C_D", "stalled");
    for (double deg = -24.0; deg <= 24.0; deg += 4.0) {
        const SurfaceLoad l = rudderAt(r, degToRad(-deg));  // rudder -delta gives alpha = +delta
        std::printf("%8.1f %10.5f %10.5f %8d\n", deg, l.coefficients.lift, l.coefficients.drag,
                    static_cast<int>(l.coefficients.stalled));
        EXPECT_NEAR(radToDeg(l.coefficients.alpha_rad), deg, 1e-9);
        if (deg != 0.0) {
            EXPECT_EQ(l.coefficients.lift > 0.0, deg > 0.0);
            // Drag always along the inflow (aft), lift to the side of the leading edge.
            EXPECT_LT(l.wrench.force.x(), 0.0);
        }
        const SurfaceLoad mirrored = rudderAt(r, degToRad(deg));
        EXPECT_NEAR(mirrored.coefficients.lift, -l.coefficients.lift, 1e-12);
    }
    const SurfaceLoad below = rudderAt(r, -degToRad(14.9));
    const SurfaceLoad above = rudderAt(r, -degToRad(16.0));
    std::printf("stall at 15 deg: C_L(14.9) = %.4f, C_L(16) = %.4f (ratio %.3f), C_D %.4f -> %.4f\n",
                below.coefficients.lift, above.coefficients.lift,
                above.coefficients.lift / below.coefficients.lift, below.coefficients.drag,
                above.coefficients.drag);
    EXPECT_FALSE(below.coefficients.stalled);
    EXPECT_TRUE(above.coefficients.stalled);
    EXPECT_LT(above.coefficients.lift, 0.7 * below.coefficients.lift);
    EXPECT_GT(above.coefficients.drag, below.coefficients.drag);
}

TEST(LiftingSurface, YawRateInflowFromRigidMotion) {
    // Eq. 17: a yaw rate r moves a rudder at x_r aft with -r x_r sideways; the flow then meets
    // it at alpha = atan(r |x_r| / U) (bow to port turns the stern to starboard).
    const LiftingSurface r = testRudder();
    const double yawRate = 0.05;
    const SurfaceLoad l = rudderAt(r, 0.0, yawRate);
    const double xr = r.centreOfPressure().x();
    const double expected = std::atan(-yawRate * xr / kSpeed);
    std::printf("yaw rate %.3f rad/s at x = %.3f m: alpha %.6f rad (exact %.6f), C_L %.5f\n",
                yawRate, xr, l.coefficients.alpha_rad, expected, l.coefficients.lift);
    EXPECT_NEAR(l.coefficients.alpha_rad, expected, 1e-12);
    EXPECT_GT(l.wrench.force.y(), 0.0);   // rudder pushed to port: yaw damping
    EXPECT_LT(l.wrench.moment.z(), 0.0);
}

TEST(LiftingSurface, TrimTabActsAsThinAerofoilFlap) {
    LiftingSurface keel = testRudder();
    keel.name = "keel";
    keel.flapChordFraction = 0.25;
    const double tau = keel.flapEffectiveness();
    const double thetaF = std::acos(2.0 * 0.25 - 1.0);
    std::printf("flap E = 0.25: tau = %.5f (Glauert %.5f)\n", tau, 1.0 - (thetaF - std::sin(thetaF)) / kPi);
    EXPECT_NEAR(tau, 0.6090, 1e-4);
    FlowAtSurface withTab;
    withTab.flapDeflection_rad = degToRad(4.0);
    const SurfaceLoad tab = surfaceLoad(keel, pointMass(), towed(), withTab, kRho, kNu);
    FlowAtSurface pitched;
    pitched.deflection_rad = -tau * degToRad(4.0);
    keel.flapChordFraction = 0.0;
    const SurfaceLoad angle = surfaceLoad(keel, pointMass(), towed(), pitched, kRho, kNu);
    std::printf("C_L with 4 deg tab %.6f, with %.4f deg incidence %.6f\n", tab.coefficients.lift,
                radToDeg(tau * degToRad(4.0)), angle.coefficients.lift);
    EXPECT_NEAR(tab.coefficients.lift, angle.coefficients.lift, 1e-6);
}

TEST(LiftingSurface, KeelDownwashReducesRudderIncidence) {
    LiftingSurface keel = testRudder();
    keel.root = Vec3(0.0, 0.0, -0.5);
    keel.planform.span_m = 3.0;
    keel.planform.rootChord_m = 1.2;
    keel.planform.tipChord_m = 0.8;
    const LiftingSurface rudder = testRudder();
    RigidBodyState s = towed();
    const double leeway = degToRad(3.0);
    s.orientation = quaternionFromEuler(0.0, 0.0, leeway);  // bow to port of the track
    const SurfaceLoad k = surfaceLoad(keel, pointMass(), s, FlowAtSurface{}, kRho, kNu);
    KeelRudderInteraction inter;
    inter.c1 = 2.0;
    inter.c2 = 0.1;
    const SurfaceLoad r = surfaceLoad(rudder, pointMass(), s,
                                      inter.atRudder(k.coefficients.lift, keel.effectiveAspectRatio(), 0.0),
                                      kRho, kNu);
    const SurfaceLoad alone = surfaceLoad(rudder, pointMass(), s, FlowAtSurface{}, kRho, kNu);
    const double eps = 2.0 * k.coefficients.lift / (kPi * keel.effectiveAspectRatio());
    std::printf("keel C_L %.4f (A_eff %.3f): rudder alpha %.4f deg -> %.4f deg (downwash %.4f deg), "
                "lift ratio to isolated %.4f\n", k.coefficients.lift, keel.effectiveAspectRatio(),
                radToDeg(r.coefficients.alpha_rad), radToDeg(r.coefficients.alphaEffective_rad),
                radToDeg(eps), r.wrench.force.y() / alone.wrench.force.y());
    EXPECT_NEAR(r.coefficients.alphaEffective_rad, r.coefficients.alpha_rad - eps, 1e-12);
    // Reduced incidence, and (1 - C2)^2 of the dynamic pressure on the force.
    const double clRatio = 1.0 - eps / alone.coefficients.alpha_rad;
    EXPECT_NEAR(r.coefficients.lift / alone.coefficients.lift, clRatio, 1e-12);
    EXPECT_NEAR(r.wrench.force.y() / alone.wrench.force.y(), clRatio * 0.81, 5e-3);
}
