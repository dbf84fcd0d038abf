// WaterlineSearch (paper Figs. 8, 9): the waterline points and FP/AP found on a heeled, trimmed
// Wigley in waves lie on both the analytic hull surface and the free surface; FP of a hull with
// overhangs is the tip of the wetted surface; the failures name their reason.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "WigleyReference.hpp"
#include "solver/geometry/WaterlineSearch.hpp"

using namespace sailtank;
using sailtank::testing::WigleyReference;

namespace {

// A wave pattern of amplitude 0.01 L, oblique to the hull.
double wavy(double x, double y) {
    const double k = 2.0 * kPi / 0.5;
    return 0.01 * std::sin(k * x + 0.4) * std::cos(0.5 * k * y + 0.2);
}
double flat(double, double) { return 0.0; }

struct Errors {
    double surface = 0.0, freeSurface = 0.0;
};

Errors measure(const Waterlines& w, const PlacedHull& placed, const FreeSurfaceHeight& h,
               const WigleyReference& ref) {
    Errors e;
    auto check = [&](const HullPoint& p) {
        e.freeSurface = std::max(e.freeSurface, std::abs(p.x.z() - h(p.x.x(), p.x.y())));
        e.surface = std::max(e.surface, ref.residual(placed.attitude.toHull(p.x)));
    };
    for (const auto& p : w.port) check(p);
    for (const auto& p : w.starboard) check(p);
    check(w.fore);
    check(w.aft);
    return e;
}

// A canoe body 1.3 m long whose keel profile rises out of the water before the hull ends (both
// ends overhang): sections from the port sheer round the keel to the starboard sheer, superellipses
// |y / b|^p + |(zs - z) / (zs - zk)|^p = 1 (p = 2 a half ellipse, p = 4 flat across the bottom).
HullSurface overhangingCanoe(double p) {
    std::vector<SectionPoints> sections;
    for (int i = 0; i <= 60; ++i) {
        const double x = -0.65 + 1.3 * i / 60.0, q = x / 0.65;
        const double zs = 0.12 + 0.02 * q * q, zk = -0.07 + 0.12 * q * q;
        const double b = 0.12 * std::sqrt(1.0 - std::pow(x / 0.68, 2));
        SectionPoints s;
        for (int k = 0; k <= 48; ++k) {
            const double u = kPi * k / 48.0, c = std::cos(u), sn = std::sin(u);
            s.points.emplace_back(x, b * std::copysign(std::pow(std::abs(c), 2.0 / p), c),
                                  zs - (zs - zk) * std::pow(sn, 2.0 / p));
        }
        sections.push_back(std::move(s));
    }
    return HullSurface::fromSections(sections, p == 2.0 ? "canoe body" : "spoon bow");
}

}  // namespace

