#include "ui/run/YachtSimulation.hpp"

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/SessionRestart.hpp"
#include "app/SessionYacht.hpp"
#include "app/results/BoatScene.hpp"
#include "app/results/TankResults.hpp"
#include "solver/motion/MotionHistory.hpp"

namespace sailtank {

namespace {

// Due at most once per kFlowSceneInterval; a run's first step is always due.
class FlowSceneRate {
public:
    bool due() {
        const auto now = std::chrono::steady_clock::now();
        if (last_ && now - *last_ < kFlowSceneInterval) return false;
        last_ = now;
        return true;
    }

private:
    std::optional<std::chrono::steady_clock::time_point> last_;
};

// The live controls the user changed, held for the rest of the run: applied when changed and
// again after every step, so that a procedure phase that begins later (e.g. the autopilot
// engaging with the session's target) does not undo them. What was never changed is left to
// the session and its procedure, so that an untouched run is the CLI's.
class LiveOverride {
public:
    LiveOverride(const ReferenceScales& scales, double referenceHeading_rad)
        : scales_(scales), referenceHeading_rad_(referenceHeading_rad) {}

    // Eq. 23's gains per L / U as in the session, the target relative to the initial heading,
    // a new true wind angle off the present heading.
    void change(const LiveControlChange& c, YachtState& state) {
        const AutopilotGains gains =
            AutopilotGains::fromNonDimensionalGains(c.gp.value_or(0.0), c.gd.value_or(0.0), scales_);
        if (c.gp) proportional_per_s_ = gains.proportional_per_s;
        if (c.gd) derivative_ = gains.derivative;
        if (c.target_heading_deg) targetHeading_rad_ = referenceHeading_rad_ + degToRad(*c.target_heading_deg);
        if (c.true_wind_speed_mps || c.true_wind_angle_deg) {
            Wind wind = wind_.value_or(state.wind);  // ground-fixed once set: it does not turn with the boat
            if (c.true_wind_speed_mps) wind.trueSpeed_mps = *c.true_wind_speed_mps;
            if (c.true_wind_angle_deg)
                wind.fromDirection_rad = Wind::fromTrueWindAngle(wind.trueSpeed_mps, degToRad(*c.true_wind_angle_deg),
                                                                 eulerAngles(state.body.orientation).z())
                                             .fromDirection_rad;
            wind_ = wind;
        }
        apply(state);
    }

    void apply(YachtState& state) const {
        if (proportional_per_s_) state.autopilot.gains.proportional_per_s = *proportional_per_s_;
        if (derivative_) state.autopilot.gains.derivative = *derivative_;
        if (targetHeading_rad_) state.autopilot.targetHeading_rad = *targetHeading_rad_;
        if (wind_) {
            state.wind.trueSpeed_mps = wind_->trueSpeed_mps;
            state.wind.fromDirection_rad = wind_->fromDirection_rad;
        }
    }

