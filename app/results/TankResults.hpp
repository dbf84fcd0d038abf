#pragma once
// What a CFD towing run shows and leaves for ParaView, from a TankState: the wetted hull with its
// pressure, the free surface with its height (the scene data of ResultDirectory.hpp), and the
// volume grid with the flow fields. SI and the ground frame in every file.
//   hull.vtp           point data "Cp" = (p + rho g z) / (rho U^2 / 2) = 2 P, the pressure
//                      without its hydrostatic part (Eq. 3's P); cell data "Cp" per face
//   free_surface.vtp   both sheets, point data "h" [m]
//   volume.vts         the O-O grid [m], cell data "velocity" [m/s], "Cp" [-], "nu_t" [m^2/s]
//   *.pvd              ParaView collections of the step_NNNNNN/ snapshots against time [s]
#include <filesystem>
#include <vector>

#include "app/results/SceneData.hpp"
#include "solver/core/Scales.hpp"
#include "solver/tank/TowingTank.hpp"

namespace sailtank {

TankSceneData tankSceneData(const TankState& state, const ReferenceScales& scales);

void writeFlowVolume(const std::filesystem::path& file, const TankState& state, const ReferenceScales& scales);

// One snapshot: hull.vtp, free_surface.vtp and volume.vts in `dir` (created if missing).
void writeTankSnapshot(const std::filesystem::path& dir, const TankState& state, const ReferenceScales& scales);

// DIR/hull.pvd, free_surface.pvd and volume.pvd listing step_NNNNNN/ snapshots at their times.
struct SnapshotEntry {
    long step = 0;
    double time_s = 0.0;
};
void writeSnapshotCollections(const std::filesystem::path& dir, const std::vector<SnapshotEntry>& snapshots);

// The folder name of a snapshot step: step_NNNNNN (six digits), as ResultDirectory reads.
std::string snapshotFolder(long step);

}  // namespace sailtank