TEST(WaterlineSearch, WigleyHeeledInWavesLiesOnBothSurfaces) {
    const WigleyReference ref;
    const HullSurface hull = HullSurface::wigley(ref.L, ref.B, ref.T, ref.F);
    struct Case {
        double heel_deg, trim_deg;
        bool waves;
        double heading_deg;
    };
    const Case cases[] = {{20, 0, true, 0},  {0, 0, true, 0},   {35, 0, true, 0},
                          {0, 3, true, 0},   {0, -3, true, 0},  {20, 2, false, 0},
                          {-25, -2, true, 0}, {20, 1, true, 15}};
    std::printf("%6s %6s %6s %8s %14s %14s %10s %10s %9s\n", "heel", "trim", "waves", "heading",
                "hull dist [L]", "|z-h| [L]", "FP Xs", "AP Xs", "time [ms]");
    for (const Case& c : cases) {
        PlacedHull placed{&hull, Attitude::fromHeelTrimSinkage(degToRad(c.heel_deg),
                                                               degToRad(c.trim_deg), 0.0,
                                                               degToRad(c.heading_deg))};
        const FreeSurfaceHeight h = c.waves ? FreeSurfaceHeight(wavy) : FreeSurfaceHeight(flat);
        const auto t0 = std::chrono::steady_clock::now();
        const Waterlines w = WaterlineSearch(placed, h).search();
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        const Errors e = measure(w, placed, h, ref);
        std::printf("%6.1f %6.1f %6d %8.1f %14.3e %14.3e %10.6f %10.6f %9.1f\n", c.heel_deg,
                    c.trim_deg, c.waves, c.heading_deg, e.surface, e.freeSurface, w.fore.xs,
                    w.aft.xs, ms);
        EXPECT_LT(e.surface, 1e-6 * ref.L);
        EXPECT_LT(e.freeSurface, 1e-6 * ref.L);
        // The Wigley's waterline ends on its stem and stern lines.
        EXPECT_NEAR(w.fore.xs, hull.xsMax(), 1e-6 * ref.L);
        EXPECT_NEAR(w.aft.xs, hull.xsMin(), 1e-6 * ref.L);
        ASSERT_EQ(static_cast<int>(w.port.size()), WaterlineOptions{}.stations);
        for (size_t i = 1; i + 1 < w.port.size(); ++i) {
            // Port and starboard on their own sides, ordered from FP to AP.
            EXPECT_GT(placed.attitude.toHull(w.port[i].x).y(), 0.0);
            EXPECT_LT(placed.attitude.toHull(w.starboard[i].x).y(), 0.0);
            EXPECT_LT(w.port[i].xs, w.port[i - 1].xs);
        }
    }
}

TEST(WaterlineSearch, UprightInCalmWaterFollowsTheDesignWaterline) {
    const WigleyReference ref;
    const HullSurface hull = HullSurface::wigley(ref.L, ref.B, ref.T, ref.F);
    const PlacedHull placed{&hull, Attitude{}};
    const Waterlines w = WaterlineSearch(placed, flat).search();
    double worst = 0.0;
    for (size_t i = 0; i < w.port.size(); ++i) {
        worst = std::max(worst, std::abs(w.port[i].x.y() - ref.halfBeam(w.port[i].x.x())));
        worst = std::max(worst, std::abs(w.starboard[i].x.y() + ref.halfBeam(w.port[i].x.x())));
    }
    std::printf("upright: worst |y - B/2 (1 - (2x/L)^2)| = %.3e m, FP (%.9f, %.2e, %.2e)\n", worst,
                w.fore.x.x(), w.fore.x.y(), w.fore.x.z());
    // FP and AP are taken 1e-8 L inside the stem and stern lines, where the angle resolves them.
    EXPECT_LT(worst, 1e-8);
    EXPECT_LT((w.fore.x - Vec3(0.5, 0.0, 0.0)).norm(), 2e-8);
    EXPECT_LT((w.aft.x - Vec3(-0.5, 0.0, 0.0)).norm(), 2e-8);
}

TEST(WaterlineSearch, TabulatedWigleyInWaves) {
    const WigleyReference ref;
    const HullSurface hull = HullSurface::fromSections(ref.sections(81, 96), "sampled Wigley");
    const PlacedHull placed{&hull, Attitude::fromHeelTrimSinkage(degToRad(20.0), 0.0, 0.0)};
    const Waterlines w = WaterlineSearch(placed, wavy).search();
    const Errors e = measure(w, placed, wavy, ref);
    std::printf("tabulated Wigley, heel 20: distance to the analytic hull %.3e L (table error), "
                "|z - h| %.3e L\n", e.surface, e.freeSurface);
    EXPECT_LT(e.freeSurface, 1e-6 * ref.L);
    EXPECT_LT(e.surface, 3e-4 * ref.L);
}

