// The O-O grid round a moving hull: valid, closed cells over a sweep of attitudes and free
// surfaces; domain volume against the analytic half-ball minus the displaced volume; exact
// geometric conservation over a rolling sequence; continuity in the attitude; clear errors for
// attitudes without a proper wetted surface; the quality measures on grids with known answers.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "OOGridCases.hpp"
#include "solver/geometry/HullFile.hpp"
#include "solver/geometry/Hydrostatics.hpp"
#include "solver/grid/OOGrid.hpp"

using namespace sailtank;
using namespace sailtank::gridcases;

namespace {

// Documented quality limits of the generated grids over the attitude sweep (heel 0-30 deg,
// trim +-2 deg, sinkage +-0.02 L, leeway +-5 deg, flat and 0.01 L waves), first cell 1e-3 L.
// The maxima sit at isolated cells: the wedge cells on the pole lines (skew near 90 deg), the
// Wigley's knife-edge stem, stern post and keel where the lines of neighbouring nodes leave
// sideways in opposite directions (wall angle near 90 deg), and the waterline corner of a heeled
// hull, where the lines must bend into the water. On the raised side of a heeled hull the
// normals point up and the lines leave horizontally instead (up to the heel angle off the
// normal), which sets the mean. A k edge at less than 90 deg from the wall normal leaves on the
// water side; the 95th percentiles and means bound the bulk of the grid.
constexpr double kMaxSkewLimit_deg = 90.0;
constexpr double kP95SkewLimit_deg = 45.0;
constexpr double kMaxAspectLimit = 1.0e3;
constexpr double kMaxWallNonOrthogonalityLimit_deg = 90.0;
constexpr double kP95WallNonOrthogonalityLimit_deg = 50.0;
constexpr double kMeanWallNonOrthogonalityLimit_deg = 25.0;

// Largest distance of the free-surface sheet nodes from z = h(x, y) and of the hull nodes from
// the hull surface at their parameters; the largest height of a volume node (between the
// sheets, off the hull) above z = h(x, y), negative when every one is under the free surface
// (the interior nodes are mapped with an interpolation of h, not h at the node).
struct BoundaryFit {
    double surface = 0.0, hull = 0.0, volumeAboveSurface = -1e300;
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
    for (int k = 1; k <= g.nk(); ++k)
        for (int j = 1; j < g.nj(); ++j)
            for (int i = 1; i < g.ni(); ++i) {
                const Vec3& x = g.node(i, j, k);
                fit.volumeAboveSurface = std::max(fit.volumeAboveSurface, x.z() - h(x.x(), x.y()));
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
    EXPECT_LT(q.p95Skew_deg, kP95SkewLimit_deg) << what;
    EXPECT_LT(q.maxAspect, kMaxAspectLimit) << what;
    EXPECT_LT(q.maxWallNonOrthogonality_deg, kMaxWallNonOrthogonalityLimit_deg) << what;
    EXPECT_LT(q.p95WallNonOrthogonality_deg, kP95WallNonOrthogonalityLimit_deg) << what;
    EXPECT_LT(q.meanWallNonOrthogonality_deg, kMeanWallNonOrthogonalityLimit_deg) << what;
    EXPECT_LT(fit.surface, 1e-12) << what;
    EXPECT_LT(fit.hull, 1e-12) << what;
    EXPECT_LT(fit.volumeAboveSurface, 0.0) << what;
    return q;
}

struct SweepWorst {
    double minVolume = 1e300, closure = 0, skew = 0, p95Skew = 0, aspect = 0, wall = 0, p95Wall = 0,
           meanWall = 0;
    int grids = 0;
    void add(const GridQuality& q) {
        minVolume = std::min(minVolume, q.minVolume);
        closure = std::max(closure, q.maxClosure);
        skew = std::max(skew, q.maxSkew_deg);
        p95Skew = std::max(p95Skew, q.p95Skew_deg);
        aspect = std::max(aspect, q.maxAspect);
        wall = std::max(wall, q.maxWallNonOrthogonality_deg);
        p95Wall = std::max(p95Wall, q.p95WallNonOrthogonality_deg);
        meanWall = std::max(meanWall, q.meanWallNonOrthogonality_deg);
        ++grids;
    }
    void print(const char* label) const {
        std::printf("%s: %d grids, worst of each: min volume %.3e m^3, closure %.2e, skew max %.1f "
                    "p95 %.1f deg, aspect %.0f, wall non-orthogonality max %.1f p95 %.1f mean %.2f deg\n",
                    label, grids, minVolume, closure, skew, p95Skew, aspect, wall, p95Wall, meanWall);
    }
};

void sweep(const HullSurface& hull, double length, const OOGridOptions& opt, bool corners,
           const char* label) {
    // One thread: for hundreds of small grids, waking and spinning OpenMP threads on a shared
    // machine costs more than it saves (the threaded paths are in the other tests).
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    const OOGridGenerator gen(hull, opt);
    int refused = 0;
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
                            // The acceptable refusals, said so, and only where they belong:
                            // the deck edge goes under at large heel (the yacht's low
                            // freeboard), a blunt end face (the yacht's bow face or transom)
                            // is wetted when the hull is sunk and trimmed towards it.
                            const std::string reason = e.what();
                            const bool deckEdge = reason.find("deck edge immersed") != std::string::npos;
                            const bool endFace = reason.find("end face of the hull") != std::string::npos;
                            if ((deckEdge && heel >= 20) || (endFace && trim != 0 && sink > 0)) {
                                ++refused;
                                std::printf("  refused (%s): %s\n", what, e.what());
                            } else {
                                ADD_FAILURE() << what << ": " << e.what();
                            }
                        }
                    }
    worst.print(label);
    std::printf("%s: %d attitudes refused (deck edge at heel >= 20 deg, or end face when sunk "
                "and trimmed)\n", label, refused);
    omp_set_num_threads(threads);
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

HullSurface iacc() { return loadHullFile(std::string(SAILTANK_SOURCE_DIR) + "/hulls/iacc.hull"); }

OOGridOptions transfinite(OOGridOptions o) {
    o.volumeSurfaceMap = VolumeSurfaceMap::Transfinite;
    return o;
}
const char* mapName(const OOGridOptions& o) {
    return o.volumeSurfaceMap == VolumeSurfaceMap::Transfinite ? "transfinite" : "h at the node";
}
constexpr double kIaccLength = 17.8;  // LWL of hulls/iacc.hull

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

TEST(OOGrid, CellCountSplitKeepsTheDefaultProportions) {
    std::printf("%10s %6s %6s %6s %12s %10s\n", "cells", "ni", "nj", "nk", "ni nj nk", "rel diff");
    for (int cells : {1000, 45000, 100000, 360000, 1500000, 5000000}) {
        OOGridOptions o;
        splitCellCount(cells, o);
        const double product = double(o.ni) * o.nj * o.nk;
        std::printf("%10d %6d %6d %6d %12.0f %10.2e\n", cells, o.ni, o.nj, o.nk, product, product / cells - 1.0);
        EXPECT_NEAR(product / cells, 1.0, 0.15);
        if (cells == 45000) {
            EXPECT_EQ(o.ni, 60);
            EXPECT_EQ(o.nj, 25);
            EXPECT_EQ(o.nk, 30);
        }
    }
    OOGridOptions o;
    EXPECT_THROW(splitCellCount(10, o), std::invalid_argument);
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
    std::printf("default grid %d x %d x %d = %zu cells (%.1f ms): min volume %.3e m^3, skew max %.1f "
                "p95 %.1f mean %.1f deg, max aspect %.0f, wall non-orth max %.1f p95 %.1f mean %.2f deg\n",
                g.ni(), g.nj(), g.nk(), g.cellCount(), ms, q.minVolume, q.maxSkew_deg, q.p95Skew_deg,
                q.meanSkew_deg, q.maxAspect, q.maxWallNonOrthogonality_deg,
                q.p95WallNonOrthogonality_deg, q.meanWallNonOrthogonality_deg);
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
            // (Face centres of a convex hull lie inside it by the sagitta, ~5e-4 m here.)
            const Vec3 n = g.faceArea(2, i, j, 0).normalized();
            if (hull.contains(att.toHull(c + 0.01 * kWigleyLength * n))) ++wrong;
            if (!hull.contains(att.toHull(c - 1e-5 * kWigleyLength * n))) ++wrong;
            if (g.faceArea(2, i, j, g.nk()).dot(g.faceCentre(2, i, j, g.nk()) - og.centre) <= 0.0) ++wrong;
        }
    for (int k = 0; k < g.nk(); ++k)
        for (int i = 0; i < g.ni(); ++i) {
            if (g.faceArea(1, i, g.nj(), k).z() <= 0.0) ++wrong;
            if (g.faceArea(1, i, 0, k).z() >= 0.0) ++wrong;
        }
    EXPECT_EQ(wrong, 0);
    checkGrid(og, hull, att, wavySurface(kWigleyLength), "default grid");
    const BoundaryFit fit = boundaryFit(og, hull, att, wavySurface(kWigleyLength));
    std::printf("free surface: sheet nodes off z = h by %.1e m at most, volume nodes %.3e m under it at "
                "least; hull nodes off the hull by %.1e m\n", fit.surface, -fit.volumeAboveSurface, fit.hull);
}

