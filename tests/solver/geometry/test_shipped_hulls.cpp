// The hulls shipped in hulls/: the Wigley file against the analytic Wigley; the yachts' main
// dimensions and hydrostatics against their class (sanity ranges), printed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/core/Scales.hpp"
#include "solver/geometry/HullFile.hpp"
#include "solver/geometry/Hydrostatics.hpp"
#include "solver/geometry/WaterlineSearch.hpp"

using namespace sailtank;

namespace {

HullSurface shipped(const char* file) {
    return loadHullFile(std::string(SAILTANK_SOURCE_DIR) + "/hulls/" + file);
}

struct Extent {
    double loa, beam, depthBelowDwl;
};

Extent extent(const HullSurface& h) {
    Extent e{h.xsMax() - h.xsMin(), 0.0, 0.0};
    for (int i = 0; i <= 200; ++i)
        for (int k = 0; k < 720; ++k) {
            const Vec3 p = h.point(h.xsMin() + e.loa * i / 200.0, 2.0 * kPi * k / 720.0);
            e.beam = std::max(e.beam, 2.0 * std::abs(p.y()));
            e.depthBelowDwl = std::max(e.depthBelowDwl, -p.z());
        }
    return e;
}

// The smallest whole-degree heel at which the deck edge reaches the calm water.
int deckImmersionHeel(const HullSurface& h) {
    for (int d = 0; d <= 80; ++d) {
        try {
            WaterlineSearch(PlacedHull{&h, Attitude::fromHeelTrimSinkage(degToRad(d), 0, 0)},
                            [](double, double) { return 0.0; })
                .search();
        } catch (const std::runtime_error&) {
            return d;
        }
    }
    return 90;
}

void report(const char* label, const HullSurface& h, const HydrostaticResult& r, const Extent& e) {
    std::printf("%s (%s):\n  LOA %.3f m, beam %.3f m, canoe-body draft %.3f m\n"
                "  LWL %.3f m, BWL %.3f m, volume %.4f m^3, displacement %.1f kg\n"
                "  LCB %.3f m (%.2f %% LWL), VCB %.3f m, wetted %.3f m^2, waterplane %.3f m^2\n"
                "  GM_T %.3f m, GM_L %.3f m (CG on the DWL at midship), deck edge in at %d deg\n",
                label, h.name().c_str(), e.loa, e.beam, e.depthBelowDwl, r.lwl_m, r.bwl_m,
                r.volume_m3, r.displacement_kg, r.lcb_m, 100.0 * r.lcb_m / r.lwl_m, r.vcb_m,
                r.wettedArea_m2, r.waterplaneArea_m2, r.gmTransverse_m, r.gmLongitudinal_m,
                deckImmersionHeel(h));
}

}  // namespace

TEST(ShippedHulls, WigleyFileMatchesTheAnalyticHull) {
    const HullSurface file = shipped("wigley.hull");
    const HullSurface exact = HullSurface::wigley(4.0, 0.4, 0.25, 0.25);
    const HydrostaticResult a = Hydrostatics(file).compute(Attitude{}, Vec3::Zero());
    const HydrostaticResult b = Hydrostatics(exact).compute(Attitude{}, Vec3::Zero());
    const double v = 4.0 / 9.0 * 4.0 * 0.4 * 0.25;
    std::printf("wigley.hull: V %.6f (exact %.6f) S %.5f (analytic surface %.5f) Awp %.5f (exact "
                "%.5f)\n", a.volume_m3, v, a.wettedArea_m2, b.wettedArea_m2, a.waterplaneArea_m2,
                2.0 / 3.0 * 4.0 * 0.4);
    EXPECT_NEAR(a.volume_m3 / v, 1.0, 0.005);
    EXPECT_NEAR(a.wettedArea_m2 / b.wettedArea_m2, 1.0, 0.005);
    EXPECT_NEAR(a.waterplaneArea_m2 / (2.0 / 3.0 * 4.0 * 0.4), 1.0, 0.005);
    EXPECT_NEAR(a.lwl_m, 4.0, 1e-3);
}

// Class ranges of a yacht canoe body; prints its particulars.
struct ClassRanges {
    double lwl, beamMin, beamMax, draftMin, draftMax, massMin, massMax;
};

HydrostaticResult expectInClass(const char* file, const HullSurface& h, const ClassRanges& c) {
    const HydrostaticResult r = Hydrostatics(h).compute(Attitude{}, Vec3::Zero());
    const Extent e = extent(h);
    report(file, h, r, e);
    EXPECT_NEAR(r.lwl_m, c.lwl, 0.01 * c.lwl);
    EXPECT_GT(e.beam, c.beamMin);
    EXPECT_LT(e.beam, c.beamMax);
    EXPECT_GT(e.depthBelowDwl, c.draftMin);
    EXPECT_LT(e.depthBelowDwl, c.draftMax);
    EXPECT_GT(r.displacement_kg, c.massMin);
    EXPECT_LT(r.displacement_kg, c.massMax);
    EXPECT_LT(std::abs(r.lcb_m), 0.03 * r.lwl_m);  // near midship
    EXPECT_GT(r.gmTransverse_m, 0.0);
    EXPECT_GE(deckImmersionHeel(h), 28);  // sails at 20-25 deg with the deck edge dry
    return r;
}

