#pragma once
// The files a towing-tank run writes for viewing; ParaView opens each of them as it is.
//   hull.vtp           hull surface, ground frame [m], point data "Cp" [-]
//   free_surface.vtp   free surface, point data "h" [m]   (or free_surface.vts, a structured grid)
//   section.vtp        optional transverse section: point data "velocity" [m/s], "Cp" [-]
// A run that keeps several steps writes them to step_NNNNNN/ (six digits) with the same files.
#include <filesystem>
#include <optional>
#include <vector>

#include "app/results/SceneData.hpp"

namespace sailtank {

inline constexpr const char* kHullFile = "hull.vtp";
inline constexpr const char* kFreeSurfaceFile = "free_surface.vtp";
inline constexpr const char* kFreeSurfaceGridFile = "free_surface.vts";
inline constexpr const char* kSectionFile = "section.vtp";

// Steps present as step_NNNNNN/ folders, ascending; empty when the files lie in dir itself.
std::vector<int> resultSteps(const std::filesystem::path& dir);
// The scene of one step (nullopt: the last one, or dir itself when it has no step folders).
// Throws std::runtime_error naming the folder or file when something is missing or unreadable.
TankSceneData readResultDirectory(const std::filesystem::path& dir,
                                  std::optional<int> step = std::nullopt);
// Writes the present parts of `data` into dir (created if missing), binary-appended XML.
void writeResultDirectory(const std::filesystem::path& dir, const TankSceneData& data);

}  // namespace sailtank
