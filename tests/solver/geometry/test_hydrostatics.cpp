// Hydrostatics against closed forms: the Wigley hull's volume, centre of buoyancy, waterplane,
// metacentric radii and wetted surface (by independent Gauss-Legendre quadrature); a box barge's
// heeled waterplane and its GZ curve against the wall-sided formula; free-floating equilibrium.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "WigleyReference.hpp"
#include "solver/core/Scales.hpp"
#include "solver/geometry/Hydrostatics.hpp"

using namespace sailtank;
using sailtank::testing::WigleyReference;

namespace {

// Gauss-Legendre nodes and weights on [-1, 1] (Newton on the Legendre polynomial).
void gaussLegendre(int n, std::vector<double>& x, std::vector<double>& w) {
    x.resize(n);
    w.resize(n);
    for (int i = 0; i < n; ++i) {
        double z = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 0.0;
        for (int it = 0; it < 100; ++it) {
            double p0 = 1.0, p1 = z;
            for (int k = 2; k <= n; ++k) {
                const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
                p0 = p1, p1 = p2;
            }
            dp = n * (z * p1 - p0) / (z * z - 1.0);
            const double dz = p1 / dp;
            z -= dz;
            if (std::abs(dz) < 1e-16) break;
        }
        x[i] = z;
        w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
}

// Wetted surface of the Wigley below z = 0: 2 * integral of sqrt(1 + y_x^2 + y_z^2) dx dz.
double wigleyWettedArea(const WigleyReference& r, int n) {
    std::vector<double> gx, gw;
    gaussLegendre(n, gx, gw);
    double s = 0.0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double xi = gx[i], zeta = 0.5 * (gx[j] - 1.0);  // zeta in [-1, 0]
            const double yx = 0.5 * r.B * (-2.0 * xi) * (2.0 / r.L) * (1.0 - zeta * zeta);
            const double yz = 0.5 * r.B * (1.0 - xi * xi) * (-2.0 * zeta) / r.T;
            s += gw[i] * gw[j] * std::sqrt(1.0 + yx * yx + yz * yz) * (0.5 * r.L) * (0.5 * r.T);
        }
    return 2.0 * s;
}

double relErr(double a, double b) { return std::abs(a - b) / std::abs(b); }

HullSurface boxBarge(double L, double B, double D, double T) {
    std::vector<SectionPoints> s;
    for (int i = 0; i <= 10; ++i) {
        const double x = L * i / 10.0;
        SectionPoints p;
        const double zt = D - T, zb = -T;  // hull origin on the design waterline
        for (int k = 0; k <= 8; ++k) p.points.emplace_back(x, 0.5 * B, zt - (zt - zb) * k / 8.0);
        for (int k = 1; k <= 8; ++k) p.points.emplace_back(x, 0.5 * B - B * k / 8.0, zb);
        for (int k = 1; k <= 8; ++k) p.points.emplace_back(x, -0.5 * B, zb + (zt - zb) * k / 8.0);
        s.push_back(std::move(p));
    }
    return HullSurface::fromSections(s, "box barge");
}

}  // namespace

