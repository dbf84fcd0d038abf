// The O-O grid round a moving hull: valid, closed cells over a sweep of attitudes and free
// surfaces; domain volume against the analytic half-ball minus the displaced volume; exact
// geometric conservation over a rolling sequence; continuity in the attitude; clear errors for
// attitudes without a proper wetted surface; the quality measures on grids with known answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "OOGridCases.hpp"
#include "solver/grid/OOGrid.hpp"

using namespace sailtank;
using namespace sailtank::gridcases;

namespace {

// Documented quality limits of the generated grids over the attitude sweep (heel 0-30 deg,
// trim +-2 deg, sinkage +-0.02 L, leeway +-5 deg, flat and 0.01 L waves). The worst skew and
// aspect ratio sit at the poles (wedge cells) and in the first wall layer (aspect from the
// first-cell height); wall non-orthogonality peaks at the waterline of the raised side of a
// heeled hull, where the lines must bend into the water.
constexpr double kMaxSkewLimit_deg = 89.0;
constexpr double kMaxAspectLimit = 5.0e3;
constexpr double kWallNonOrthogonalityLimit_deg = 60.0;
constexpr double kMeanWallNonOrthogonalityLimit_deg = 10.0;

// Largest distance of the free-surface sheet nodes from z = h(x, y) and of the hull nodes from
// the hull surface at their parameters.
struct BoundaryFit {
    double surface = 0.0, hull = 0.0;
};

BoundaryFit boundaryFit(const OOGrid& og, const HullSurface& hull, const Attitude& att,
                        const FreeSurfaceHeight& h) {
    const StructuredGrid& g = og.grid;
    BoundaryFit fit;
    for (int k = 1; k <= g.nk(); ++k)
        for (int i = 0; i <= g.ni(); ++i)
            for (int j : {0, g.nj()}) {
                const Vec3& x = g.node(i, j, k);
                fit.surface = std::max(fit.surface, std::abs(x.z() - h(x.x(), x.y())));
            }
    const PlacedHull placed{&hull, att};
    for (int j = 0; j <= g.nj(); ++j)
        for (int i = 0; i <= g.ni(); ++i) {
            const HullPoint& p = og.hullNodes[i + std::size_t(g.ni() + 1) * j];
            fit.hull = std::max(fit.hull, (g.node(i, j, 0) - placed.point(p.xs, p.theta)).norm());
        }
    return fit;
}

GridQuality checkGrid(const OOGrid& og, const HullSurface& hull, const Attitude& att,
                      const FreeSurfaceHeight& h, const std::string& what) {
    const GridQuality q = measureGridQuality(og);
    const BoundaryFit fit = boundaryFit(og, hull, att, h);
    EXPECT_GT(q.minVolume, 0.0) << what;
    EXPECT_LT(q.maxClosure, 1e-12) << what;
    EXPECT_LT(q.maxSkew_deg, kMaxSkewLimit_deg) << what;
    EXPECT_LT(q.maxAspect, kMaxAspectLimit) << what;
    EXPECT_LT(q.maxWallNonOrthogonality_deg, kWallNonOrthogonalityLimit_deg) << what;
    EXPECT_LT(q.meanWallNonOrthogonality_deg, kMeanWallNonOrthogonalityLimit_deg) << what;
    EXPECT_LT(fit.surface, 1e-12) << what;
    EXPECT_LT(fit.hull, 1e-12) << what;
    return q;
}

struct SweepWorst {
    double minVolume = 1e300, closure = 0, skew = 0, aspect = 0, wall = 0, meanWall = 0;
    int grids = 0;
    void add(const GridQuality& q) {
        minVolume = std::min(minVolume, q.minVolume);
        closure = std::max(closure, q.maxClosure);
        skew = std::max(skew, q.maxSkew_deg);
        aspect = std::max(aspect, q.maxAspect);
        wall = std::max(wall, q.maxWallNonOrthogonality_deg);
        meanWall = std::max(meanWall, q.meanWallNonOrthogonality_deg);
        ++grids;
    }
    void print(const char* label) const {
        std::printf("%s: %d grids, min volume %.3e, max closure %.2e, max skew %.1f deg, max aspect "
                    "%.0f, max wall non-orth %.1f deg, worst mean wall non-orth %.2f deg\n",
                    label, grids, minVolume, closure, skew, aspect, wall, meanWall);
    }
};

void sweep(const HullSurface& hull, double length, const OOGridOptions& opt, bool corners,
           const char* label) {
    const OOGridGenerator gen(hull, opt);
    SweepWorst worst;
    const std::vector<double> heels{0, 10, 20, 30}, trims{-2, 0, 2}, sinkages{-0.02, 0, 0.02},
        leeways{-5, 0, 5};
    for (double heel : heels)
        for (double trim : trims)
            for (double sink : sinkages)
                for (double leeway : leeways)
                    for (int wavy = 0; wavy < 2; ++wavy) {
                        const bool corner = (trim != 0) && (sink != 0) && (leeway != 0);
                        if (corners && !corner) continue;
                        const Attitude att = attitude(heel, trim, sink, leeway, length);
                        const FreeSurfaceHeight h = wavy ? wavySurface(length, 0.3) : flatSurface();
                        char what[160];
                        std::snprintf(what, sizeof what,
                                      "%s heel %g trim %g sinkage %g L leeway %g %s", hull.name().c_str(),
                                      heel, trim, sink, leeway, wavy ? "wavy" : "flat");
                        try {
                            worst.add(checkGrid(gen.generate(att, h), hull, att, h, what));
                        } catch (const std::exception& e) {
                            ADD_FAILURE() << what << ": " << e.what();
                        }
                    }
    worst.print(label);
}

double totalVolume(const StructuredGrid& g) {
    double v = 0.0;
    for (double c : g.volumes()) v += c;
    return v;
}

// Volume enclosed by the hull faces and the plane z = 0 (flat free surface): the displaced
// volume the grid sees, (1/3) sum xbar . S over the hull faces (S points into the water, out of
// the hull; the waterplane contributes nothing at z = 0).
double gridDisplacedVolume(const OOGrid& og) {
    const StructuredGrid& g = og.grid;
    double v = 0.0;
    for (int j = 0; j < g.nj(); ++j)
        for (int i = 0; i < g.ni(); ++i) {
            const auto q = g.faceNodes(2, i, j, 0);
            v += quadVolumeFlux(q[0], q[1], q[2], q[3]);
        }
    return v;
}

}  // namespace