TEST(OOGrid, WigleySweepCoarse) {
    // The full factorial sweep (216 attitude/surface pairs) on a coarse 24 x 11 x 12 grid.
    sweep(wigley(), kWigleyLength, options(kWigleyLength, 24, 11, 12), false, "Wigley sweep 24x11x12");
}

TEST(OOGrid, WigleySweepDefaultSizeCorners) {
    // The extreme combinations (trim, sinkage and leeway all non-zero) on the default 45k grid.
    sweep(wigley(), kWigleyLength, options(kWigleyLength, 60, 25, 30), true, "Wigley corners 60x25x30");
}

TEST(OOGrid, IaccSweepCoarse) {
    sweep(iacc(), kIaccLength, options(kIaccLength, 24, 11, 12), false, "IACC sweep 24x11x12");
}

TEST(OOGrid, TransfiniteVolumeMapSweeps) {
    // The same checks (positive, closed cells, the quality limits, sheets on z = h, every volume
    // node under it) with the volume nodes mapped by the transfinite interpolation.
    sweep(wigley(), kWigleyLength, transfinite(options(kWigleyLength, 24, 11, 12)), false,
          "Wigley sweep 24x11x12, transfinite");
    sweep(wigley(), kWigleyLength, transfinite(options(kWigleyLength, 60, 25, 30)), true,
          "Wigley corners 60x25x30, transfinite");
    sweep(iacc(), kIaccLength, transfinite(options(kIaccLength, 24, 11, 12)), false, "IACC sweep 24x11x12, transfinite");
}