TEST(Hydrostatics, WigleyUprightAgainstClosedForms) {
    const WigleyReference r;
    const HullSurface hull = HullSurface::wigley(r.L, r.B, r.T, r.F);
    const double sExact = wigleyWettedArea(r, 96), sCheck = wigleyWettedArea(r, 192);
    std::printf("Wigley wetted area by Gauss-Legendre: %.10f (96^2), %.10f (192^2); quoted 0.1488\n",
                sExact, sCheck);
    EXPECT_NEAR(sExact, sCheck, 1e-9);
    EXPECT_NEAR(sExact, 0.1488, 0.0005);
    const double vExact = 4.0 / 9.0 * r.L * r.B * r.T, awExact = 2.0 / 3.0 * r.L * r.B;
    const double bmT = 3.0 * r.B * r.B / (35.0 * r.T), bmL = 3.0 * r.L * r.L / (40.0 * r.T);
    const Vec3 cg(0.0, 0.0, 0.0);
    std::printf("%8s %8s %12s %12s %12s %12s %12s %12s\n", "stations", "girth", "volume", "wetted",
                "waterplane", "VCB", "BM_T", "BM_L");
    double prev[3] = {0, 0, 0};
    for (int level = 0; level < 3; ++level) {
        HydrostaticsOptions o;
        o.stations = 51 << level;
        o.girthPoints = 61 << level;
        const HydrostaticResult h = Hydrostatics(hull, o).compute(Attitude{}, cg);
        const double e[3] = {relErr(h.volume_m3, vExact), relErr(h.wettedArea_m2, sExact),
                             relErr(h.waterplaneArea_m2, awExact)};
        std::printf("%8d %8d %12.3e %12.3e %12.3e %12.3e %12.3e %12.3e   (relative errors)\n",
                    o.stations, o.girthPoints, e[0], e[1], e[2], relErr(h.vcb_m, -3.0 * r.T / 8.0),
                    relErr(h.gmTransverse_m - h.vcb_m, bmT), relErr(h.gmLongitudinal_m - h.vcb_m, bmL));
        if (level) {
            for (int q = 0; q < 3; ++q) EXPECT_LT(e[q], prev[q] + 1e-12);
        }
        std::copy(e, e + 3, prev);
    }
    const HydrostaticResult h = Hydrostatics(hull).compute(Attitude{}, cg);
    std::printf("default: V %.8f (exact %.8f), S %.8f (exact %.8f), Awp %.8f (exact %.8f)\n",
                h.volume_m3, vExact, h.wettedArea_m2, sExact, h.waterplaneArea_m2, awExact);
    std::printf("         LWL %.8f BWL %.8f LCB %.2e VCB %.8f (exact %.8f) GM_T %.6f GM_L %.4f\n",
                h.lwl_m, h.bwl_m, h.lcb_m, h.vcb_m, -3.0 * r.T / 8.0, h.gmTransverse_m,
                h.gmLongitudinal_m);
    EXPECT_LT(relErr(h.volume_m3, vExact), 0.002);
    EXPECT_LT(relErr(h.wettedArea_m2, sExact), 0.005);
    EXPECT_LT(relErr(h.wettedArea_m2, 0.1488), 0.005);
    EXPECT_LT(relErr(h.waterplaneArea_m2, awExact), 0.002);
    EXPECT_NEAR(h.displacement_kg, 1025.0 * h.volume_m3, 1e-12);
    EXPECT_NEAR(h.lwl_m, r.L, 1e-6);
    EXPECT_NEAR(h.bwl_m, r.B, 1e-9);
    EXPECT_NEAR(h.lcb_m, 0.0, 1e-9);
    EXPECT_LT(relErr(h.vcb_m, -3.0 * r.T / 8.0), 0.002);
    EXPECT_LT(relErr(h.gmTransverse_m - h.vcb_m, bmT), 0.005);
    EXPECT_LT(relErr(h.gmLongitudinal_m - h.vcb_m, bmL), 0.005);
    EXPECT_NEAR(h.waterplaneCentroid.norm(), 0.0, 1e-9);
}

