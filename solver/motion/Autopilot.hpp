#pragma once
// Rudder autopilot of the paper's course-change manoeuvre, Eq. 23 in rate form:
//   d(delta)/dt = Gp psi_e + Gd d(psi_e)/dt,   psi_e = psi_target - psi (heading error)
// with rudder angle and rate limits. delta > 0 turns the bow to port (heading +), so a positive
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
};

// Heading error wrapped to (-pi, pi].
double headingError(double target_rad, double heading_rad);

// The rudder angle after dt: Eq. 23 integrated over the step with the errors at its two ends
// (trapezoid for Gp, exact for Gd), the rate and then the angle clipped.
double updateRudder(const AutopilotState& pilot, const RudderLimits& limits, double rudder_rad,
                    double errorBefore_rad, double errorAfter_rad, double dt);

}  // namespace sailtank
