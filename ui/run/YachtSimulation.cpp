#include "ui/run/YachtSimulation.hpp"

#include <cmath>
#include <memory>
#include <optional>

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

SimulationRun sessionSimulation(const Session& session, const std::filesystem::path& file, HullForceSource source) {
    return runsInTowingTank(session, source) ? towingTankSimulation(session, file)
                                             : yachtSimulation(session, file, source);
}

SimulationRun yachtSimulation(const Session& session, const std::filesystem::path& file, HullForceSource source) {
    auto run = std::make_shared<SessionYacht>(session, file, source);
    const double dt = run->timeStep();
    const long lastStep = run->lastStep();
    const ReferenceScales scales = sessionScales(session);
    const double referenceHeading = sessionReferenceHeading(session);
    YachtState* state = &run->state();

    // Live controls, once given, hold for the rest of the run: they are applied again after
    // every step, so a procedure phase that begins later (e.g. the autopilot engaging with the
    // session's target) does not undo the user's change.
    struct Override {
        AutopilotGains gains;
        double targetHeading_rad = 0.0;
        Wind wind;  // ground-fixed once set: the true wind does not turn with the boat
    };
    auto live = std::make_shared<std::optional<Override>>();
    const auto apply = [state](const Override& o) {
        state->autopilot.gains = o.gains;
        state->autopilot.targetHeading_rad = o.targetHeading_rad;
        state->wind = o.wind;
    };

    SimulationRun simulation;
    simulation.totalSteps = lastStep;
    const Vec3 cg = session.mass.cg_m;
    auto rate = std::make_shared<FlowSceneRate>();
    simulation.step = [run, state, dt, lastStep, live, apply, cg, rate](RunSample& sample) {
        const HistoryRow row = run->yacht().advance(*state, dt);
        if (*live) apply(**live);
        fillSample(row, cg, state->stepCount, sample);
        const bool more = state->stepCount < lastStep;
        // The CFD flow round the boat, copied here on the worker: the view never shares it.
        if (const auto& cfd = run->cfdHullForces(); cfd && (rate->due() || !more))
            sample.scene = tankSceneData(cfd->flow(), cfd->tank().model().scales);
        return more;
    };
    // Called on the worker thread between two steps: Eq. 23's gains per L/U as in the session,
    // the target relative to the initial heading, the true wind angle off the present heading.
    simulation.applyControls = [run, state, scales, referenceHeading, live, apply](const LiveControls& c) {
        Override o;
        o.gains = AutopilotGains::fromNonDimensionalGains(c.gp, c.gd, scales);
        o.targetHeading_rad = referenceHeading + degToRad(c.target_heading_deg);
        o.wind = Wind::fromTrueWindAngle(c.true_wind_speed_mps, degToRad(c.true_wind_angle_deg),
                                         eulerAngles(state->body.orientation).z());
        o.wind.referenceHeight_m = state->wind.referenceHeight_m;
        o.wind.gradientExponent = state->wind.gradientExponent;
        *live = o;
        apply(o);
    };
    simulation.restart = [run, lastStep](const std::filesystem::path& sessionFile) {
        return run->restartSection(sessionFile, lastStep);
    };
    return simulation;
}

SimulationRun towingTankSimulation(const Session& session, const std::filesystem::path& file) {
    auto tank = std::make_shared<SessionTowingTank>(session, file);
    auto rate = std::make_shared<FlowSceneRate>();
    // The hull stands where the flow has it; its rudder and trim tab as the session sets them.
    BoatPose pose;
    if (session.appendages.rudder) pose.rudder_rad = degToRad(session.appendages.rudder->deflection_deg);
    if (session.appendages.trim_tab) pose.trimTab_rad = degToRad(session.appendages.trim_tab->deflection_deg);
    SimulationRun simulation;
    simulation.totalSteps = tank->criterion().maxSteps;
    simulation.step = [tank, rate, pose](RunSample& sample) mutable {
        TankStepReport report;
        TowingRunCallbacks callbacks;
        callbacks.history = [&report](const TankHistoryRow& row) { report = row.report; };
        const bool more = tank->stepOnce(callbacks);
        const TankState& state = tank->state();
        const ReferenceScales& scales = tank->scales();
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
    simulation.restart = [tank](const std::filesystem::path& sessionFile) { return tank->restartSection(sessionFile); };
    return simulation;
}

}  // namespace sailtank
