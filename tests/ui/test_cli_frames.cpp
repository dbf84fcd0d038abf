// sailtank-cli run --screenshot-every N with the fast hull model, through the real binaries: the
// frames of the boat's pose are written like those of a CFD run (a step_NNNNNN/ snapshot drawn by
// sailtank-render), and each snapshot has the hull where the history puts the boat at that step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../app/CliRunner.hpp"
#include "app/SessionFile.hpp"
#include "app/results/BoatScene.hpp"
#include "app/results/ResultDirectory.hpp"
#include "app/results/TankResults.hpp"
#include "solver/core/Scales.hpp"

using namespace sailtank;
using sailtank::test::CliResult;
using sailtank::test::runCli;
using sailtank::test::slurp;

namespace {

const std::filesystem::path kSession =
    std::filesystem::path(SAILTANK_SOURCE_DIR) / "resources/sessions/iacc-course-change-case2.json";

// history.csv as rows of named columns.
std::vector<std::map<std::string, double>> readHistory(const std::filesystem::path& file) {
    std::istringstream in(slurp(file));
    std::string line;
    while (std::getline(in, line) && line.starts_with('#')) {  // the header's comment lines
    }
    std::vector<std::string> names;
    for (std::istringstream h(line); std::getline(h, line, ',');) names.push_back(line);
    std::vector<std::map<std::string, double>> rows;
    while (std::getline(in, line)) {
        std::map<std::string, double> row;
        std::istringstream cells(line);
        std::string cell;
        for (std::size_t c = 0; c < names.size() && std::getline(cells, cell, ','); ++c) {
            char* end = nullptr;
            const double v = std::strtod(cell.c_str(), &end);
            if (end != cell.c_str()) row[names[c]] = v;
        }
        rows.push_back(row);
    }
    return rows;
}

// The pose the history records at a row, as the coupled boat's HistoryRow has it.
BoatPose poseOfRow(const std::map<std::string, double>& r, const Vec3& cg) {
    HistoryRow row;
    row.position = Vec3(r.at("x_m"), r.at("y_m"), r.at("z_m"));
    row.euler_rad = Vec3(degToRad(r.at("heel_deg")), degToRad(r.at("trim_deg")), degToRad(r.at("heading_deg")));
    row.rudder_rad = degToRad(r.at("rudder_deg"));
    return historyPose(row, cg);
}

double largestDistance(const SurfaceMesh& a, const SurfaceMesh& b) {
    EXPECT_EQ(a.points.size(), b.points.size());
    double worst = 0.0;
    for (std::size_t n = 0; n < std::min(a.points.size(), b.points.size()); ++n)
        worst = std::max(worst, (a.points[n] - b.points[n]).norm());
    return worst;
}

}  // namespace

TEST(CliFrames, FastModelRunWritesFramesOfTheBoatAtItsPose) {
    const std::filesystem::path out = std::filesystem::path(SAILTANK_TEST_OUTPUT_DIR) / "ui" / "cli-frames";
    std::filesystem::remove_all(out);
    const CliResult r = runCli("run '" + kSession.string() + "' --steps 40 --screenshot-every 20 --out '" +
                               out.string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err.find("could not render"), std::string::npos) << r.err;
    for (const char* frame : {"frame_000020.png", "frame_000040.png"}) {
        const std::string png = slurp(out / "frames" / frame);
        std::printf("%s: %zu bytes\n", frame, png.size());
        ASSERT_GT(png.size(), 10000u) << frame << " missing or empty\n" << r.err;  // a drawn picture
        EXPECT_EQ(png.substr(1, 3), "PNG");
    }
    EXPECT_FALSE(std::filesystem::exists(out / "frames" / "frame_000010.png"));

    // Each snapshot: the session's hull at the pose of its history row, on flat water.
    const Session session = loadSession(kSession).session;
    const SessionBoat boat(session, kSession);
    const auto history = readHistory(out / "history.csv");
    ASSERT_EQ(history.size(), 41u);  // the initial state and 40 steps
    std::map<int, SurfaceMesh> hulls;
    for (int step : {20, 40}) {
        const TankSceneData written = readResultDirectory(out / snapshotFolder(step));
        ASSERT_TRUE(written.hull && written.freeSurface);
        const BoatPose pose = tankPose(poseOfRow(history[std::size_t(step)], session.mass.cg_m));
        const TankSceneData expected = boat.place(pose);
        const double distance = largestDistance(*written.hull, *expected.hull);
        const auto& h = written.freeSurface->pointScalars.at("h");
        const auto [lo, hi] = std::minmax_element(h.begin(), h.end());
        std::printf("step %d: heel %.3f deg, heading %.3f deg; hull points %zu, largest distance from the "
                    "history's pose %.2e m; h from %g to %g m\n",
                    step, history[std::size_t(step)].at("heel_deg"), history[std::size_t(step)].at("heading_deg"),
                    written.hull->points.size(), distance, *lo, *hi);
        EXPECT_LT(distance, 1e-4);  // the CSV's printed digits, not the geometry
        EXPECT_EQ(*lo, 0.0);
        EXPECT_EQ(*hi, 0.0);
        hulls[step] = *written.hull;
    }
    // The boat moved between the frames: the pictures are of a run, not of one pose.
    const double moved = largestDistance(hulls[20], hulls[40]);
    std::printf("largest hull point movement between steps 20 and 40: %.3e m\n", moved);
    EXPECT_GT(moved, 1e-3);
}
