// Smagorinsky SGS viscosity with van Driest damping (paper, after Eq. 11) and the wall quantities
// it needs: exact strain rates of linear fields, the formula on a stretched grid with the wall on
// different sides, the damping limits, and Spalding's law of the wall behind the friction velocity.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "solver/flow/turbulence/EddyViscosity.hpp"

using namespace sailtank;
using namespace sailtank::turbulence;

namespace {

// Box [0, lx] x [0, ly] x [0, lz] with geometric stretching `ratio` away from z = 0 (or towards it).
StructuredGrid stretchedBox(int ni, int nj, int nk, double lx, double ly, double firstDz, double ratio) {
    StructuredGrid g(ni, nj, nk);
    std::vector<double> z(nk + 1, 0.0);
    for (int k = 1; k <= nk; ++k) z[k] = z[k - 1] + firstDz * std::pow(ratio, k - 1);
    for (int k = 0; k <= nk; ++k)
        for (int j = 0; j <= nj; ++j)
            for (int i = 0; i <= ni; ++i) g.node(i, j, k) = Vec3(lx * i / ni, ly * j / nj, z[k]);
    g.computeMetrics();
    return g;
}

}  // namespace

TEST(Smagorinsky, StrainAndVorticityOfLinearFields) {
    const double a = 3.0, e = 0.7, omega = 1.3;
    Mat3 shear = Mat3::Zero();  // u = (a z, 0, 0)
    shear(0, 2) = a;
    Mat3 strain = Mat3::Zero();  // u = (e x, -e y, 0)
    strain(0, 0) = e;
    strain(1, 1) = -e;
    Mat3 rotation = Mat3::Zero();  // u = omega (-y, x, 0)
    rotation(0, 1) = -omega;
    rotation(1, 0) = omega;
    std::printf("field          |S|        expected   |omega|    expected\n");
    std::printf("shear          %.12f %.12f %.12f %.12f\n", strainRateMagnitude(shear), a,
                vorticityMagnitude(shear), a);
    std::printf("pure strain    %.12f %.12f %.12f %.12f\n", strainRateMagnitude(strain), 2 * e,
                vorticityMagnitude(strain), 0.0);
    std::printf("rotation       %.12f %.12f %.12f %.12f\n", strainRateMagnitude(rotation), 0.0,
                vorticityMagnitude(rotation), 2 * omega);
    EXPECT_NEAR(strainRateMagnitude(shear), a, 1e-14);
    EXPECT_NEAR(vorticityMagnitude(shear), a, 1e-14);
    EXPECT_NEAR(strainRateMagnitude(strain), 2 * e, 1e-14);
    EXPECT_NEAR(vorticityMagnitude(strain), 0.0, 1e-14);
    EXPECT_NEAR(strainRateMagnitude(rotation), 0.0, 1e-14);
    EXPECT_NEAR(vorticityMagnitude(rotation), 2 * omega, 1e-14);
}

TEST(Smagorinsky, VanDriestDampingLimits) {
    const SmagorinskyConstants c;
    const double delta = 0.01, s = 2.5, undamped = std::pow(c.cs * delta, 2) * s;
    std::printf("C_s = %.2f, A+ = %.0f; undamped (C_s Delta)^2 |S| = %.6e\n", c.cs, c.aPlus, undamped);
    std::printf("      y+   nu_t/undamped   (y+/25)^2 (small y+)\n");
    for (double yp : {1e-6, 1e-3, 1.0, 25.0, 100.0, 1000.0}) {
        const double ratio = smagorinskyViscosity(delta, s, yp, c) / undamped;
        std::printf("%8.0e   %.6e   %.6e\n", yp, ratio, std::pow(yp / c.aPlus, 2));
        EXPECT_NEAR(ratio, std::pow(1.0 - std::exp(-yp / c.aPlus), 2), 1e-14);
    }
    EXPECT_NEAR(smagorinskyViscosity(delta, s, 1e-6, c) / undamped / std::pow(1e-6 / 25.0, 2), 1.0, 1e-6);
    EXPECT_EQ(smagorinskyViscosity(delta, s, 0.0, c), 0.0);
    EXPECT_NEAR(smagorinskyViscosity(delta, s, 1000.0, c) / undamped, 1.0, 1e-15);
    EXPECT_EQ(smagorinskyViscosity(delta, s, std::numeric_limits<double>::infinity(), c), undamped);
}

