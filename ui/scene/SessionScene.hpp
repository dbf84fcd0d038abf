#pragma once
// The scene of a session before any flow is computed: its hull, placed at the session's
// attitude, on a flat free surface (h = 0).
#include <filesystem>
#include <optional>

#include "app/Session.hpp"
#include "solver/geometry/HullSurface.hpp"
#include "app/results/SceneData.hpp"
#include "ui/scene/TankScene.hpp"

namespace sailtank {

// The hull surface as quads over (Xs, theta): `stations` along the axis, `girth` points once
// round the closed section (shell and deck), in ground coordinates of `placed`.
SurfaceMesh hullSurfaceMesh(const PlacedHull& placed, int stations = 81, int girth = 96);

// z = 0 over a rectangle round the hull: one length ahead and behind, 0.75 length abeam.
SurfaceMesh flatFreeSurfaceMesh(double xMin, double xMax, double yMin, double yMax, int nx, int ny);

// The session's view section in scene terms; nullopt where the scene has no equivalent
// (eddy viscosity is not drawn yet). "perspective" is the three-quarter bow view.
CameraView sceneView(CameraPreset preset);
std::optional<SceneField> sceneField(ViewField field);
std::optional<ColourRange> sceneColourRange(const ViewSpec& view);  // nullopt: automatic

// `sessionFile` locates a relative hull file (app/SessionHull). Throws SessionError for a hull
// file that cannot be read.
TankSceneData sessionSceneData(const Session& session, const std::filesystem::path& sessionFile);

}  // namespace sailtank