TEST(Hydrostatics, HeadingAndHorizontalPositionChangeNothing) {
    const WigleyReference r;
    const HullSurface hull = HullSurface::wigley(r.L, r.B, r.T, r.F);
    const Hydrostatics hs(hull);
    const Vec3 cg(0.0, 0.0, -0.01);
    Attitude a = Attitude::fromHeelTrimSinkage(degToRad(25.0), degToRad(1.5), 0.004);
    const HydrostaticResult h0 = hs.compute(a, cg);
    a.heading_rad = degToRad(40.0);
    a.origin.x() = 3.0, a.origin.y() = -2.0;
    const HydrostaticResult h1 = hs.compute(a, cg);
    std::printf("heel 25 trim 1.5: V %.10f / %.10f, GM_T %.8f / %.8f, S %.8f / %.8f\n", h0.volume_m3,
                h1.volume_m3, h0.gmTransverse_m, h1.gmTransverse_m, h0.wettedArea_m2,
                h1.wettedArea_m2);
    EXPECT_NEAR(h0.volume_m3, h1.volume_m3, 1e-12);
    EXPECT_NEAR(h0.gmTransverse_m, h1.gmTransverse_m, 1e-10);
    EXPECT_NEAR(h0.gmLongitudinal_m, h1.gmLongitudinal_m, 1e-9);
    EXPECT_NEAR(h0.wettedArea_m2, h1.wettedArea_m2, 1e-10);
    EXPECT_NEAR(h0.lcb_m, h1.lcb_m, 1e-10);
    EXPECT_NEAR(h0.lwl_m, h1.lwl_m, 1e-10);
}

TEST(Hydrostatics, BoxBargeHeeledWaterplaneAndGZ) {
    const double L = 10.0, B = 2.0, D = 2.0, T = 0.8, kg = 0.7;
    const HullSurface hull = boxBarge(L, B, D, T);
    const Hydrostatics hs(hull);
    const Vec3 cg(0.5 * L, 0.0, kg - T);
    // Wall-sided: heeling about the centreline keeps the volume; the waterplane widens by 1/cos.
    const double phi = degToRad(20.0);
    const HydrostaticResult h = hs.compute(Attitude::fromHeelTrimSinkage(phi, 0.0, 0.0), cg);
    std::printf("box heeled 20: V %.6f (exact %.6f), Awp %.6f (exact %.6f), BWL %.6f (exact %.6f)\n",
                h.volume_m3, L * B * T, h.waterplaneArea_m2, L * B / std::cos(phi), h.bwl_m,
                B / std::cos(phi));
    EXPECT_LT(relErr(h.volume_m3, L * B * T), 0.001);
    EXPECT_LT(relErr(h.waterplaneArea_m2, L * B / std::cos(phi)), 0.001);
    EXPECT_LT(relErr(h.bwl_m, B / std::cos(phi)), 0.001);

    const double mass = 1025.0 * L * B * T;
    const double bm = B * B / (12.0 * T), gm = 0.5 * T + bm - kg;
    std::vector<double> heel;
    for (int d : {0, 5, 10, 15, 20, 25, 30, 40, 50, 60, 70, 80, 90}) heel.push_back(degToRad(d));
    const std::vector<double> gz = hs.gzCurve(heel, mass, cg);
    std::printf("GM %.5f m, BM %.5f m\n%6s %12s %12s %10s\n", gm, bm, "heel", "GZ [m]",
                "wall-sided", "rel. err");
    double worst = 0.0;
    for (size_t i = 0; i < heel.size(); ++i) {
        const double p = heel[i], ws = std::sin(p) * (gm + 0.5 * bm * std::tan(p) * std::tan(p));
        const bool inRange = radToDeg(p) <= 30.0 + 1e-9;
        const double e = i ? relErr(gz[i], ws) : std::abs(gz[i]);
        if (inRange) worst = std::max(worst, i ? e : 0.0);
        std::printf("%6.0f %12.6f %12s %10s\n", radToDeg(p), gz[i],
                    inRange ? std::to_string(ws).c_str() : "-",
                    inRange ? std::to_string(e).c_str() : "-");
        if (inRange && i) {
            EXPECT_LT(e, 0.01) << radToDeg(p);
        }
    }
    std::printf("worst GZ error up to 30 deg: %.3e\n", worst);
    EXPECT_NEAR(gz[0], 0.0, 1e-6);
}

