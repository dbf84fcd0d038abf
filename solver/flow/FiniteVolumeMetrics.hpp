#pragma once
// Cell-centred finite-volume metrics built around StructuredGrid: cell fields padded with two
// layers of dummy (ghost) cells, ghost-cell maps that apply the boundary conditions, and the
// face and cell gradient metrics of the curvilinear grid.
//
// Gradients on the non-orthogonal grid use the local transformation x(xi): with
// J = [x_xi x_eta x_zeta] from differences of cell centres, grad phi = J^-T (d phi / d xi_m).
// At face (d; i, j, k) between cells L and R the derivative along d is phi_R - phi_L and the
// two others are the averages of the centred differences in L and R. Both are exact for linear
// fields on any grid, hence second order on smooth grids, and give a compact 19-point Laplacian.
#include <array>
#include <cstddef>
#include <vector>

#include "solver/grid/StructuredGrid.hpp"

namespace sailtank {

// Loops over fewer cells or faces than this run on one thread: starting threads would cost more
// than they save (and on a loaded machine far more).
constexpr std::size_t kParallelMinimum = 16384;

// Indexing of a cell field with kGhost dummy layers on every side.
class PaddedLayout {
public:
    static constexpr int kGhost = 2;
    PaddedLayout() = default;
    PaddedLayout(int ni, int nj, int nk)
        : n_{ni, nj, nk}, stride1_(ni + 2 * kGhost), stride2_(std::size_t(ni + 2 * kGhost) * (nj + 2 * kGhost)) {}
    std::size_t operator()(int i, int j, int k) const {
        return std::size_t(i + kGhost) + stride1_ * std::size_t(j + kGhost) + stride2_ * std::size_t(k + kGhost);
    }
    std::size_t operator()(const std::array<int, 3>& c) const { return (*this)(c[0], c[1], c[2]); }
    std::size_t count() const { return stride2_ * std::size_t(n_[2] + 2 * kGhost); }
    int n(int d) const { return n_[d]; }
    // Padded-index distance between neighbours along direction d.
    std::size_t stride(int d) const { return d == 0 ? 1 : d == 1 ? stride1_ : stride2_; }
    std::size_t cellCount() const { return std::size_t(n_[0]) * n_[1] * n_[2]; }
    // Padded index of cell `c` in StructuredGrid::cellIndex order.
    std::size_t ofCell(std::size_t c) const {
        const int i = int(c % n_[0]), j = int((c / n_[0]) % n_[1]), k = int(c / (std::size_t(n_[0]) * n_[1]));
        return (*this)(i, j, k);
    }

private:
    std::array<int, 3> n_{0, 0, 0};
    std::size_t stride1_ = 0, stride2_ = 0;
};

template <class W>
W unitWeight();
template <>
inline double unitWeight<double>() { return 1.0; }
template <>
inline Mat3 unitWeight<Mat3>() { return Mat3::Identity(); }

// A dummy cell's value as an affine function of other padded cells:
// f[ghost] = sum weight[n] f[source[n]] + offset. Sources are interior cells or dummy cells
// earlier in the list, so applying the list in order fills every dummy cell.
constexpr int kMaxGhostTerms = 5;
template <class W, class V>
struct GhostLink {
    GhostLink() {
        weight.fill(W(0.0 * unitWeight<W>()));
        source.fill(0);
    }
    std::size_t ghost = 0;
    int count = 0;
    std::array<std::size_t, kMaxGhostTerms> source;
    std::array<W, kMaxGhostTerms> weight;
    V offset{};
    void add(std::size_t cell, const W& w) {
        source[std::size_t(count)] = cell;
        weight[std::size_t(count++)] = w;
    }
};

template <class W, class V>
class GhostMaps {
public:
    std::vector<GhostLink<W, V>> links;
    // The dummies a boundary condition decides (non-periodic face dummies): link index, side
    // and interior cell, so refresh() can re-evaluate the condition at a new time.
    struct FaceOrigin {
        std::size_t link;
        int d, side, a, b;
        std::array<int, 3> cell;
    };
    std::vector<FaceOrigin> faceOrigins;

    // Re-evaluate the boundary conditions' terms (same rule signature as buildGhostMaps).
    template <class FaceRule>
    void refresh(FaceRule&& faceRule) {
        for (const FaceOrigin& o : faceOrigins) {
            GhostLink<W, V> link;
            link.ghost = links[o.link].ghost;
            faceRule(o.d, o.side, o.cell, o.a, o.b, link);
            links[o.link] = link;
        }
    }

    // Index into links of every padded cell, -1 for interior cells and unused dummies.
    std::vector<int> linkIndex(std::size_t paddedCount) const {
        std::vector<int> of(paddedCount, -1);
        for (std::size_t l = 0; l < links.size(); ++l) of[links[l].ghost] = int(l);
        return of;
    }

