#include "solver/flow/FlowOperators.hpp"

#include <Eigen/SparseLU>
#include <algorithm>
#include <stdexcept>

#include "solver/flow/FlowModel.hpp"

namespace sailtank {

FaceField makeFaceField(const StructuredGrid& g) {
    FaceField f;
    for (int d = 0; d < 3; ++d) f[d].assign(g.faceCount(d), 0.0);
    return f;
}

FaceVectorField makeFaceVectorField(const StructuredGrid& g) {
    FaceVectorField f;
    for (int d = 0; d < 3; ++d) f[d].assign(g.faceCount(d), Vec3::Zero());
    return f;
}

void upwindFaceValues(const FiniteVolumeMetrics& m, const std::vector<Vec3>& u, const FaceField& w,
                      double kappa, FaceVectorField& faceValue) {
    const auto& g = m.grid();
    const auto& L = m.layout();
    forEachFace(m, [&](int d, int i, int j, int k, bool boundary) {
        std::array<int, 3> r{i, j, k};
        std::array<int, 3> l = r, l2 = r, r2 = r;
        l[d] -= 1;
        l2[d] -= 2;
        r2[d] += 1;
        const std::size_t f = g.faceIndex(d, i, j, k);
        const Vec3& uL = u[L(l)];
        const Vec3& uR = u[L(r)];
        if (boundary) {
            faceValue[d][f] = 0.5 * (uL + uR);
            return;
        }
        const Vec3& uL2 = u[L(l2)];
        const Vec3& uR2 = u[L(r2)];
        const double sign = w[d][f] > 0.0 ? 1.0 : w[d][f] < 0.0 ? -1.0 : 0.0;
        faceValue[d][f] = (-uL2 + 7.0 * uL + 7.0 * uR - uR2) / 12.0 +
                          (sign * kappa / 12.0) * (-uL2 + 3.0 * uL - 3.0 * uR + uR2);
    });
}

void viscousFluxes(const FiniteVolumeMetrics& m, const std::vector<Vec3>& u, const FaceField& nu,
                   const FaceField* nuTranspose, FaceVectorField& flux) {
    const auto& g = m.grid();
    forEachFace(m, [&](int d, int i, int j, int k, bool) {
        const std::size_t f = g.faceIndex(d, i, j, k);
        const auto fc = m.faceCells(d, i, j, k);
        const auto du = m.faceDifferences(d, fc, u);
        const Vec3& a = m.faceAlpha(d, f);
        Vec3 q = nu[d][f] * (a[0] * du[0] + a[1] * du[1] + a[2] * du[2]);
        if (nuTranspose && (*nuTranspose)[d][f] != 0.0) {
            Mat3 D;  // D(m, c) = delta_m u_c
            for (int r = 0; r < 3; ++r) D.row(r) = du[r].transpose();
            const Mat3 gradU = m.faceGradientMetric(d, f) * D;  // (a, c) = d u_c / d x_a
            q += (*nuTranspose)[d][f] * (gradU * g.faceArea(d, i, j, k));
        }
        flux[d][f] = q;
    });
}

void implicitLineTransport(const FiniteVolumeMetrics& m, int d, const FaceField& nu, const FaceField& relativeFlux,
                           int convectionFaces, int endLayers,
                           const std::vector<double>& newVolume,
                           const std::array<std::vector<Vec3>, 2>& boundaryWeight, double dt,
                           const std::vector<Vec3>& un, std::vector<Vec3>& u) {
    const auto& g = m.grid();
    const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
    const int n = m.n(d), na = m.n(e1), nb = m.n(e2);
    const bool parallelWorth = g.cellCount() >= kParallelMinimum;
    using Array3 = Eigen::Array3d;
#pragma omp parallel if (parallelWorth)
    {
        // Per line: coupling coefficients c_f = nu alpha_d and relative fluxes flux_f (along +d) of
        // its n + 1 faces, the matrix (lower, diagonal per component, upper) and the right-hand side.
        std::vector<double> c(n + 1), flux(n + 1, 0.0), lower(n), upper(n);
        std::vector<Array3> diag(n), rhs(n);
        std::vector<std::size_t> cell(n);
#pragma omp for collapse(2) schedule(static)
        for (int b = 0; b < nb; ++b)
            for (int a = 0; a < na; ++a) {
                std::array<int, 3> at{};
                at[e1] = a;
                at[e2] = b;
                if (endLayers > 0 && inEndLayer(at[0], g.ni(), endLayers)) continue;
                for (int q = 0; q <= n; ++q) {
                    at[d] = q;
                    const std::size_t f = g.faceIndex(d, at[0], at[1], at[2]);
                    c[q] = std::max(0.0, nu[d][f] * m.faceAlpha(d, f)[d]);
                    if (q < convectionFaces) flux[q] = relativeFlux[d][f];
                    if (q < n) cell[q] = g.cellIndex(at[0], at[1], at[2]);
                }
                const std::size_t t = std::size_t(a) + std::size_t(na) * b;
                // (A x)_q = c_{q+1} (x_{q+1} - x_q) - c_q (x_q - x_{q-1})
                //         - [f_{q+1}^+ x_q + f_{q+1}^- x_{q+1}] + [f_q^+ x_{q-1} + f_q^- x_q],
                // f^+ = max(flux, 0), f^- = min(flux, 0) (upwind); x_{-1} = w0 x_0, x_n = w1 x_{n-1},
                // the weights per component.
                const Array3 w0 = boundaryWeight[0][t].array(), w1 = boundaryWeight[1][t].array();
                for (int q = 0; q < n; ++q) {
                    const double inLow = std::max(flux[q], 0.0), outLow = std::min(flux[q], 0.0);
                    const double outHigh = std::max(flux[q + 1], 0.0), inHigh = std::min(flux[q + 1], 0.0);
                    const double low = c[q] + inLow, high = c[q + 1] - inHigh;  // >= 0
                    double offLow = q > 0 ? low : 0.0, offHigh = q + 1 < n ? high : 0.0;
                    Array3 centre = Array3::Constant(-(c[q] + c[q + 1]) - outHigh + outLow);
                    if (q == 0) centre += w0 * low;
                    if (q + 1 == n) centre += w1 * high;
                    Array3 Ax = centre * (u[cell[q]] - un[cell[q]]).array();
                    if (q > 0) Ax += offLow * (u[cell[q - 1]] - un[cell[q - 1]]).array();
                    if (q + 1 < n) Ax += offHigh * (u[cell[q + 1]] - un[cell[q + 1]]).array();
                    rhs[q] = dt * Ax;
                    lower[q] = -dt * offLow;
                    upper[q] = -dt * offHigh;
                    diag[q] = newVolume[cell[q]] - dt * centre;
                }
                // Thomas algorithm, per component: the matrix is diagonally dominant without
                // convection (c >= 0, |w| <= 1); the upwind convection keeps its off-diagonals <= 0.
                for (int q = 1; q < n; ++q) {
                    const Array3 r = lower[q] / diag[q - 1];
                    diag[q] -= r * upper[q - 1];
                    rhs[q] -= r * rhs[q - 1];
                }
                rhs[n - 1] /= diag[n - 1];
                for (int q = n - 2; q >= 0; --q) rhs[q] = (rhs[q] - upper[q] * rhs[q + 1]) / diag[q];
                for (int q = 0; q < n; ++q) u[cell[q]] += rhs[q].matrix();
            }
    }
}

void implicitEndLayerTransport(const FiniteVolumeMetrics& m, int layers, const FaceField& nu,
                               const FaceField& relativeFlux, const std::vector<double>& newVolume,
                               const std::array<std::array<std::vector<Vec3>, 2>, 3>& boundaryWeight, double dt,
                               const std::vector<Vec3>& un, std::vector<Vec3>& u) {
    const auto& g = m.grid();
    const int n[3] = {g.ni(), g.nj(), g.nk()};
    // The unknowns: the end-layer cells, numbered in cellIndex order.
    std::vector<int> unknown(g.cellCount(), -1);
    std::vector<std::array<int, 3>> cells;
    std::vector<std::size_t> cellOf;
    for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j)
            for (int i = 0; i < n[0]; ++i)
                if (inEndLayer(i, n[0], layers)) {
                    unknown[g.cellIndex(i, j, k)] = int(cells.size());
                    cells.push_back({i, j, k});
                    cellOf.push_back(g.cellIndex(i, j, k));
                }
    const Eigen::Index N = Eigen::Index(cells.size());
    if (N == 0) return;
    // A as triplets (row r, column of the neighbour or r itself, coefficient), less the dummies'
    // part of the diagonal, which depends on the velocity component: boundaryDiagonal.
    std::vector<Eigen::Triplet<double>> A;
    A.reserve(std::size_t(N) * 7);
    Eigen::MatrixXd boundaryDiagonal = Eigen::MatrixXd::Zero(N, 3);
    for (Eigen::Index r = 0; r < N; ++r) {
        const auto& c = cells[std::size_t(r)];
        for (int d = 0; d < 3; ++d)
            for (int e = 0; e < 2; ++e) {
                std::array<int, 3> face = c;
                face[d] += e;
                const std::size_t f = g.faceIndex(d, face[0], face[1], face[2]);
                const double out = e == 1 ? relativeFlux[d][f] : -relativeFlux[d][f];  // outward
                const double coupling = std::max(0.0, nu[d][f] * m.faceAlpha(d, f)[d]);
                // Outflow carries the cell's own value out; inflow the neighbour's (upwind).
                A.emplace_back(int(r), int(r), -std::max(out, 0.0) - coupling);
                const double in = std::max(-out, 0.0) + coupling;
                std::array<int, 3> nb = c;
                nb[d] += e == 1 ? 1 : -1;
                if (nb[d] < 0 || nb[d] >= n[d]) {
                    if (m.periodic(d)) {
                        nb[d] = (nb[d] + n[d]) % n[d];
                    } else {  // the dummy w x_c
                        const int a = c[(d + 1) % 3], b = c[(d + 2) % 3];
                        const Vec3& w = boundaryWeight[d][e][std::size_t(a) + std::size_t(n[(d + 1) % 3]) * b];
                        boundaryDiagonal.row(r) += in * w.transpose();
                        continue;
                    }
                }
                const int col = unknown[g.cellIndex(nb[0], nb[1], nb[2])];
                if (col >= 0) A.emplace_back(int(r), col, in);
            }
    }
    Eigen::SparseMatrix<double> op(N, N);
    op.setFromTriplets(A.begin(), A.end());
    Eigen::MatrixXd x(N, 3);
    for (Eigen::Index r = 0; r < N; ++r) x.row(r) = (u[cellOf[std::size_t(r)]] - un[cellOf[std::size_t(r)]]).transpose();
    const Eigen::MatrixXd rhs = dt * (op * x + boundaryDiagonal.cwiseProduct(x));
    // One LU per distinct boundary diagonal: one for all three components where every dummy
    // weight is a multiple of the identity (walls, inflow, outlet, the free surface), two at a
    // slip wall on a coordinate plane (the double body's surface: +1 along it, -1 across).
    Eigen::MatrixXd delta(N, 3);
    std::array<bool, 3> solved{};
    for (int q = 0; q < 3; ++q) {
        if (solved[q]) continue;
        Eigen::SparseMatrix<double> system = -dt * op;
        for (Eigen::Index r = 0; r < N; ++r)
            system.coeffRef(r, r) += newVolume[cellOf[std::size_t(r)]] - dt * boundaryDiagonal(r, q);
        system.makeCompressed();
        Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
        lu.compute(system);
        if (lu.info() != Eigen::Success)
            throw std::runtime_error("implicitEndLayerTransport: the end-layer matrix is singular");
        for (int p = q; p < 3; ++p)
            if (!solved[p] && boundaryDiagonal.col(p) == boundaryDiagonal.col(q)) {
                delta.col(p) = lu.solve(rhs.col(p));
                solved[p] = true;
            }
    }
    for (Eigen::Index r = 0; r < N; ++r) u[cellOf[std::size_t(r)]] += delta.row(r).transpose();
}

void cellGradient(const FiniteVolumeMetrics& m, const std::vector<double>& p, std::vector<Vec3>& grad) {
    const auto& g = m.grid();
    const bool parallelWorth = g.cellCount() >= kParallelMinimum;
    grad.resize(g.cellCount());
#pragma omp parallel for collapse(2) schedule(static) if (parallelWorth)
    for (int k = 0; k < g.nk(); ++k)
        for (int j = 0; j < g.nj(); ++j)
            for (int i = 0; i < g.ni(); ++i) {
                const auto dp = m.cellDifferences(i, j, k, p);
                const std::size_t c = g.cellIndex(i, j, k);
                grad[c] = m.cellGradientMetric(c) * Vec3(dp[0], dp[1], dp[2]);
            }
}

}  // namespace sailtank
