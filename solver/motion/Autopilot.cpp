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

double updateRudder(AutopilotState& pilot, const RudderLimits& limits, double rudder,
                    double e0, double e1, double dt) {
    if (!pilot.engaged) return rudder;
    const double change = pilot.gains.proportional_per_s * 0.5 * (e0 + e1) * dt +
                          pilot.gains.derivative * std::remainder(e1 - e0, 2.0 * kPi);
    pilot.commandedRudder_rad =
        std::clamp(pilot.commandedRudder_rad + change, -limits.maxAngle_rad, limits.maxAngle_rad);
    const double maxChange = limits.maxRate_radps * dt;
    return rudder + std::clamp(pilot.commandedRudder_rad - rudder, -maxChange, maxChange);
}

}  // namespace sailtank