TEST(Smagorinsky, LinearShearOnStretchedGridMatchesFormula) {
    // u = (a z, 0, 0) over a wall z = 0 at rest: tau_w = a / Re, u_tau = sqrt(a / Re). The first
    // cell sits at y+ = 0.2, where Spalding's law is u+ = y+ - exp(-kappa B) (kappa y+)^4 / 24 + ...,
    // so u_tau found from it is sqrt(a/Re) to ~exp(-kappa B) kappa^4 y+^3 / 48 = 6e-7.
    const double re = 1e6, a = 1.0, uTau = std::sqrt(a / re);
    const double firstDz = 2 * 0.2 / (uTau * re);
    const StructuredGrid g = stretchedBox(3, 2, 40, 0.3, 0.2, firstDz, 1.25);
    std::vector<Mat3> grad(g.cellCount(), Mat3::Zero());
    for (auto& m : grad) m(0, 2) = a;
    std::vector<Vec3> u(g.cellCount());
    for (std::size_t c = 0; c < g.cellCount(); ++c) u[c] = Vec3(a * g.centres()[c].z(), 0.0, 0.0);
    const WallSide wall{2, false, {}};
    TurbulenceOptions opt;
    opt.model = TurbulenceModel::Smagorinsky;
    const auto field = computeEddyViscosity(g, wall, grad, u, std::vector<Vec3>(wall.faceCount(g), Vec3::Zero()),
                                            re, opt);
    std::printf("u_tau from the first cell %.12e, exact %.12e\n", field.frictionVelocity[0], uTau);
    EXPECT_NEAR(field.frictionVelocity[0] / uTau, 1.0, 1e-6);
    std::printf("  k        z         Delta        y+        nu_t        expected    rel.err\n");
    double worst = 0.0;
    for (int k = 0; k < g.nk(); ++k)
        for (int j = 0; j < g.nj(); ++j)
            for (int i = 0; i < g.ni(); ++i) {
                const std::size_t c = g.cellIndex(i, j, k);
                const double z = g.centres()[c].z();
                const double dz = g.node(0, 0, k + 1).z() - g.node(0, 0, k).z();
                const double delta = std::min({0.1, 0.1, dz});
                const double yp = z * uTau * re;
                const double expected = std::pow(0.5 * delta * (1.0 - std::exp(-yp / 25.0)), 2) * a;
                const double err = std::abs(field.nuT[c] - expected) / expected;
                worst = std::max(worst, err);
                EXPECT_NEAR(field.wallDistance[c], z, 1e-15);
                if (i == 0 && j == 0 && k % 5 == 0)
                    std::printf("%3d  %.4e  %.4e  %9.3f  %.4e  %.4e  %.1e\n", k, z, delta, yp,
                                field.nuT[c], expected, err);
            }
    std::printf("worst relative error %.2e (tolerance 2e-6: u_tau through the wall law)\n", worst);
    EXPECT_LT(worst, 2e-6);
}

