#pragma once
// The session's boat as plain scene data, before any flow is computed: its hull placed at a pose
// on a flat free surface (h = 0), its appendages and sails. No VTK: the desktop's scene, the
// headless renderer and the frames of `sailtank-cli run --screenshot-every` are drawn from it.
#include <filesystem>

#include "app/Session.hpp"
#include "app/results/BoatPose.hpp"
#include "app/results/SceneData.hpp"
#include "solver/geometry/HullSurface.hpp"

namespace sailtank {

// The hull surface as quads over (Xs, theta): `stations` along the axis, `girth` points once
// round the closed section (shell and deck), in ground coordinates of `placed`.
SurfaceMesh hullSurfaceMesh(const PlacedHull& placed, int stations = 81, int girth = 96);

// z = 0 over a rectangle round the hull: one length ahead and behind, 0.75 length abeam.
SurfaceMesh flatFreeSurfaceMesh(double xMin, double xMax, double yMin, double yMax, int nx, int ny);

// A wing-like appendage as a thin planform (one quad, no thickness) in hull-fixed coordinates:
// root quarter-chord point at `position_m`, the span hanging down raked aft by `rake_deg`, the
// quarter-chord line swept aft by `sweep_deg` (as solver/motion/LiftingSurface), turned by
// `deflection_rad` about its span axis (trailing edge to port +).
SurfaceMesh foilPlanformMesh(const FoilSpec& foil, double deflection_rad);
// The bulb as a body of revolution about a hull-fixed X axis through its centre: an ellipsoid of
// its length and diameter.
SurfaceMesh bulbMesh(const BulbSpec& bulb, int stations = 24, int girth = 16);
// The sails as triangles in the centre plane, hull-fixed, with the session's areas and centres of
// effort (a triangle's centroid) and the rig proportions the yacht model assumes
// (app/SessionYacht: the main's centre of effort at 0.4 of the mast height, boom at 0.1, luff on
// the mast; the jib's tack and clew on deck, head on the mast), reefed by `reef` (heights and
// chords scaled, areas by reef^2).
SurfaceMesh sailPlanMesh(const SailPlanSpec& sails);

// The session's boat meshed once in hull-fixed coordinates (hull, appendages, sails) and placed
// at any pose on flat water round it. `sessionFile` locates a relative hull file
// (app/SessionHull); throws SessionError for a hull file that cannot be read.
class SessionBoat {
public:
    SessionBoat(const Session& session, const std::filesystem::path& sessionFile);

    // The session's own attitude, with its initial rudder and trim-tab angles.
    BoatPose sessionPose() const { return pose_; }
    // The hull at `pose`; the free surface (h = 0) stays centred on the hull's mid-length at
    // z = 0 in ground x, y: the tank is drawn moving with the boat.
    TankSceneData place(const BoatPose& pose) const;
    // Appendages and sails at `pose`, with its rudder and trim-tab angles.
    RigMeshes rig(const BoatPose& pose) const;

private:
    Session session_;
    BoatPose pose_;
    SurfaceMesh hull_;   // hull-fixed
    std::optional<SurfaceMesh> sails_;
    double xMid_ = 0.0, length_ = 1.0;
};

// SessionBoat(session, sessionFile).place(its session pose).
TankSceneData sessionSceneData(const Session& session, const std::filesystem::path& sessionFile);

// A flow's scene (ground frame) moved with the boat as tankPose moves it: the hull whose pose is
// `pose` to the horizontal position tankPose(pose) draws it at.
TankSceneData sceneInTank(TankSceneData scene, const BoatPose& pose);

}  // namespace sailtank