    template <class T>
    void apply(std::vector<T>& f) const {
        for (const auto& l : links) {
            T v = l.offset;
            for (int n = 0; n < l.count; ++n) v += l.weight[n] * f[l.source[n]];
            f[l.ghost] = v;
        }
    }
};

// Face ghosts (layer 1; layers 1 and 2 where periodic) then edge ghosts (layer 1 in two
// directions). faceRule(d, side, interior cell (i, j, k), tangential (a, b), link) adds the
// terms and offset of the dummy next to that interior cell to `link`; periodicOffset(d, side,
// a, b) is the value shift across a periodic seam (zero for flow fields, the period for
// coordinates).
template <class W, class V, class FaceRule, class PeriodicOffset>
GhostMaps<W, V> buildGhostMaps(const PaddedLayout& L, const std::array<bool, 3>& periodic,
                               FaceRule&& faceRule, PeriodicOffset&& periodicOffset) {
    GhostMaps<W, V> maps;
    auto add = [&](const GhostLink<W, V>& link) { maps.links.push_back(link); };
    for (int d = 0; d < 3; ++d) {
        const int e1 = (d + 1) % 3, e2 = (d + 2) % 3, n = L.n(d);
        for (int s = 0; s < 2; ++s)
            for (int b = 0; b < L.n(e2); ++b)
                for (int a = 0; a < L.n(e1); ++a) {
                    std::array<int, 3> c{};
                    c[e1] = a;
                    c[e2] = b;
                    const int layers = periodic[d] ? 2 : 1;
                    for (int l = 1; l <= layers; ++l) {
                        std::array<int, 3> g = c, src = c;
                        g[d] = s == 0 ? -l : n - 1 + l;
                        GhostLink<W, V> link;
                        link.ghost = L(g);
                        if (periodic[d]) {
                            src[d] = s == 0 ? ((n - l) % n + n) % n : (l - 1) % n;
                            link.add(L(src), unitWeight<W>());
                            link.offset = periodicOffset(d, s, a, b);
                        } else {
                            src[d] = s == 0 ? 0 : n - 1;
                            faceRule(d, s, src, a, b, link);
                            maps.faceOrigins.push_back({maps.links.size(), d, s, a, b, src});
                        }
                        add(link);
                    }
                }
    }
    for (int d1 = 0; d1 < 3; ++d1)
        for (int d2 = d1 + 1; d2 < 3; ++d2) {
            const int d3 = 3 - d1 - d2;
            for (int s1 = 0; s1 < 2; ++s1)
                for (int s2 = 0; s2 < 2; ++s2)
                    for (int t = 0; t < L.n(d3); ++t) {
                        std::array<int, 3> g{};
                        g[d1] = s1 == 0 ? -1 : L.n(d1);
                        g[d2] = s2 == 0 ? -1 : L.n(d2);
                        g[d3] = t;
                        const int in1 = s1 == 0 ? 0 : L.n(d1) - 1, in2 = s2 == 0 ? 0 : L.n(d2) - 1;
                        GhostLink<W, V> link;
                        link.ghost = L(g);
                        if (periodic[d1] || periodic[d2]) {
                            // The dummy across the seam is the image's dummy of the other side.
                            const int dp = periodic[d1] ? d1 : d2, sp = periodic[d1] ? s1 : s2;
                            std::array<int, 3> src = g;
                            src[dp] = sp == 0 ? L.n(dp) - 1 : 0;
                            std::array<int, 3> tang = {std::max(0, std::min(g[0], L.n(0) - 1)),
                                                       std::max(0, std::min(g[1], L.n(1) - 1)),
                                                       std::max(0, std::min(g[2], L.n(2) - 1))};
                            link.add(L(src), unitWeight<W>());
                            link.offset = periodicOffset(dp, sp, tang[(dp + 1) % 3], tang[(dp + 2) % 3]);
                        } else {
                            // Parallelogram rule: exact for linear fields.
                            std::array<int, 3> a = g, b = g, c = g;
                            a[d2] = in2;
                            b[d1] = in1;
                            c[d1] = in1;
                            c[d2] = in2;
                            link.add(L(a), unitWeight<W>());
                            link.add(L(b), unitWeight<W>());
                            link.add(L(c), W(-unitWeight<W>()));
                            link.offset = V{};
                            if constexpr (std::is_same_v<V, Vec3>) link.offset = Vec3::Zero();
                        }
                        add(link);
                    }
        }
    return maps;
}

// A term phi(cell) * coefficient of a face stencil.
struct StencilTerm {
    std::size_t cell = 0;  // padded index
    double coefficient = 0.0;
};

class FiniteVolumeMetrics {
public:
    FiniteVolumeMetrics(const StructuredGrid& grid, const std::array<bool, 3>& periodic);