TEST(Smagorinsky, PureStrainWithoutWallIsUndamped) {
    // No wall faces on the side: y+ is infinite and nu_t = (C_s Delta)^2 2e exactly.
    const double e = 0.4;
    const StructuredGrid g = stretchedBox(4, 3, 6, 0.4, 0.3, 0.01, 1.5);
    std::vector<Mat3> grad(g.cellCount(), Mat3::Zero());
    std::vector<Vec3> u(g.cellCount());
    for (std::size_t c = 0; c < g.cellCount(); ++c) {
        grad[c](0, 0) = e;
        grad[c](1, 1) = -e;
        u[c] = Vec3(e * g.centres()[c].x(), -e * g.centres()[c].y(), 0.0);
    }
    WallSide wall{2, false, {}};
    wall.isWall.assign(wall.faceCount(g), 0);
    TurbulenceOptions opt;
    opt.model = TurbulenceModel::Smagorinsky;
    const auto field = computeEddyViscosity(g, wall, grad, u, std::vector<Vec3>(wall.faceCount(g), Vec3::Zero()),
                                            1e5, opt);
    double worst = 0.0;
    for (int k = 0; k < g.nk(); ++k) {
        const double dz = g.node(0, 0, k + 1).z() - g.node(0, 0, k).z();
        const double expected = std::pow(0.5 * std::min(0.1, dz), 2) * 2 * e;
        const double got = field.nuT[g.cellIndex(1, 1, k)];
        std::printf("k %d  Delta %.5f  nu_t %.10e  expected %.10e\n", k, std::min(0.1, dz), got, expected);
        for (int j = 0; j < g.nj(); ++j)
            for (int i = 0; i < g.ni(); ++i)
                worst = std::max(worst, std::abs(field.nuT[g.cellIndex(i, j, k)] - expected) / expected);
    }
    std::printf("worst relative error %.2e\n", worst);
    EXPECT_LT(worst, 1e-13);
    EXPECT_EQ(field.frictionVelocity[0], 0.0);
    EXPECT_TRUE(std::isinf(field.yPlus[0]));
}

TEST(Smagorinsky, WallOnTheMaximumISide) {
    // The same shear turned: wall x = 1 (node index i = ni), moving at w_wall along z; the fluid's
    // w = w_wall + a (1 - x) relative to it. Exercises the side indexing and the wall velocity.
    const double re = 2e5, a = 2.0, wWall = 0.3, uTau = std::sqrt(a / re);
    const int ni = 30;
    StructuredGrid g(ni, 2, 3);
    const double first = 0.3 / (uTau * re);
    std::vector<double> x(ni + 1, 1.0);  // nodes clustered towards x = 1
    for (int i = ni - 1; i >= 0; --i) x[i] = x[i + 1] - first * std::pow(1.2, ni - 1 - i);
    for (int k = 0; k <= 3; ++k)
        for (int j = 0; j <= 2; ++j)
            for (int i = 0; i <= ni; ++i) g.node(i, j, k) = Vec3(x[i], 0.05 * j, 0.05 * k);
    g.computeMetrics();
    std::vector<Mat3> grad(g.cellCount(), Mat3::Zero());
    std::vector<Vec3> u(g.cellCount());
    for (std::size_t c = 0; c < g.cellCount(); ++c) {
        grad[c](2, 0) = -a;
        u[c] = Vec3(0.0, 0.0, wWall + a * (1.0 - g.centres()[c].x()));
    }
    const WallSide wall{0, true, {}};
    TurbulenceOptions opt;
    opt.model = TurbulenceModel::Smagorinsky;
    const auto field = computeEddyViscosity(g, wall, grad, u, std::vector<Vec3>(wall.faceCount(g), Vec3(0, 0, wWall)),
                                            re, opt);
    double worst = 0.0;
    for (int i = 0; i < ni; ++i) {
        const std::size_t c = g.cellIndex(i, 1, 2);
        const double yw = 1.0 - g.centres()[c].x();
        const double delta = std::min({0.05, x[i + 1] - x[i]});
        const double expected = std::pow(0.5 * delta * (1.0 - std::exp(-yw * uTau * re / 25.0)), 2) * a;
        worst = std::max(worst, std::abs(field.nuT[c] - expected) / expected);
        EXPECT_NEAR(field.wallDistance[c], yw, 1e-15);
    }
    std::printf("wall at i = ni: u_tau %.10e (exact %.10e), worst relative error of nu_t %.2e\n",
                field.frictionVelocity[0], uTau, worst);
    EXPECT_NEAR(field.frictionVelocity[0] / uTau, 1.0, 1e-6);
    EXPECT_LT(worst, 2e-6);
}

