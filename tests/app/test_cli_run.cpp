// sailtank-cli run through the real binary: a run stopped (by --stop-after-steps and by a real
// SIGINT) and resumed matches the uninterrupted run; the paper's course-change cases settle on
// the new heading; the forced roll follows its history with the righting moment of the hull's
// GZ curve; a bare hull and a restart file of no run give clear errors.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "CliHistory.hpp"
#include "CliRunner.hpp"
#include "app/SessionFile.hpp"
#include "app/SessionHull.hpp"
#include "solver/geometry/Hydrostatics.hpp"

using sailtank::test::CliResult;
using sailtank::test::History;
using sailtank::test::readHistory;
using sailtank::test::runCli;
using sailtank::test::slurp;

extern char** environ;

namespace {

const std::string kSessions = std::string(SAILTANK_SOURCE_DIR) + "/resources/sessions/";

std::filesystem::path outDir(const std::string& name) {
    const auto d = std::filesystem::path(SAILTANK_TEST_OUTPUT_DIR) / "app" / "run" / name;
    std::filesystem::remove_all(d);
    return d;
}

nlohmann::json readJson(const std::filesystem::path& p) { return nlohmann::json::parse(slurp(p)); }

// Rows of two histories, compared value by value; returns the largest difference.
double compareHistories(const History& a, const History& b) {
    EXPECT_EQ(a.rows.size(), b.rows.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < std::min(a.rows.size(), b.rows.size()); ++i)
        for (std::size_t k = 0; k < a.rows[i].size(); ++k)
            worst = std::max(worst, std::abs(a.rows[i][k] - b.rows[i][k]));
    return worst;
}

}  // namespace

