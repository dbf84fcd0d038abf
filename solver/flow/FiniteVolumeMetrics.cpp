#include "solver/flow/FiniteVolumeMetrics.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sailtank {

std::array<int, 3> boundaryFaceIndex(const PaddedLayout& L, int d, int s, int a, int b) {
    std::array<int, 3> f{};
    f[d] = s == 0 ? 0 : L.n(d);
    f[(d + 1) % 3] = a;
    f[(d + 2) % 3] = b;
    return f;
}

FiniteVolumeMetrics::FiniteVolumeMetrics(const StructuredGrid& grid, const std::array<bool, 3>& periodic)
    : grid_(&grid), layout_(grid.ni(), grid.nj(), grid.nk()), periodic_(periodic) {
    if (grid.volumes().size() != grid.cellCount())
        throw std::invalid_argument("FiniteVolumeMetrics: grid metrics not computed (computeMetrics)");
    const PaddedLayout& L = layout_;
    const bool parallelWorth = L.cellCount() >= kParallelMinimum;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    centres_.assign(L.count(), Vec3(nan, nan, nan));
    for (int k = 0; k < L.n(2); ++k)
        for (int j = 0; j < L.n(1); ++j)
            for (int i = 0; i < L.n(0); ++i) centres_[L(i, j, k)] = grid.centre(i, j, k);

    // Dummy centres: mirrored at the boundary face centre, or shifted by the seam's offset.
    auto faceCentreAt = [&](int d, int s, int a, int b) {
        const auto f = boundaryFaceIndex(L, d, s, a, b);
        return grid.faceCentre(d, f[0], f[1], f[2]);
    };
    const auto geometry = buildGhostMaps<double, Vec3>(
        L, periodic_,
        [&](int d, int s, const std::array<int, 3>& cell, int a, int b, GhostLink<double, Vec3>& link) {
            link.add(L(cell), -1.0);
            link.offset = 2.0 * faceCentreAt(d, s, a, b);
        },
        [&](int d, int s, int a, int b) -> Vec3 { return faceCentreAt(d, s, a, b) - faceCentreAt(d, 1 - s, a, b); });
    geometry.apply(centres_);

    for (int d = 0; d < 3; ++d) {
        faceMetric_[d].assign(grid.faceCount(d), Mat3::Zero());
        faceAlpha_[d].assign(grid.faceCount(d), Vec3::Zero());
        const int n0 = L.n(0) + (d == 0), n1 = L.n(1) + (d == 1), n2 = L.n(2) + (d == 2);
        const auto& areas = grid.faceAreas(d);
#pragma omp parallel for collapse(2) schedule(static) if (parallelWorth)
        for (int k = 0; k < n2; ++k)
            for (int j = 0; j < n1; ++j)
                for (int i = 0; i < n0; ++i) {
                    const std::size_t f = grid.faceIndex(d, i, j, k);
                    // A degenerate face (the O-O grid's pole lines) carries no flux: its metric
                    // stays zero rather than the inverse of a singular cell-to-cell Jacobian.
                    if (areas[f].squaredNorm() == 0.0) continue;
                    const auto fc = faceCells(d, i, j, k);
                    const auto dx = faceDifferences(d, fc, centres_);
                    Mat3 J;
                    for (int m = 0; m < 3; ++m) J.col(m) = dx[m];
                    const Mat3 inv = J.inverse();
                    faceMetric_[d][f] = inv.transpose();
                    faceAlpha_[d][f] = inv * areas[f];
                }
        for (const Mat3& m : faceMetric_[d])
            if (!m.allFinite())
                throw std::invalid_argument("FiniteVolumeMetrics: singular face metric in direction " +
                                            std::to_string(d) + " (degenerate cells next to a face)");
    }
    cellMetric_.assign(grid.cellCount(), Mat3::Zero());
#pragma omp parallel for collapse(2) schedule(static) if (parallelWorth)
    for (int k = 0; k < L.n(2); ++k)
        for (int j = 0; j < L.n(1); ++j)
            for (int i = 0; i < L.n(0); ++i) {
                const auto dx = cellDifferences(i, j, k, centres_);
                Mat3 J;
                for (int m = 0; m < 3; ++m) J.col(m) = dx[m];
                cellMetric_[grid.cellIndex(i, j, k)] = J.inverse().transpose();
            }
}

}  // namespace sailtank