TEST(WallLaw, SpaldingLimitsAndFrictionVelocity) {
    const SpaldingLaw law;
    std::printf("    y+        u+(Spalding)   sublayer / log law\n");
    for (double yp : {0.1, 1.0, 5.0, 30.0, 300.0, 3000.0, 3e4}) {
        const double up = law.uPlus(yp);
        const double reference = yp < 5.0 ? yp : std::log(yp) / law.kappa + law.b;
        std::printf("%9.1f   %.8f   %.8f\n", yp, up, reference);
        EXPECT_NEAR(law.yPlus(up), yp, 1e-10 * yp);  // the inverse is an inverse
        if (yp <= 1.0) { EXPECT_NEAR(up / yp, 1.0, 3e-4 * yp * yp * yp); }
        if (yp >= 300.0) { EXPECT_NEAR(up, reference, 0.05); }
    }
    // The friction velocity back from a first cell on the wall law, sublayer to log layer.
    const double re = 3e6, uTau = 0.04;
    std::printf("  y1+     U1          u_tau found      exact\n");
    for (double y1p : {0.3, 2.0, 12.0, 60.0, 400.0}) {
        const double y1 = y1p / (uTau * re), u1 = uTau * law.uPlus(y1p);
        const double found = frictionVelocity(u1, y1, re, law);
        std::printf("%6.1f  %.8f  %.12f  %.12f\n", y1p, u1, found, uTau);
        EXPECT_NEAR(found / uTau, 1.0, 1e-11);
    }
    EXPECT_EQ(frictionVelocity(0.0, 1e-4, re, law), 0.0);
    EXPECT_DOUBLE_EQ(frictionVelocityFromShear(-4e-6), 2e-3);
}

TEST(TurbulenceModel, BadInputAndLaminar) {
    const StructuredGrid g = stretchedBox(2, 2, 2, 1, 1, 0.1, 1.0);
    std::vector<Mat3> grad(g.cellCount(), Mat3::Zero());
    std::vector<Vec3> u(g.cellCount(), Vec3::Zero()), uw(4, Vec3::Zero());
    TurbulenceOptions opt;
    opt.model = TurbulenceModel::Laminar;
    EXPECT_THROW(computeEddyViscosity(g, {2, false, {}}, grad, std::vector<Vec3>(3), uw, 1e6, opt),
                 std::invalid_argument);
    EXPECT_THROW(computeEddyViscosity(g, {3, false, {}}, grad, u, uw, 1e6, opt), std::invalid_argument);
    EXPECT_THROW(computeEddyViscosity(g, {2, false, {}}, grad, u, uw, 0.0, opt), std::invalid_argument);
    const auto lam = computeEddyViscosity(g, {2, false, {}}, grad, u, uw, 1e6, opt);
    for (double v : lam.nuT) EXPECT_EQ(v, 0.0);
}

TEST(TurbulenceModel, DegenerateWallFaceUsesCentreDistance) {
    // An O-O grid's pole: the wall face collapses to a segment (zero area vector), so the wall
    // distance is measured from the face centre itself.
    StructuredGrid g(1, 1, 3);
    for (int k = 0; k <= 3; ++k)
        for (int j = 0; j <= 1; ++j)
            for (int i = 0; i <= 1; ++i) {
                const double w = k == 0 ? 0.0 : 0.1 * k;  // the wall face's i-extent is zero
                g.node(i, j, k) = Vec3(w * (i - 0.5), 0.1 * j, 0.1 * k);
            }
    g.computeMetrics();
    EXPECT_EQ(g.faceArea(2, 0, 0, 0).norm(), 0.0);
    std::vector<Mat3> grad(g.cellCount(), Mat3::Zero());
    std::vector<Vec3> u(g.cellCount(), Vec3(0.05, 0.0, 0.0));
    TurbulenceOptions opt;
    opt.model = TurbulenceModel::Smagorinsky;
    const auto field = computeEddyViscosity(g, {2, false, {}}, grad, u, {Vec3::Zero()}, 1e6, opt);
    for (int k = 0; k < 3; ++k) {
        const double expected = (g.centre(0, 0, k) - g.faceCentre(2, 0, 0, 0)).norm();
        std::printf("k %d: wall distance %.12f, |centre - face centre| %.12f\n", k,
                    field.wallDistance[g.cellIndex(0, 0, k)], expected);
        EXPECT_NEAR(field.wallDistance[g.cellIndex(0, 0, k)], expected, 1e-15);
    }
    EXPECT_GT(field.frictionVelocity[0], 0.0);
}
