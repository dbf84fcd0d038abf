#pragma once
// The session in the VTK scene: its view section as camera, field and colour range, and its boat
// (app/results/BoatScene.hpp) drawn at a pose.
#include <optional>

#include "app/Session.hpp"
#include "app/results/BoatScene.hpp"
#include "ui/scene/TankScene.hpp"

namespace sailtank {

// The session's view section in scene terms; nullopt where the scene has no equivalent
// (eddy viscosity is not drawn yet). "perspective" is the three-quarter bow view.
CameraView sceneView(CameraPreset preset);
std::optional<SceneField> sceneField(ViewField field);
std::optional<ColourRange> sceneColourRange(const ViewSpec& view);  // nullopt: automatic

// The boat at `pose` into the scene: hull on flat water, appendages and sails.
void drawBoat(TankScene& scene, const SessionBoat& boat, const BoatPose& pose);

}  // namespace sailtank