TEST(OOGridQuality, MeasuresKnownBoxes) {
    // An orthogonal box with spacings 0.1 x 0.2 x 0.05: no skew, aspect 4, wall-orthogonal.
    OOGrid box;
    box.grid = StructuredGrid(4, 3, 5);
    const double shear = std::tan(degToRad(20.0));
    for (int pass = 0; pass < 2; ++pass) {
        for (int k = 0; k <= 5; ++k)
            for (int j = 0; j <= 3; ++j)
                for (int i = 0; i <= 4; ++i)
                    box.grid.node(i, j, k) = Vec3(0.1 * i + (pass ? shear * 0.05 * k : 0.0), 0.2 * j, 0.05 * k);
        box.grid.computeMetrics();
        const GridQuality q = measureGridQuality(box);
        std::printf("%s box: skew %.6f deg, aspect %.6f, wall non-orth %.6f deg, closure %.1e, "
                    "volume %.15f\n",
                    pass ? "sheared (20 deg)" : "orthogonal", q.maxSkew_deg, q.maxAspect,
                    q.maxWallNonOrthogonality_deg, q.maxClosure, q.totalVolume);
        EXPECT_NEAR(q.maxSkew_deg, pass ? 20.0 : 0.0, 1e-9);
        EXPECT_NEAR(q.maxWallNonOrthogonality_deg, pass ? 20.0 : 0.0, 1e-9);
        // The k edge of the sheared box is 0.05 / cos(20 deg) long.
        EXPECT_NEAR(q.maxAspect, pass ? 0.2 / (0.05 / std::cos(degToRad(20.0))) : 4.0, 1e-9);
        EXPECT_NEAR(q.totalVolume, 0.4 * 0.6 * 0.25, 1e-14);
        EXPECT_LT(q.maxClosure, 1e-15);
    }
}

