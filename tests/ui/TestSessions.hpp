#pragma once
// A complete, valid session for the UI tests: a 4 m Wigley model heeled 15 deg with a rudder,
// true wind and the Eq. 23 autopilot, so that every live control has a field to edit.
#include "app/Session.hpp"

namespace sailtank::testsession {

inline Session heeledWigley() {
    Session s;
    s.description = "Wigley model heeled 15 deg (UI test)";
    s.hull.shape = WigleyHull{4.0, 0.4, 0.25, 0.15};
    s.hull.reference_length_m = 4.0;
    s.hull.attitude.heel_deg = 15.0;
    s.mass.mass_kg = 200.0;
    s.mass.cg_m = Vec3(0.0, 0.0, -0.05);
    FoilSpec rudder;
    rudder.span_m = 0.3;
    rudder.root_chord_m = 0.12;
    rudder.tip_chord_m = 0.08;
    rudder.position_m = Vec3(-1.8, 0.0, -0.05);
    s.appendages.rudder = rudder;
    WindSpec wind;
    wind.true_wind_speed = SpeedValue{SpeedValue::Unit::Knots, 14.0};
    wind.true_wind_angle_deg = 45.0;
    s.wind = wind;
    AutopilotSpec autopilot;
    autopilot.gp = 3.75;
    autopilot.gd = 3.0;
    autopilot.target_heading_deg = -4.0;
    s.autopilot = autopilot;
    s.procedure.speed = SpeedValue{SpeedValue::Unit::MetresPerSecond, 1.5};
    return s;
}

}  // namespace sailtank::testsession