// A canoe body with overhangs: the keel profile rises out of the water before the hull ends, so
// FP and AP lie inside [xsMin, xsMax] where the section's wet arc shrinks to a point.
TEST(WaterlineSearch, OverhangingEndsConvergeToTheTipOfTheWetArc) {
    const HullSurface hull = overhangingCanoe(2.0);
    constexpr double tipGap = 3e-4;  // of the hull's length
    const double length = hull.xsMax() - hull.xsMin();
    std::printf("%6s %12s %12s %12s %12s %12s %8s\n", "heel", "FP Xs", "AP Xs", "|z-h| [m]", "wet past FP", "past AP",
                "inside");
    for (double heel : {0.0, 20.0, 35.0}) {
        const PlacedHull placed{&hull, Attitude::fromHeelTrimSinkage(degToRad(heel), 0.0, 0.0)};
        const WaterlineSearch search(placed, wavy);
        const Waterlines w = search.search();
        double dz = 0.0;
        for (const HullPoint* p : {&w.fore, &w.aft})
            dz = std::max(dz, std::abs(p->x.z() - wavy(p->x.x(), p->x.y())));
        for (const auto& p : w.port) dz = std::max(dz, std::abs(p.x.z() - wavy(p.x.x(), p.x.y())));
        // FP and AP lie on the bottom line (the hull's own, see WaterlineSearch::endPoint); the
        // wet arc's true tip differs from it by what the surface's cross slope adds (up to 0.13
        // here): the sections beyond are wet for at most tipGap of the hull length.
        const double step = 1e-5 * length;
        double foreGap = 0.0, aftGap = 0.0;
        while (search.sectionCrossing(w.fore.xs + foreGap + step, true)) foreGap += step;
        while (search.sectionCrossing(w.aft.xs - aftGap - step, true)) aftGap += step;
        const bool tips = search.sectionCrossing(w.fore.xs - 1e-3, true) && search.sectionCrossing(w.aft.xs + 1e-3, false);
        std::printf("%6.1f %12.6f %12.6f %12.3e %12.2e %12.2e %8s\n", heel, w.fore.xs, w.aft.xs, dz,
                    foreGap / length, aftGap / length, tips ? "ok" : "WRONG");
        EXPECT_LT(foreGap, tipGap * length);
        EXPECT_LT(aftGap, tipGap * length);
        EXPECT_LT(dz, 1e-6);
        EXPECT_TRUE(tips);
        EXPECT_LT(w.fore.xs, hull.xsMax() - 0.05);
        EXPECT_GT(w.aft.xs, hull.xsMin() + 0.05);
        // Port and starboard meet at FP: the crossings next to it close in on it.
        EXPECT_LT((w.port[1].x - w.starboard[1].x).norm(), 0.02);
    }
}