TEST(OOGrid, DefaultSizeTopologyAndFaceBlocks) {
    const HullSurface hull = wigley();
    OOGridOptions opt;
    opt.referenceLength_m = kWigleyLength;
    const OOGridGenerator gen(hull, opt);
    const Attitude att = attitude(20, 1, 0.01, 3, kWigleyLength);
    const auto t0 = std::chrono::steady_clock::now();
    const OOGrid og = gen.generate(att, wavySurface(kWigleyLength));
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const StructuredGrid& g = og.grid;
    const GridQuality q = measureGridQuality(og);
    std::printf("default grid %d x %d x %d = %zu cells (%.1f ms): min volume %.3e m^3, max skew %.1f "
                "deg (mean %.1f), max aspect %.0f, wall non-orth max %.1f mean %.2f deg\n",
                g.ni(), g.nj(), g.nk(), g.cellCount(), ms, q.minVolume, q.maxSkew_deg,
                q.meanSkew_deg, q.maxAspect, q.maxWallNonOrthogonality_deg,
                q.meanWallNonOrthogonality_deg);
    EXPECT_EQ(g.cellCount(), 45000u);
    // Face blocks: the hull and outer blocks cover ni x nj faces, the sheets ni x nk.
    EXPECT_EQ(og.hullFaces().count(), std::size_t(g.ni()) * g.nj());
    EXPECT_EQ(og.outerFaces().count(), std::size_t(g.ni()) * g.nj());
    EXPECT_EQ(og.starboardSurfaceFaces().count(), std::size_t(g.ni()) * g.nk());
    EXPECT_EQ(og.portSurfaceFaces().count(), std::size_t(g.ni()) * g.nk());
    // Pole faces have zero area; every other boundary face has a positive one.
    double poleArea = 0.0, minBoundaryArea = 1e300;
    for (const FaceBlock& b : {og.forePoleFaces(), og.aftPoleFaces()})
        for (int k = b.begin.k; k < b.end.k; ++k)
            for (int j = b.begin.j; j < b.end.j; ++j)
                for (int i = b.begin.i; i < b.end.i; ++i)
                    poleArea = std::max(poleArea, g.faceArea(0, i, j, k).norm());
    for (const FaceBlock& b : {og.hullFaces(), og.outerFaces(), og.starboardSurfaceFaces(), og.portSurfaceFaces()})
        for (int k = b.begin.k; k < b.end.k; ++k)
            for (int j = b.begin.j; j < b.end.j; ++j)
                for (int i = b.begin.i; i < b.end.i; ++i)
                    minBoundaryArea = std::min(minBoundaryArea, g.faceArea(b.direction, i, j, k).norm());
    std::printf("pole faces: largest area %.1e; smallest hull/outer/sheet face area %.3e m^2\n",
                poleArea, minBoundaryArea);
    EXPECT_EQ(poleArea, 0.0);
    EXPECT_GT(minBoundaryArea, 0.0);
    // The hull faces' normals point out of the hull, the outer faces' away from the centre, the
    // free-surface sheets' up at port (j = nj) and down at starboard (j = 0, towards the water).
    int wrong = 0;
    for (int j = 0; j < g.nj(); ++j)
        for (int i = 0; i < g.ni(); ++i) {
            const Vec3 c = g.faceCentre(2, i, j, 0);
            if (hull.contains(att.toHull(c + 1e-4 * g.faceArea(2, i, j, 0).normalized()))) ++wrong;
            if (g.faceArea(2, i, j, g.nk()).dot(g.faceCentre(2, i, j, g.nk()) - og.centre) <= 0.0) ++wrong;
        }
    for (int k = 0; k < g.nk(); ++k)
        for (int i = 0; i < g.ni(); ++i) {
            if (g.faceArea(1, i, g.nj(), k).z() <= 0.0) ++wrong;
            if (g.faceArea(1, i, 0, k).z() >= 0.0) ++wrong;
        }
    EXPECT_EQ(wrong, 0);
    checkGrid(og, hull, att, wavySurface(kWigleyLength), "default grid");
}