TEST(ShippedHulls, IaccCanoeBodyIsInClass) {
    const HullSurface h = shipped("iacc.hull");
    // IACC boats displace about 24 t, some 19 t of it the lead bulb: the canoe body a little less.
    const HydrostaticResult r =
        expectInClass("iacc.hull", h, {17.8, 4.4, 5.1, 0.75, 1.0, 15000.0, 25000.0});
    EXPECT_NEAR(extent(h).loa, 24.0, 0.5);
    const double fn = knotsToMps(9.0) / std::sqrt(PhysicalConstants{}.gravity * r.lwl_m);
    std::printf("  Fn at 9 kn: %.4f\n", fn);
    EXPECT_NEAR(fn, 0.35, 0.002);
    // Heeled, the overhangs lengthen the waterline.
    const PlacedHull heeled{&h, Attitude::fromHeelTrimSinkage(degToRad(20), 0, 0)};
    const Waterlines w = WaterlineSearch(heeled, [](double, double) { return 0.0; }).search();
    std::printf("  heel 20: FP x %.3f m, AP x %.3f m (upright: +-8.9 m)\n", w.fore.x.x(), w.aft.x.x());
    EXPECT_GT(w.fore.x.x() - w.aft.x.x(), r.lwl_m);
    // Righting arm of the canoe body, CG 0.5 m below the DWL (the bulb's share is not included).
    const std::vector<double> heel = {degToRad(10), degToRad(20), degToRad(30), degToRad(45)};
    const std::vector<double> gz =
        Hydrostatics(h).gzCurve(heel, r.displacement_kg, Vec3(r.lcb_m, 0, -0.5));
    for (size_t i = 0; i < heel.size(); ++i) {
        std::printf("  GZ(%2.0f deg) = %.3f m\n", radToDeg(heel[i]), gz[i]);
        EXPECT_GT(gz[i], 0.0);
    }
}

TEST(ShippedHulls, CruiserRacerIsInClass) {
    const HullSurface h = shipped("cruiser-racer.hull");
    expectInClass("cruiser-racer.hull", h, {10.0, 3.0, 3.8, 0.4, 0.8, 4000.0, 9000.0});
    // Trimmed 3 deg by the stern the transom dips: the waterlines end apart on its corners.
    const PlacedHull placed{&h, Attitude::fromHeelTrimSinkage(0.0, degToRad(-3.0), 0.0)};
    const Waterlines w = WaterlineSearch(placed, [](double, double) { return 0.0; }).search();
    const Vec3 p = w.port.back().x, s = w.starboard.back().x;
    std::printf("  trim -3 deg: transom immersed %d, waterline ends (%.3f, %.3f, %.1e) and (%.3f, "
                "%.3f, %.1e), AP under water at z %.3f m\n", w.aftOnEndFace, p.x(), p.y(), p.z(),
                s.x(), s.y(), s.z(), w.aft.x.z());
    EXPECT_TRUE(w.aftOnEndFace);
    EXPECT_FALSE(w.foreOnEndFace);
    EXPECT_NEAR(w.port.back().xs, h.xsMin(), 1e-6);
    EXPECT_GT(p.y() - s.y(), 1.0);
    EXPECT_NEAR(p.z(), 0.0, 1e-9);
    EXPECT_NEAR(s.z(), 0.0, 1e-9);
    EXPECT_LT(w.aft.x.z(), 0.0);
}

TEST(ShippedHulls, IaccWaterlineInWavesAtHeelAndTrim) {
    const HullSurface h = shipped("iacc.hull");
    const double L = 17.8, k = 2.0 * kPi / (0.5 * L);
    // Waves of amplitude 0.01 L, oblique to the hull.
    const FreeSurfaceHeight wave = [&](double x, double y) {
        return 0.01 * L * std::sin(k * x + 0.4) * std::cos(0.5 * k * y + 0.2);
    };
    constexpr double tipGap = 1e-4;  // of L
    std::printf("%6s %6s %10s %10s %12s %10s %10s %8s\n", "heel", "trim", "FP x [m]", "AP x [m]", "|z-h| [L]",
                "wet >FP [L]", "wet <AP", "tips");
    for (const auto& [heel, trim] : {std::pair{0.0, 0.0}, {15.0, 0.0}, {25.0, 0.0}, {20.0, 3.0},
                                     {20.0, -3.0}}) {
        const PlacedHull placed{&h, Attitude::fromHeelTrimSinkage(degToRad(heel), degToRad(trim), 0)};
        const WaterlineSearch search(placed, wave);
        const Waterlines w = search.search();
        double dz = 0.0;
        for (const auto* line : {&w.port, &w.starboard})
            for (const HullPoint& p : *line) dz = std::max(dz, std::abs(p.x.z() - wave(p.x.x(), p.x.y())));
        // FP and AP are the tips of the wetted surface (on the hull's bottom line, see
        // WaterlineSearch::endPoint): the sections beyond are wet for at most tipGap (what the
        // waves' cross slope adds to the tip), unless the waterline ends on the hull's end
        // section (the stem bow-down in a crest); two crossings inside.
        const bool foreOnEnd = w.fore.xs > h.xsMax() - 1e-6, aftOnEnd = w.aft.xs < h.xsMin() + 1e-6;
        const double step = 1e-5 * L;
        double foreGap = 0.0, aftGap = 0.0;
        while (!foreOnEnd && search.sectionCrossing(w.fore.xs + foreGap + step, true)) foreGap += step;
        while (!aftOnEnd && search.sectionCrossing(w.aft.xs - aftGap - step, true)) aftGap += step;
        const bool tips = foreGap < tipGap * L && aftGap < tipGap * L &&
                          search.sectionCrossing(w.fore.xs - 1e-2, true) &&
                          search.sectionCrossing(w.aft.xs + 1e-2, false);
        std::printf("%6.1f %6.1f %10.4f %10.4f %12.3e %10.1e %10.1e %8s%s\n", heel, trim, w.fore.x.x(),
                    w.aft.x.x(), dz / L, foreGap / L, aftGap / L, tips ? "ok" : "WRONG",
                    foreOnEnd ? " (FP on the stem end)" : "");
        EXPECT_LT(dz, 1e-6 * L);
        EXPECT_TRUE(tips);
    }
}
