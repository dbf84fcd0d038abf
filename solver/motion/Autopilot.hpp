#pragma once
// Rudder autopilot of the paper's course-change manoeuvre, Eq. 23 in rate form:
//   d(delta_c)/dt = Gp psi_e + Gd d(psi_e)/dt,   psi_e = psi_target - psi (heading error)
// for the commanded rudder angle delta_c (clipped to the angle limit; a step of the target
// gives the command a kick of Gd times the step), which the steering gear follows at no more
// than its rate limit. Integrating the command rather than the clipped rudder keeps the
// result independent of the time step when the rate limit is active. delta > 0 turns the bow to port (heading +), so a positive
// error asks for positive rudder. Gains in SI (Gp [1/s], Gd [-]); the paper's gains are per
// non-dimensional time t' = t U / L, converted by fromNonDimensionalGains:
//   Gp_SI = Gp' U / L,  Gd_SI = Gd'.
#include "solver/core/Attitude.hpp"
#include "solver/core/Scales.hpp"

namespace sailtank {

struct AutopilotGains {
    double proportional_per_s = 0.0;  // Gp
    double derivative = 0.0;          // Gd
    static AutopilotGains fromNonDimensionalGains(double gp, double gd, const ReferenceScales& s);
};

struct RudderLimits {
    double maxAngle_rad = degToRad(30.0);
    double maxRate_radps = degToRad(15.0);  // per second
};

struct AutopilotState {
    bool engaged = false;
    AutopilotGains gains{};
    double targetHeading_rad = 0.0;
    double commandedRudder_rad = 0.0;  // delta_c
};

// Heading error wrapped to (-pi, pi].
double headingError(double target_rad, double heading_rad);

// Advances the command over dt by Eq. 23 with the errors at the two ends of the step
// (trapezoid for Gp, exact for Gd) and returns the rudder angle after dt, moved towards the
// command at no more than the rate limit. Disengaged: command and rudder unchanged.
double updateRudder(AutopilotState& pilot, const RudderLimits& limits, double rudder_rad,
                    double errorBefore_rad, double errorAfter_rad, double dt);

}  // namespace sailtank