TEST(OOGrid, WigleySweepCoarse) {
    // The full factorial sweep (216 attitude/surface pairs) on a coarse 30 x 13 x 15 grid.
    sweep(wigley(), kWigleyLength, options(kWigleyLength, 30, 13, 15), false, "Wigley sweep 30x13x15");
}

TEST(OOGrid, WigleySweepDefaultSizeCorners) {
    // The extreme combinations (trim, sinkage and leeway all non-zero) on the default 45k grid.
    sweep(wigley(), kWigleyLength, options(kWigleyLength, 60, 25, 30), true, "Wigley corners 60x25x30");
}

TEST(OOGrid, DomainVolumeConvergesToHalfBallMinusDisplacement) {
    // Flat free surface: the cells fill the half-ball of radius R below z = 0 less the displaced
    // volume. The upright Wigley displaces (4/9) L B T exactly.
    const HullSurface hull = wigley();
    const double L = kWigleyLength, B = 0.1 * L, T = L / 16.0;
    const double displaced = 4.0 / 9.0 * L * B * T;
    std::printf("%8s %10s %14s %12s %6s %14s %12s %6s\n", "cells", "grid", "sum volumes", "rel error",
                "order", "hull volume", "rel error", "order");
    double prevErr = 0.0, prevHullErr = 0.0;
    for (int level = 0; level < 3; ++level) {
        const double f = std::pow(2.0, level - 1);  // 0.5, 1, 2 times the default resolution
        OOGridOptions opt = options(L, int(60 * f), int(std::lround(25 * f)), int(30 * f));
        const OOGrid og = OOGridGenerator(hull, opt).generate(Attitude{}, flatSurface());
        const double R = og.outerRadius;
        const double exact = 2.0 / 3.0 * kPi * R * R * R - displaced;
        const double err = std::abs(totalVolume(og.grid) - exact) / exact;
        const double hullErr = std::abs(gridDisplacedVolume(og) - displaced) / displaced;
        char grid[32];
        std::snprintf(grid, sizeof grid, "%dx%dx%d", opt.ni, opt.nj, opt.nk);
        std::printf("%8zu %10s %14.8f %12.3e %6.2f %14.8e %12.3e %6.2f\n", og.grid.cellCount(), grid,
                    totalVolume(og.grid), err, level ? std::log2(prevErr / err) : 0.0,
                    gridDisplacedVolume(og), hullErr, level ? std::log2(prevHullErr / hullErr) : 0.0);
        if (level == 1) {
            EXPECT_LT(err, 1e-3);  // default grid: within 0.1 %
            EXPECT_LT(hullErr, 1e-2);
        }
        if (level > 0) {
            EXPECT_LT(err, prevErr);
            EXPECT_GT(std::log2(prevHullErr / hullErr), 1.5);  // second order on the hull
        }
        prevErr = err;
        prevHullErr = hullErr;
    }
}

