#include "solver/grid/StructuredGrid.hpp"

#include <stdexcept>

namespace sailtank {

Vec3 quadArea(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    return 0.5 * (c - a).cross(d - b);
}

double quadVolumeFlux(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& area) {
    const Vec3 centre = 0.25 * (a + b + c + d);
    return centre.dot(area) / 3.0;
}

double quadVolumeFlux(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    return quadVolumeFlux(a, b, c, d, quadArea(a, b, c, d));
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

namespace {

// Node index strides along i, j, k.
std::array<std::size_t, 3> nodeStrides(const StructuredGrid& g) {
    return {1, std::size_t(g.ni() + 1), std::size_t(g.ni() + 1) * std::size_t(g.nj() + 1)};
}

// Calls f(k, j) for the rows [0, n2) x [0, n1) as an OpenMP worksharing loop without a barrier
// at its end: inside a parallel region each thread runs its static share (a fixed one, so the
// results do not depend on the thread count), outside one all of them.
template <class F>
void forEachRow(int n2, int n1, F&& f) {
#pragma omp for collapse(2) schedule(static) nowait
    for (int k = 0; k < n2; ++k)
        for (int j = 0; j < n1; ++j) f(k, j);
}

// Calls f(face index, node index of the face's first node) for every face of direction d, as
// forEachRow.
template <class F>
void forEachFaceOf(const StructuredGrid& g, int d, F&& f) {
    forEachRow(g.nk() + (d == 2), g.nj() + (d == 1), [&](int k, int j) {
        std::size_t face = g.faceIndex(d, 0, j, k), node = g.nodeIndex(0, j, k);
        for (int i = 0; i < g.ni() + (d == 0); ++i, ++face, ++node) f(face, node);
    });
}

// Area vectors (if asked for) and phi of the faces of direction d, as forEachRow.
void faceMetrics(const StructuredGrid& g, int d, std::vector<Vec3>* area, std::vector<double>& phi) {
    const auto stride = nodeStrides(g);
    const std::size_t s1 = stride[(d + 1) % 3], s2 = stride[(d + 2) % 3];
    const std::vector<Vec3>& x = g.nodes();
    forEachFaceOf(g, d, [&](std::size_t f, std::size_t n) {
        const Vec3 &a = x[n], &b = x[n + s1], &c = x[n + s1 + s2], &e = x[n + s2];
        const Vec3 S = quadArea(a, b, c, e);
        if (area) (*area)[f] = S;
        phi[f] = quadVolumeFlux(a, b, c, e, S);
    });
}

}  // namespace

void StructuredGrid::computeMetrics() {
    for (int d = 0; d < 3; ++d) {
        faceArea_[d].resize(faceCount(d));
        faceVolumeFlux_[d].resize(faceCount(d));
    }
    volume_.resize(cellCount());
    centre_.resize(cellCount());
    const auto& phi = faceVolumeFlux_;
    const auto stride = nodeStrides(*this);
    // One parallel region: a fork costs far more than a barrier on a busy machine.
#pragma omp parallel if (cellCount() >= kGridParallelMinimum)
    {
        for (int d = 0; d < 3; ++d) faceMetrics(*this, d, &faceArea_[d], faceVolumeFlux_[d]);
#pragma omp barrier
        forEachRow(nk_, nj_, [&](int k, int j) {
            // Face indices of the cell's low faces; the high ones are one stride on.
            std::size_t c = cellIndex(0, j, k), n = nodeIndex(0, j, k);
            std::size_t f0 = faceIndex(0, 0, j, k), f1 = faceIndex(1, 0, j, k), f2 = faceIndex(2, 0, j, k);
            const std::size_t s1 = std::size_t(ni_), s2 = std::size_t(ni_) * nj_;
            for (int i = 0; i < ni_; ++i, ++c, ++n, ++f0, ++f1, ++f2) {
                volume_[c] = phi[0][f0 + 1] - phi[0][f0] + phi[1][f1 + s1] - phi[1][f1] + phi[2][f2 + s2] - phi[2][f2];
                Vec3 sum = Vec3::Zero();
                for (int a = 0; a < 2; ++a)
                    for (int b = 0; b < 2; ++b)
                        for (int e = 0; e < 2; ++e) sum += nodes_[n + a * stride[0] + b * stride[1] + e * stride[2]];
                centre_[c] = sum / 8.0;
            }
        });
    }
}

std::array<std::vector<double>, 3> sweptVolumes(const StructuredGrid& before, const StructuredGrid& after) {
    if (before.ni() != after.ni() || before.nj() != after.nj() || before.nk() != after.nk())
        throw std::invalid_argument("sweptVolumes: grids differ in size");
    // phi of the old and the new faces, as stored by computeMetrics or computed here (own).
    std::array<std::array<std::vector<double>, 3>, 2> own;
    std::array<std::array<const std::vector<double>*, 3>, 2> phi;
    for (int t = 0; t < 2; ++t) {
        const StructuredGrid& g = t == 0 ? before : after;
        for (int d = 0; d < 3; ++d) {
            phi[t][d] = &g.faceVolumeFluxes(d);
            if (phi[t][d]->size() == g.faceCount(d)) continue;
            own[t][d].resize(g.faceCount(d));
            phi[t][d] = &own[t][d];
        }
    }
    // Edge sweeps: edge[e][n] is phi of the quadrilateral (P, Q, Q', P') swept by the edge from
    // node n = P to its neighbour Q along e (P', Q' the same nodes in `after`).
    const auto stride = nodeStrides(before);
    const std::vector<Vec3>&x0 = before.nodes(), &x1 = after.nodes();
    const int n[3] = {before.ni(), before.nj(), before.nk()};
    std::array<std::vector<double>, 3> edge, swept;
    for (int d = 0; d < 3; ++d) {
        edge[d].resize(before.nodeCount());
        swept[d].resize(before.faceCount(d));
    }
#pragma omp parallel if (before.cellCount() >= kGridParallelMinimum)
    {
        for (int t = 0; t < 2; ++t)
            for (int d = 0; d < 3; ++d)
                if (!own[t][d].empty()) faceMetrics(t == 0 ? before : after, d, nullptr, own[t][d]);
        for (int e = 0; e < 3; ++e) {
            const std::size_t s = stride[e];
            forEachRow(n[2] + (e != 2), n[1] + (e != 1), [&](int k, int j) {
                std::size_t p = before.nodeIndex(0, j, k);
                for (int i = 0; i < n[0] + (e != 0); ++i, ++p) edge[e][p] = quadVolumeFlux(x0[p], x0[p + s], x1[p + s], x1[p]);
            });
        }
#pragma omp barrier
        // Face q0 q1 q2 q3 (q1 along d + 1, q3 along d + 2 from q0): its hexahedron's volume is
        // phi(new) - phi(old) + E(q0 q1) + E(q1 q2) + E(q2 q3) + E(q3 q0), the last two against
        // the edges' direction.
        for (int d = 0; d < 3; ++d) {
            const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
            const std::size_t s1 = stride[e1], s2 = stride[e2];
            const std::vector<double>&p0 = *phi[0][d], &p1 = *phi[1][d], &E1 = edge[e1], &E2 = edge[e2];
            forEachFaceOf(before, d, [&](std::size_t f, std::size_t q) {
                swept[d][f] = (p1[f] - p0[f]) + E1[q] + E2[q + s1] - E1[q + s2] - E2[q];
            });
        }
    }
    return swept;
}

}  // namespace sailtank
