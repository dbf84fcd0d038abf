#pragma once
// A structured curvilinear grid of hexahedral control volumes given by its nodes, with the
// finite-volume metrics the flow solver needs: cell volumes, face area vectors, cell centres and
// the volumes swept by faces between two grids of the same topology (geometric conservation,
// Rosenfeld & Kwak, as the paper uses).
//
// Cells are (i, j, k) with 0 <= i < ni, 0 <= j < nj, 0 <= k < nk; nodes run one further.
// Faces of direction d are indexed by the node index along d and the cell index along the other
// two; their area vector points towards increasing index d. Degenerate (zero-area) faces, as on
// the pole lines of an O-O grid, are legal: their area vector is zero.
//
// Consistency: every volume here (cell or swept) is computed by the same face function
// phi(face) = (1/3) xbar . S with S = (1/2) d1 x d2 from the face diagonals. Hence a cell's volume
// change equals the sum of its faces' swept volumes to round-off, for any node motion.
//
// The loops run on all OpenMP threads from kGridParallelMinimum items on; every item is computed
// by one thread in a fixed order, so the results do not depend on the thread count.
#include <array>
#include <cstddef>
#include <vector>

#include "solver/core/Attitude.hpp"

namespace sailtank {

// Below this many cells (faces, nodes) a grid loop runs on one thread: the fork costs more.
inline constexpr std::size_t kGridParallelMinimum = 16384;

struct GridIndex {
    int i = 0, j = 0, k = 0;
};

class StructuredGrid {
public:
    StructuredGrid() = default;
    StructuredGrid(int ni, int nj, int nk);

    int ni() const { return ni_; }
    int nj() const { return nj_; }
    int nk() const { return nk_; }
    std::size_t cellCount() const { return std::size_t(ni_) * nj_ * nk_; }
    std::size_t nodeCount() const { return nodes_.size(); }

    std::size_t nodeIndex(int i, int j, int k) const {
        return std::size_t(i) + std::size_t(ni_ + 1) * (std::size_t(j) + std::size_t(nj_ + 1) * k);
    }
    std::size_t cellIndex(int i, int j, int k) const {
        return std::size_t(i) + std::size_t(ni_) * (std::size_t(j) + std::size_t(nj_) * k);
    }
    // Number of faces of direction d (0: i, 1: j, 2: k) and the index of face (i, j, k) of it.
    std::size_t faceCount(int d) const;
    std::size_t faceIndex(int d, int i, int j, int k) const {
        const int n0 = d == 0 ? ni_ + 1 : ni_;
        const int n1 = d == 1 ? nj_ + 1 : nj_;
        return std::size_t(i) + std::size_t(n0) * (std::size_t(j) + std::size_t(n1) * k);
    }

    Vec3& node(int i, int j, int k) { return nodes_[nodeIndex(i, j, k)]; }
    const Vec3& node(int i, int j, int k) const { return nodes_[nodeIndex(i, j, k)]; }
    std::vector<Vec3>& nodes() { return nodes_; }
    const std::vector<Vec3>& nodes() const { return nodes_; }

    // Recompute volumes, centres, face areas and face volume fluxes after the nodes changed
    // (in place: no allocation when the sizes are unchanged).
    void computeMetrics();

    double volume(int i, int j, int k) const { return volume_[cellIndex(i, j, k)]; }
    const std::vector<double>& volumes() const { return volume_; }
    const Vec3& centre(int i, int j, int k) const { return centre_[cellIndex(i, j, k)]; }
    const std::vector<Vec3>& centres() const { return centre_; }
    const Vec3& faceArea(int d, int i, int j, int k) const { return faceArea_[d][faceIndex(d, i, j, k)]; }
    const std::vector<Vec3>& faceAreas(int d) const { return faceArea_[d]; }
    // phi(face) = quadVolumeFlux of every face, indexed like faceAreas(d): a cell's volume is the
    // balance of its six, and sweptVolumes reuses them.
    const std::vector<double>& faceVolumeFluxes(int d) const { return faceVolumeFlux_[d]; }
    // Centroid (node average) of face (d; i, j, k).
    Vec3 faceCentre(int d, int i, int j, int k) const;

    // The four nodes of face (d; i, j, k) in the cyclic order that gives its area vector.
    std::array<Vec3, 4> faceNodes(int d, int i, int j, int k) const;

private:
    int ni_ = 0, nj_ = 0, nk_ = 0;
    std::vector<Vec3> nodes_;
    std::vector<double> volume_;
    std::vector<Vec3> centre_;
    std::array<std::vector<Vec3>, 3> faceArea_;
    std::array<std::vector<double>, 3> faceVolumeFlux_;
};

// Area vector of the quadrilateral a-b-c-d (cyclic order): half the cross product of the diagonals.
Vec3 quadArea(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
// phi(face) = (1/3) xbar . S, the face's share of a divergence-theorem volume.
double quadVolumeFlux(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
// The same for its area vector already known (quadArea(a, b, c, d)).
double quadVolumeFlux(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& area);

// Volume swept by every face from grid `before` to grid `after` (same sizes), positive when the
// face moves along its area vector: the volume of the hexahedron between the old and the new
// face, phi(new face) - phi(old face) plus the fluxes of the four quadrilaterals swept by its
// edges. Each edge's is computed once and shared by the faces that meet at it, so that they
// cancel exactly in a cell's sum. The result is indexed like faceAreas(d). The face fluxes of
// a grid whose metrics are computed are taken as stored (so they must be current).
std::array<std::vector<double>, 3> sweptVolumes(const StructuredGrid& before,
                                               const StructuredGrid& after);

}  // namespace sailtank
