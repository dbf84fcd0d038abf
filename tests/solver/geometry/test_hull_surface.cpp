// HullSurface (paper Eq. 22): the analytic Wigley surface, tables from sections against it
// (convergence of the second-order interpolation), normals, inside test, degenerate ends.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "WigleyReference.hpp"
#include "solver/geometry/HullSurface.hpp"

using namespace sailtank;
using sailtank::testing::WigleyReference;

namespace {

// Largest radius error of `h` against the exact Wigley over a parameter grid, hull ends excluded
// (xs in [-0.45 L, 0.45 L]) where the stem line makes r(theta) a spike.
double maxRadiusError(const HullSurface& h, const HullSurface& exact, double& rmsOut) {
    double worst = 0.0, sum = 0.0;
    int count = 0;
    for (int i = 0; i <= 90; ++i) {
        const double xs = -0.45 + 0.9 * i / 90.0;
        for (int j = 0; j < 360; ++j) {
            const double th = kThetaDeckStart + 2.0 * kPi * (j + 0.37) / 360.0;
            const double e = std::abs(h.radius(xs, th) - exact.radius(xs, th));
            worst = std::max(worst, e);
            sum += e * e;
            ++count;
        }
    }
    rmsOut = std::sqrt(sum / count);
    return worst;
}

}  // namespace

TEST(HullSurface, AnalyticWigleyPointsLieOnTheSurface) {
    const WigleyReference w;
    const HullSurface h = HullSurface::wigley(w.L, w.B, w.T, w.F);
    double worst = 0.0, worstNormal = 0.0;
    for (int i = 0; i <= 200; ++i) {
        const double xs = h.xsMin() + (h.xsMax() - h.xsMin()) * i / 200.0;
        for (int j = 0; j <= 400; ++j) {
            const double th = kThetaDeckStart + 2.0 * kPi * j / 400.0;
            const Vec3 p = h.point(xs, th), n = h.normal(xs, th);
            ASSERT_TRUE(p.allFinite() && n.allFinite()) << xs << " " << th;
            worst = std::max(worst, w.residual(p));
            EXPECT_NEAR(n.norm(), 1.0, 1e-12);
            // Outward: the section is convex about the axis, so the normal points away from it.
            const Vec3 axis(xs, 0.0, h.axisHeight(xs));
            if ((p - axis).norm() > 1e-6) {
                EXPECT_GT(n.dot(p - axis), -1e-9) << xs << " " << th;
            }
            // Lens normal against the analytic gradient of |y| - b(x)(1 - z^2/T^2).
            if (p.z() < -0.05 * w.T && p.z() > -0.95 * w.T && std::abs(xs) < 0.45) {
                const double xi = 2.0 * xs / w.L, zeta = p.z() / w.T;
                const double db = -0.5 * w.B * 2.0 * xi * 2.0 / w.L;
                Vec3 g(-db * (1.0 - zeta * zeta), p.y() > 0 ? 1.0 : -1.0,
                       w.halfBeam(xs) * 2.0 * zeta / w.T);
                worstNormal = std::max(worstNormal, (n - g.normalized()).norm());
            }
        }
    }
    std::printf("analytic Wigley: worst surface residual %.3e m, worst normal error %.3e\n", worst,
                worstNormal);
    EXPECT_LT(worst, 1e-12);
    EXPECT_LT(worstNormal, 1e-6);
    EXPECT_NEAR(h.portSheerTheta(0.0), std::atan2(h.axisHeight(0.0) - w.F, 0.5 * w.B), 1e-14);
    EXPECT_NEAR(h.starboardSheerTheta(0.0), kPi - h.portSheerTheta(0.0), 1e-14);
}

TEST(HullSurface, TablesFromSectionsConvergeToTheWigley) {
    const WigleyReference w;
    const HullSurface exact = HullSurface::wigley(w.L, w.B, w.T, w.F);
    std::printf("%8s %8s %14s %14s %8s\n", "sections", "girth", "max |dr| [m]", "rms |dr| [m]",
                "order");
    double prevRms = 0.0, prevMax = 0.0;
    for (int level = 0; level < 3; ++level) {
        const int nx = 21 << level, ng = 24 << level;
        const HullSurface h = HullSurface::fromSections(w.sections(nx, ng), "sampled Wigley");
        double rms = 0.0;
        const double mx = maxRadiusError(h, exact, rms);
        const double order = level ? std::log2(prevRms / rms) : 0.0;
        std::printf("%8d %8d %14.4e %14.4e %8.2f\n", nx, ng, mx, rms, order);
        if (level) {
            EXPECT_GT(order, 1.7);  // second order: polygon chords and quadratic interpolation
            EXPECT_LT(mx, prevMax);
        }
        prevRms = rms;
        prevMax = mx;
    }
    EXPECT_LT(prevRms, 1e-5 * w.L);
}

