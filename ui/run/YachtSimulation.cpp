#include "ui/run/YachtSimulation.hpp"

#include <cmath>
#include <memory>
#include <optional>

#include "app/SessionYacht.hpp"
#include "solver/motion/MotionHistory.hpp"

namespace sailtank {

namespace {

// The time histories of the paper's Fig. 15 and the loads a designer watches; the label of the
// plot's first curve names the hull-force source, so that fast-model runs are never mistaken for CFD.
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
    // The hull-fixed origin from the CG: x = R X + origin.
    BoatPose pose;
    pose.attitude.heel_rad = row.euler_rad.x();
    pose.attitude.trim_rad = row.euler_rad.y();
    pose.attitude.heading_rad = row.euler_rad.z();
    pose.attitude.origin = row.position - pose.attitude.rotation() * cg;
    pose.rudder_rad = row.rudder_rad;
    pose.trimTab_rad = row.trimTab_rad;
    sample.pose = pose;
}

}  // namespace

SimulationRun yachtSimulation(const Session& session, const std::filesystem::path& file) {
    std::vector<std::string> warnings;
    auto yacht = std::make_shared<SailingYacht>(sessionYachtModel(session, file),
                                                sessionFastHullModel(session, file, warnings));
    auto state = std::make_shared<YachtState>(initialYachtState(session));
    const double dt = sessionTimeStep(session);
    const long lastStep = sessionLastStep(session, dt);
    const ReferenceScales scales = sessionScales(session);
    const double referenceHeading = sessionReferenceHeading(session);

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

    SimulationRun run;
    run.totalSteps = lastStep;
    const Vec3 cg = session.mass.cg_m;
    run.step = [yacht, state, dt, lastStep, live, apply, cg](RunSample& sample) {
        const HistoryRow row = yacht->advance(*state, dt);
        if (*live) apply(**live);
        fillSample(row, cg, state->stepCount, sample);
        return state->stepCount < lastStep;
    };
    // Called on the worker thread between two steps: Eq. 23's gains per L/U as in the session,
    // the target relative to the initial heading, the true wind angle off the present heading.
    run.applyControls = [state, scales, referenceHeading, live, apply](const LiveControls& c) {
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
    return run;
}

}  // namespace sailtank
