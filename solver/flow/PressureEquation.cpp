#include "solver/flow/PressureEquation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sailtank {

namespace {

// The padded terms of row (i, j, k): +/- the stencils of its pressure-driven faces.
template <class Emit>
void visitRow(const FiniteVolumeMetrics& m, const std::array<std::vector<char>, 3>& inMatrix, int i, int j,
              int k, Emit&& emit) {
    const auto& g = m.grid();
    for (int d = 0; d < 3; ++d)
        for (int s = 0; s < 2; ++s) {
            std::array<int, 3> f{i, j, k};
            f[d] += s;
            if (!inMatrix[d][g.faceIndex(d, f[0], f[1], f[2])]) continue;
            const double sign = s == 0 ? -1.0 : 1.0;
            for (const StencilTerm& t : m.faceStencil(d, f[0], f[1], f[2])) emit(t.cell, sign * t.coefficient);
        }
}

// Replace a dummy cell by the interior cells of its map (weights only).
template <class Emit>
void expandTerm(const PressureGhostMaps& maps, const std::vector<int>& linkOf, const std::vector<int>& cellOf,
                std::size_t cell, double c, Emit&& emit) {
    if (cellOf[cell] >= 0) {
        emit(cellOf[cell], c);
        return;
    }
    const int l = linkOf[cell];
    if (l < 0) throw std::logic_error("PressureEquation: stencil reaches an undefined dummy cell");
    const auto& link = maps.links[std::size_t(l)];
    for (int n = 0; n < link.count; ++n) expandTerm(maps, linkOf, cellOf, link.source[n], c * link.weight[n], emit);
}

}  // namespace

void addPressureGhostTerms(const FiniteVolumeMetrics& m, int d, int s, const std::array<int, 3>& cell,
                           double weight, double offset, const Vec3& n, GhostLink<double, double>& link) {
    const PaddedLayout& L = m.layout();
    link.add(L(cell), weight);
    link.offset = offset;
    if (weight != 1.0) return;
    std::array<int, 3> ghost = cell;
    ghost[d] += s == 0 ? -1 : 1;
    const auto& x = m.paddedCentres();
    const Vec3 r = x[L(ghost)] - x[L(cell)];
    const double dist = r.dot(n);
    if (!(dist > 0.0)) return;
    const double g = offset / dist;
    const Vec3 rt = r - dist * n;
    // Tangential differences along the boundary: centred inside, one-sided at its edges,
    // wrapped where periodic (values from interior cells only).
    struct Difference {
        std::size_t plus = 0, minus = 0;  // interior cells of the value difference
        double scale = 0.5;               // 1/2 centred, 1 one-sided
        Vec3 dx = Vec3::Zero();           // scale (x_plus - x_minus), periodic images shifted
    };
    std::array<Difference, 2> diff;
    int count = 0;
    for (int t = 0; t < 2; ++t) {
        const int e = (d + 1 + t) % 3, ne = L.n(e);
        if (ne < 2) continue;
        std::array<int, 3> hi = cell, lo = cell;
        hi[e] += 1;
        lo[e] -= 1;
        Difference df;
        if (!m.periodic(e) && cell[e] == 0) lo = cell, df.scale = 1.0;
        if (!m.periodic(e) && cell[e] == ne - 1) hi = cell, df.scale = 1.0;
        df.dx = df.scale * (x[L(hi)] - x[L(lo)]);
        if (m.periodic(e)) hi[e] = (hi[e] + ne) % ne, lo[e] = (lo[e] + ne) % ne;
        df.plus = L(hi);
        df.minus = L(lo);
        diff[std::size_t(count++)] = df;
    }
    if (count == 0) return;
    // r_t = sum c_e t_e, t_e the tangential parts of the differences (least squares).
    Eigen::Matrix<double, 3, 2> T = Eigen::Matrix<double, 3, 2>::Zero();
    for (int q = 0; q < count; ++q) T.col(q) = diff[std::size_t(q)].dx - n.dot(diff[std::size_t(q)].dx) * n;
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    if (count == 2) c = (T.transpose() * T).ldlt().solve(T.transpose() * rt);
    else c[0] = T.col(0).dot(rt) / T.col(0).squaredNorm();
    for (int q = 0; q < count; ++q) {
        const Difference& df = diff[std::size_t(q)];
        // The value difference is grad P . dx; its tangential part drops g n.dx.
        link.add(df.plus, c[q] * df.scale);
        link.add(df.minus, -c[q] * df.scale);
        link.offset -= c[q] * g * n.dot(df.dx);
    }
}