TEST(OOGrid, TransfiniteVolumeMapKeepsTheEdgesAndTheFirstCells) {
    // The transfinite map moves only the volume nodes inside: the sheet, hull, pole and outer
    // nodes are those of h at the node, bit for bit. Inside, the nodes move only vertically, by
    // less than crest to trough (where the edges are at a crest and h at the node in a trough:
    // the analytic wave runs on under the hull) plus the tangent plane's reach (normalExtent
    // |grad h| / e), and the first node off the hull by a small part of the first cell height
    // (the map is h to first order at the hull).
    const HullSurface hull = wigley();
    const double L = kWigleyLength, a = 0.01 * L;
    OOGridOptions opt = options(L, 60, 25, 30);
    opt.firstCellHeight = 1e-4;
    const Attitude att = attitude(20, 1, 0.01, 3, L);
    const FreeSurfaceHeight h = wavySurface(L, 0.3);
    const OOGrid exact = OOGridGenerator(hull, opt).generate(att, h);
    const OOGrid tfi = OOGridGenerator(hull, transfinite(opt)).generate(att, h);
    const StructuredGrid& e = exact.grid;
    const StructuredGrid& t = tfi.grid;
    double edge = 0.0, inner = 0.0, horizontal = 0.0, first = 0.0;
    for (int k = 0; k <= e.nk(); ++k)
        for (int j = 0; j <= e.nj(); ++j)
            for (int i = 0; i <= e.ni(); ++i) {
                const Vec3 d = t.node(i, j, k) - e.node(i, j, k);
                const bool onEdge = k == 0 || k == e.nk() || j == 0 || j == e.nj() || i == 0 || i == e.ni();
                (onEdge ? edge : inner) = std::max(onEdge ? edge : inner, d.norm());
                horizontal = std::max(horizontal, std::hypot(d.x(), d.y()));
                if (k == 1 && !onEdge)
                    first = std::max(first, std::abs(d.z()) / (e.node(i, j, 1) - e.node(i, j, 0)).norm());
            }
    std::printf("transfinite vs h at the node: edge nodes differ by %.1e m, inner nodes by %.3e m at most "
                "(%.3f wave heights), horizontally %.1e m; first node off the hull by %.2e first cell heights\n",
                edge, inner, inner / a, horizontal, first);
    EXPECT_EQ(edge, 0.0);
    EXPECT_EQ(horizontal, 0.0);
    EXPECT_LT(inner, 2.0 * a + opt.normalExtent * L * (2.0 * kPi / (0.5 * L)) * a / std::exp(1.0));
    EXPECT_LT(first, 0.05);
}

