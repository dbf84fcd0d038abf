#include "solver/flow/FlowOperators.hpp"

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
