#pragma once
// Where the boat is in a frame: its attitude (the hull-fixed -> ground transform of
// solver/core/Attitude.hpp) and the angles of its moving appendages. A run reports one per step
// so that the view can draw the boat there. Plain data: no Qt, no VTK.
#include "solver/core/Attitude.hpp"
#include "solver/motion/MotionHistory.hpp"

namespace sailtank {

struct BoatPose {
    Attitude attitude;
    double rudder_rad = 0.0;   // about the rudder's span axis, trailing edge to port +
    double trimTab_rad = 0.0;  // likewise for the trim tab
};

// Where a history row of the coupled boat has it: the hull-fixed origin from the CG `cg_m`
// (hull-fixed), x = R X + origin.
BoatPose historyPose(const HistoryRow& row, const Vec3& cg_m);

// The pose drawn in a tank that moves with the boat: heel, trim, heading and sinkage as they
// are, the horizontal position at the centre of the water shown.
BoatPose tankPose(BoatPose pose);

}  // namespace sailtank
