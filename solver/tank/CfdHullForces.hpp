#pragma once
// The hull forces of the CFD towing tank with the hull driven by the rigid body (paper Fig. 2):
// the flow of TowingTank stepped from the accepted state n to the rigid body's trial state n+1
// (its attitude moves the O-O grid, its velocity and acceleration move the no-slip wall, Eqs.
// 4-8), the loads of Eqs. 14-15 of the new flow returned in SI, ground frame, about the CG; the
// hull's weight is left to the rigid body. A flow solver's forces belong to its current flow,
// so forces() answers at the accepted or the latest trial state only.
#include <functional>
#include <optional>
#include <string>

#include "solver/motion/HullForces.hpp"
#include "solver/tank/TowingTank.hpp"

namespace sailtank {

// The rigid body's motion over a step from `from` to `to` (dt_s seconds) as the flow solver's
// hull motion at `to` (Eq. 4), non-dimensional on L and U: the CG x / L, v / U, omega L / U in
// the ground frame, and the accelerations of the step, (v_to - v_from) / dt. The one conversion
// between solver/motion and the flow; the attitude is RigidBodyState::attitude.
RigidBodyMotion flowHullMotion(const RigidBodyState& from, const RigidBodyState& to, double dt_s,
                               const ReferenceScales& scales);

// The body state a fraction s in [0, 1] of the way from `from` to `to`: positions, velocities
// and time linear, orientation by slerp (the flow's sub-steps inside one rigid-body step).
RigidBodyState interpolateBodyState(const RigidBodyState& from, const RigidBodyState& to, double s);

// The flow step at the scheme's Courant number `courant` for the water's velocity relative to a
// grid that moves with the body, sum_f |(u - v_b(x_f)) . A_f| dt / (2 V) <= C: the flow's own
// limit sees only the fluxes of the step before, nothing of a hull set moving through water at
// rest. The faces whose convection is implicit are left out, as in the flow's own limit
// (FlowSolver::explicitConvection): counted, they held the IACC's flow at dt 2.5e-5 L / U at
// speed, 505 flow steps per rigid-body step against 98; so are the cells of the implicit pole
// layers (FlowSolver::implicitEndCell). Infinite where no explicit face has a relative flux.
double motionTimeStep(const StructuredGrid& g, const std::vector<Vec3>& velocity, const RigidBodyMotion& body,
                      double courant, const FlowSolver& flow);

struct CfdStartOptions {
    // A body that starts moving starts in a flow that moves with it: the hull towed at its initial
    // attitude from rest to its initial velocity over rampTime along the towing tank's start
    // (TankModel::startupTime, 0.5 (1 - cos(pi t / T))), then holdTime at that velocity, before
    // t = 0 (in L / U; rampTime <= 0: the model's startupTime, or TankModel's default where that
    // is 0). A hull set moving through water at rest throws the bow wave over the deck in its
    // first step.
    double rampTime = 0.0;
    double holdTime = 0.0;
};

class CfdHullForces final : public HullForces {
public:
    // The tank's hull, scales, grid, numerics and free surface; its attitude, towing and
    // moment reference are replaced by the body's: the hull starts at `initial` in the flow of
    // CfdStartOptions (the water at rest where the body is at rest). Throws
    // std::invalid_argument naming the field for an unusable model.
    CfdHullForces(TankModel model, MassProperties mass, const RigidBodyState& initial, CfdStartOptions start = {});

    std::string name() const override;
    bool evaluatesTrialStates() const override { return false; }
    // The loads of the flow at `state`: the accepted flow, or the trial flow of the last
    // advance(). Throws std::logic_error at any other time.
    HullLoad forces(const RigidBodyState& state) override;
    // The accepted flow copied and stepped to `trial` over dt [s], in flow steps no longer than
    // the flow's stable time step, the body moving along interpolateBodyState between them.
    void advance(const RigidBodyState& from, const RigidBodyState& trial, double dt) override;
    void accept() override;
    // The pressure's answer to the wall acceleration (Eq. 8) of the initial flow: one flow step
    // with a unit acceleration of each DOF against one without, -dF/da on the diagonal.
    AddedMass addedMass() const override { return addedMass_; }

    const TowingTank& tank() const { return tank_; }
    // The accepted flow: with the rigid body's state, everything a run needs to resume.
    const TankState& flow() const { return accepted_.flow; }
    // Continue from a flow written by an interrupted run, accepted at body state `body`.
    void resume(TankState flow, const RigidBodyState& body);
    // The last flow step of the last advance() and how many it took.
    const TankStepReport& lastFlowStep() const { return lastReport_; }
    int flowStepsOfLastAdvance() const { return lastFlowSteps_; }

private:
    struct Evaluated {
        TankState flow;
        double time_s = 0.0;  // the body's time this flow belongs to
        HullLoad load;
    };
    // The loads of `flow` at the body's state, with the acceleration its wall last moved with.
    HullLoad hullLoad(const TankForces& forces, const TankState& flow, const RigidBodyState& state) const;
    // The flow stepped over dt [s] with the body along path(s), s in [0, 1], in flow steps no
    // longer than its stable step; returns the number of flow steps.
    int stepFlow(TankState& flow, const std::function<RigidBodyState(double)>& path, double dt_s);
    TankState startedFlow(const RigidBodyState& initial, const CfdStartOptions& start);
    AddedMass probeAddedMass(const RigidBodyState& body);

    MassProperties mass_;
    TowingTank tank_;
    HullHydrostaticRestoring restoring_;
    Evaluated accepted_;
    std::optional<Evaluated> trial_;
    TankStepReport lastReport_;
    int lastFlowSteps_ = 0;
    AddedMass addedMass_ = AddedMass::Zero();
};

}  // namespace sailtank
