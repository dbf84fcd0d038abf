#include "solver/motion/Autopilot.hpp"

#include <algorithm>
#include <cmath>

#include "solver/core/Attitude.hpp"

namespace sailtank {

AutopilotGains AutopilotGains::fromNonDimensionalGains(double gp, double gd,
                                                       const ReferenceScales& s) {
    return {gp / s.timeScale_s(), gd};
}

double headingError(double target, double heading) {
    return std::remainder(target - heading, 2.0 * kPi);
}

double updateRudder(const AutopilotState& pilot, const RudderLimits& limits, double rudder,
                    double e0, double e1, double dt) {
    if (!pilot.engaged) return rudder;
    const double change = pilot.gains.proportional_per_s * 0.5 * (e0 + e1) * dt +
                          pilot.gains.derivative * std::remainder(e1 - e0, 2.0 * kPi);
    const double maxChange = limits.maxRate_radps * dt;
    const double next = rudder + std::clamp(change, -maxChange, maxChange);
    return std::clamp(next, -limits.maxAngle_rad, limits.maxAngle_rad);
}

}  // namespace sailtank
