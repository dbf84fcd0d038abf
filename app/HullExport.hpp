#pragma once
// The hull surface as triangles, for ParaView (.vtp) and STL viewers.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "solver/geometry/HullSurface.hpp"

namespace sailtank {

struct SurfaceTriangulation {
    std::vector<Vec3> points;
    std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside
};

// A closed triangulation of the hull (shell and deck) on `stations` x `girthPoints` parameter
// points of Eq. 22, in the coordinates the placed hull's attitude gives (ground frame). An end
// section of zero radius becomes one pole vertex; one of finite radius (a transom) is closed by a
// fan from its axis point.
SurfaceTriangulation triangulateHull(const PlacedHull& hull, int stations, int girthPoints);

enum class SurfaceFileFormat { VtkPolyData, Stl };
// From the extension (.vtp, .stl, any case); nullopt for anything else.
std::optional<SurfaceFileFormat> surfaceFileFormat(const std::filesystem::path& file);

// Throws std::runtime_error naming the file if it cannot be written.
void writeSurface(const SurfaceTriangulation& surface, const std::filesystem::path& file,
                  SurfaceFileFormat format, const std::string& name);

}  // namespace sailtank