TEST(OOGrid, GeometricConservationWhileRolling) {
    // Heel rising at 30 deg per unit time with a travelling wave: every cell's volume change is
    // the sum of its faces' swept volumes, to round-off.
    const HullSurface hull = wigley();
    const double L = kWigleyLength, dt = 0.05;
    const OOGridGenerator gen(hull, options(L, 40, 17, 20));
    OOGrid before = gen.generate(attitude(0, 0, 0, 0, L), wavySurface(L, 0.0));
    double worst = 0.0, worstAbs = 0.0, poleSwept = 0.0, maxMove = 0.0;
    for (int step = 1; step <= 20; ++step) {
        const double t = step * dt;
        const OOGrid after = gen.generate(attitude(30.0 * t, 0, 0, 0, L), wavySurface(L, t));
        const GridMotion m = gridMotion(before.grid, after.grid, dt);
        const StructuredGrid& a = before.grid;
        const StructuredGrid& b = after.grid;
        for (int k = 0; k < a.nk(); ++k)
            for (int j = 0; j < a.nj(); ++j)
                for (int i = 0; i < a.ni(); ++i) {
                    const double sum = m.swept[0][a.faceIndex(0, i + 1, j, k)] - m.swept[0][a.faceIndex(0, i, j, k)] +
                                       m.swept[1][a.faceIndex(1, i, j + 1, k)] - m.swept[1][a.faceIndex(1, i, j, k)] +
                                       m.swept[2][a.faceIndex(2, i, j, k + 1)] - m.swept[2][a.faceIndex(2, i, j, k)];
                    const double dv = b.volume(i, j, k) - a.volume(i, j, k);
                    const double scale = a.volume(i, j, k) + b.volume(i, j, k);
                    worst = std::max(worst, std::abs(dv - sum) / scale);
                    worstAbs = std::max(worstAbs, std::abs(dv - sum));
                }
        for (int k = 0; k < a.nk(); ++k)
            for (int j = 0; j < a.nj(); ++j) {
                poleSwept = std::max(poleSwept, std::abs(m.swept[0][a.faceIndex(0, 0, j, k)]));
                poleSwept = std::max(poleSwept, std::abs(m.swept[0][a.faceIndex(0, a.ni(), j, k)]));
            }
        for (std::size_t n = 0; n < m.nodeVelocity.size(); ++n) {
            const Vec3 moved = a.nodes()[n] + dt * m.nodeVelocity[n];
            maxMove = std::max(maxMove, (moved - b.nodes()[n]).norm());
        }
        before = after;
    }
    std::printf("GCL over 20 steps (heel 0 -> 30 deg, moving wave): max |dV - sum swept| / (V0 + V1) "
                "= %.2e (absolute %.2e m^3); pole faces' swept volume %.1e; node velocity round trip "
                "%.1e m\n",
                worst, worstAbs, poleSwept, maxMove);
    EXPECT_LT(worst, 1e-11);
    EXPECT_EQ(poleSwept, 0.0);
    EXPECT_LT(maxMove, 1e-13);
}

TEST(OOGrid, NodesMoveInProportionToTheAttitudeChange) {
    // Continuity in the attitude and the free surface: the largest node displacement per unit
    // change tends to a finite derivative (no index jumps or re-ordering).
    const HullSurface hull = wigley();
    const double L = kWigleyLength;
    const OOGridGenerator gen(hull, options(L, 40, 17, 20));
    const OOGrid base = gen.generate(attitude(20, 1, 0.01, 2, L), wavySurface(L, 0.2));
    auto maxShift = [&](const OOGrid& other) {
        double d = 0.0;
        for (std::size_t n = 0; n < base.grid.nodeCount(); ++n)
            d = std::max(d, (other.grid.nodes()[n] - base.grid.nodes()[n]).norm());
        return d;
    };
    std::printf("%12s %10s %16s %16s %16s\n", "perturbation", "delta", "heel: dx/(L d)", "trim: dx/(L d)",
                "wave t: dx/(L d)");
    double prev[3] = {0, 0, 0};
    for (double delta : {1e-3, 1e-4, 1e-5}) {
        const double dHeel = maxShift(gen.generate(attitude(20 + radToDeg(delta), 1, 0.01, 2, L), wavySurface(L, 0.2))) / (L * delta);
        const double dTrim = maxShift(gen.generate(attitude(20, 1 + radToDeg(delta), 0.01, 2, L), wavySurface(L, 0.2))) / (L * delta);
        const double dWave = maxShift(gen.generate(attitude(20, 1, 0.01, 2, L), wavySurface(L, 0.2 + delta))) / (L * delta);
        std::printf("%12s %10.0e %16.4f %16.4f %16.4f\n", "", delta, dHeel, dTrim, dWave);
        const double now[3] = {dHeel, dTrim, dWave};
        for (int c = 0; c < 3; ++c) {
            EXPECT_LT(now[c], 10.0);  // bounded: a node moves at most ~ L times the change
            if (delta < 1e-3) {
                EXPECT_NEAR(now[c], prev[c], 0.2 * prev[c]);
            }
            prev[c] = now[c];
        }
    }
}