TEST(OOGrid, VolumeMapsKeepTheFirstGirthRowWhereTheSurfaceFallsAwayFromTheHull) {
    // The tank's surface, as SheetHeightField gives it: inside the waterplane the waterline's
    // height, outside a trough that falls 0.01 L within 0.003 L of the hull (the shape, not the
    // depth, of the one the CFD forced roll met). h at the node keeps every node under the
    // surface at its own (x, y). The transfinite map's hull term extrapolates tangent planes of h
    // over normalExtent; with the waterline node's own slope (a central difference, half inside
    // the waterplane, steep here) against the flat one of the node under it, their difference
    // lifted the first girth row out through the sheet 0.1-0.2 L off the hull: cell (15, 0, 7)
    // folded. Both maps must leave the first row its share of the girth.
    const double L = kIaccLength;
    const HullSurface hull = iacc();
    const OOGridOptions opt = options(L, 30, 12, 16);
    const OOGrid upright = OOGridGenerator(hull, opt).generate(attitude(0, 0, 0, 0, L), flatSurface());
    std::vector<double> xs, halfBreadths;  // the upright waterline, aft to fore
    for (int i = opt.ni; i >= 0; --i) {
        xs.push_back(upright.grid.node(i, 0, 0).x());
        halfBreadths.push_back(std::abs(upright.grid.node(i, 0, 0).y()));
    }
    ASSERT_LT(xs.front(), xs.back());
    auto halfBreadth = [&](double x) {
        if (!(x > xs.front() && x < xs.back())) return 0.0;
        const std::size_t n = std::size_t(std::upper_bound(xs.begin(), xs.end(), x) - xs.begin());
        const double t = (x - xs[n - 1]) / (xs[n] - xs[n - 1]);
        return (1.0 - t) * halfBreadths[n - 1] + t * halfBreadths[n];
    };
    const double waterline = -0.004 * L, trough = 0.01 * L, width = 0.003 * L;
    const FreeSurfaceHeight h = [&](double x, double y) {
        const double off = std::abs(y) - halfBreadth(x);
        return off <= 0.0 ? waterline : waterline - trough * (1.0 - std::exp(-off / width));
    };
    // The smallest volume ratio of a cell next to a sheet to the cell inside it (0: folded).
    auto firstRowRatio = [&](const OOGridOptions& o) {
        try {
            const StructuredGrid g = OOGridGenerator(hull, o).generate(attitude(1, 0, 0, 0, L), h).grid;
            double ratio = std::numeric_limits<double>::infinity();
            for (int k = 0; k < g.nk(); ++k)
                for (int i = 0; i < g.ni(); ++i)
                    for (const auto& [row, inner] : {std::pair{0, 1}, std::pair{g.nj() - 1, g.nj() - 2}})
                        ratio = std::min(ratio, g.volume(i, row, k) / g.volume(i, inner, k));
            return ratio;
        } catch (const std::runtime_error& e) {
            std::printf("%s: %s\n", mapName(o), e.what());
            return 0.0;
        }
    };
    const double atNode = firstRowRatio(opt), tfi = firstRowRatio(transfinite(opt));
    std::printf("IACC 30x12x16 at 1 deg heel, a 0.01 L trough next to the hull: first girth row / second "
                "row volume at least %.3f with h at the node, %.3f with the transfinite map\n",
                atNode, tfi);
    EXPECT_GT(atNode, 0.25);
    EXPECT_GT(tfi, 0.25);
}