// A spoon bow flat across at its tip (superellipse sections, z ~ y^4 under the keel, as the IACC
// hull's): the tip of the wet arc is ill-conditioned across it, a cross slope of the surface moves
// the wet arc's middle next to the tip by far more than it moves the surface. FP is on the hull's
// bottom line instead: on the centre plane whatever the slope, and continuous in heel.
TEST(WaterlineSearch, FlatBottomedBowKeepsItsEndPointOffTheSurfaceCrossSlope) {
    const HullSurface hull = overhangingCanoe(4.0);
    const PlacedHull upright{&hull, Attitude::fromHeelTrimSinkage(0.0, 0.0, 0.0)};
    std::printf("%12s %14s %22s\n", "cross slope", "FP y [m]", "wet arc middle y [m]");
    double worstFp = 0.0, worstArc = 0.0;
    for (double slope : {-2e-6, -1e-6, 1e-6, 2e-6}) {
        const WaterlineSearch search(upright, [slope](double, double y) { return slope * y; });
        const Waterlines w = search.search();
        // The wet arc's middle on the section 1e-5 L behind FP, where Fig. 9's M would put it.
        const auto port = search.sectionCrossing(w.fore.xs - 1.3e-5, true);
        const auto stbd = search.sectionCrossing(w.fore.xs - 1.3e-5, false);
        ASSERT_TRUE(port && stbd);
        const double arcMiddle = hull.point(w.fore.xs - 1.3e-5, 0.5 * (port->theta + stbd->theta)).y();
        std::printf("%12.1e %14.3e %22.3e\n", slope, w.fore.x.y(), arcMiddle);
        worstFp = std::max(worstFp, std::abs(w.fore.x.y()) / std::abs(slope));
        worstArc = std::max(worstArc, std::abs(arcMiddle) / std::abs(slope));
    }
    std::printf("lateral offset per unit cross slope: FP %.3e m, wet arc middle %.3e m\n", worstFp, worstArc);
    EXPECT_LT(worstFp, 1e-3);              // round-off: FP does not see the slope
    EXPECT_GT(worstArc, 100.0 * worstFp);  // what the wet arc's middle would have done
    // Continuous and monotone in heel: FP's lateral position along sweeps of small heel angles
    // at two step sizes; the largest step of FP shrinks with the heel step (no jumps).
    auto sweep = [&](double stepDeg, int n, double& largest) {
        double previous = 0.0;
        bool monotone = true;
        largest = 0.0;
        for (int k = 0; k <= n; ++k) {
            const PlacedHull heeled{&hull, Attitude::fromHeelTrimSinkage(degToRad(stepDeg * k), 0.0, 0.0)};
            const double y = WaterlineSearch(heeled, flat).search().fore.x.y();
            if (k > 0) largest = std::max(largest, std::abs(y - previous)), monotone = monotone && y <= previous;
            previous = y;
        }
        return monotone;
    };
    double coarse = 0.0, fine = 0.0;
    const bool coarseMonotone = sweep(0.05, 10, coarse), fineMonotone = sweep(0.005, 10, fine);
    std::printf("heel steps 0.05 / 0.005 deg from upright: largest FP step %.3e / %.3e m (ratio %.3f), monotone %d %d\n",
                coarse, fine, fine / coarse, coarseMonotone, fineMonotone);
    EXPECT_TRUE(coarseMonotone && fineMonotone);
    EXPECT_GT(coarse, 0.0);
    EXPECT_LT(fine, 0.5 * coarse);
}

// A box barge: its waterlines run into both flat end faces (immersed transoms) and stay apart.
TEST(WaterlineSearch, ImmersedEndFacesKeepTheWaterlinesApart) {
    const double L = 10.0, B = 2.0, T = 0.8, D = 2.0;
    std::vector<SectionPoints> s;
    for (int i = 0; i <= 10; ++i) {
        SectionPoints p;
        const double x = L * i / 10.0, zt = D - T;
        p.points = {Vec3(x, 0.5 * B, zt), Vec3(x, 0.5 * B, -T), Vec3(x, -0.5 * B, -T),
                    Vec3(x, -0.5 * B, zt)};
        s.push_back(std::move(p));
    }
    const HullSurface hull = HullSurface::fromSections(s, "box barge");
    const Waterlines w = WaterlineSearch(PlacedHull{&hull, Attitude{}}, flat).search();
    const double errPort = (w.port.back().x - Vec3(0.0, 0.5 * B, 0.0)).norm();
    const double errStbd = (w.starboard.front().x - Vec3(L, -0.5 * B, 0.0)).norm();
    const double errAft = (w.aft.x - Vec3(0.0, 0.0, -T)).norm();
    std::printf("box: end faces fore %d aft %d; AP-end port corner error %.2e m, FP-end starboard "
                "corner error %.2e m, AP (bottom centre of the stern face) error %.2e m\n",
                w.foreOnEndFace, w.aftOnEndFace, errPort, errStbd, errAft);
    EXPECT_TRUE(w.foreOnEndFace && w.aftOnEndFace);
    EXPECT_LT(errPort, 1e-6);
    EXPECT_LT(errStbd, 1e-6);
    EXPECT_LT(errAft, 1e-6);
}

