#pragma once
// The flow solver of WISDAM-VII type: momentum and mass conservation in control volumes that
// deform in time (Eqs. 1-2, ALE), cell-centred finite volumes on a structured curvilinear grid,
// MAC-type time marching: explicit momentum predictor, Poisson equation for the kinematic
// pressure, projection of the momentum-interpolated face fluxes and the cell velocities.
//
//   FlowSolver solver(model);
//   FlowState state = makeFlowState(model, grid, u0);
//   while (...) { fill state.eddyViscosity; solver.step(state, solver.stableTimeStep(state)); }
#include <memory>
#include <stdexcept>
#include <string>

#include "solver/flow/FlowModel.hpp"
#include "solver/flow/FlowState.hpp"
#include "solver/flow/PressureSolver.hpp"

namespace sailtank {

// The grid and body motion at the end of a step (t + dt) of a moving-grid computation.
struct GridMotion {
    StructuredGrid grid;
    std::vector<RigidBodyMotion> bodies;
};

// The stable time step and what sets it: the cell, and whether the viscous (else the
// convective Courant) limit.
struct TimeStepLimit {
    double timeStep = 0.0;
    GridIndex cell;
    bool viscous = false;
};

struct StepReport {
    double timeStep = 0.0;
    double maxCourant = 0.0;     // dt sum_f |F_f - dV_f/dt| / (2 V), after the step
    double maxDivergence = 0.0;  // max |sum_f F_f| / V after the projection
    double predictedDivergence = 0.0;  // the same for the predicted fluxes F* before it
    PressureSolveReport pressure;
    // Wall-clock seconds of the phases: momentum predictor (with dummy cells and metrics of a
    // new grid), pressure equation (right-hand side and solve), projection and checks.
    double momentumSeconds = 0.0, pressureSeconds = 0.0, projectionSeconds = 0.0;
};

// A diverged step: names the step, the cell and the quantity; the state is left as it was
// before the step (the last good state).
class FlowBlowUp : public std::runtime_error {
public:
    FlowBlowUp(long step, GridIndex cell, std::string quantity, double value);
    long step;
    GridIndex cell;
    std::string quantity;
    double value;
};

class FlowSolver {
public:
    explicit FlowSolver(FlowModel model);
    ~FlowSolver();
    FlowSolver(const FlowSolver&) = delete;
    FlowSolver& operator=(const FlowSolver&) = delete;

    const FlowModel& model() const { return model_; }

    // The time step of the Courant and viscous limits of SchemeOptions for the state's fluxes.
    double stableTimeStep(const FlowState& state) const;
    // The same, with the cell that sets it and which limit it is.
    TimeStepLimit timeStepLimit(const FlowState& state) const;
    // One step on a fixed grid with fixed body motion.
    StepReport step(FlowState& state, double dt);
    // One step to a new grid (same topology) and body motion at t + dt.
    StepReport step(FlowState& state, double dt, const GridMotion& next);

    // The velocity gradient gradU(r, c) = d u_r / d x_c of every cell, with the boundary
    // conditions' dummy cells: what a turbulence model needs to fill state.eddyViscosity.
    std::vector<Mat3> velocityGradient(const FlowState& state) const;
    // sum_f F_f / V per cell of the state (the continuity residual).
    std::vector<double> divergence(const FlowState& state) const;
    // With SchemeOptions::pressurePreconditionerReuse = K > 0, the step from a state whose step
    // count is a multiple of K (a restart point: restartPoint(state.step)) builds a new
    // preconditioner on the next grid's pressure matrix, and the K - 1 steps after it keep it (or
    // renew it sooner, as their solves say). What they do thus follows from the state at the restart point: a run resumed from one
    // repeats the uninterrupted run bit for bit; resumed from another state, it agrees to the
    // pressure tolerance. Every state is a restart point with K = 0.
    bool restartPoint(long step) const {
        const int K = model_.scheme.pressurePreconditionerReuse;
        return K <= 0 || step % K == 0;
    }
    // The next step to a new grid builds a new preconditioner whatever the step count: for a
    // caller that steps copies of one state or goes back to an earlier one (the coupled boat's
    // trial steps and added-mass probes), whose sequence of matrices no step count describes.
    void renewPressurePreconditioner() { renewPreconditioner_ = true; }
    // Replace the pressure solver (benchmarks compare hypre and Eigen).
    void setPressureSolver(std::unique_ptr<PressureSolver> solver);
    const PressureSolver& pressureSolver() const { return *pressureSolver_; }
    // Whether face `index` of direction d counts in the Courant number (not when its convection
    // is implicit: SchemeOptions::implicitConvectionFaces).
    bool explicitConvection(int d, int index) const {
        return !(d == model_.scheme.implicitViscousDirection && index < model_.scheme.implicitConvectionFaces);
    }
    // Whether the cells of layer i of direction 0 have all their convection and orthogonal
    // viscous terms implicit, out of the time-step limits (SchemeOptions::implicitEndLayers).
    bool implicitEndCell(int i) const { return inEndLayer(i, model_.ni, model_.scheme.implicitEndLayers); }

private:
    struct Cache;
    StepReport advance(FlowState& state, double dt, const GridMotion* next);

    FlowModel model_;
    std::unique_ptr<PressureSolver> pressureSolver_;
    std::unique_ptr<Cache> cache_;
    bool renewPreconditioner_ = false;
};

}  // namespace sailtank
