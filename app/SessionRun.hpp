#pragma once
// The runs a session describes, set up once for every front end (`sailtank-cli run` and the
// desktop's worker thread): which hull forces, and from them either the CFD towing tank (a towing
// procedure with CFD, issue 5) or the coupled boat of solver/motion (SailingYacht with the fast
// hull model or the CFD hull forces of CfdHullForces), started from rest or resumed from the
// restart file of an interrupted run. The front ends own their step loops and outputs.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/Session.hpp"
#include "solver/motion/SailingYacht.hpp"
#include "solver/tank/CfdHullForces.hpp"
#include "solver/tank/TowingRun.hpp"

namespace sailtank {

// Where the hull's hydrodynamic loads come from: the fast model (DSYHS + ITTC-1957 +
// hydrostatics) or the CFD flow of the towing tank.
enum class HullForceSource { Fast, Cfd };

// "fast" / "cfd", as `run --hull-forces` and a restart section's "hull_forces" spell them.
std::optional<HullForceSource> hullForceSourceFromName(const std::string& name);
const char* hullForceSourceName(HullForceSource source);
// What a session asks for when the front end is not told: the hull forces of the run its restart
// section continues ("hull_forces"), else the fast model.
HullForceSource sessionHullForceSource(const Session& session);
// A towing procedure with CFD runs in the CFD towing tank; everything else with SailingYacht.
bool runsInTowingTank(const Session& session, HullForceSource source);

// The restart section of `restartFile` (the restart.json of an interrupted run), which must
// have `required` (a key of the section; empty: the section itself, described by
// `expectation`) and be the session's own (the same session but for its restart section).
// SessionError naming the file and pointer otherwise; its warnings are appended to `warnings`.
nlohmann::ordered_json sessionRestartSection(const std::filesystem::path& restartFile, const Session& session,
                                             const std::filesystem::path& sessionFile,
                                             const std::string& required, const std::string& expectation,
                                             std::vector<std::string>& warnings);

// The step the interrupted run of a restart section had reached (the towing tank's step, the
// boat's step count); nullopt where the section has neither.
std::optional<long> restartStep(const nlohmann::ordered_json& section);

// The step an interrupted run of the coupled boat ends at: its restart section's last_step, else
// the session's at the section's time step (sessionLastStep). SessionError naming `restartFile`.
long restartLastStep(const nlohmann::ordered_json& section, const Session& session,
                     const std::filesystem::path& restartFile);

// Where the CFD flow of an interrupted run goes: STEM_tank.bin beside its restart file STEM.json
// (restart.json: restart_tank.bin), named in the restart section relative to that file.
std::filesystem::path restartTankStateFile(const std::filesystem::path& restartFile);

// The CFD towing tank of a towing session: its model (sessionTankModel), the steady-state
// criterion (sessionTowingCriterion), the tank and its state, the water at rest at step 0.
class SessionTowingTank {
public:
    SessionTowingTank(const Session& session, const std::filesystem::path& sessionFile);

    // The state of the interrupted run of `restartFile` (its /restart/tank_state file), stepped
    // on to the section's step where the file holds the restart point before it.
    void resume(const std::filesystem::path& restartFile, std::vector<std::string>& warnings);

    const TankModel& model() const { return tank_.model(); }
    const ReferenceScales& scales() const { return tank_.model().scales; }
    TowingTank& tank() { return tank_; }
    TankState& state() { return state_; }
    const TankState& state() const { return state_; }
    TowingRunCriterion& criterion() { return criterion_; }

    // The restart section of the run as it stands between two steps, for a session saved as
    // `restartFile` (what resume() reads back); writes the flow to restartTankStateFile. Between
    // two restart points (TowingTank::restartPoint) that stepOnce() stepped through, the flow
    // written is the one at the last restart point, and the section's step the one reached:
    // resume() repeats the steps between, so that the resumed run goes on bit for bit.
    nlohmann::ordered_json restartSection(const std::filesystem::path& restartFile) const;

    // One step of runTowingTank (so that the steady-state window lives in the state as ever);
    // false once the run is complete (steady, or the step or time limit). FlowBlowUp and grid
    // failures propagate with the state the last good one.
    bool stepOnce(const TowingRunCallbacks& callbacks = {});
    // The result of the last stepOnce() that ended the run.
    const TowingRunResult& result() const { return result_; }

private:
    Session session_;
    std::filesystem::path file_;
    TowingTank tank_;
    TowingRunCriterion criterion_;
    TankState state_;
    TankState restartPoint_;  // the state at the last restart point stepOnce() or resume() reached
    TowingRunResult result_;
};

// The coupled boat of a session (any procedure): SailingYacht with the chosen hull forces, its
// state, time step and last step. With CFD the flow starts from the water at rest round the
// initial state.
class SessionYacht {
public:
    SessionYacht(const Session& session, const std::filesystem::path& sessionFile, HullForceSource source);

    // The state, time step, last step and (CFD) flow of the interrupted run of `restartFile`.
    void resume(const std::filesystem::path& restartFile, std::vector<std::string>& warnings);

    // The restart section of the run as it stands between two steps, ending at `lastStep`, for a
    // session saved as `restartFile` (what resume() reads back); with CFD it writes the flow to
    // restartTankStateFile.
    nlohmann::ordered_json restartSection(const std::filesystem::path& restartFile, long lastStep) const;

    SailingYacht& yacht() { return *yacht_; }
    YachtState& state() { return state_; }
    const YachtState& state() const { return state_; }
    double timeStep() const { return dt_; }
    // The step the session's run ends at (its duration or max_steps), or the interrupted run's.
    long lastStep() const { return lastStep_; }
    // Null with the fast model.
    const std::shared_ptr<CfdHullForces>& cfdHullForces() const { return cfd_; }
    // The fast model's notes on the session (e.g. coefficients outside their fitted range).
    const std::vector<std::string>& warnings() const { return warnings_; }

private:
    Session session_;
    std::filesystem::path file_;
    std::vector<std::string> warnings_;
    YachtState state_;
    std::shared_ptr<CfdHullForces> cfd_;
    std::unique_ptr<SailingYacht> yacht_;
    double dt_ = 0.0;
    long lastStep_ = 0;
};

}  // namespace sailtank
