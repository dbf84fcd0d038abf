#pragma once
// The discrete operators of the momentum equation (Eqs. 1-3) on a FiniteVolumeMetrics grid,
// acting on padded cell fields whose dummy cells are already filled. Face arrays are indexed
// like StructuredGrid::faceAreas(d); face quantities point along +d.
#include <array>
#include <vector>

#include "solver/flow/FiniteVolumeMetrics.hpp"

namespace sailtank {

using FaceField = std::array<std::vector<double>, 3>;
using FaceVectorField = std::array<std::vector<Vec3>, 3>;

FaceField makeFaceField(const StructuredGrid& g);
FaceVectorField makeFaceVectorField(const StructuredGrid& g);

// Third-order upwind-biased face values along each grid line, upwind side from the sign of the
// relative flux w (= (u - v).S): u_f = (-u_{-2} + 7 u_{-1} + 7 u_{+1} - u_{+2}) / 12
// + sign(w) kappa (-u_{-2} + 3 u_{-1} - 3 u_{+1} + u_{+2}) / 12. kappa = 1 is the third-order
// upwind scheme, kappa = 3 Kawamura-Kuwahara. On non-periodic boundary faces the value is the
// boundary value (mean of interior and dummy cell).
void upwindFaceValues(const FiniteVolumeMetrics& m, const std::vector<Vec3>& u, const FaceField& w,
                      double kappa, FaceVectorField& faceValue);

// Viscous flux through each face: nu_f (grad u)_f . S + nuT_f (grad u)_f^T . S (the transpose
// part of Eq. 3 matters only where the eddy viscosity varies; pass nullptr to omit it).
void viscousFluxes(const FiniteVolumeMetrics& m, const std::vector<Vec3>& u, const FaceField& nu,
                   const FaceField* nuTranspose, FaceVectorField& flux);

// The orthogonal viscous term along grid direction d taken implicitly (backward Euler, delta
// form): solves (V1 - dt A) delta = dt A (u - un) on every grid line of direction d by the
// Thomas algorithm and adds delta to u (cellIndex order, in place). A is the part
// nu_f alpha_f[d] (u_{+} - u_{-}) of the viscous flux that couples a cell to its two neighbours
// along d and the first-order upwind convection by relativeFlux (the flux relative to the grid,
// (u - v).S, per face) through the first convectionFaces faces of each line; at the ends of a line the
// dummy cell is w u_c per component, w the diagonal of the boundary condition's weight (-1 at a
// no-slip wall; at a slip wall on a coordinate plane +1 along it and -1 across), given per side as
// boundaryWeight[side][a + na b] over the side's tangential indices. A stiff cell whose implicit
// weight differed from the explicit ghost would stay frozen: there the implicit part undoes what
// the explicit step changed. A steady state (u = un) is
// left unchanged; the explicit viscous (and on those faces the convective) time-step limit of
// cells thin along d is lifted. Not for a periodic direction d. With endLayers > 0 (d != 0) the
// lines in the end layers of direction 0 are left alone: implicitEndLayerTransport treats them.
void implicitLineTransport(const FiniteVolumeMetrics& m, int d, const FaceField& nu, const FaceField& relativeFlux,
                           int convectionFaces, int endLayers,
                           const std::vector<double>& newVolume,
                           const std::array<std::vector<Vec3>, 2>& boundaryWeight, double dt,
                           const std::vector<Vec3>& un, std::vector<Vec3>& u);

// The convection by relativeFlux, first-order upwind through every face, and the orthogonal
// viscous coupling nu_f alpha_f[e] (x_+ - x_-) of every direction e taken implicitly in the cells of
// the end layers of direction 0 (inEndLayer, FlowModel.hpp), in the delta form of implicitLineTransport:
// solves (V1 - dt A) delta = dt A (u - un) over those cells by one sparse LU and adds delta to u.
// A couples the end-layer cells among themselves; a face to a cell outside them counts on the
// diagonal only (outflow, viscous coupling), the outside cell's part staying explicit; at a
// boundary face of direction e the dummy is w u_c per component, w = boundaryWeight[e][side][a + na b]
// over the side's tangential indices (the diagonal of the condition's weight, as in
// implicitLineTransport). After an explicit step of A it gives the backward-Euler step of A in
// those cells; after the scheme's own explicit step, a deferred correction whose steady state is
// the explicit one. A steady state (u = un) and the cells outside are left unchanged. Direction 0
// not periodic.
void implicitEndLayerTransport(const FiniteVolumeMetrics& m, int layers, const FaceField& nu,
                               const FaceField& relativeFlux, const std::vector<double>& newVolume,
                               const std::array<std::array<std::vector<Vec3>, 2>, 3>& boundaryWeight, double dt,
                               const std::vector<Vec3>& un, std::vector<Vec3>& u);

// Cell-centred gradient J^-T (centred differences), exact for linear fields.
void cellGradient(const FiniteVolumeMetrics& m, const std::vector<double>& p, std::vector<Vec3>& grad);

// Net outflow sum_f (+/-) q_f of every cell, in StructuredGrid::cellIndex order.
template <class T>
void faceBalance(const StructuredGrid& g, const std::array<std::vector<T>, 3>& q, std::vector<T>& cell) {
    cell.resize(g.cellCount());
    const bool parallelWorth = g.cellCount() >= kParallelMinimum;
#pragma omp parallel for collapse(2) schedule(static) if (parallelWorth)
    for (int k = 0; k < g.nk(); ++k)
        for (int j = 0; j < g.nj(); ++j)
            for (int i = 0; i < g.ni(); ++i)
                cell[g.cellIndex(i, j, k)] = q[0][g.faceIndex(0, i + 1, j, k)] - q[0][g.faceIndex(0, i, j, k)] +
                                             q[1][g.faceIndex(1, i, j + 1, k)] - q[1][g.faceIndex(1, i, j, k)] +
                                             q[2][g.faceIndex(2, i, j, k + 1)] - q[2][g.faceIndex(2, i, j, k)];
}

// Visit every face (d; i, j, k) of the grid in parallel; onBoundary is true for faces on a
// non-periodic grid side.
template <class F>
void forEachFace(const FiniteVolumeMetrics& m, F&& visit) {
    for (int d = 0; d < 3; ++d) {
        const int n0 = m.n(0) + (d == 0), n1 = m.n(1) + (d == 1), n2 = m.n(2) + (d == 2);
        const int nd = m.n(d);
        const bool periodic = m.periodic(d);
        const bool parallelWorth = std::size_t(n0) * n1 * n2 >= kParallelMinimum;
#pragma omp parallel for collapse(2) schedule(static) if (parallelWorth)
        for (int k = 0; k < n2; ++k)
            for (int j = 0; j < n1; ++j)
                for (int i = 0; i < n0; ++i) {
                    const int id = d == 0 ? i : d == 1 ? j : k;
                    visit(d, i, j, k, !periodic && (id == 0 || id == nd));
                }
    }
}

}  // namespace sailtank
