// The desktop's run of a session (fast hull model): it reproduces the CLI's coupled boat step for
// step, and a live change of the target heading (paper Eq. 23 autopilot) turns the boat onto it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "app/SessionFile.hpp"
#include "app/SessionYacht.hpp"
#include "ui/run/YachtSimulation.hpp"

using namespace sailtank;

namespace {

const std::filesystem::path kSession =
    std::filesystem::path(SAILTANK_SOURCE_DIR) / "resources/sessions/iacc-course-change-case2.json";

double value(const RunSample& s, const std::string& name) {
    for (const auto& [n, v] : s.values)
        if (n == name) return v;
    ADD_FAILURE() << "no value " << name;
    return NAN;
}

}  // namespace

TEST(YachtSimulation, MatchesTheCoupledBoatStepForStep) {
    const Session session = loadSession(kSession).session;
    SimulationRun run = yachtSimulation(session, kSession);
    std::vector<std::string> warnings;
    SailingYacht yacht(sessionYachtModel(session, kSession), sessionFastHullModel(session, kSession, warnings));
    YachtState state = initialYachtState(session);
    const double dt = sessionTimeStep(session);
    EXPECT_EQ(run.totalSteps, sessionLastStep(session, dt));
    double worst = 0.0;
    for (int n = 1; n <= 50; ++n) {
        RunSample sample;
        ASSERT_TRUE(run.step(sample));
        const HistoryRow row = yacht.advance(state, dt);
        EXPECT_EQ(sample.step, n);
        EXPECT_DOUBLE_EQ(sample.time_s, row.time_s);
        worst = std::max({worst, std::abs(value(sample, "heading [deg]") - radToDeg(row.euler_rad.z())),
                          std::abs(value(sample, "speed [kn]") - mpsToKnots(row.speed_mps))});
    }
    std::printf("largest difference from the coupled boat over 50 steps: %.3e\n", worst);
    EXPECT_EQ(worst, 0.0);
}

TEST(YachtSimulation, LiveTargetHeadingTurnsTheBoat) {
    const Session session = loadSession(kSession).session;
    ASSERT_TRUE(session.autopilot.has_value());
    ASSERT_TRUE(session.wind.has_value());
    SimulationRun run = yachtSimulation(session, kSession);
    LiveControls controls;
    controls.gp = session.autopilot->gp;
    controls.gd = session.autopilot->gd;
    controls.target_heading_deg = 2.0;  // a new order relative to the initial heading, to port
    controls.true_wind_speed_mps = session.wind->true_wind_speed.metresPerSecond(
        session.hull.reference_length_m, PhysicalConstants{}.gravity);
    controls.true_wind_angle_deg = session.wind->true_wind_angle_deg;
    run.applyControls(controls);
    RunSample sample;
    const double dt = sessionTimeStep(session);
    const long steps = std::lround(40.0 / dt);
    for (long n = 0; n < steps && run.step(sample); ++n) {
    }
    const double heading = value(sample, "heading [deg]") - radToDeg(sessionReferenceHeading(session));
    std::printf("after %.1f s: heading change %.4f deg (ordered 2.0), speed %.3f kn, rudder %.3f deg\n",
                sample.time_s, heading, value(sample, "speed [kn]"), value(sample, "rudder [deg]"));
    EXPECT_NEAR(heading, 2.0, 0.1);
}
