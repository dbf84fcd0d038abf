#pragma once
// Plain data a tank scene is drawn from: surface meshes in ground coordinates with point fields.
// No VTK here, so the solver side (hull panels, free-surface grid, sections, motion histories) can
// fill it without knowing how it is drawn. Positions in metres, ground frame (solver/core/Attitude).
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "solver/core/Attitude.hpp"

namespace sailtank {

// Point-field names, the same in memory and in the .vtp files of a result directory.
inline constexpr const char* kFieldPressureCoefficient = "Cp";  // p / (rho U^2 / 2) [-]
inline constexpr const char* kFieldWaveHeight = "h";            // free-surface elevation [m]
inline constexpr const char* kFieldVelocity = "velocity";       // flow velocity, ground frame [m/s]

// A surface of triangles and quadrilaterals (point indices, counter-clockwise seen from outside).
struct SurfaceMesh {
    std::vector<Vec3> points;
    std::vector<std::array<int, 3>> triangles;
    std::vector<std::array<int, 4>> quads;
    std::map<std::string, std::vector<double>> pointScalars;  // one value per point
    std::map<std::string, std::vector<Vec3>> pointVectors;    // one vector per point

    bool empty() const { return points.empty(); }
};

// What one frame of the tank shows. Absent parts are not drawn; a transverse section carries
// "velocity" (vectors) and "Cp" (colour).
struct TankSceneData {
    std::optional<SurfaceMesh> hull;          // field "Cp" when the flow is known
    std::optional<SurfaceMesh> freeSurface;   // field "h"
    std::optional<SurfaceMesh> section;       // a plane x = const with "velocity" and "Cp"
    double time_s = 0.0;
};

// The boat's appendages (keel fin, bulb, rudder, trim tab) and sails: geometry from the session
// at the boat's pose, without fields, ground coordinates [m]. Kept apart from TankSceneData,
// which carries what the flow solver computes.
struct RigMeshes {
    std::optional<SurfaceMesh> appendages;
    std::optional<SurfaceMesh> sails;
};

}  // namespace sailtank