TEST(OOGrid, IaccSweepDefaultSizeCorners) {
    sweep(iacc(), kIaccLength, options(kIaccLength, 60, 25, 30), true, "IACC corners 60x25x30");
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

TEST(OOGrid, DisplacedVolumeMatchesHydrostaticsWhenHeeled) {
    // The hull faces of the default grid enclose (with the plane z = 0) the displaced volume that
    // Hydrostatics integrates from the same hull surface, heeled and trimmed.
    struct Case {
        const char* name;
        HullSurface hull;
        double length;
        Attitude att;
    };
    const Case cases[] = {
        {"Wigley heel 20 trim 1", wigley(), kWigleyLength, attitude(20, 1, 0.005, 0, kWigleyLength)},
        {"IACC upright", iacc(), kIaccLength, attitude(0, 0, 0, 0, kIaccLength)},
        {"IACC heel 20 trim -1", iacc(), kIaccLength, attitude(20, -1, 0.0, 0, kIaccLength)},
    };
    for (const Case& c : cases) {
        const OOGrid og = OOGridGenerator(c.hull, options(c.length, 60, 25, 30)).generate(c.att, flatSurface());
        const double hydro = Hydrostatics(c.hull).compute(c.att, Vec3::Zero()).volume_m3;
        const double grid = gridDisplacedVolume(og);
        const double R = og.outerRadius;
        const double domainErr = std::abs(totalVolume(og.grid) - (2.0 / 3.0 * kPi * R * R * R - hydro)) /
                                 (2.0 / 3.0 * kPi * R * R * R - hydro);
        std::printf("%-22s displaced volume: grid %.6e m^3, Hydrostatics %.6e m^3, rel diff %.2e; "
                    "domain volume rel error %.2e\n", c.name, grid, hydro, std::abs(grid / hydro - 1.0), domainErr);
        EXPECT_LT(std::abs(grid / hydro - 1.0), 1e-2) << c.name;
        EXPECT_LT(domainErr, 1e-3) << c.name;
    }
}

TEST(OOGrid, RegenerationInPlaceEqualsFresh) {
    // The time-stepping path reuses the storage of an older grid; every node is rewritten.
    const HullSurface hull = wigley();
    const OOGridGenerator gen(hull, options(kWigleyLength, 20, 9, 8));
    OOGrid reused = gen.generate(attitude(0, 0, 0, 0, kWigleyLength), flatSurface());
    const Attitude att = attitude(25, -1, 0.01, 4, kWigleyLength);
    gen.generate(att, wavySurface(kWigleyLength, 0.4), reused);
    const OOGrid fresh = gen.generate(att, wavySurface(kWigleyLength, 0.4));
    double worst = 0.0;
    for (std::size_t n = 0; n < fresh.grid.nodeCount(); ++n)
        worst = std::max(worst, (reused.grid.nodes()[n] - fresh.grid.nodes()[n]).norm());
    std::printf("in place vs fresh: largest node difference %.1e m\n", worst);
    EXPECT_EQ(worst, 0.0);
    EXPECT_EQ(reused.grid.volumes(), fresh.grid.volumes());
}

TEST(OOGrid, SurfaceHeightRangeGivesTheSameGrid) {
    // The waterline search's shortcut with the surface's bounds changes nothing in the grid.
    const HullSurface hull = wigley();
    const OOGridGenerator gen(hull, options(kWigleyLength, 40, 17, 20));
    const Attitude att = attitude(20, 1, 0.01, 3, kWigleyLength);
    const FreeSurfaceHeight h = wavySurface(kWigleyLength, 0.3);
    const OOGrid plain = gen.generate(att, h);
    const OOGrid bounded = gen.generate(att, h, SurfaceHeightRange{-0.01 * kWigleyLength, 0.01 * kWigleyLength});
    double worst = 0.0;
    for (std::size_t n = 0; n < plain.grid.nodeCount(); ++n)
        worst = std::max(worst, (bounded.grid.nodes()[n] - plain.grid.nodes()[n]).norm());
    std::printf("with vs without the surface height range: largest node difference %.1e m\n", worst);
    EXPECT_EQ(worst, 0.0);
}

TEST(OOGrid, SameGridOnOneAndTwoThreads) {
    // The stations, lines and waterline sections are shared out between the cores; each node's
    // value does not depend on which core computes it.
    const HullSurface hull = wigley();
    const Attitude att = attitude(20, 1, 0.01, 3, kWigleyLength);
    const FreeSurfaceHeight h = wavySurface(kWigleyLength, 0.3);
    const SurfaceHeightRange range{-0.01 * kWigleyLength, 0.01 * kWigleyLength};
    const int threads = omp_get_max_threads();
    for (const OOGridOptions& opt : {options(kWigleyLength, 60, 25, 30), transfinite(options(kWigleyLength, 60, 25, 30))}) {
        const OOGridGenerator gen(hull, opt);
        omp_set_num_threads(1);
        const OOGrid one = gen.generate(att, h, range);
        omp_set_num_threads(2);
        const OOGrid two = gen.generate(att, h, range);
        omp_set_num_threads(threads);
        std::size_t differ = 0;
        for (std::size_t n = 0; n < one.grid.nodeCount(); ++n) differ += one.grid.nodes()[n] != two.grid.nodes()[n];
        std::printf("%s: %zu of %zu nodes differ between 1 and 2 threads\n", mapName(opt), differ, one.grid.nodeCount());
        EXPECT_EQ(differ, 0u);
        EXPECT_EQ(one.grid.volumes(), two.grid.volumes());
    }
}

TEST(OOGrid, NondimensionalGridIsTheSiGridOverL) {
    const HullSurface hull = wigley();
    OOGridOptions opt = options(kWigleyLength, 20, 9, 8);
    const Attitude att = attitude(10, 0, 0, 0, kWigleyLength);
    const OOGrid si = OOGridGenerator(hull, opt).generate(att, wavySurface(kWigleyLength));
    opt.nondimensional = true;
    const OOGrid nd = OOGridGenerator(hull, opt).generate(att, wavySurface(kWigleyLength));
    double worst = 0.0;
    for (std::size_t n = 0; n < si.grid.nodeCount(); ++n)
        worst = std::max(worst, (nd.grid.nodes()[n] - si.grid.nodes()[n] / kWigleyLength).norm());
    std::printf("non-dimensional grid: largest |x/L - x_nd| = %.1e, R/L = %.3f\n", worst, nd.outerRadius);
    EXPECT_LT(worst, 1e-14);
    EXPECT_NEAR(nd.outerRadius, opt.outerRadius, 1e-14);
}

TEST(OOGrid, GeometricConservationWhileRolling) {
    // Heel rising at 30 deg per unit time with a travelling wave: every cell's volume change is
    // the sum of its faces' swept volumes, to round-off.
    const HullSurface hull = wigley();
    const double L = kWigleyLength, dt = 0.05;
    for (const OOGridOptions& opt : {options(L, 40, 17, 20), transfinite(options(L, 40, 17, 20))}) {
    const OOGridGenerator gen(hull, opt);
    OOGrid before = gen.generate(attitude(0, 0, 0, 0, L), wavySurface(L, 0.0));
    double worst = 0.0, worstAbs = 0.0, poleSwept = 0.0, maxMove = 0.0;
    for (int step = 1; step <= 20; ++step) {
        const double t = step * dt;
        const OOGrid after = gen.generate(attitude(30.0 * t, 0, 0, 0, L), wavySurface(L, t));
        const GridNodeMotion m = gridMotion(before.grid, after.grid, dt);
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
    std::printf("GCL over 20 steps (heel 0 -> 30 deg, moving wave, %s): max |dV - sum swept| / (V0 + V1) "
                "= %.2e (absolute %.2e m^3); pole faces' swept volume %.1e; node velocity round trip "
                "%.1e m\n",
                mapName(opt), worst, worstAbs, poleSwept, maxMove);
    EXPECT_LT(worst, 1e-11);
    EXPECT_EQ(poleSwept, 0.0);
    EXPECT_LT(maxMove, 1e-13);
    }
}

TEST(OOGrid, NodesMoveInProportionToTheAttitudeChange) {
    // Continuity in the attitude and the free surface: the largest node displacement per unit
    // change tends to a finite derivative (no index jumps or re-ordering).
    const HullSurface hull = wigley();
    const double L = kWigleyLength;
    for (const OOGridOptions& opt : {options(L, 40, 17, 20), transfinite(options(L, 40, 17, 20))}) {
    const OOGridGenerator gen(hull, opt);
    const OOGrid base = gen.generate(attitude(20, 1, 0.01, 2, L), wavySurface(L, 0.2));
    auto maxShift = [&](const OOGrid& other) {
        double d = 0.0;
        for (std::size_t n = 0; n < base.grid.nodeCount(); ++n)
            d = std::max(d, (other.grid.nodes()[n] - base.grid.nodes()[n]).norm());
        return d;
    };
    std::printf("%s:\n%12s %10s %16s %16s %16s\n", mapName(opt), "perturbation", "delta", "heel: dx/(L d)",
                "trim: dx/(L d)", "wave t: dx/(L d)");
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
        const OOGrid og = OOGridGenerator(hull, opt).generate(attitude(0, 0, 0, 0, L), flatSurface());
        const StructuredGrid& g = og.grid;
        double worst = 0.0, worstAngle = 0.0;
        for (int j = 0; j <= g.nj(); ++j)
            for (int i = 1; i < g.ni(); ++i) {
                const double height = (g.node(i, j, 1) - g.node(i, j, 0)).norm();
                worst = std::max(worst, std::abs(height / (first * L) - 1.0));
            }
        // Where the hull is smooth (the neighbours' normals within 10 deg), away from the
        // waterline and the ends, the first k edge is along the hull normal.
        const PlacedHull placed{&hull, attitude(0, 0, 0, 0, L)};
        auto hullNormal = [&](int i, int j) {
            const HullPoint& p = og.hullNodes[i + std::size_t(g.ni() + 1) * j];
            return placed.normal(p.xs, p.theta);
        };
        int smooth = 0;
        for (int j = opt.waterlineBlendCells; j <= g.nj() - opt.waterlineBlendCells; ++j)
            for (int i = g.ni() / 4; i <= 3 * g.ni() / 4; ++i) {
                const Vec3 n = hullNormal(i, j);
                bool isSmooth = true;
                for (const auto& [a, b] : {std::pair{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}})
                    isSmooth = isSmooth && n.dot(hullNormal(a, b)) > std::cos(degToRad(10.0));
                if (!isSmooth) continue;
                ++smooth;
                const Vec3 e = (g.node(i, j, 1) - g.node(i, j, 0)).normalized();
                worstAngle = std::max(worstAngle, radToDeg(std::acos(std::clamp(n.dot(e), -1.0, 1.0))));
            }
        EXPECT_GT(smooth, g.ni() * g.nj() / 8);
        std::printf("first cell %.0e L: worst relative height error %.3e; worst angle to the hull "
                    "normal (smooth mid-body, %d nodes) %.2f deg\n", first, worst, smooth, worstAngle);
        EXPECT_LT(worst, 0.02);
        EXPECT_LT(worstAngle, 8.0);  // the direction smoothing turns them by a few degrees
    }
}

TEST(OOGrid, NominalWallDistancesAreTheNodesDistancesFromTheHull) {
    // wallNormalNodeDistances on a line of the outer radius, which the towing tank turns into
    // y+ for its implicit wall-normal convection, against the generated grid: on the mid-body,
    // where the lines leave along the normal, every node within 0.02 L of the hull. The lines'
    // lengths differ from R by up to the hull's half-beam and the outer sphere's offset, which
    // changes their stretching by a few per cent (the y+ criterion needs no more); each line's
    // own length leaves the departure's curvature.
    const HullSurface hull = wigley();
    const double L = kWigleyLength;
    OOGridOptions opt = options(L, 40, 17, 20);
    opt.firstCellHeight = 2e-5;
    opt.nondimensional = true;
    const std::vector<double> nominal = wallNormalNodeDistances(opt, opt.outerRadius);
    ASSERT_EQ(nominal.size(), std::size_t(opt.nk + 1));
    EXPECT_DOUBLE_EQ(nominal[1], opt.firstCellHeight);
    EXPECT_DOUBLE_EQ(nominal[opt.nk], opt.outerRadius);
    const StructuredGrid& g = OOGridGenerator(hull, opt).generate(attitude(0, 0, 0, 0, L), flatSurface()).grid;
    double worst = 0.0, worstOwn = 0.0;
    int compared = 0;
    for (int j = opt.waterlineBlendCells; j <= g.nj() - opt.waterlineBlendCells; ++j)
        for (int i = g.ni() / 4; i <= 3 * g.ni() / 4; ++i) {
            const std::vector<double> own = wallNormalNodeDistances(opt, (g.node(i, j, g.nk()) - g.node(i, j, 0)).norm());
            for (int k = 1; k <= g.nk() && nominal[k] < 0.02; ++k, ++compared) {
                const double d = (g.node(i, j, k) - g.node(i, j, 0)).norm();
                worst = std::max(worst, std::abs(d / nominal[k] - 1.0));
                worstOwn = std::max(worstOwn, std::abs(d / own[k] - 1.0));
            }
        }
    std::printf("nominal wall distances 0 .. 0.02 L (%d nodes): worst relative difference %.3e (%.3e on "
                "each line's own length)\n", compared, worst, worstOwn);
    EXPECT_GT(compared, 5 * (g.ni() / 2) * (g.nj() - 2 * opt.waterlineBlendCells));
    EXPECT_LT(worst, 0.1);
    EXPECT_LT(worstOwn, 0.04);
    EXPECT_THROW(wallNormalNodeDistances(opt, 1e-6), std::invalid_argument);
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
    // The yacht trimmed 2 deg by the bow and sunk 0.02 L wets the blunt face that ends its bow.
    {
        const HullSurface yacht = iacc();
        std::string message;
        try {
            OOGridGenerator(yacht, options(kIaccLength, 30, 13, 15))
                .generate(attitude(0, 2, 0.02, 0, kIaccLength), flatSurface());
        } catch (const std::runtime_error& e) {
            message = e.what();
        }
        std::printf("IACC bow face under water: \"%s\"\n", message.c_str());
        EXPECT_NE(message.find("fore end face of the hull"), std::string::npos);
    }
    OOGridOptions bad = options(L, 30, 13, 15);
    bad.referenceLength_m = 0.0;
    EXPECT_THROW(OOGridGenerator(hull, bad), std::invalid_argument);
}