    // The controls of `state` as the live controls show them, the wind as the row has it.
    LiveControls inEffect(const YachtState& state, const HistoryRow& row) const {
        return {state.autopilot.gains.proportional_per_s * scales_.timeScale_s(), state.autopilot.gains.derivative,
                radToDeg(headingError(state.autopilot.targetHeading_rad, referenceHeading_rad_)),
                row.trueWindSpeed_mps, radToDeg(row.trueWindAngle_rad)};
    }

private:
    ReferenceScales scales_;
    double referenceHeading_rad_;
    std::optional<double> proportional_per_s_, derivative_, targetHeading_rad_;
    std::optional<Wind> wind_;
};

// The time histories of the paper's Fig. 15 and the loads a designer watches.
void fillSample(const HistoryRow& row, const Vec3& cg, long step, RunSample& sample) {
    sample.step = step;
    sample.time_s = row.time_s;
    const auto& names = loadNames();
    Vec3 hydrodynamic = Vec3::Zero();
    for (std::size_t i = 0; i < names.size() && i < row.loads.size(); ++i)
        if (names[i] == "hull_hydrodynamic") hydrodynamic = row.loads[i].force;
    // Resistance and side force in the heading's horizontal axes.
    const double psi = row.euler_rad.z();
    const Vec3 forward(std::cos(psi), std::sin(psi), 0.0), port(-std::sin(psi), std::cos(psi), 0.0);
    sample.values = {{"speed [kn]", mpsToKnots(row.speed_mps)},
                     {"heel [deg]", radToDeg(row.euler_rad.x())},
                     {"leeway [deg]", radToDeg(row.leeway_rad)},
                     {"heading [deg]", radToDeg(psi)},
                     {"rudder [deg]", radToDeg(row.rudder_rad)},
                     {"hull resistance [N]", -hydrodynamic.dot(forward)},
                     {"hull side force [N]", hydrodynamic.dot(port)}};
    sample.pose = historyPose(row, cg);
}

}  // namespace

SimulationRun sessionSimulation(const Session& session, const std::filesystem::path& file, HullForceSource source,
                                const std::optional<std::filesystem::path>& restartFile) {
    return runsInTowingTank(session, source) ? towingTankSimulation(session, file, restartFile)
                                             : yachtSimulation(session, file, source, restartFile);
}

SimulationRun yachtSimulation(const Session& session, const std::filesystem::path& file, HullForceSource source,
                              const std::optional<std::filesystem::path>& restartFile) {
    SimulationRun simulation;
    simulation.preparation = source == HullForceSource::Cfd ? "building the grid and the flow round the hull"
                                                             : "setting up the hull model";
    if (restartFile) {
        // Only the restart file's JSON, for the length of the run; the worker reads it again
        // where it resumes the boat.
        std::vector<std::string> warnings;
        const nlohmann::ordered_json section = sessionRestartSection(
            *restartFile, session, file, "", "a restart section (written by an interrupted run)", warnings);
        simulation.totalSteps = restartLastStep(section, session, *restartFile);
    } else {
        simulation.totalSteps = sessionLastStep(session, sessionTimeStep(session));
    }

    // Built by `prepare` on the worker; the other members run after it, on the worker too.
    auto boat = std::make_shared<std::unique_ptr<SessionYacht>>();
    simulation.prepare = [boat, session, file, source, restartFile] {
        auto built = std::make_unique<SessionYacht>(session, file, source);
        if (restartFile) {
            std::vector<std::string> warnings;
            built->resume(*restartFile, warnings);
        }
        *boat = std::move(built);
    };
    auto live = std::make_shared<LiveOverride>(sessionScales(session), sessionReferenceHeading(session));
    auto rate = std::make_shared<FlowSceneRate>();
    const Vec3 cg = session.mass.cg_m;
    simulation.step = [boat, live, rate, cg](RunSample& sample) {
        SessionYacht& run = **boat;
        YachtState& state = run.state();
        const HistoryRow row = run.yacht().advance(state, run.timeStep());
        fillSample(row, cg, state.stepCount, sample);
        sample.controls = live->inEffect(state, row);  // before a later phase is overridden again
        live->apply(state);
        const bool more = state.stepCount < run.lastStep();
        // The CFD flow round the boat, copied here on the worker: the view never shares it.
        if (const auto& cfd = run.cfdHullForces(); cfd && (rate->due() || !more))
            sample.scene = tankSceneData(cfd->flow(), cfd->tank().model().scales);
        return more;
    };
    simulation.applyControls = [boat, live](const LiveControlChange& c) { live->change(c, (*boat)->state()); };
    simulation.restart = [boat](const std::filesystem::path& sessionFile) {
        return (*boat)->restartSection(sessionFile, (*boat)->lastStep());
    };
    return simulation;
}

SimulationRun towingTankSimulation(const Session& session, const std::filesystem::path& file,
                                   const std::optional<std::filesystem::path>& restartFile) {
    SimulationRun simulation;
    simulation.preparation = "building the grid, the flow solver and the water at rest";
    simulation.totalSteps = session.numerics.max_steps;  // sessionTowingCriterion's limit
    auto tank = std::make_shared<std::unique_ptr<SessionTowingTank>>();
    simulation.prepare = [tank, session, file, restartFile] {
        auto built = std::make_unique<SessionTowingTank>(session, file);
        if (restartFile) {
            std::vector<std::string> warnings;
            built->resume(*restartFile, warnings);
        }
        *tank = std::move(built);
    };
    auto rate = std::make_shared<FlowSceneRate>();
    // The hull stands where the flow has it; its rudder and trim tab as the session sets them.
    BoatPose pose;
    if (session.appendages.rudder) pose.rudder_rad = degToRad(session.appendages.rudder->deflection_deg);
    if (session.appendages.trim_tab) pose.trimTab_rad = degToRad(session.appendages.trim_tab->deflection_deg);
    simulation.step = [tank, rate, pose](RunSample& sample) mutable {
        SessionTowingTank& run = **tank;
        TankStepReport report;
        TowingRunCallbacks callbacks;
        callbacks.history = [&report](const TankHistoryRow& row) { report = row.report; };
        const bool more = run.stepOnce(callbacks);
        const TankState& state = run.state();
        const ReferenceScales& scales = run.scales();
        const TankForces& f = report.forces;
        sample.step = state.step;
        sample.time_s = state.time * scales.timeScale_s();
        // Towed along +x: the resistance is -Fx; the coefficients on 0.5 rho U^2 S, in 1e-3.
        sample.values = {{"resistance [N]", -f.force_n.x()},
                         {"side force [N]", f.force_n.y()},
                         {"1000 Ct [-]", 1000.0 * f.ct},
                         {"1000 Cf [-]", 1000.0 * f.cf},
                         {"1000 Cp [-]", 1000.0 * f.cp}};
        pose.attitude = state.attitude;
        sample.pose = pose;
        if (rate->due() || !more) sample.scene = tankSceneData(state, scales);
        return more;
    };
    simulation.restart = [tank](const std::filesystem::path& sessionFile) { return (*tank)->restartSection(sessionFile); };
    return simulation;
}

}  // namespace sailtank
