#pragma once
// The constant part of a flow computation: grid topology, boundary conditions per grid side (or
// index range of a side), Reynolds number and the scheme options. Everything that changes in
// time lives in FlowState.
#include <memory>
#include <string>
#include <vector>

#include "solver/flow/FlowBoundary.hpp"

namespace sailtank {

enum class GridSide { iMin, iMax, jMin, jMax, kMin, kMax };
inline int sideDirection(GridSide s) { return int(s) / 2; }
inline bool sideIsMax(GridSide s) { return int(s) % 2 == 1; }
const char* sideName(GridSide s);

// A boundary condition on the cells [aBegin, aEnd) x [bBegin, bEnd) of one side, a along the
// direction (d+1)%3 and b along (d+2)%3 of the side's normal direction d. The default range
// (aEnd, bEnd < 0) is the whole side.
struct BoundaryPatch {
    GridSide side = GridSide::iMin;
    std::shared_ptr<const BoundaryCondition> condition;
    int aBegin = 0, aEnd = -1, bBegin = 0, bEnd = -1;
};

enum class TimeScheme {
    EulerExplicit,  // first order, as in the paper
    AdamsBashforth2,  // second order for convection and diffusion (grid-motion flux stays Euler)
};

enum class PressureSolverKind { HypreBoomerAMG, EigenBiCGSTAB };

struct SchemeOptions {
    // Third-order upwind face value u_f = central4 + sign(w) kappa D3 / 12 along each grid line:
    // kappa = 1 the standard third-order upwind scheme, kappa = 3 Kawamura-Kuwahara.
    double upwindDissipation = 1.0;
    TimeScheme timeScheme = TimeScheme::EulerExplicit;
    double courantNumber = 0.5;   // target for FlowSolver::stableTimeStep
    double viscousNumber = 0.8;   // fraction of the explicit viscous limit
    double blowUpCourant = 5.0;   // a step above this local Courant number is a blow-up
    // Grid direction (0 i, 1 j, 2 k) whose orthogonal viscous term is implicit (backward Euler,
    // a tridiagonal solve along each grid line): lifts the explicit viscous limit of cells thin
    // in that direction, i.e. the wall-normal one next to a no-slip wall at y+ ~ 1, which at
    // Re 1e6 would otherwise cap the step near 1e-4 L/U. -1: everything explicit (the paper).
    int implicitViscousDirection = -1;
    // With implicitViscousDirection >= 0: the convection by the flux relative to the grid through
    // the first implicitConvectionFaces faces of each line of that direction from its low end (the
    // wall) first-order upwind and implicit (backward Euler, in the same delta form), and those
    // faces out of the Courant limit.
    // Where the grid slides along a curved wall (the pole cells at FP and AP), its faces, chords of
    // the hull, are not carried rigidly with it: the wall face's swept volume differs from the
    // body's, and in a y+ ~ 1 cell the flux relative to the grid through the wall face and the one
    // above it alone set Courant numbers of 2 to 5. Only there, where the wall-normal flow is the
    // grid's artefact: implicit everywhere, the first-order operator damps a heaving hull's flow
    // (an amplitude ratio of 22 per period).
    int implicitConvectionFaces = 0;
    // A second grid direction whose orthogonal viscous term is implicit (viscous only), solved
    // after implicitViscousDirection's lines in the same delta form: a sequential splitting of the
    // two backward-Euler factors, first order in time and with the explicit scheme's steady state.
    // For cells thin in two directions, such as those under a free surface whose girthwise (j)
    // spacing is graded towards the surface away from the wall-normal (k) wall: on the 180k-cell
    // Wigley grid one in the wake, 1.7e-3 L high under the surface with an eddy viscosity of
    // 1000 nu, held the step at 9.9e-4 L/U, where the flow's Courant limit is 1.7e-3. -1: none.
    int secondImplicitViscousDirection = -1;
    // The cells of the first and last implicitEndLayers layers of grid direction 0 (i <
    // implicitEndLayers, i >= ni - implicitEndLayers): their convection relative to the grid
    // (first-order upwind) and their orthogonal viscous terms of every direction implicit, in the
    // delta form (implicitEndLayerTransport), and the cells out of both time-step limits. For the
    // wedge cells round the pole lines of an O-O grid, whose girthwise width vanishes at the pole:
    // at the stem the flow splits girthwise through them, and on a 20k-cell Wigley grid one such
    // cell held the step 6.5 times below the rest of the grid. The explicit part keeps the
    // scheme's face values (a deferred correction): the implicit part vanishes in a steady state,
    // which is the explicit scheme's. With first-order face values in the explicit part too (as
    // at the implicit wall faces) the steady loads moved, because the end cells do not shrink in
    // i as the grid is refined (the end stations' spacing has a floor): the Wigley double body's
    // viscous pressure drag on 5.8k cells went from 0.36e-3 to 0.85e-3 (0.18e-3 of it from the
    // bow's layer, 0.32e-3 from the stern's). Needs implicitViscousDirection != 0 and a
    // non-periodic direction 0.
    int implicitEndLayers = 0;
    PressureSolverKind pressureSolver = PressureSolverKind::HypreBoomerAMG;
    double pressureTolerance = 1e-8;  // relative residual of the pressure equation
    int pressureMaxIterations = 500;
    // hypre: how many new pressure matrices (one per step on a moving grid) may keep the AMG
    // hierarchy built on an earlier one (HyprePressureSolver). Saves the set-up that dominates a
    // moving-grid step. The hierarchy is not part of the state: FlowSolver renews it at every
    // K-th step (FlowSolver::restartPoint), so that a run resumed from such a step repeats the
    // uninterrupted one bit for bit, and from any other agrees to the pressure tolerance.
    // 0: rebuilt every step.
    int pressurePreconditionerReuse = 0;
};

// Whether cell layer i of the ni of direction 0 is one of the `layers` first or last (an end
// layer: SchemeOptions::implicitEndLayers).
inline bool inEndLayer(int i, int ni, int layers) { return i < layers || i >= ni - layers; }

struct FlowModel {
    int ni = 0, nj = 0, nk = 0;
    double reynolds = 100.0;  // Re = U L / nu
    SchemeOptions scheme;
    std::vector<BoundaryPatch> patches;

    // The patches with their default ranges resolved; throws std::invalid_argument naming the
    // side and cell when a boundary face has no condition or two, or when a periodic side is not
    // matched by a periodic opposite side.
    std::vector<BoundaryPatch> resolvedPatches() const;
    // Which patch owns each face of side s, indexed a + na * b; -1 where none.
    std::vector<int> patchOfFaces(GridSide s) const;
    bool periodic(int direction) const;
};

}  // namespace sailtank