TEST(Hydrostatics, WigleyRisesWhenLightened) {
    const WigleyReference r;
    const HullSurface hull = HullSurface::wigley(r.L, r.B, r.T, r.F);
    const double design = 1025.0 * 4.0 / 9.0 * r.L * r.B * r.T, mass = 0.9 * design;
    // Analytic draft: V(z) = (2LB/3)(z - z^3/(3T^2) + 2T/3) = 0.9 (4/9) L B T, Newton on z.
    double z = -0.05 * r.T;
    for (int it = 0; it < 50; ++it) {
        const double f = r.volume(z) * 1025.0 - mass;
        const double df = 1025.0 * (2.0 * r.L * r.B / 3.0) * (1.0 - z * z / (r.T * r.T));
        z -= f / df;
    }
    const Vec3 cg(0.0, 0.0, -0.03);
    const EquilibriumResult fixed = solveEquilibrium(hull, mass, cg, 0.0, 0.0);
    const EquilibriumResult free = solveEquilibrium(hull, mass, cg);
    std::printf("analytic rise %.9f m; fixed heel: sinkage %.9f trim %.2e (%d it); free: sinkage "
                "%.9f trim %.2e heel %.2e (%d it)\n", -z, fixed.sinkage_m, fixed.trim_rad,
                fixed.iterations, free.sinkage_m, free.trim_rad, free.heel_rad, free.iterations);
    const double riseErr = relErr(-fixed.sinkage_m, -z);
    std::printf("equilibrium rise relative error %.3e\n", riseErr);
    ASSERT_TRUE(fixed.converged) << fixed.message;
    ASSERT_TRUE(free.converged) << free.message;
    EXPECT_LT(riseErr, 0.01);
    EXPECT_LT(relErr(-free.sinkage_m, -z), 0.01);
    EXPECT_NEAR(fixed.trim_rad, 0.0, 1e-6);
    EXPECT_NEAR(free.heel_rad, 0.0, 1e-6);
}

TEST(Hydrostatics, HeelingMomentBalancedByRightingMoment) {
    const double L = 10.0, B = 2.0, D = 2.0, T = 0.8, kg = 0.7;
    const HullSurface hull = boxBarge(L, B, D, T);
    const double mass = 1025.0 * L * B * T, g = PhysicalConstants{}.gravity;
    const double bm = B * B / (12.0 * T), gm = 0.5 * T + bm - kg;
    const double phi = degToRad(15.0);
    const double moment = mass * g * std::sin(phi) * (gm + 0.5 * bm * std::tan(phi) * std::tan(phi));
    const EquilibriumResult e = solveEquilibrium(hull, mass, Vec3(0.5 * L, 0, kg - T), moment);
    std::printf("heeling moment %.1f N m: heel %.5f deg (wall-sided %.5f), sinkage %.2e, trim %.2e\n",
                moment, radToDeg(e.heel_rad), radToDeg(phi), e.sinkage_m, e.trim_rad);
    ASSERT_TRUE(e.converged) << e.message;
    EXPECT_LT(relErr(e.heel_rad, phi), 0.01);
}

TEST(Hydrostatics, NoEquilibriumWhenTooHeavy) {
    const WigleyReference r;
    const HullSurface hull = HullSurface::wigley(r.L, r.B, r.T, r.F);
    const double total = Hydrostatics(hull).totalVolume();
    const double exact = (2.0 * r.L * r.B / 3.0) * (2.0 * r.T / 3.0) + 2.0 * r.L * r.B / 3.0 * r.F;
    std::printf("Wigley total volume %.8f (exact %.8f)\n", total, exact);
    EXPECT_LT(relErr(total, exact), 0.002);
    const EquilibriumResult e = solveEquilibrium(hull, 1.05 * 1025.0 * exact, Vec3(0, 0, 0));
    std::printf("  %s\n", e.message.c_str());
    EXPECT_FALSE(e.converged);
    EXPECT_NE(e.message.find("no equilibrium"), std::string::npos);
    const EquilibriumResult neg = solveEquilibrium(hull, -1.0, Vec3(0, 0, 0));
    EXPECT_FALSE(neg.converged);
}
