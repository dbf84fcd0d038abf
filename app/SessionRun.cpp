#include "app/SessionRun.hpp"

#include <stdexcept>

#include "app/SessionError.hpp"
#include "app/SessionFile.hpp"
#include "app/SessionRestart.hpp"
#include "app/SessionTank.hpp"
#include "app/SessionYacht.hpp"
#include "solver/tank/TankStateFile.hpp"

namespace sailtank {

namespace {

// The session without its run state: what a restart file must share with the session resumed.
Session withoutRestart(Session s) {
    s.restart.reset();
    return s;
}

// The flow state file a restart section names, next to the restart file, on the tank's grid.
TankState restartTankState(const nlohmann::ordered_json& section, const std::filesystem::path& restartFile,
                           const TankModel& model) {
    if (!section.contains("tank_state") || !section["tank_state"].is_string())
        throw SessionError(restartFile.string(), "/restart/tank_state", "the CFD flow state of an interrupted CFD run");
    const std::filesystem::path stateFile = restartFile.parent_path() / section["tank_state"].get<std::string>();
    try {
        return readTankState(stateFile, model.grid.ni, model.grid.nj, model.grid.nk);
    } catch (const std::runtime_error& e) {
        throw SessionError(restartFile.string(), "/restart/tank_state", std::string("a readable tank state: ") + e.what());
    }
}

}  // namespace

std::optional<long> restartStep(const nlohmann::ordered_json& section) {
    if (section.contains("step") && section["step"].is_number_integer()) return section["step"].get<long>();
    const nlohmann::ordered_json::json_pointer boat("/yacht_state/step_count");
    if (section.contains(boat) && section[boat].is_number_integer()) return section[boat].get<long>();
    return std::nullopt;
}

long restartLastStep(const nlohmann::ordered_json& section, const Session& session,
                     const std::filesystem::path& restartFile) {
    if (section.contains("last_step") && section["last_step"].is_number_integer()) return section["last_step"].get<long>();
    return sessionLastStep(session, restartTimeStep(section, restartFile));
}

std::filesystem::path restartTankStateFile(const std::filesystem::path& restartFile) {
    return restartFile.parent_path() / (restartFile.stem().string() + "_tank.bin");
}

std::optional<HullForceSource> hullForceSourceFromName(const std::string& name) {
    if (name == "fast") return HullForceSource::Fast;
    if (name == "cfd") return HullForceSource::Cfd;
    return std::nullopt;
}

const char* hullForceSourceName(HullForceSource source) {
    return source == HullForceSource::Cfd ? "cfd" : "fast";
}

HullForceSource sessionHullForceSource(const Session& session) {
    if (session.restart && session.restart->contains("hull_forces") && (*session.restart)["hull_forces"].is_string())
        if (const auto s = hullForceSourceFromName((*session.restart)["hull_forces"].get<std::string>())) return *s;
    return HullForceSource::Fast;
}

bool runsInTowingTank(const Session& session, HullForceSource source) {
    return source == HullForceSource::Cfd && session.procedure.type == ProcedureType::Towing;
}

nlohmann::ordered_json sessionRestartSection(const std::filesystem::path& restartFile, const Session& session,
                                             const std::filesystem::path& sessionFile,
                                             const std::string& required, const std::string& expectation,
                                             std::vector<std::string>& warnings) {
    const LoadedSession restart = loadSession(restartFile);
    warnings.insert(warnings.end(), restart.warnings.begin(), restart.warnings.end());
    const auto& section = restart.session.restart;
    if (!section || (!required.empty() && !section->contains(required)))
        throw SessionError(restartFile.string(), required.empty() ? "/restart" : "/restart/" + required, expectation);
    if (!(withoutRestart(restart.session) == withoutRestart(session)))
        throw SessionError(restartFile.string(), "",
                           "the restart state of " + sessionFile.string() +
                               " (this file was written for another session)");
    return *restart.session.restart;
}

// ---- the CFD towing tank -----------------------------------------------------------------------

SessionTowingTank::SessionTowingTank(const Session& session, const std::filesystem::path& file)
    : session_(session),
      file_(file),
      tank_(sessionTankModel(session, file)),
      criterion_(sessionTowingCriterion(session, tank_.model())),
      state_(tank_.initialState()),
      restartPoint_(state_) {}

void SessionTowingTank::resume(const std::filesystem::path& restartFile, std::vector<std::string>& warnings) {
    const nlohmann::ordered_json section = sessionRestartSection(
        restartFile, session_, file_, "tank_state", "the tank state file of an interrupted CFD run", warnings);
    state_ = restartTankState(section, restartFile, tank_.model());
    restartPoint_ = state_;
    const long reached = restartStep(section).value_or(state_.step);
    while (state_.step < reached && stepOnce()) {
    }
}

nlohmann::ordered_json SessionTowingTank::restartSection(const std::filesystem::path& restartFile) const {
    const std::filesystem::path stateFile = restartTankStateFile(restartFile);
    // restartPoint_ is the last restart point if none lies after it, up to the step reached (not
    // so where the steps went past stepOnce: the CLI's run, which stops at restart points).
    bool latest = true;
    for (long s = restartPoint_.step + 1; s <= state_.step && latest; ++s) latest = !tank_.restartPoint(s);
    writeTankState(stateFile, latest ? restartPoint_ : state_);
    return {{"hull_forces", hullForceSourceName(HullForceSource::Cfd)},
            {"tank_state", stateFile.filename().string()},
            {"step", state_.step}};
}

bool SessionTowingTank::stepOnce(const TowingRunCallbacks& callbacks) {
    TowingRunCallbacks once = callbacks;
    const long before = state_.step;
    const auto stop = callbacks.stopRequested;
    once.stopRequested = [this, before, stop] { return state_.step > before || (stop && stop()); };
    const TowingRunResult r = runTowingTank(tank_, state_, criterion_, once);
    if (tank_.restartPoint(state_.step)) restartPoint_ = state_;
    // Interrupted after its one step: the criterion was not met, the run goes on.
    const bool more = r.interrupted && state_.step > before;
    if (!more) result_ = r;
    return more;
}

// ---- the coupled boat --------------------------------------------------------------------------

SessionYacht::SessionYacht(const Session& session, const std::filesystem::path& file, HullForceSource source)
    : session_(session), file_(file), state_(initialYachtState(session)) {
    // The yacht model first: its errors (a missing keel) say more than the hull model's.
    YachtModel model = sessionYachtModel(session, file);
    std::shared_ptr<HullForces> hull;
    if (source == HullForceSource::Cfd) {
        cfd_ = sessionCfdHullForces(session, file, state_.body);
        hull = cfd_;
    } else {
        hull = sessionFastHullModel(session, file, warnings_);
    }
    yacht_ = std::make_unique<SailingYacht>(std::move(model), std::move(hull));
    dt_ = sessionTimeStep(session);
    lastStep_ = sessionLastStep(session, dt_);
}

void SessionYacht::resume(const std::filesystem::path& restartFile, std::vector<std::string>& warnings) {
    const nlohmann::ordered_json section = sessionRestartSection(
        restartFile, session_, file_, "", "a restart section (written by an interrupted run)", warnings);
    state_ = yachtStateFromRestart(section, restartFile);
    dt_ = restartTimeStep(section, restartFile);
    lastStep_ = restartLastStep(section, session_, restartFile);
    if (cfd_) cfd_->resume(restartTankState(section, restartFile, cfd_->tank().model()), state_.body);
}

nlohmann::ordered_json SessionYacht::restartSection(const std::filesystem::path& restartFile, long lastStep) const {
    nlohmann::ordered_json section = sailtank::restartSection(state_, dt_);
    section["last_step"] = lastStep;
    if (cfd_) {
        const std::filesystem::path stateFile = restartTankStateFile(restartFile);
        writeTankState(stateFile, cfd_->flow());
        section["hull_forces"] = hullForceSourceName(HullForceSource::Cfd);
        section["tank_state"] = stateFile.filename().string();
    }
    return section;
}

}  // namespace sailtank