TEST(WaterlineSearch, SurfaceHeightRangeSparesEvaluationsNotResults) {
    // With the surface's bounds given, points clear of them are not asked about h: the same
    // waterlines bit for bit, from far fewer evaluations. Also for the attitudes that fail, the
    // same reason.
    const WigleyReference ref;
    const HullSurface hull = HullSurface::wigley(ref.L, ref.B, ref.T, ref.F);
    const SurfaceHeightRange range{-0.01, 0.01};  // wavy's amplitude
    auto same = [](const HullPoint& a, const HullPoint& b) { return a.xs == b.xs && a.theta == b.theta && a.x == b.x; };
    const Attitude attitudes[] = {Attitude::fromHeelTrimSinkage(degToRad(20.0), 0.0, 0.0),
                                  Attitude::fromHeelTrimSinkage(degToRad(-25.0), degToRad(-2.0), 0.01, degToRad(10.0)),
                                  Attitude::fromHeelTrimSinkage(0.0, degToRad(3.0), 0.0)};
    for (const Attitude& a : attitudes) {
        const PlacedHull placed{&hull, a};
        std::atomic<long> all = 0, bounded = 0;  // the stations run on both cores
        const Waterlines w = WaterlineSearch(placed, [&](double x, double y) { ++all; return wavy(x, y); }).search();
        const Waterlines r =
            WaterlineSearch(placed, [&](double x, double y) { ++bounded; return wavy(x, y); }, {}, range).search();
        int differ = !same(w.fore, r.fore) + !same(w.aft, r.aft);
        for (std::size_t i = 0; i < w.port.size(); ++i)
            differ += !same(w.port[i], r.port[i]) + !same(w.starboard[i], r.starboard[i]);
        std::printf("heel %5.1f deg: %ld evaluations of h unbounded, %ld with the range; %d waterline points "
                    "differ\n", radToDeg(a.heel_rad), all.load(), bounded.load(), differ);
        EXPECT_EQ(differ, 0);
        EXPECT_LT(bounded.load(), all.load() / 2);
    }
    auto reason = [&](const Attitude& a, const SurfaceHeightRange& bounds) -> std::string {
        try {
            WaterlineSearch(PlacedHull{&hull, a}, wavy, {}, bounds).search();
        } catch (const std::runtime_error& e) {
            return e.what();
        }
        return "no error";
    };
    for (const Attitude& a : {Attitude::fromHeelTrimSinkage(0, 0, -0.2), Attitude::fromHeelTrimSinkage(0, 0, 0.3),
                              Attitude::fromHeelTrimSinkage(degToRad(60.0), 0, 0)})
        EXPECT_EQ(reason(a, {}), reason(a, range));
    EXPECT_THROW(WaterlineSearch(PlacedHull{&hull, Attitude{}}, wavy, {}, {1.0, -1.0}), std::runtime_error);
}

TEST(WaterlineSearch, FailuresNameTheirReason) {
    const WigleyReference ref;
    const HullSurface hull = HullSurface::wigley(ref.L, ref.B, ref.T, ref.F);
    auto reason = [&](const Attitude& a) -> std::string {
        try {
            WaterlineSearch(PlacedHull{&hull, a}, flat).search();
        } catch (const std::runtime_error& e) {
            std::printf("  %s\n", e.what());
            return e.what();
        }
        return "no error";
    };
    EXPECT_NE(reason(Attitude::fromHeelTrimSinkage(0, 0, -0.2)).find("out of the water"),
              std::string::npos);
    EXPECT_NE(reason(Attitude::fromHeelTrimSinkage(0, 0, 0.3)).find("fully submerged"),
              std::string::npos);
    EXPECT_NE(reason(Attitude::fromHeelTrimSinkage(degToRad(60.0), 0, 0)).find("deck edge immersed"),
              std::string::npos);
    EXPECT_NE(reason(Attitude::fromHeelTrimSinkage(0, degToRad(12.0), 0)).find("deck edge immersed"),
              std::string::npos);
}
