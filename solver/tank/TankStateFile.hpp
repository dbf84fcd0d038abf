#pragma once
// The whole TankState in one binary file, so that an interrupted towing run resumes exactly where
// it stopped (bit for bit: the doubles are stored as they are). Written atomically (a temporary
// file renamed over the old one), so a crash while saving keeps the last good state.
#include <filesystem>

#include "solver/tank/TowingTank.hpp"

namespace sailtank {

void writeTankState(const std::filesystem::path& path, const TankState& state);

// Throws std::runtime_error naming the file and what is wrong (not a tank state, truncated, or
// a grid of other dimensions than ni x nj x nk).
TankState readTankState(const std::filesystem::path& path, int ni, int nj, int nk);

}  // namespace sailtank
