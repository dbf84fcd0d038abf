// Metrics of StructuredGrid: exact volumes of boxes and sheared boxes, closed cells, and the
// discrete geometric conservation law for an arbitrary node motion, the exact swept volumes of a
// translation, and the same swept volumes from stored and from recomputed face fluxes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "solver/grid/StructuredGrid.hpp"

using namespace sailtank;

namespace {

StructuredGrid distortedBox(int n, double amplitude, double phase) {
    StructuredGrid g(n, n + 1, n + 2);
    for (int k = 0; k <= g.nk(); ++k)
        for (int j = 0; j <= g.nj(); ++j)
            for (int i = 0; i <= g.ni(); ++i) {
                const double x = double(i) / g.ni(), y = double(j) / g.nj(), z = double(k) / g.nk();
                const double s = amplitude * std::sin(2 * kPi * x + phase) * std::sin(2 * kPi * y) *
                                 std::sin(2 * kPi * z);
                g.node(i, j, k) = Vec3(x + s, y + 0.7 * s, z - 0.5 * s);
            }
    g.computeMetrics();
    return g;
}

}  // namespace

TEST(StructuredGrid, BoxVolumesAreExact) {
    StructuredGrid g(3, 4, 5);
    for (int k = 0; k <= 5; ++k)
        for (int j = 0; j <= 4; ++j)
            for (int i = 0; i <= 3; ++i) g.node(i, j, k) = Vec3(0.5 * i, 0.25 * j + 0.1 * i, 0.2 * k);
    g.computeMetrics();
    double total = 0.0;
    for (double v : g.volumes()) {
        EXPECT_NEAR(v, 0.5 * 0.25 * 0.2, 1e-15);
        total += v;
    }
    std::printf("sheared box: total volume %.15f, expected %.15f\n", total, 1.5 * 1.0 * 1.0);
    EXPECT_NEAR(total, 1.5, 1e-13);
    // Face i of a sheared box: area vector normal to the (y,z)-plane cross-section of the shear.
    EXPECT_NEAR(g.faceArea(0, 1, 1, 1).x(), 0.25 * 0.2, 1e-15);
}

TEST(StructuredGrid, CellsAreClosedOnDistortedGrid) {
    const StructuredGrid g = distortedBox(6, 0.03, 0.3);
    double worst = 0.0;
    for (int k = 0; k < g.nk(); ++k)
        for (int j = 0; j < g.nj(); ++j)
            for (int i = 0; i < g.ni(); ++i) {
                const Vec3 sum = g.faceArea(0, i + 1, j, k) - g.faceArea(0, i, j, k) +
                                 g.faceArea(1, i, j + 1, k) - g.faceArea(1, i, j, k) +
                                 g.faceArea(2, i, j, k + 1) - g.faceArea(2, i, j, k);
                const double scale = g.faceArea(0, i, j, k).norm();
                worst = std::max(worst, sum.norm() / scale);
                EXPECT_GT(g.volume(i, j, k), 0.0);
            }
    std::printf("largest |sum of face areas| / |face area|: %.3e (limit 1e-12)\n", worst);
    EXPECT_LT(worst, 1e-12);
}

TEST(StructuredGrid, SweptVolumesSatisfyGeometricConservation) {
    const StructuredGrid a = distortedBox(5, 0.03, 0.0);
    StructuredGrid b = distortedBox(5, 0.04, 0.9);
    // Add a rigid rotation and a random jitter: the identity must hold for any motion.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> jitter(-0.005, 0.005);
    const Mat3 r = eulerRotation(0.2, -0.1, 0.3);
    for (auto& x : b.nodes()) x = r * x + Vec3(jitter(rng), jitter(rng), jitter(rng));
    b.computeMetrics();
    const auto swept = sweptVolumes(a, b);
    double worst = 0.0;
    for (int k = 0; k < a.nk(); ++k)
        for (int j = 0; j < a.nj(); ++j)
            for (int i = 0; i < a.ni(); ++i) {
                const double sum = swept[0][a.faceIndex(0, i + 1, j, k)] - swept[0][a.faceIndex(0, i, j, k)] +
                                   swept[1][a.faceIndex(1, i, j + 1, k)] - swept[1][a.faceIndex(1, i, j, k)] +
                                   swept[2][a.faceIndex(2, i, j, k + 1)] - swept[2][a.faceIndex(2, i, j, k)];
                const double change = b.volume(i, j, k) - a.volume(i, j, k);
                worst = std::max(worst, std::abs(sum - change) / a.volume(i, j, k));
            }
    std::printf("largest |dV - sum swept| / V: %.3e (limit 1e-12)\n", worst);
    EXPECT_LT(worst, 1e-12);
}