TEST(CliRun, StoppedAndResumedRunMatchesTheUninterruptedOne) {
    const std::string session = kSessions + "iacc-course-change-case1.json";
    const auto whole = outDir("whole"), parts = outDir("parts");
    CliResult r = runCli("run '" + session + "' --steps 40 --out '" + whole.string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = runCli("run '" + session + "' --steps 40 --stop-after-steps 17 --out '" + parts.string() +
               "'");
    ASSERT_EQ(r.exitCode, 130) << r.err;
    EXPECT_NE(r.err.find("interrupted at step 17"), std::string::npos) << r.err;
    const nlohmann::json stopped = readJson(parts / "restart.json");
    EXPECT_EQ(stopped["restart"]["yacht_state"]["step_count"], 17);
    EXPECT_EQ(readHistory(parts / "history.csv").rows.size(), 18u);  // t = 0 and 17 steps
    // No --steps: the resumed run goes on to the interrupted one's last step (40).
    r = runCli("run '" + session + "' --out '" + parts.string() + "' --resume '" +
               (parts / "restart.json").string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const History a = readHistory(whole / "history.csv"), b = readHistory(parts / "history.csv");
    const double worst = compareHistories(a, b);
    std::printf(
        "uninterrupted vs stopped at 17 and resumed: %zu rows x %zu columns, largest "
        "difference %.3g\n",
        a.rows.size(), a.columns.size(), worst);
    EXPECT_EQ(a.rows.size(), 41u);
    EXPECT_EQ(worst, 0.0);
    EXPECT_EQ(a.lines, b.lines);
    EXPECT_NE(a.source.find("fast model (not CFD)"), std::string::npos) << a.source;
    const nlohmann::json summary = readJson(parts / "summary.json");
    EXPECT_EQ(summary["steps"], 40);
    EXPECT_EQ(summary["interrupted"], false);
    for (const char* key : {"speed_kn", "heel_deg", "leeway_deg", "heading_deg", "rudder_deg",
                            "steps", "wall_s", "hull_forces"})
        EXPECT_TRUE(summary.contains(key)) << key;
}

TEST(CliRun, SigintWritesTheStateAndTheResumedRunMatches) {
    const std::string session = kSessions + "iacc-forced-roll.json";
    const auto stopped = outDir("sigint"), whole = outDir("sigint-whole");
    std::filesystem::create_directories(stopped);
    const std::string out = stopped.string();
    std::vector<std::string> argv = {SAILTANK_CLI, "run",     session,    "--out",
                                     out,          "--steps", "100000000"};
    std::vector<char*> cargv;
    for (auto& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 2, (out + "/stderr.txt").c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t child = 0;
    ASSERT_EQ(posix_spawn(&child, SAILTANK_CLI, &actions, nullptr, cargv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&actions);
    // Wait until it is stepping (rows in the history), then interrupt it.
    for (int i = 0; i < 600 && readHistory(stopped / "history.csv").rows.size() < 20; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ASSERT_EQ(kill(child, SIGINT), 0);
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), 130) << slurp(stopped / "stderr.txt");
    const long k = readJson(stopped / "restart.json")["restart"]["yacht_state"]["step_count"];
    std::printf("SIGINT stopped the forced-roll run at step %ld\n", k);
    const std::string steps = std::to_string(k + 10);
    CliResult r = runCli("run '" + session + "' --steps " + steps + " --out '" + out +
                         "' --resume '" + (stopped / "restart.json").string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = runCli("run '" + session + "' --steps " + steps + " --out '" + whole.string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const History a = readHistory(whole / "history.csv"), b = readHistory(stopped / "history.csv");
    const double worst = compareHistories(a, b);
    std::printf("uninterrupted vs SIGINT at %ld and resumed: %zu rows, largest difference %.3g\n",
                k, a.rows.size(), worst);
    EXPECT_EQ(worst, 0.0);
    EXPECT_EQ(a.lines, b.lines);
}

// The paper's course change (Fig. 15): 4 deg to starboard from heading 3 deg (the leeway) to
// -1 deg. In full 60 s runs case1 (Gp' 3.75) stays within 0.1 deg of the new heading from 7.0 s
// on, case2 (Gp' 1.88) from 18.8 s on (heading errors 1e-7 and 8e-5 deg at 60 s); the tests run
// 15 s and 25 s of it.
void courseChangeSettles(const std::string& name, double duration_s) {
    const std::string session = kSessions + "iacc-course-change-" + name + ".json";
    const auto dir = outDir(name);
    const CliResult r = runCli("run '" + session + "' --duration " + std::to_string(duration_s) +
                               " --out '" + dir.string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json s = readJson(dir / "summary.json");
    const History h = readHistory(dir / "history.csv");
    const auto time = h.column("time_s"), speed = h.column("speed_mps");
    const auto heading = h.column("heading_deg"), err = h.column("heading_error_deg");
    const auto rudder = h.column("rudder_deg");
    const double vmin = *std::min_element(speed.begin(), speed.end());
    const double vmax = *std::max_element(speed.begin(), speed.end());
    double overshoot = 0.0;  // past the new heading: a positive error
    std::size_t last = 0;    // the last row off the new heading by 0.1 deg or more
    for (std::size_t i = 0; i < err.size(); ++i) {
        overshoot = std::max(overshoot, err[i]);
        if (std::abs(err[i]) >= 0.1) last = i;
    }
    const double kn = 1852.0 / 3600.0;
    std::printf(
        "%s: %zu steps, %.1f s (wall %.2f s); speed start %.3f kn, min %.3f, max %.3f, end %.3f "
        "kn; speed at 5, 10 s: %.3f, %.3f kn; heading %.3f -> %.4f deg (error %.4f deg, "
        "overshoot %.3f deg, within 0.1 deg from %.2f s); rudder end %.3f deg\n",
        name.c_str(), h.rows.size() - 1, s["time_s"].get<double>(), s["wall_s"].get<double>(),
        speed.front() / kn, vmin / kn, vmax / kn, speed.back() / kn,
        speed[std::lround(5.0 / time[1])] / kn, speed[std::lround(10.0 / time[1])] / kn,
        heading.front(), heading.back(), err.back(), overshoot, time[last + 1], rudder.back());
    EXPECT_LT(std::abs(err.back()), 0.1) << name;
    EXPECT_LT(std::abs(s["heading_error_deg"].get<double>()), 0.1);
    EXPECT_NEAR(heading.back(), -1.0, 0.1);
    EXPECT_NEAR(s["time_s"].get<double>(), duration_s, 0.05);
}

TEST(CliRun, CourseChangeCase1SettlesOnTheNewHeading) { courseChangeSettles("case1", 15.0); }
TEST(CliRun, CourseChangeCase2SettlesOnTheNewHeading) { courseChangeSettles("case2", 25.0); }

// Paper Fig. 13: rolled at 60 deg per 2 L/U with heave free, towed at Fn 0.35. The heel must
// follow the forced history, the speed stay at U, and the hull's buoyancy moment about the CG be
// the static righting moment m g GZ(heel) of the hull (the roll is slow: the heave follows).
// They differ by the run's held trim (GZ frees it), its coarse buoyancy integration (41 x 81) and
// the heave dynamics: 0.1 % at 10 deg growing to 3.5 % at 50 deg; 5 % allowed.
TEST(CliRun, ForcedRollFollowsItsHistoryWithTheHullsRightingMoment) {
    const std::string session = kSessions + "iacc-forced-roll.json";
    const auto dir = outDir("forced-roll");
    const CliResult r = runCli("run '" + session + "' --out '" + dir.string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const History h = readHistory(dir / "history.csv");
    const auto time = h.column("time_s"), heel = h.column("heel_deg"),
               speed = h.column("speed_mps");
    const auto mx = h.column("hull_hydrostatic_Mx_nm");
    double heelError = 0.0, speedError = 0.0;
    const double u = 0.35 * std::sqrt(9.80665 * 17.8);
    for (std::size_t i = 0; i < time.size(); ++i) {
        heelError = std::max(heelError, std::abs(heel[i] - 60.0 * time[i] / 7.6986));
        speedError = std::max(speedError, std::abs(speed[i] - u));
    }
    std::printf(
        "forced roll: %zu rows to %.4f s, heel %.6f deg at the end; largest heel error "
        "%.2e deg, speed error %.2e m/s\n",
        time.size(), time.back(), heel.back(), heelError, speedError);
    EXPECT_LT(heelError, 1e-6);
    EXPECT_LT(speedError, 1e-6);
    EXPECT_NEAR(time.back(), 7.6986, time[1]);

    const sailtank::Session s = sailtank::loadSession(session).session;
    const sailtank::HullSurface hull = sailtank::sessionHullSurface(s, session);
    const sailtank::Hydrostatics hydrostatics(hull);  // refers to `hull`
    std::printf("  heel   GZ static   -Mx/(m g) run   rel. difference\n");
    for (int k = 1; k <= 5; ++k) {
        const double target = 10.0 * k;
        const std::size_t i = std::lround(target / 60.0 * (time.size() - 1));
        const double gz =
            hydrostatics.gzCurve({heel[i] * sailtank::kPi / 180.0}, s.mass.mass_kg, s.mass.cg_m)[0];
        const double arm = -mx[i] / (s.mass.mass_kg * 9.80665);
        std::printf("  %5.1f  %8.4f m  %8.4f m      %+.4f\n", heel[i], gz, arm, arm / gz - 1.0);
        EXPECT_NEAR(arm / gz, 1.0, 0.05) << "heel " << heel[i];
    }
}

TEST(CliRun, BareHullAndForeignRestartAreClearErrors) {
    const auto dir = outDir("errors");
    CliResult r = runCli("run '" + kSessions + "wigley-fn0316.json' --out '" + dir.string() + "'");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("/appendages/keel"), std::string::npos) << r.err;
    std::printf("bare Wigley: %s", r.err.c_str());
    r = runCli("run '" + kSessions + "iacc-forced-roll.json' --out '" + dir.string() +
               "' --resume '" + kSessions + "iacc-forced-roll.json'");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("/restart"), std::string::npos) << r.err;
}
