#pragma once
// The run's schedule, as in a towing tank (paper, "Simulation procedure"): phases with a mode for
// each DOF (free / fixed / forced, artificial damping) and changes of the controls when a phase
// begins. At the start of a phase every DOF is anchored at its current value and rate, so fixing
// holds a DOF where it is and forced motions are measured from there.
#include <optional>
#include <string>
#include <vector>

#include "solver/motion/Autopilot.hpp"
#include "solver/motion/RigidBody.hpp"
#include "solver/motion/SailPlan.hpp"

namespace sailtank {

struct ProcedurePhase {
    std::string name{};
    double duration_s = 0.0;  // the last phase lasts for ever
    DofSettings dofs = allFree();
    // Applied when the phase begins (unset: unchanged).
    std::optional<bool> autopilotEngaged{};
    std::optional<double> targetHeading_rad{};
    std::optional<AutopilotGains> gains{};
    std::optional<Wind> wind{};
    std::optional<double> rudder_rad{};
    std::optional<double> trimTab_rad{};
};

struct Procedure {
    std::vector<ProcedurePhase> phases;
};
// Throws std::invalid_argument naming the phase and field.
void validate(const Procedure& p);

struct ProcedureState {
    int phase = -1;   // -1: not started
    DofAnchor anchor{};
};

// Index of the phase that should be active at time t given the current one. The procedure
// starts at t = 0 and each phase is due at the sum of the durations before it.
int phaseAt(const Procedure& p, const ProcedureState& s, double t);

// Towing-tank test: accelerate to speed with all DOFs but heave fixed, then move heel and
// leeway slowly to the target with heave and pitch free (artificially damped), then release the
// chosen DOFs (free, with the same damping setting) and measure.
struct TowingTankTest {
    double speed_mps = 1.0;
    double accelerationTime_s = 10.0;
    double heel_rad = 0.0;
    double leeway_rad = 0.0;         // course along ground x: heading = leeway
    double attitudeRampTime_s = 10.0;
    double heaveDamping = 0.0;       // N s/m
    double pitchDamping = 0.0;       // N m s/rad
    std::vector<Dof> released;       // freed in the last phase
    double releasedDamping = 0.0;
};
Procedure towingTankProcedure(const TowingTankTest& t);

// Forced roll (paper, "Forced roll motion"): towed upright at speed, then rolled about the CG at
// a constant rate with heave free, the other DOFs fixed.
Procedure forcedRollProcedure(double speed_mps, double accelerationTime_s, double rollRate_radps,
                              double rollRampTime_s, double heaveDamping = 0.0);

// Free running under sail and autopilot: the listed DOFs fixed at their initial values.
Procedure freeRunningProcedure(const std::vector<Dof>& fixed = {});

}  // namespace sailtank
