// The desktop's run of a session (fast hull model): it reproduces the CLI's coupled boat step for
// step, and a live change of the target heading (paper Eq. 23 autopilot) turns the boat onto it.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "app/SessionError.hpp"
#include "app/SessionFile.hpp"
#include "app/SessionYacht.hpp"
#include "solver/core/Scales.hpp"
#include "ui/run/RunReportQueue.hpp"
#include "ui/run/YachtSimulation.hpp"
#include "app/SessionRun.hpp"
#include "app/results/SceneData.hpp"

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
    run.prepare();
    std::vector<std::string> warnings;
    SailingYacht yacht(sessionYachtModel(session, kSession), sessionFastHullModel(session, kSession, warnings));
    YachtState state = initialYachtState(session);
    const double dt = sessionTimeStep(session);
    EXPECT_EQ(run.totalSteps, sessionLastStep(session, dt));
    double worst = 0.0, gains = 0.0;
    for (int n = 1; n <= 50; ++n) {
        RunSample sample;
        ASSERT_TRUE(run.step(sample));
        const HistoryRow row = yacht.advance(state, dt);
        EXPECT_EQ(sample.step, n);
        EXPECT_DOUBLE_EQ(sample.time_s, row.time_s);
        worst = std::max({worst, std::abs(value(sample, "heading [deg]") - radToDeg(row.euler_rad.z())),
                          std::abs(value(sample, "speed [kn]") - mpsToKnots(row.speed_mps))});
        // The controls in effect are recorded: the session's autopilot (engaged at t = 0) and wind.
        ASSERT_TRUE(sample.controls.has_value());
        gains = std::max({gains, std::abs(sample.controls->gp - session.autopilot->gp),
                          std::abs(sample.controls->gd - session.autopilot->gd),
                          std::abs(sample.controls->target_heading_deg - session.autopilot->target_heading_deg)});
        EXPECT_EQ(sample.controls->true_wind_speed_mps, row.trueWindSpeed_mps);
        EXPECT_EQ(sample.controls->true_wind_angle_deg, radToDeg(row.trueWindAngle_rad));
    }
    std::printf("largest difference from the coupled boat over 50 steps: %.3e; recorded autopilot against the "
                "session's: %.3e\n",
                worst, gains);
    EXPECT_EQ(worst, 0.0);
    EXPECT_LT(gains, 1e-12);
}

// Making a run builds nothing: a session whose hull file is missing makes a run (on the GUI
// thread, at once), and its preparation (on the worker) fails naming the file and field.
TEST(YachtSimulation, TheRunIsBuiltByItsPreparation) {
    Session session = loadSession(kSession).session;
    session.hull.shape = HullFileRef{"no-such-hull.hull", kSession.parent_path() / "no-such-hull.hull"};
    for (const HullForceSource source : {HullForceSource::Fast, HullForceSource::Cfd}) {
        SimulationRun run = sessionSimulation(session, kSession, source);
        EXPECT_FALSE(run.preparation.empty());
        ASSERT_TRUE(run.prepare);
        try {
            run.prepare();
            ADD_FAILURE() << "the preparation built a missing hull";
        } catch (const SessionError& e) {
            std::printf("%s preparation: %s\n", hullForceSourceName(source), e.what());
            EXPECT_NE(std::string(e.what()).find("no-such-hull.hull"), std::string::npos);
            EXPECT_EQ(e.location(), "/hull/file");
        }
    }
}

