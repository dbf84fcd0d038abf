// Hull loads (Eqs. 14-16): Archimedes on a submerged hemisphere and an inclined cylinder segment
// from the pressure integral with gravity folded into P, its moment about an off-centre CG, a
// uniform shear, and the ITTC-1957 friction ratio of Eq. 16.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/core/Scales.hpp"
#include "solver/grid/StructuredGrid.hpp"
#include "solver/tank/HullLoads.hpp"

using namespace sailtank;

namespace {

// The wetted surface of a hemisphere of radius R below z = 0, centre c, as quads (theta, phi).
std::vector<HullFaceSample> hemisphere(int n, double R, const Vec3& c) {
    std::vector<HullFaceSample> faces;
    const auto at = [&](int a, int b) {
        const double polar = 0.5 * kPi * a / n;        // from the bottom pole
        const double azimuth = 2.0 * kPi * b / (4 * n);
        return Vec3(c.x() + R * std::sin(polar) * std::cos(azimuth),
                    c.y() + R * std::sin(polar) * std::sin(azimuth), c.z() - R * std::cos(polar));
    };
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < 4 * n; ++b) {
            const Vec3 p0 = at(a, b), p1 = at(a + 1, b), p2 = at(a + 1, b + 1), p3 = at(a, b + 1);
            HullFaceSample f;
            f.centre = 0.25 * (p0 + p1 + p2 + p3);
            f.area = quadArea(p0, p1, p2, p3);
            if (f.area.dot(f.centre - c) < 0.0) f.area = -f.area;  // out of the hull
            faces.push_back(f);
        }
    return faces;
}

}  // namespace

TEST(HullLoads, StillWaterPressureGivesArchimedesBuoyancy) {
    const double fn = 0.3, R = 0.2;
    const Vec3 cg(0.05, -0.02, -0.03);
    const double exactVolume = 2.0 / 3.0 * kPi * R * R * R;
    const double exactLift = exactVolume / (fn * fn);  // rho g V on rho U^2 L^2
    // Centre of buoyancy of a hemisphere: 3R/8 below the waterplane.
    const Vec3 cb(0.0, 0.0, -3.0 * R / 8.0);
    const Vec3 exactMoment = (cb - cg).cross(Vec3(0, 0, exactLift));
    std::printf("%5s %14s %10s %12s\n", "n", "Fz", "rel err", "moment err");
    double previous = 0.0, order = 0.0;
    for (int n : {8, 16, 32, 64}) {
        const HullLoads loads = integrateHullLoads(hemisphere(n, R, Vec3::Zero()), fn, cg);
        const double err = std::abs(loads.pressureForce.z() - exactLift) / exactLift;
        const double momentErr = (loads.pressureMoment - exactMoment).norm() / exactMoment.norm();
        if (previous > 0.0) order = std::log2(previous / err);
        std::printf("%5d %14.8f %10.3e %12.3e\n", n, loads.pressureForce.z(), err, momentErr);
        EXPECT_LT(std::abs(loads.pressureForce.x()) + std::abs(loads.pressureForce.y()), 1e-12);
        if (n == 64) {
            EXPECT_LT(err, 1e-3);
            EXPECT_LT(momentErr, 2e-3);
        }
        previous = err;
    }
    std::printf("observed order of the buoyancy integral: %.2f\n", order);
    EXPECT_GT(order, 1.8);
}

TEST(HullLoads, UniformPressureOnClosedSurfaceCancels) {
    auto faces = hemisphere(16, 0.2, Vec3::Zero());
    // Close the hemisphere with its lid at z = 0 (area pointing up, out of the body).
    HullFaceSample lid;
    // The polygonal hemisphere's rim is a 64-gon: its lid area is the polygon's.
    const int m = 64;
    lid.area = Vec3(0, 0, 0.5 * m * 0.2 * 0.2 * std::sin(2 * kPi / m));
    faces.push_back(lid);
    for (auto& f : faces) f.pressure = 2.5;
    const HullLoads loads = integrateHullLoads(faces, 1e9, Vec3::Zero());  // no gravity term
    std::printf("closed surface, uniform P: |F| = %.3e\n", loads.pressureForce.norm());
    EXPECT_LT(loads.pressureForce.norm(), 1e-13);
}

TEST(HullLoads, UniformShearGivesTractionTimesArea) {
    auto faces = hemisphere(16, 0.2, Vec3::Zero());
    double area = 0.0;
    for (auto& f : faces) {
        f.viscousTraction = Vec3(-0.003, 0.0, 0.0);
        area += f.area.norm();
    }
    const HullLoads loads = integrateHullLoads(faces, 0.3, Vec3::Zero());
    EXPECT_NEAR(loads.viscousForce.x(), -0.003 * area, 1e-15);
    EXPECT_NEAR(loads.wettedArea, area, 1e-15);
    // The analytic wetted area of the hemisphere, 2 pi R^2, within the polygonal approximation.
    std::printf("hemisphere wetted area %.6f, exact %.6f\n", area, 2 * kPi * 0.04);
    EXPECT_NEAR(area, 2 * kPi * 0.04, 2e-3);
}

TEST(HullLoads, FrictionScaledWithIttc1957Ratio) {
    HullLoads loads;
    loads.viscousForce = Vec3(-1.0, 0.1, 0.0);
    loads.pressureForce = Vec3(-0.5, 0.0, 2.0);
    FrictionScaling s{1e6, 1e8};
    const HullLoads full = scaleFrictionToFullSize(loads, s);
    // shared/reference: 4.6875e-3 at Re 1e6, 2.0833e-3 at 1e8.
    std::printf("Cf(1e6) %.5e  Cf(1e7) %.5e  Cf(1e8) %.5e  ratio %.5f\n", ittc1957Cf(1e6),
                ittc1957Cf(1e7), ittc1957Cf(1e8), s.ratio());
    EXPECT_NEAR(ittc1957Cf(1e6), 4.6875e-3, 1e-7);
    EXPECT_NEAR(ittc1957Cf(1e7), 3.000e-3, 1e-7);
    EXPECT_NEAR(ittc1957Cf(1e8), 2.0833e-3, 1e-7);
    EXPECT_NEAR(full.viscousForce.x(), -2.0833333e-3 / 4.6875e-3, 1e-6);
    EXPECT_EQ(full.pressureForce, loads.pressureForce);
}