TEST(OOGrid, FirstCellHeightAndWallNormal) {
    // The first node off the hull sits at the requested height; with a y+ target the height
    // follows the ITTC-1957 flat-plate estimate.
    const double Re = 1.0e7;
    const double cf = 0.075 / std::pow(std::log10(Re) - 2.0, 2);
    const double expected = 1.0 / (Re * std::sqrt(cf / 2.0));
    std::printf("y+ = 1 at Re = 1e7: first cell %.6e L (hand: %.6e L)\n", firstCellHeightForYPlus(1.0, Re), expected);
    EXPECT_NEAR(firstCellHeightForYPlus(1.0, Re), expected, 1e-12 * expected);

    const HullSurface hull = wigley();
    const double L = kWigleyLength;
    for (double first : {1e-3, 1e-5}) {
        OOGridOptions opt = options(L, 40, 17, 20);
        opt.firstCellHeight = first;
        const OOGrid og = OOGridGenerator(hull, opt).generate(attitude(10, 0, 0, 0, L), flatSurface());
        const StructuredGrid& g = og.grid;
        double worst = 0.0, worstAngle = 0.0;
        for (int j = 0; j <= g.nj(); ++j)
            for (int i = 1; i < g.ni(); ++i) {
                const double height = (g.node(i, j, 1) - g.node(i, j, 0)).norm();
                worst = std::max(worst, std::abs(height / (first * L) - 1.0));
            }
        // Away from the waterline and the ends the first k edge is along the hull normal.
        for (int j = opt.waterlineBlendCells; j <= g.nj() - opt.waterlineBlendCells; ++j)
            for (int i = g.ni() / 4; i <= 3 * g.ni() / 4; ++i) {
                const HullPoint& p = og.hullNodes[i + std::size_t(g.ni() + 1) * j];
                const Vec3 n = PlacedHull{&hull, attitude(10, 0, 0, 0, L)}.normal(p.xs, p.theta);
                const Vec3 e = (g.node(i, j, 1) - g.node(i, j, 0)).normalized();
                if (n.z() <= 0.0) worstAngle = std::max(worstAngle, radToDeg(std::acos(std::clamp(n.dot(e), -1.0, 1.0))));
            }
        std::printf("first cell %.0e L: worst relative height error %.3e; worst angle to the hull "
                    "normal (mid-body, downward normals) %.2f deg\n", first, worst, worstAngle);
        EXPECT_LT(worst, 0.02);
        EXPECT_LT(worstAngle, 5.0);
    }
}

TEST(OOGrid, AttitudesWithoutProperWettedSurfaceThrow) {
    const HullSurface hull = wigley();
    const double L = kWigleyLength;
    const OOGridGenerator gen(hull, options(L, 30, 13, 15));
    struct Bad {
        const char* name;
        Attitude att;
        const char* reason;
    };
    const Bad cases[] = {
        {"lifted out of the water", attitude(0, 0, -0.2, 0, L), "out of the water"},
        {"sunk below the surface", attitude(0, 0, 0.5, 0, L), "submerged"},
        {"heeled 70 deg", attitude(70, 0, 0, 0, L), "deck edge immersed"},
    };
    for (const Bad& c : cases) {
        std::string message;
        try {
            gen.generate(c.att, flatSurface());
        } catch (const std::runtime_error& e) {
            message = e.what();
        }
        std::printf("%s: \"%s\"\n", c.name, message.c_str());
        EXPECT_NE(message.find(c.reason), std::string::npos) << c.name;
        EXPECT_NE(message.find("OOGridGenerator"), std::string::npos) << c.name;
    }
    OOGridOptions bad = options(L, 30, 13, 15);
    bad.referenceLength_m = 0.0;
    EXPECT_THROW(OOGridGenerator(hull, bad), std::invalid_argument);
}
