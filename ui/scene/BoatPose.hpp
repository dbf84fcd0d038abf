#pragma once
// Where the boat is in a frame: its attitude (the hull-fixed -> ground transform of
// solver/core/Attitude.hpp) and the angles of its moving appendages. A run reports one per step
// so that the view can draw the boat there. Plain data: no Qt, no VTK.
#include "solver/core/Attitude.hpp"

namespace sailtank {

struct BoatPose {
    Attitude attitude;
    double rudder_rad = 0.0;   // about the rudder's span axis, trailing edge to port +
    double trimTab_rad = 0.0;  // likewise for the trim tab
};

}  // namespace sailtank