TEST(YachtSimulation, LiveTargetHeadingTurnsTheBoat) {
    const Session session = loadSession(kSession).session;
    ASSERT_TRUE(session.autopilot.has_value());
    ASSERT_TRUE(session.wind.has_value());
    SimulationRun run = yachtSimulation(session, kSession);
    run.prepare();
    LiveControlChange controls;
    controls.target_heading_deg = 2.0;  // a new order relative to the initial heading, to port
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

// As the GUI runs it: on the worker thread, paused, stepped 20 times, a live change of the target
// heading posted, 20 more steps. The histories equal, to the last bit, those of the run stepped
// directly with the change applied after step 20; each step's pose places the CG where the
// boat's heading and heel say.
TEST(YachtSimulation, OnTheWorkerThreadALiveChangeLandsBetweenTwoSteps) {
    using namespace std::chrono_literals;
    const Session session = loadSession(kSession).session;
    LiveControlChange changed;
    changed.target_heading_deg = 2.0;
    constexpr int kBefore = 20, kAfter = 20;

    SimulationRun direct = yachtSimulation(session, kSession), unchanged = yachtSimulation(session, kSession);
    direct.prepare();
    unchanged.prepare();
    std::vector<RunSample> expected(kBefore + kAfter), withoutChange(kBefore + kAfter);
    for (std::size_t n = 0; n < expected.size(); ++n) {
        if (n == kBefore) direct.applyControls(changed);
        direct.step(expected[n]);
        unchanged.step(withoutChange[n]);
    }

    SimulationRun threaded = yachtSimulation(session, kSession);
    RunReportQueue queue([] {});
    std::vector<RunSample> got;
    auto collect = [&](std::size_t n) {
        for (int wait = 0; got.size() < n && wait < 60000; ++wait) {
            for (RunReport& r : queue.take())
                if (r.sample) got.push_back(std::move(*r.sample));
            if (got.size() < n) std::this_thread::sleep_for(1ms);
        }
        return got.size() == n;
    };
    RunController controller(queue.callbacks());
    controller.start(threaded.step, threaded.totalSteps, /*paused=*/true, threaded.prepare);
    for (int n = 0; n < kBefore; ++n) controller.step();
    ASSERT_TRUE(collect(kBefore));
    auto apply = threaded.applyControls;
    controller.post([apply, changed] { apply(changed); });
    for (int n = 0; n < kAfter; ++n) controller.step();
    ASSERT_TRUE(collect(kBefore + kAfter));
    controller.stop();

    double worst = 0.0, effect = 0.0;
    for (std::size_t n = 0; n < got.size(); ++n) {
        ASSERT_EQ(got[n].values.size(), expected[n].values.size());
        for (std::size_t k = 0; k < got[n].values.size(); ++k) {
            worst = std::max(worst, std::abs(got[n].values[k].second - expected[n].values[k].second));
            effect = std::max(effect, std::abs(got[n].values[k].second - withoutChange[n].values[k].second));
        }
        ASSERT_TRUE(got[n].pose.has_value());
        const Attitude& a = got[n].pose->attitude;
        EXPECT_EQ(radToDeg(a.heading_rad), value(got[n], "heading [deg]"));
        EXPECT_EQ(radToDeg(a.heel_rad), value(got[n], "heel [deg]"));
        EXPECT_EQ(radToDeg(got[n].pose->rudder_rad), value(got[n], "rudder [deg]"));
    }
    std::printf("worker thread, %d + %d steps: largest difference from direct stepping %.3e; "
                "from the run without the change %.3e\n",
                kBefore, kAfter, worst, effect);
    EXPECT_EQ(worst, 0.0);
    EXPECT_GT(effect, 1e-6);  // the change did reach the boat
}

// The desktop's CFD towing tank steps one step per call of the same run as `sailtank-cli run
// --hull-forces cfd` (runTowingTank over the whole criterion): the same Ct at every step, the end
// at the same step, the flow's scene with the first step and the last.
TEST(TowingTankSimulation, MatchesTheTowingRunStepForStep) {
    const std::filesystem::path file =
        std::filesystem::path(SAILTANK_SOURCE_DIR) / "resources/sessions/wigley-fn0316-coarse.json";
    Session session = loadSession(file).session;
    constexpr long kSteps = 12;
    session.numerics.max_steps = kSteps;
    ASSERT_TRUE(runsInTowingTank(session, HullForceSource::Cfd));
    ASSERT_FALSE(runsInTowingTank(session, HullForceSource::Fast));
    SimulationRun run = sessionSimulation(session, file, HullForceSource::Cfd);
    EXPECT_EQ(run.totalSteps, kSteps);
    EXPECT_FALSE(run.applyControls);
    run.prepare();

    SessionTowingTank whole(session, file);
    std::vector<double> ct;
    TowingRunCallbacks callbacks;
    callbacks.history = [&ct](const TankHistoryRow& row) { ct.push_back(row.report.forces.ct); };
    const TowingRunResult result = runTowingTank(whole.tank(), whole.state(), whole.criterion(), callbacks);
    ASSERT_EQ(long(ct.size()), kSteps);

    double worst = 0.0;
    long steps = 0, scenes = 0;
    bool more = true;
    std::optional<TankSceneData> first, last;
    while (more) {
        RunSample sample;
        more = run.step(sample);
        ++steps;
        ASSERT_LE(steps, kSteps);
        EXPECT_EQ(sample.step, steps);
        worst = std::max(worst, std::abs(value(sample, "1000 Ct [-]") - 1000.0 * ct[std::size_t(steps - 1)]));
        if (sample.scene) {
            ++scenes;
            if (!first) first = sample.scene;
            last = sample.scene;
        }
    }
    std::printf("towing tank stepped by the desktop: %ld steps (the whole run: %ld, %s), largest 1000 Ct difference "
                "%.3e, final Ct %.5f; %ld flow scenes\n",
                steps, long(ct.size()), result.stopReason.c_str(), worst, ct.back(), scenes);
    EXPECT_EQ(steps, kSteps);
    EXPECT_EQ(worst, 0.0);
    ASSERT_TRUE(first && last && first->hull && last->hull && last->freeSurface);
    EXPECT_GE(scenes, 2);  // the first step's and the last's, and a few a second between
    const auto& cp = last->hull->pointScalars.at("Cp");
    const auto [lo, hi] = std::minmax_element(cp.begin(), cp.end());
    std::printf("last scene: hull Cp from %.4f to %.4f on %zu points, %zu free-surface points\n", *lo, *hi,
                cp.size(), last->freeSurface->points.size());
    EXPECT_GT(*hi - *lo, 0.01);
}
