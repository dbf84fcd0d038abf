#pragma once
// The desktop's runs of a session, stepped on the worker thread, set up as `sailtank-cli run`
// sets them up (app/SessionRun): the coupled boat of solver/motion with the fast hull model or
// the CFD hull forces, or, for a towing procedure with CFD, the CFD towing tank; from rest, or
// continuing an interrupted run from its restart file as `run --resume` does. Making the run
// builds nothing: its `prepare` builds the hull model, the grid and the flow on the worker. CFD
// runs report the flow's scene (hull Cp, free-surface h) copied on the worker at a bounded rate.
#include <chrono>
#include <filesystem>
#include <optional>

#include "app/Session.hpp"
#include "app/SessionRun.hpp"
#include "ui/run/RunController.hpp"

namespace sailtank {

// Where the flow's scene goes with a sample: at most once per `interval` of wall-clock time
// (the first step's always), so that the worker copies the fields and the view redraws a few
// times a second however short the steps are.
inline constexpr std::chrono::milliseconds kFlowSceneInterval{300};

// runsInTowingTank(session, source) ? towingTankSimulation : yachtSimulation. With a
// `restartFile` (the restart.json of an interrupted run, or a session saved with its restart
// section) the run continues that run from the step it reached. Throws SessionError (naming file
// and field) for what can be told without building the run (a malformed restart section);
// what building it finds (a missing hull, a grid error) fails the run from its `prepare`.
SimulationRun sessionSimulation(const Session& session, const std::filesystem::path& sessionFile,
                                HullForceSource source,
                                const std::optional<std::filesystem::path>& restartFile = std::nullopt);
SimulationRun yachtSimulation(const Session& session, const std::filesystem::path& sessionFile,
                              HullForceSource source = HullForceSource::Fast,
                              const std::optional<std::filesystem::path>& restartFile = std::nullopt);
// The hull towed at the session's attitude until Ct is steady (issue 5); no live controls.
SimulationRun towingTankSimulation(const Session& session, const std::filesystem::path& sessionFile,
                                   const std::optional<std::filesystem::path>& restartFile = std::nullopt);

}  // namespace sailtank
