#pragma once
// The coupled boat: rigid body (Eqs. 12-13) driven by hull, sails, keel, bulb, rudder, gravity and
// artificial damping, steered by the autopilot (Eq. 23) and scheduled by a Procedure. A constant
// model (YachtModel) and a mutable state (YachtState) that holds everything needed to resume.
// One coupled step, each phase a named function:
//   beginPhase  -> the procedure's phase for this time, DOFs anchored, controls changed
//   moveBody    -> rigid-body step from n to n+1 (hull forces of a flow solver held over the
//                  step, with optional sub-iterations)
//   steer       -> rudder from the heading error at n and n+1 (Eq. 23)
//   record      -> history row of the state at n+1 with every load by component
#include <memory>
#include <optional>
#include <string>

#include "solver/core/Scales.hpp"
#include "solver/motion/Autopilot.hpp"
#include "solver/motion/HullForces.hpp"
#include "solver/motion/LiftingSurface.hpp"
#include "solver/motion/MotionHistory.hpp"
#include "solver/motion/Procedure.hpp"
#include "solver/motion/SailPlan.hpp"

namespace sailtank {

struct Appendages {
    LiftingSurface keel{};                 // carries the trim tab (flapChordFraction)
    std::optional<LiftingSurface> bulb{};
    LiftingSurface rudder{};
    KeelRudderInteraction interaction{};
};

struct YachtModel {
    MassProperties mass{};
    Appendages appendages{};
    SailPlan sails{};
    RudderLimits rudderLimits{};
    Procedure procedure{};
    PhysicalConstants constants{};
    CouplingOptions coupling{};  // for hull forces from a flow solver
};
// Throws std::invalid_argument naming the field and the expected value.
void validate(const YachtModel& m);

struct YachtState {
    RigidBodyState body{};
    double rudder_rad = 0.0;
    double trimTab_rad = 0.0;
    AutopilotState autopilot{};
    Wind wind{};
    ProcedureState procedure{};
    long stepCount = 0;
};

struct YachtLoads {
    HullLoad hull;
    SailLoad sails;
    SurfaceLoad keel, bulb, rudder;
    Wrench gravity;
    Wrench total;  // applied (without damping and constraint reactions)
};

// The controls that balance a steady sailing state (used to start a manoeuvre from trim).
struct SailingTrim {
    double trueWindSpeed_mps = 0.0;
    double rudder_rad = 0.0;
    double trimTab_rad = 0.0;
    Vec3 residual = Vec3::Zero();  // ground Fx, Fy [N], Mz [N m] left
    int iterations = 0;
    bool converged = false;
};

class SailingYacht {
public:
    SailingYacht(YachtModel model, std::shared_ptr<HullForces> hull);
    const YachtModel& model() const { return model_; }
    const HullForces& hullForces() const { return *hull_; }

    // One coupled step of dt from state n to n+1; returns the history row of n+1.
    HistoryRow advance(YachtState& state, double dt);

    void beginPhase(YachtState& state) const;
    RigidBodyState moveBody(const YachtState& state, double dt);
    // Eq. 23 between the heading error before the step (with the target then in force) and after.
    void steer(YachtState& state, const RigidBodyState& before, double targetBefore_rad, double dt) const;
    HistoryRow record(const YachtState& state);

    // Every load at a body state with the controls of `state` and given hull forces.
    YachtLoads loads(const YachtState& state, const RigidBodyState& body, const HullLoad& hull) const;
    MotionConstraints constraints(const YachtState& state) const;

    // Newton iteration on true wind speed, rudder and trim tab so that the ground x, y forces
    // and the yaw moment vanish with the body moving as in `state` (fast hull models only).
    SailingTrim balance(const YachtState& state, double twa_rad, double tolerance = 1e-6,
                        int maxIterations = 30);

private:
    YachtModel model_;
    std::shared_ptr<HullForces> hull_;
};

}  // namespace sailtank
