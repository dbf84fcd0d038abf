// Metrics of StructuredGrid: exact volumes of boxes and sheared boxes, closed cells, and the
// discrete geometric conservation law for an arbitrary node motion.
#include <gtest/gtest.h>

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