    const StructuredGrid& grid() const { return *grid_; }
    const PaddedLayout& layout() const { return layout_; }
    bool periodic(int d) const { return periodic_[d]; }
    const std::array<bool, 3>& periodicity() const { return periodic_; }
    int n(int d) const { return layout_.n(d); }

    // Cell centres with dummy cells mirrored across the boundary faces (periodic: shifted
    // images); NaN where no dummy is defined.
    const std::vector<Vec3>& paddedCentres() const { return centres_; }
    // J^-T at each face: grad phi_f = J^-T (delta_xi phi, delta_eta phi, delta_zeta phi).
    const Mat3& faceGradientMetric(int d, std::size_t f) const { return faceMetric_[d][f]; }
    // J^-1 S: grad phi_f . S_f = alpha . delta phi.
    const Vec3& faceAlpha(int d, std::size_t f) const { return faceAlpha_[d][f]; }
    const Mat3& cellGradientMetric(std::size_t c) const { return cellMetric_[c]; }

    // The padded cells L (below) and R (above) of face (d; i, j, k) and the cells of its
    // tangential differences: delta_d = R - L, delta_e = (R+e - R-e + L+e - L-e) / 4.
    struct FaceCells {
        std::size_t left, right;
        std::array<std::array<std::size_t, 4>, 2> tangential;  // per e: R+e, R-e, L+e, L-e
    };
    FaceCells faceCells(int d, int i, int j, int k) const;
    // The 10-term stencil of alpha . delta phi at the face.
    std::array<StencilTerm, 10> faceStencil(int d, int i, int j, int k) const;

    // Differences delta_m phi at the face (m = direction) for any field with + and scaling.
    template <class T>
    std::array<T, 3> faceDifferences(int d, const FaceCells& fc, const std::vector<T>& f) const {
        std::array<T, 3> out;
        out[d] = f[fc.right] - f[fc.left];
        for (int t = 0; t < 2; ++t) {
            const auto& q = fc.tangential[t];
            out[(d + 1 + t) % 3] = 0.25 * (f[q[0]] - f[q[1]] + f[q[2]] - f[q[3]]);
        }
        return out;
    }
    // Centred differences (phi(c+e) - phi(c-e)) / 2 of interior cell c.
    template <class T>
    std::array<T, 3> cellDifferences(int i, int j, int k, const std::vector<T>& f) const {
        const auto& L = layout_;
        return {0.5 * (f[L(i + 1, j, k)] - f[L(i - 1, j, k)]), 0.5 * (f[L(i, j + 1, k)] - f[L(i, j - 1, k)]),
                0.5 * (f[L(i, j, k + 1)] - f[L(i, j, k - 1)])};
    }

private:
    const StructuredGrid* grid_;
    PaddedLayout layout_;
    std::array<bool, 3> periodic_;
    std::vector<Vec3> centres_;
    std::array<std::vector<Mat3>, 3> faceMetric_;
    std::array<std::vector<Vec3>, 3> faceAlpha_;
    std::vector<Mat3> cellMetric_;
};

// Grid face index of the boundary face of side s (0 min, 1 max) of direction d at tangential
// cell (a, b), and the interior cell next to it.
std::array<int, 3> boundaryFaceIndex(const PaddedLayout& L, int d, int s, int a, int b);

// Inline: on the hot path of every face loop.
inline FiniteVolumeMetrics::FaceCells FiniteVolumeMetrics::faceCells(int d, int i, int j, int k) const {
    FaceCells fc;
    fc.right = layout_(i, j, k);
    fc.left = fc.right - layout_.stride(d);
    for (int t = 0; t < 2; ++t) {
        const std::size_t se = layout_.stride((d + 1 + t) % 3);
        fc.tangential[t] = {fc.right + se, fc.right - se, fc.left + se, fc.left - se};
    }
    return fc;
}

inline std::array<StencilTerm, 10> FiniteVolumeMetrics::faceStencil(int d, int i, int j, int k) const {
    const auto fc = faceCells(d, i, j, k);
    const Vec3& a = faceAlpha_[d][grid_->faceIndex(d, i, j, k)];
    std::array<StencilTerm, 10> s;
    s[0] = {fc.right, a[d]};
    s[1] = {fc.left, -a[d]};
    for (int t = 0; t < 2; ++t) {
        const double c = 0.25 * a[(d + 1 + t) % 3];
        const auto& q = fc.tangential[t];
        s[2 + 4 * t] = {q[0], c};
        s[3 + 4 * t] = {q[1], -c};
        s[4 + 4 * t] = {q[2], c};
        s[5 + 4 * t] = {q[3], -c};
    }
    return s;
}

}  // namespace sailtank