TEST(HullSurface, DegenerateEndsGiveNoNaN) {
    const WigleyReference w;
    // Sampled Wigley: its end sections are stem lines of zero width.
    const HullSurface h = HullSurface::fromSections(w.sections(41, 48), "sampled Wigley");
    int bad = 0;
    for (int i = 0; i <= 400; ++i) {
        const double xs = h.xsMin() + (h.xsMax() - h.xsMin()) * i / 400.0;
        for (int j = 0; j <= 720; ++j) {
            const double th = kThetaDeckStart + 2.0 * kPi * j / 720.0;
            const Vec3 p = h.point(xs, th), n = h.normal(xs, th);
            const double ps = h.portSheerTheta(xs), ss = h.starboardSheerTheta(xs);
            if (!p.allFinite() || !n.allFinite() || !std::isfinite(ps) || !std::isfinite(ss) ||
                std::abs(n.norm() - 1.0) > 1e-9 || h.radius(xs, th) < 0.0)
                ++bad;
        }
    }
    std::printf("sampled Wigley: %d non-finite or invalid evaluations of 289161\n", bad);
    EXPECT_EQ(bad, 0);
    EXPECT_NEAR(h.portSheerTheta(h.xsMax()), -kPi / 2.0, 1e-12);
    EXPECT_NEAR(h.starboardSheerTheta(h.xsMax()), 1.5 * kPi, 1e-12);
    // A section collapsing to a single point is accepted too.
    std::vector<SectionPoints> s = w.sections(5, 12);
    s.front().points = {Vec3(-0.5, 0.0, 0.0)};
    const HullSurface pointEnd = HullSurface::fromSections(s, "point end");
    EXPECT_TRUE(pointEnd.point(-0.5, 0.3).allFinite());
    EXPECT_NEAR(pointEnd.radius(-0.5, 0.3), 0.0, 1e-12);
}

TEST(HullSurface, ContainsSeparatesInsideFromOutside) {
    const WigleyReference w;
    const HullSurface exact = HullSurface::wigley(w.L, w.B, w.T, w.F);
    const HullSurface tables = HullSurface::fromSections(w.sections(81, 96), "sampled Wigley");
    int wrong = 0, checked = 0;
    for (const HullSurface* h : {&exact, &tables}) {
        for (int i = 1; i < 40; ++i) {
            const double xs = -0.45 + 0.9 * i / 40.0;
            for (int j = 0; j < 72; ++j) {
                const double th = kThetaDeckStart + 2.0 * kPi * (j + 0.5) / 72.0;
                const Vec3 p = h->point(xs, th);
                const Vec3 axis(xs, 0.0, h->axisHeight(xs));
                const Vec3 in = axis + 0.98 * (p - axis), out = axis + 1.02 * (p - axis);
                wrong += !h->contains(in) + h->contains(out);
                checked += 2;
            }
        }
        wrong += h->contains(Vec3(0.6, 0.0, 0.0)) + h->contains(Vec3(0.0, 0.0, -0.07));
        wrong += !h->contains(Vec3(0.0, 0.0, -0.03));
    }
    std::printf("contains: %d wrong of %d\n", wrong, checked + 6);
    EXPECT_EQ(wrong, 0);
}

TEST(HullSurface, BadSectionsAreRejected) {
    const WigleyReference w;
    std::vector<SectionPoints> s = w.sections(5, 12);
    std::swap(s[1], s[2]);
    EXPECT_THROW(HullSurface::fromSections(s, "unordered"), std::runtime_error);
    EXPECT_THROW(HullSurface::fromSections({s[0], s[1]}, "two"), std::runtime_error);
    s = w.sections(5, 12);
    s[2].points.clear();
    EXPECT_THROW(HullSurface::fromSections(s, "empty"), std::runtime_error);
    EXPECT_THROW(HullSurface::wigley(1.0, -0.1, 0.06, 0.05), std::runtime_error);
}
