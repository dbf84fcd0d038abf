// Sails: apparent wind against the vector triangle, heeling moment ~ TWS^2, and the IMS/Hazen
// force composition against a hand evaluation of the tables.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "IaccYacht.hpp"

using namespace sailtank;

namespace {

SailPlan iaccLikeRig() { return sailtank::testing::iaccSails(); }

RigidBodyState sailing(double heading, double speed, double heel) {
    RigidBodyState s;
    s.orientation = quaternionFromEuler(heel, 0.0, heading);
    s.velocity = speed * Vec3(std::cos(heading), std::sin(heading), 0.0);
    return s;
}

}  // namespace

TEST(Sails, ApparentWindIsTheVectorTriangle) {
    const MassProperties m;
    const double tws = 8.0, v = 4.6, heading = 0.3;
    double worst = 0.0;
    std::printf("%8s %10s %10s %10s %10s\n", "TWA", "AWA", "exact", "AWS", "exact");
    for (double twaDeg : {-150.0, -90.0, -45.0, 30.0, 45.0, 90.0, 135.0, 170.0}) {
        const double twa = degToRad(twaDeg);
        const ApparentWind a = apparentWind(Wind::fromTrueWindAngle(tws, twa, heading),
                                            sailing(heading, v, 0.0), m, Vec3::Zero());
        const double aws = std::sqrt(tws * tws + v * v + 2.0 * tws * v * std::cos(twa));
        const double awa = std::atan2(tws * std::sin(twa), v + tws * std::cos(twa));
        std::printf("%8.1f %10.5f %10.5f %10.5f %10.5f\n", twaDeg, radToDeg(a.angle_rad),
                    radToDeg(awa), a.speed_mps, aws);
        worst = std::max({worst, std::abs(a.angle_rad - awa), std::abs(a.speed_mps - aws)});
    }
    std::printf("largest difference %.2e\n", worst);
    EXPECT_LT(worst, 1e-12);
}

TEST(Sails, WindGradientPowerLaw) {
    Wind w = Wind::fromTrueWindAngle(10.0, 0.5, 0.0);
    w.gradientExponent = 1.0 / 7.0;
    EXPECT_NEAR(w.velocityAt(10.0).norm(), 10.0, 1e-12);
    EXPECT_NEAR(w.velocityAt(20.0).norm(), 10.0 * std::pow(2.0, 1.0 / 7.0), 1e-12);
}

TEST(Sails, HeelingMomentScalesWithTrueWindSpeedSquared) {
    const SailPlan rig = iaccLikeRig();
    const MassProperties m;
    const double heel = degToRad(20.0), twa = degToRad(40.0);
    std::printf("%8s %12s %14s %14s\n", "TWS", "AWA", "M_heel/TWS^2", "drive/TWS^2");
    double ref = 0.0;
    for (double tws : {4.0, 8.0, 12.0, 16.0}) {
        // Boat speed in proportion to the wind: the same apparent wind angle.
        const SailLoad l = sailLoad(rig, Wind::fromTrueWindAngle(tws, twa, 0.0),
                                    sailing(0.0, 0.45 * tws, heel), m);
        const double k = l.heelingMoment_nm / (tws * tws);
        std::printf("%8.1f %12.6f %14.6f %14.6f\n", tws, radToDeg(l.apparent.angle_rad), k,
                    l.drive_n / (tws * tws));
        if (ref == 0.0) ref = k;
        EXPECT_NEAR(k, ref, 1e-10 * std::abs(ref));
        EXPECT_GT(l.heelingMoment_nm, 0.0);  // wind from port heels to starboard
        EXPECT_GT(l.drive_n, 0.0);
        EXPECT_LT(l.sideForce_n, 0.0);
    }
}

TEST(Sails, HazenCompositionMatchesTables) {
    SailPlan rig = iaccLikeRig();
    const MassProperties m;
    const double tws = 10.0, beta = degToRad(30.0);
    // Tables by hand at 30 deg: main between 28 and 60 deg, jib between 27 and 50 deg.
    const double clM = 1.347 + (2.0 / 32.0) * (1.239 - 1.347), cdM = 0.033 + (2.0 / 32.0) * (0.113 - 0.033);
    const double clJ = 1.450, cdJ = 0.037 + (3.0 / 23.0) * (0.250 - 0.037);
    for (double flat : {1.0, 0.8}) {
        rig.flat = flat;
        const double an = 310.0;
        const double cl = (clM * 200.0 + clJ * 110.0) / an;
        const double cd = (cdM * 200.0 + cdJ * 110.0) / an +
                          flat * flat * cl * cl * an / (kPi * std::pow(rig.effectiveRigHeight_m, 2));
        const double q = 0.5 * rig.airDensity * tws * tws;
        const double drive = q * an * (flat * cl * std::sin(beta) - cd * std::cos(beta));
        const double side = -q * an * (flat * cl * std::cos(beta) + cd * std::sin(beta));
        const SailLoad l = sailLoad(rig, Wind::fromTrueWindAngle(tws, beta, 0.0), sailing(0.0, 0.0, 0.0), m);
        std::printf("flat %.1f: drive %.3f N (hand %.3f), side %.3f N (hand %.3f)\n", flat, l.drive_n,
                    drive, l.sideForce_n, side);
        EXPECT_NEAR(l.drive_n, drive, 1e-9 * std::abs(side));
        EXPECT_NEAR(l.sideForce_n, side, 1e-9 * std::abs(side));
    }
}

TEST(Sails, ReefScalesAreaAndCentreHeight) {
    SailPlan rig = iaccLikeRig();
    const MassProperties m;
    const Wind w = Wind::fromTrueWindAngle(10.0, degToRad(30.0), 0.0);
    const SailLoad full = sailLoad(rig, w, sailing(0.0, 0.0, 0.0), m);
    rig.reef = 0.8;
    const SailLoad reefed = sailLoad(rig, w, sailing(0.0, 0.0, 0.0), m);
    // Same coefficients: heeling force ~ reef^2, its arm above the deck ~ reef.
    const double armFull = full.heelingMoment_nm / -full.sideForce_n;
    const double armReefed = reefed.heelingMoment_nm / -reefed.sideForce_n;
    std::printf("reef 0.8: side force ratio %.5f, CE above deck "
                "%.4f -> %.4f m\n", reefed.sideForce_n / full.sideForce_n, armFull - 1.0, armReefed - 1.0);
    EXPECT_NEAR(reefed.sideForce_n / full.sideForce_n, 0.64, 1e-9);
    EXPECT_NEAR((armReefed - 1.0) / (armFull - 1.0), 0.8, 1e-9);
    rig.reef = 1.5;
    EXPECT_THROW(validate(rig), std::invalid_argument);
}
