#pragma once
// The Poisson equation for the kinematic pressure of the MAC-type projection:
// sum_f (grad P)_f . S_f = sum_f F*_f / dt over each cell, with the compact face gradient of
// FiniteVolumeMetrics (no checkerboard decoupling: the face flux sees P_R - P_L directly, as in
// Rhie-Chow momentum interpolation). Faces whose flux a boundary condition fixes carry no
// pressure term; dummy cells enter through their ghost maps. With no prescribed pressure
// anywhere, P is fixed to zero in cell 0.
#include <array>
#include <vector>

#include "solver/flow/FiniteVolumeMetrics.hpp"
#include "solver/flow/PressureSolver.hpp"

namespace sailtank {

using PressureGhostMaps = GhostMaps<double, double>;

// The pressure dummy across side (d, s) of interior cell `cell` for a condition P_g = w P_1 + c.
// For a Neumann condition (w = 1, c = dP/dn (x_g - x_1).n) the tangential part
// grad_t P . (x_g - x_1) is added from the interior cells along the boundary, so the dummy stays
// second-order accurate where the grid is not orthogonal to the boundary.
void addPressureGhostTerms(const FiniteVolumeMetrics& m, int d, int s, const std::array<int, 3>& cell,
                           double weight, double offset, const Vec3& outwardNormal,
                           GhostLink<double, double>& link);

class PressureEquation {
public:
    // inMatrix[d][f]: face f of direction d is pressure-driven (interior, periodic or a
    // prescribed-pressure boundary). The matrix uses the weights of `ghosts`.
    PressureEquation(const FiniteVolumeMetrics& m, const PressureGhostMaps& ghosts,
                     std::array<std::vector<char>, 3> inMatrix, bool pinned);

    const SparseRowMatrix& matrix() const { return matrix_; }
    bool symmetric() const { return symmetric_; }
    bool inMatrix(int d, std::size_t f) const { return inMatrix_[d][f] != 0; }
    std::size_t unknowns() const { return matrix_.rows(); }

    // (grad P)_f . S_f on a padded pressure field with filled dummies.
    double faceGradientFlux(int d, int i, int j, int k, const std::vector<double>& p) const;
    // Solve sum over pressure-driven faces of +/- (grad P)_f . S_f = source (per cell) with the
    // offsets of `ghosts` (same structure as at construction). p: padded, initial guess in,
    // solution with dummies filled out.
    PressureSolveReport solve(const std::vector<double>& source, const PressureGhostMaps& ghosts,
                              PressureSolver& solver, std::vector<double>& p) const;

private:
    const FiniteVolumeMetrics* m_;
    std::array<std::vector<char>, 3> inMatrix_;
    bool pinned_;
    bool symmetric_ = false;
    SparseRowMatrix matrix_;  // minus the operator, positive on the diagonal
};

}  // namespace sailtank
