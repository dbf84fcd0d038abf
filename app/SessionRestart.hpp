#pragma once
// The restart section of a session: the complete YachtState of an interrupted run (rigid body,
// controls, autopilot, wind, procedure phase and anchor, step count), written with shortest
// round-trip numbers so that a resumed run continues bit for bit.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "solver/motion/SailingYacht.hpp"

namespace sailtank {

// {"yacht_state": {...}, "time_step_s": dt}
nlohmann::ordered_json restartSection(const YachtState& state, double timeStep_s);
// Throws SessionError naming `file` and the JSON pointer (/restart/yacht_state/...) of a missing
// or malformed field.
YachtState yachtStateFromRestart(const nlohmann::ordered_json& restart,
                                 const std::filesystem::path& file);
double restartTimeStep(const nlohmann::ordered_json& restart, const std::filesystem::path& file);

}  // namespace sailtank
