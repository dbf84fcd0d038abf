#pragma once
// Forces and moments of the main hull about the CG (paper Eqs. 14-15: pressure including the
// hydrostatic part, and viscous stress; the hull's gravity is applied with the whole mass by the
// rigid body, not here). One interface, two kinds of source:
//  - a fast model that can be evaluated at any trial state (FastHullModel below);
//  - a flow solver (CfdHullForces of solver/tank), whose forces belong to its current flow: the
//    coupled step holds them over the step (forces at n move the boat to n+1) and may sub-iterate
//    by advancing the flow repeatedly from the same accepted flow to refined trial states.
// The hull's added mass comes with the flow solver's pressure integral (its answer to the wall
// acceleration of Eq. 8); the fast model has none. A flow solver may also give an estimate of it,
// which the coupled step puts on both sides of Eqs. 12-13 against the added-mass instability of
// explicit coupling (coupledStep below): the estimate changes the iteration, not its fixed point.
#include <functional>
#include <memory>
#include <string>

#include "solver/core/Scales.hpp"
#include "solver/geometry/Hydrostatics.hpp"
#include "solver/motion/RigidBody.hpp"

namespace sailtank {

struct HullLoad {
    Wrench total;                 // ground, about the CG
    Wrench hydrostatic;           // buoyancy (the fast model's restoring part)
    Wrench hydrodynamic;          // resistance and side force
    double frictionalResistance_n = 0.0;
    double residuaryResistance_n = 0.0;
    double inducedResistance_n = 0.0;
    double sideForce_n = 0.0;     // + to port of the track
    double leeway_rad = 0.0;      // heading minus course of the hull's reference point
    // The hull's acceleration whose added-mass reaction `total` carries: the CG's dv/dt and the
    // angular acceleration d omega/dt, both ground frame [m/s^2, rad/s^2], that the flow's wall
    // moved with over its last step (Eq. 8). Zero for models without added mass.
    DofVector bodyAcceleration = DofVector::Zero();
};

// Added mass on the diagonal of the DOFs: surge, sway, heave [kg] along the ground axes; roll,
// pitch, yaw [kg m^2] about the ground axes through the CG.
using AddedMass = DofVector;

class HullForces {
public:
    virtual ~HullForces() = default;
    // The labelled source the history carries, e.g. "fast model (not CFD): ...".
    virtual std::string name() const = 0;
    // True if forces() may be called at any trial state (fast models); false for a flow solver.
    virtual bool evaluatesTrialStates() const = 0;
    virtual HullLoad forces(const RigidBodyState& state) = 0;
    // Flow solvers: advance the flow from the accepted state `from` to `trial` over dt (the grid
    // follows the trial motion), so that forces(trial) returns the new flow's loads. Called once
    // per sub-iteration, each time from the same accepted flow; accept() commits the last one.
    virtual void advance(const RigidBodyState& /*from*/, const RigidBodyState& /*trial*/,
                         double /*dt*/) {}
    virtual void accept() {}
    // An estimate of the added mass in the flow's loads, for the coupling's stabilisation (the
    // loads themselves carry the true one). Zero: the model has none.
    virtual AddedMass addedMass() const { return AddedMass::Zero(); }
};

// The applied loads on the body at a state with the hull's part given (the rest: appendages,
// sails, gravity), for coupledStep.
using CoupledLoads = std::function<Wrench(const RigidBodyState&, const HullLoad&)>;

// How a flow solver's hull forces are coupled to the rigid body.
struct CouplingOptions {
    // Rigid-body solves per step: 1 = explicit (forces at n move the boat to n+1); k > 1 repeats
    // the step from n with the mean of the forces at n and at the latest trial n+1 (trapezoidal,
    // second order), the flow advanced afresh from n to each trial.
    int subIterations = 1;
    // Stop the sub-iterations once the hull load of a trial changes from the trial before by
    // less than this, relative to the weight (forces) and the weight times the radius of
    // gyration (moments); 0: always subIterations.
    double tolerance = 0.0;
    // The hull's addedMass() estimate M on both sides of Eqs. 12-13 in the DOFs where it exceeds
    // the body's own mass or inertia (see coupledStep).
    bool addedMassStabilisation = true;
    // Rigid-body solves a step, at least, where the estimate is in use: the explicit step with
    // the estimate alone is marginal there (the flow meets more added mass than the estimate, and
    // the lag left grows the motion; docs/validation.md), two secant sub-iterations are not.
    int stabilisedSubIterations = 3;
};

// What one coupled step did.
struct CouplingReport {
    int iterations = 0;      // rigid-body solves
    double change = 0.0;     // relative change of the hull load at the last sub-iteration
};

// One rigid-body step of dt from `body` with the hull forces of `hull` (paper Fig. 2). A fast
// model is evaluated at every RK4 stage. A flow solver's forces at n are held over the step
// (forces at n move the boat to n+1, whose motion moves the grid); with sub-iterations the step
// is repeated from n with the mean of the forces at n and at the latest trial n+1.
// A flow's force answers the hull's acceleration a with -M_true a: explicitly, a body lighter
// than its added mass (M_true > m) overshoots more each step. With the estimate M of
// hull.addedMass() the free DOFs where it exceeds the body's own mass (inertia) solve
//   explicit:       (m + M) a^{n+1} = F(loads of n) + M a^n
//   sub-iteration:  (m + M/2) a = F(mean of the loads at n and at the trial) + M/2 a_trial
// with a^n, a_trial the accelerations those loads answered (HullLoad::bodyAcceleration). The
// estimate cancels most of the lagged reaction: the error left grows by (M - M_true) / (m + M)
// a step (sub-iterations: (M - M_true) / (2 m + M) an iteration). The sub-iterations converge to
// a = a_trial, where the equation is m a = F: the added mass is counted once, by the flow, and the
// fixed point does not depend on M. Where the estimate is in use the step makes at least
// stabilisedSubIterations solves. The flow of the returned state is accepted.
RigidBodyState coupledStep(HullForces& hull, const MassProperties& mass, const RigidBodyState& body,
                           const MotionConstraints& constraints, const CoupledLoads& loads, double dt,
                           const CouplingOptions& options, CouplingReport* report = nullptr);
RigidBodyState coupledStep(HullForces& hull, const MassProperties& mass, const RigidBodyState& body,
                           const MotionConstraints& constraints, const CoupledLoads& loads, double dt,
                           int subIterations = 1);

// Buoyancy of the hull at the state's attitude: the restoring part of the fast model. The
// geometric implementation integrates the hull surface (solver/geometry Hydrostatics).
class HydrostaticRestoring {
public:
    virtual ~HydrostaticRestoring() = default;
    virtual std::string name() const = 0;
    // Buoyancy force and its moment about the CG, ground frame.
    virtual Wrench restoring(const RigidBodyState& state, const MassProperties& mass) const = 0;
};

// Buoyancy from the hull surface at the state's attitude in the flat free surface z = 0:
// F = rho g V e_z at the centre of buoyancy (solver/geometry Hydrostatics), moment about the CG.
class HullHydrostaticRestoring final : public HydrostaticRestoring {
public:
    HullHydrostaticRestoring(HullSurface hull, HydrostaticsOptions options = {},
                             double gravity = PhysicalConstants{}.gravity);
    HullHydrostaticRestoring(const HullHydrostaticRestoring&) = delete;
    HullHydrostaticRestoring& operator=(const HullHydrostaticRestoring&) = delete;
    std::string name() const override;
    Wrench restoring(const RigidBodyState& state, const MassProperties& mass) const override;
    const Hydrostatics& hydrostatics() const { return hydrostatics_; }

private:
    HullSurface hull_;  // owned: hydrostatics_ refers to it
    HydrostaticsOptions options_;
    Hydrostatics hydrostatics_;
    double gravity_;
};

// Canoe-body particulars for the Delft Systematic Yacht Hull Series regression (upright).
struct CanoeBody {
    double lwl_m = 10.0;
    double bwl_m = 3.0;
    double draft_m = 0.5;                // canoe-body draft Tc
    double volume_m3 = 5.0;              // canoe-body displaced volume
    double waterplaneArea_m2 = 20.0;
    double wettedArea_m2 = 25.0;         // canoe body, upright
    double prismaticCoefficient = 0.55;
    double lcbFraction = 0.53;           // LCB from the forward perpendicular / LWL
    double lcfFraction = 0.56;           // LCF from the forward perpendicular / LWL
    double formFactor = 1.0;             // (1 + k) on the ITTC-57 friction (DSYHS uses 1)
    Vec3 resistanceCentre = Vec3::Zero();  // hull-fixed point where resistance acts
    Vec3 sideForceCentre = Vec3::Zero();   // hull-fixed centre of the canoe body's side force
};
// Throws std::invalid_argument naming the field outside the regression's validity.
void validate(const CanoeBody& hull);

// Fast hull model (not CFD):
//  - buoyancy from a HydrostaticRestoring;
//  - frictional resistance R_f = 1/2 rho U^2 S_c (1 + k) C_f, C_f the ITTC-1957 line at
//    Re = U 0.7 LWL / nu (the DSYHS convention);
//  - residuary resistance R_r = rho g V_c P(Fn), the bare-hull polynomial of Keuning &
//    Sonnenberg (1998), "Approximation of the hydrodynamic forces on a sailing yacht based on the
//    'Delft Systematic Yacht Hull Series'", 15th HISWA Symposium, Amsterdam: coefficients a0..a8
//    at Fn = 0.10 .. 0.60, linear in Fn between them, zero at Fn = 0, extrapolated beyond 0.60
//    with the last interval's slope;
//  - side force of the canoe body as a slender low-aspect-ratio wing mirrored in the free
//    surface (R. T. Jones 1946, NACA Report 835): L = pi q T_e^2 sin(2 beta)/2, T_e = Tc cos(heel),
//    with its induced resistance D_i = L beta / 2; the keel and rudder carry the rest.
// Forces act horizontally (resistance against, side force across, the horizontal velocity of the
// reference points).
class FastHullModel final : public HullForces {
public:
    FastHullModel(CanoeBody hull, MassProperties mass,
                  std::shared_ptr<const HydrostaticRestoring> restoring,
                  PhysicalConstants constants = {});
    std::string name() const override;
    bool evaluatesTrialStates() const override { return true; }
    HullLoad forces(const RigidBodyState& state) override;

    // Rr / (rho g V_c) of the regression at a Froude number (exposed for tests and reports).
    double residuaryResistanceRatio(double froude) const;

private:
    CanoeBody hull_;
    MassProperties mass_;
    std::shared_ptr<const HydrostaticRestoring> restoring_;
    PhysicalConstants constants_;
};

}  // namespace sailtank