TEST(StructuredGrid, TranslationSweepsFaceTimesDistance) {
    StructuredGrid a(1, 1, 1);
    for (int k = 0; k <= 1; ++k)
        for (int j = 0; j <= 1; ++j)
            for (int i = 0; i <= 1; ++i) a.node(i, j, k) = Vec3(i, j, k);
    StructuredGrid b = a;
    for (auto& x : b.nodes()) x += Vec3(0.3, 0.0, 0.0);
    const auto swept = sweptVolumes(a, b);
    EXPECT_NEAR(swept[0][a.faceIndex(0, 0, 0, 0)], 0.3, 1e-15);
    EXPECT_NEAR(swept[1][a.faceIndex(1, 0, 0, 0)], 0.0, 1e-15);
}

TEST(StructuredGrid, TranslatedDistortedGridSweepsEveryFaceAreaTimesDistance) {
    // A rigid translation by t sweeps every face, of any direction and shape, through S . t: the
    // swept hexahedron's volume phi(new) - phi(old) plus its four edge sweeps, exactly so for the
    // bilinear faces' diagonal area vector S.
    const StructuredGrid a = distortedBox(4, 0.04, 0.3);
    StructuredGrid b = a;
    const Vec3 t(0.013, -0.007, 0.021);
    for (auto& x : b.nodes()) x += t;
    b.computeMetrics();
    const auto swept = sweptVolumes(a, b);
    double worst = 0.0, largest = 0.0;
    for (int d = 0; d < 3; ++d)
        for (std::size_t f = 0; f < a.faceCount(d); ++f) {
            const double exact = a.faceAreas(d)[f].dot(t);
            worst = std::max(worst, std::abs(swept[d][f] - exact));
            largest = std::max(largest, std::abs(exact));
        }
    std::printf("translation: largest |swept - S.t| %.3e over faces with |S.t| up to %.3e (limit 1e-15)\n", worst,
                largest);
    EXPECT_LT(worst, 1e-15);
}

TEST(StructuredGrid, SweptVolumesOfGridsWithAndWithoutMetricsAgree) {
    // sweptVolumes takes the face fluxes phi that computeMetrics stored, or computes them from
    // the nodes of a grid without metrics: the two must be the same numbers.
    const StructuredGrid a = distortedBox(5, 0.03, 0.0);
    const StructuredGrid b = distortedBox(5, 0.05, 0.7);
    StructuredGrid aBare(a.ni(), a.nj(), a.nk()), bBare(b.ni(), b.nj(), b.nk());
    aBare.nodes() = a.nodes();
    bBare.nodes() = b.nodes();
    const auto stored = sweptVolumes(a, b);
    double worst = 0.0, largest = 0.0;
    for (const auto& other : {sweptVolumes(aBare, bBare), sweptVolumes(a, bBare), sweptVolumes(aBare, b)})
        for (int d = 0; d < 3; ++d)
            for (std::size_t f = 0; f < a.faceCount(d); ++f) {
                worst = std::max(worst, std::abs(other[d][f] - stored[d][f]));
                largest = std::max(largest, std::abs(stored[d][f]));
            }
    std::printf("swept volumes, stored vs recomputed face fluxes: largest difference %.3e (swept up to %.3e)\n",
                worst, largest);
    EXPECT_EQ(worst, 0.0);
    EXPECT_GT(largest, 1e-4);  // the grids do move
}