PressureEquation::PressureEquation(const FiniteVolumeMetrics& m, const PressureGhostMaps& ghosts,
                                   std::array<std::vector<char>, 3> inMatrix, bool pinned)
    : m_(&m), inMatrix_(std::move(inMatrix)), pinned_(pinned) {
    const auto& g = m.grid();
    const auto& L = m.layout();
    const int n = int(g.cellCount());
    const bool parallelWorth = g.cellCount() >= kParallelMinimum;
    std::vector<int> cellOf(L.count(), -1);
    for (int k = 0; k < g.nk(); ++k)
        for (int j = 0; j < g.nj(); ++j)
            for (int i = 0; i < g.ni(); ++i) cellOf[L(i, j, k)] = int(g.cellIndex(i, j, k));
    const std::vector<int> linkOf = ghosts.linkIndex(L.count());

    // One pass: each thread builds its rows, a contiguous range in the static schedule (row r =
    // cellIndex(i, j, k) runs with i fastest, as the loops do), into its own buffer, merging a
    // row's repeated columns through a dense marker of where each column sits in the row; then
    // the row offsets, and the buffers copied into the compressed arrays of the matrix itself
    // (no triplet list, no copy of the matrix: the grid may change every step). Rows are sorted.
    matrix_.resize(n, n);
    int* outer = matrix_.outerIndexPtr();  // n + 1 entries, zero
#pragma omp parallel if (parallelWorth)
    {
        std::vector<int> cols;
        std::vector<double> vals;
        std::vector<int> at(std::size_t(n), -1);  // position of column c in the row being built
        std::vector<std::pair<int, double>> row;
        int firstRow = -1;
#pragma omp for collapse(2) schedule(static)
        for (int k = 0; k < g.nk(); ++k)
            for (int j = 0; j < g.nj(); ++j)
                for (int i = 0; i < g.ni(); ++i) {
                    const int r = int(g.cellIndex(i, j, k));
                    if (firstRow < 0) firstRow = r;
                    row.clear();
                    if (pinned_ && r == 0) {
                        row.emplace_back(0, 1.0);
                    } else {
                        visitRow(m, inMatrix_, i, j, k, [&](std::size_t cell, double c) {
                            expandTerm(ghosts, linkOf, cellOf, cell, -c, [&](int col, double v) {
                                if (pinned_ && col == 0) return;
                                int& q = at[std::size_t(col)];
                                if (q < 0) {
                                    q = int(row.size());
                                    row.emplace_back(col, v);
                                } else {
                                    row[std::size_t(q)].second += v;
                                }
                            });
                        });
                        for (const auto& e : row) at[std::size_t(e.first)] = -1;
                        std::sort(row.begin(), row.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
                    }
                    outer[r + 1] = int(row.size());
                    for (const auto& [col, v] : row) {
                        cols.push_back(col);
                        vals.push_back(v);
                    }
                }
#pragma omp single
        {
            for (int r = 0; r < n; ++r) outer[r + 1] += outer[r];
            matrix_.resizeNonZeros(outer[n]);
        }
        if (firstRow >= 0) {
            std::copy(cols.begin(), cols.end(), matrix_.innerIndexPtr() + outer[firstRow]);
            std::copy(vals.begin(), vals.end(), matrix_.valuePtr() + outer[firstRow]);
        }
    }
    const int* inner = matrix_.innerIndexPtr();
    const double* values = matrix_.valuePtr();
    // Symmetric when every a_rc matches a_cr (zero where absent) to 1e-12 of the largest entry:
    // looked up in the sorted row c, without forming the transpose.
    const double scale = matrix_.coeffs().cwiseAbs().maxCoeff();
    const auto entry = [&](int r, int c) {
        const int* at = std::lower_bound(inner + outer[r], inner + outer[r + 1], c);
        return at != inner + outer[r + 1] && *at == c ? values[at - inner] : 0.0;
    };
    symmetric_ = true;
    for (int r = 0; r < n && symmetric_; ++r)
        for (int q = outer[r]; q < outer[r + 1]; ++q)
            if (std::abs(values[q] - entry(inner[q], r)) > 1e-12 * scale) {
                symmetric_ = false;
                break;
            }
}

double PressureEquation::faceGradientFlux(int d, int i, int j, int k, const std::vector<double>& p) const {
    double q = 0.0;
    for (const StencilTerm& t : m_->faceStencil(d, i, j, k)) q += t.coefficient * p[t.cell];
    return q;
}

PressureSolveReport PressureEquation::solve(const std::vector<double>& source, const PressureGhostMaps& ghosts,
                                            PressureSolver& solver, std::vector<double>& p) const {
    const auto& g = m_->grid();
    const auto& L = m_->layout();
    // The dummies' offsets: the operator applied to zero interior values (only cells next to
    // the boundary reach dummies).
    std::vector<double> zero(L.count(), 0.0);
    const bool parallelWorth = g.cellCount() >= kParallelMinimum;
    ghosts.apply(zero);
    Eigen::VectorXd b(Eigen::Index(g.cellCount())), x(Eigen::Index(g.cellCount()));
#pragma omp parallel for collapse(2) schedule(static) if (parallelWorth)
    for (int k = 0; k < g.nk(); ++k)
        for (int j = 0; j < g.nj(); ++j)
            for (int i = 0; i < g.ni(); ++i) {
                const std::size_t c = g.cellIndex(i, j, k);
                double constant = 0.0;
                const bool nearBoundary = i == 0 || j == 0 || k == 0 || i == g.ni() - 1 || j == g.nj() - 1 || k == g.nk() - 1;
                if (nearBoundary)
                    visitRow(*m_, inMatrix_, i, j, k, [&](std::size_t cell, double coef) { constant += coef * zero[cell]; });
                b[Eigen::Index(c)] = constant - source[c];
                x[Eigen::Index(c)] = p[L(i, j, k)];
            }
    if (pinned_) {
        b[0] = 0.0;
        x[0] = 0.0;
    }
    const PressureSolveReport report = solver.solve(b, x);
#pragma omp parallel for collapse(2) schedule(static) if (parallelWorth)
    for (int k = 0; k < g.nk(); ++k)
        for (int j = 0; j < g.nj(); ++j)
            for (int i = 0; i < g.ni(); ++i) p[L(i, j, k)] = x[Eigen::Index(g.cellIndex(i, j, k))];
    ghosts.apply(p);
    return report;
}

}  // namespace sailtank
