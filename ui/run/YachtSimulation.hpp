#pragma once
// The desktop's run of a session: the coupled boat of solver/motion stepped on the worker thread,
// with the fast hull model (not CFD) until the CFD towing tank provides hull forces.
#include <filesystem>

#include "app/Session.hpp"
#include "ui/run/RunController.hpp"

namespace sailtank {

// Throws SessionError (naming file and field) when the session cannot be run.
SimulationRun yachtSimulation(const Session& session, const std::filesystem::path& sessionFile);

}  // namespace sailtank
