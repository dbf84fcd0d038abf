#include "solver/grid/StructuredGrid.hpp"

#include <stdexcept>

namespace sailtank {

Vec3 quadArea(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    return 0.5 * (c - a).cross(d - b);
}

double quadVolumeFlux(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    const Vec3 centre = 0.25 * (a + b + c + d);
    return centre.dot(quadArea(a, b, c, d)) / 3.0;
}

namespace {

// Local corner (a, b, c) -> slot in an 8-node array.
constexpr int corner(int a, int b, int c) { return a + 2 * b + 4 * c; }

// The face of a hexahedron normal to local direction d at side s (0 or 1), in the cyclic order
// (b, c) = the two directions after d, so that its area vector points along +d.
std::array<int, 4> hexFace(int d, int s) {
    std::array<int, 4> out{};
    const int order[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int n = 0; n < 4; ++n) {
        int idx[3];
        idx[d] = s;
        idx[(d + 1) % 3] = order[n][0];
        idx[(d + 2) % 3] = order[n][1];
        out[n] = corner(idx[0], idx[1], idx[2]);
    }
    return out;
}

}  // namespace

double hexahedronVolume(const std::array<Vec3, 8>& h) {
    double v = 0.0;
    for (int d = 0; d < 3; ++d) {
        const auto hi = hexFace(d, 1);
        const auto lo = hexFace(d, 0);
        v += quadVolumeFlux(h[hi[0]], h[hi[1]], h[hi[2]], h[hi[3]]);
        v -= quadVolumeFlux(h[lo[0]], h[lo[1]], h[lo[2]], h[lo[3]]);
    }
    return v;
}

StructuredGrid::StructuredGrid(int ni, int nj, int nk) : ni_(ni), nj_(nj), nk_(nk) {
    if (ni < 1 || nj < 1 || nk < 1) throw std::invalid_argument("StructuredGrid: sizes must be >= 1");
    nodes_.assign(std::size_t(ni + 1) * (nj + 1) * (nk + 1), Vec3::Zero());
}

std::size_t StructuredGrid::faceCount(int d) const {
    const int n[3] = {ni_, nj_, nk_};
    std::size_t count = 1;
    for (int e = 0; e < 3; ++e) count *= std::size_t(e == d ? n[e] + 1 : n[e]);
    return count;
}

std::size_t StructuredGrid::faceIndex(int d, int i, int j, int k) const {
    const int n0 = d == 0 ? ni_ + 1 : ni_;
    const int n1 = d == 1 ? nj_ + 1 : nj_;
    return std::size_t(i) + std::size_t(n0) * (std::size_t(j) + std::size_t(n1) * k);
}

std::array<Vec3, 4> StructuredGrid::faceNodes(int d, int i, int j, int k) const {
    std::array<Vec3, 4> out;
    const int order[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int n = 0; n < 4; ++n) {
        int idx[3] = {i, j, k};
        idx[(d + 1) % 3] += order[n][0];
        idx[(d + 2) % 3] += order[n][1];
        out[n] = node(idx[0], idx[1], idx[2]);
    }
    return out;
}

Vec3 StructuredGrid::faceCentre(int d, int i, int j, int k) const {
    const auto q = faceNodes(d, i, j, k);
    return 0.25 * (q[0] + q[1] + q[2] + q[3]);
}

void StructuredGrid::computeMetrics() {
    std::array<std::vector<double>, 3> phi;
    for (int d = 0; d < 3; ++d) {
        faceArea_[d].assign(faceCount(d), Vec3::Zero());
        phi[d].assign(faceCount(d), 0.0);
        const int n0 = d == 0 ? ni_ + 1 : ni_;
        const int n1 = d == 1 ? nj_ + 1 : nj_;
        const int n2 = d == 2 ? nk_ + 1 : nk_;
#pragma omp parallel for collapse(2) schedule(static)
        for (int k = 0; k < n2; ++k)
            for (int j = 0; j < n1; ++j)
                for (int i = 0; i < n0; ++i) {
                    const auto q = faceNodes(d, i, j, k);
                    const std::size_t f = faceIndex(d, i, j, k);
                    faceArea_[d][f] = quadArea(q[0], q[1], q[2], q[3]);
                    phi[d][f] = quadVolumeFlux(q[0], q[1], q[2], q[3]);
                }
    }
    volume_.assign(cellCount(), 0.0);
    centre_.assign(cellCount(), Vec3::Zero());
#pragma omp parallel for collapse(2) schedule(static)
    for (int k = 0; k < nk_; ++k)
        for (int j = 0; j < nj_; ++j)
            for (int i = 0; i < ni_; ++i) {
                const std::size_t c = cellIndex(i, j, k);
                volume_[c] = phi[0][faceIndex(0, i + 1, j, k)] - phi[0][faceIndex(0, i, j, k)] +
                             phi[1][faceIndex(1, i, j + 1, k)] - phi[1][faceIndex(1, i, j, k)] +
                             phi[2][faceIndex(2, i, j, k + 1)] - phi[2][faceIndex(2, i, j, k)];
                Vec3 sum = Vec3::Zero();
                for (int a = 0; a < 2; ++a)
                    for (int b = 0; b < 2; ++b)
                        for (int e = 0; e < 2; ++e) sum += node(i + a, j + b, k + e);
                centre_[c] = sum / 8.0;
            }
}

std::array<std::vector<double>, 3> sweptVolumes(const StructuredGrid& before,
                                               const StructuredGrid& after) {
    if (before.ni() != after.ni() || before.nj() != after.nj() || before.nk() != after.nk())
        throw std::invalid_argument("sweptVolumes: grids differ in size");
    std::array<std::vector<double>, 3> swept;
    for (int d = 0; d < 3; ++d) {
        swept[d].assign(before.faceCount(d), 0.0);
        const int n0 = d == 0 ? before.ni() + 1 : before.ni();
        const int n1 = d == 1 ? before.nj() + 1 : before.nj();
        const int n2 = d == 2 ? before.nk() + 1 : before.nk();
#pragma omp parallel for collapse(2) schedule(static)
        for (int k = 0; k < n2; ++k)
            for (int j = 0; j < n1; ++j)
                for (int i = 0; i < n0; ++i) {
                    // The swept hexahedron: old face at local index 0 of direction d, new face at 1.
                    // Local direction 0 is the sweep, 1 and 2 follow the face's cyclic order.
                    const auto q0 = before.faceNodes(d, i, j, k);
                    const auto q1 = after.faceNodes(d, i, j, k);
                    std::array<Vec3, 8> h;
                    h[corner(0, 0, 0)] = q0[0];
                    h[corner(0, 1, 0)] = q0[1];
                    h[corner(0, 1, 1)] = q0[2];
                    h[corner(0, 0, 1)] = q0[3];
                    h[corner(1, 0, 0)] = q1[0];
                    h[corner(1, 1, 0)] = q1[1];
                    h[corner(1, 1, 1)] = q1[2];
                    h[corner(1, 0, 1)] = q1[3];
                    swept[d][before.faceIndex(d, i, j, k)] = hexahedronVolume(h);
                }
    }
    return swept;
}

}  // namespace sailtank
