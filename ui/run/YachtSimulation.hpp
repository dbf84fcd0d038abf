#pragma once
// The desktop's runs of a session, stepped on the worker thread, set up as `sailtank-cli run`
// sets them up (app/SessionRun): the coupled boat of solver/motion with the fast hull model or
// the CFD hull forces, or, for a towing procedure with CFD, the CFD towing tank. CFD runs report
// the flow's scene (hull Cp, free-surface h) copied on the worker at a bounded rate.
#include <chrono>
#include <filesystem>

#include "app/Session.hpp"
#include "app/SessionRun.hpp"
#include "ui/run/RunController.hpp"

namespace sailtank {

// Where the flow's scene goes with a sample: at most once per `interval` of wall-clock time
// (the first step's always), so that the worker copies the fields and the view redraws a few
// times a second however short the steps are.
inline constexpr std::chrono::milliseconds kFlowSceneInterval{300};

// runsInTowingTank(session, source) ? towingTankSimulation : yachtSimulation.
// Throws SessionError (naming file and field) when the session cannot be run.
SimulationRun sessionSimulation(const Session& session, const std::filesystem::path& sessionFile,
                                HullForceSource source);
SimulationRun yachtSimulation(const Session& session, const std::filesystem::path& sessionFile,
                              HullForceSource source = HullForceSource::Fast);
// The hull towed at the session's attitude until Ct is steady (issue 5); no live controls.
SimulationRun towingTankSimulation(const Session& session, const std::filesystem::path& sessionFile);

}  // namespace sailtank
