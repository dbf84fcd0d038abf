// sailtank-cli run --hull-forces cfd through the real binary: the CFD towing tank's files (the
// summary's exact keys, the history, the wave profile, ParaView files with their fields), a run
// stopped at step k and resumed matching the uninterrupted one bit for bit, and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLStructuredGridReader.h>

#include "CliHistory.hpp"
#include "CliRunner.hpp"

using sailtank::test::CliResult;
using sailtank::test::readHistory;
using sailtank::test::runCli;
using sailtank::test::slurp;

namespace {

const std::string kSessions = std::string(SAILTANK_SOURCE_DIR) + "/resources/sessions/";
constexpr int kNi = 24, kNj = 10, kNk = 12, kSteps = 24;

std::filesystem::path outDir(const std::string& name) {
    const auto d = std::filesystem::path(SAILTANK_TEST_OUTPUT_DIR) / "app" / "tank" / name;
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

// The Wigley session on a coarse grid, a short run at Re 1e5 with Baldwin-Lomax.
std::filesystem::path smallWigleySession(const std::filesystem::path& dir) {
    std::ifstream in(kSessions + "wigley-fn0316.json");
    nlohmann::json s = nlohmann::json::parse(in);
    s["hull"]["wigley"]["length_m"] = 4.0;
    s["numerics"]["grid"] = {{"ni", kNi}, {"nj", kNj}, {"nk", kNk}};
    s["numerics"]["max_steps"] = kSteps;
    s["numerics"]["reynolds_number"] = 1e5;
    s["numerics"]["turbulence_model"] = "baldwin_lomax";
    s["procedure"]["speed_ramp_time_s"] = 1.0;
    const auto path = dir / "small-wigley.json";
    std::ofstream(path) << s.dump(2);
    return path;
}

std::vector<std::string> lines(const std::filesystem::path& p) {
    std::istringstream in(slurp(p));
    std::vector<std::string> out;
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

// The history columns up to the phase timings (which differ between runs).
std::string withoutTimings(const std::string& line) {
    std::size_t at = 0;
    for (int c = 0; c < 17 && at != std::string::npos; ++c) at = line.find(',', at + 1);
    return line.substr(0, at);
}

}  // namespace

TEST(CliTank, TowingRunWritesItsFiles) {
    const auto dir = outDir("files");
    const auto session = smallWigleySession(dir);
    const CliResult r = runCli("run '" + session.string() + "' --hull-forces cfd --snapshot-every 12 --out '" +
                               (dir / "out").string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::printf("%s", r.out.c_str());

    const nlohmann::ordered_json summary = nlohmann::ordered_json::parse(slurp(dir / "out" / "summary.json"));
    std::vector<std::string> keys;
    for (auto it = summary.begin(); it != summary.end(); ++it) keys.push_back(it.key());
    EXPECT_EQ(keys, (std::vector<std::string>{"ct", "cf", "cp", "fx_n", "fy_n", "fz_n", "mx_nm", "my_nm", "mz_nm",
                                              "steps", "cells", "wall_s", "converged"}));
    EXPECT_EQ(summary["steps"].get<long>(), kSteps);
    EXPECT_EQ(summary["cells"].get<long>(), kNi * kNj * kNk);
    const double ct = summary["ct"], cf = summary["cf"], cp = summary["cp"];
    std::printf("Ct %.6f = Cf %.6f + Cp %.6f (difference %.2e)\n", ct, cf, cp, ct - cf - cp);
    EXPECT_NEAR(ct, cf + cp, 1e-12);
    EXPECT_GT(cf, 0.0);

    // One history row per step, the last one the summary's.
    const auto history = lines(dir / "out" / "history.csv");
    ASSERT_EQ(history.size(), std::size_t(kSteps + 1));
    EXPECT_EQ(history[0].substr(0, 10), "step,time,");
    double lastCt = 0.0;
    {
        std::istringstream row(history.back());
        std::string cell;
        for (int c = 0; c <= 8 && std::getline(row, cell, ','); ++c) lastCt = std::stod(cell);
    }
    std::printf("last history Ct %.8g, summary Ct %.8g\n", lastCt, ct);
    EXPECT_NEAR(lastCt, ct, 1e-7 * std::abs(ct));

    // Wave profile: one row per station FP..AP, x/L from +0.5 to -0.5.
    const auto profile = lines(dir / "out" / "wave_profile.csv");
    ASSERT_EQ(profile.size(), std::size_t(kNi + 2));
    EXPECT_EQ(profile[0], "x_over_L,h_over_L_starboard,h_over_L_port");
    EXPECT_NEAR(std::stod(profile[1]), 0.5, 0.02);
    EXPECT_NEAR(std::stod(profile.back()), -0.5, 0.02);

    // ParaView: the volume with its three cell fields, the hull with Cp, the snapshot series.
    vtkNew<vtkXMLStructuredGridReader> volume;
    volume->SetFileName((dir / "out" / "volume.vts").c_str());
    volume->Update();
    vtkStructuredGrid* grid = volume->GetOutput();
    ASSERT_NE(grid, nullptr);
    EXPECT_EQ(grid->GetNumberOfCells(), vtkIdType(kNi * kNj * kNk));
    for (const char* field : {"velocity", "Cp", "nu_t"})
        EXPECT_NE(grid->GetCellData()->GetArray(field), nullptr) << field;
    double range[2];
    grid->GetCellData()->GetArray("nu_t")->GetRange(range);
    std::printf("volume.vts: %lld cells, nu_t %.3g .. %.3g m^2/s\n", (long long)grid->GetNumberOfCells(), range[0],
                range[1]);
    EXPECT_GT(range[1], 0.0) << "Baldwin-Lomax gave no eddy viscosity";
    vtkNew<vtkXMLPolyDataReader> hull;
    hull->SetFileName((dir / "out" / "hull.vtp").c_str());
    hull->Update();
    EXPECT_EQ(hull->GetOutput()->GetNumberOfPoints(), vtkIdType((kNi + 1) * (kNj + 1)));
    EXPECT_NE(hull->GetOutput()->GetPointData()->GetArray("Cp"), nullptr);
    for (const char* pvd : {"hull.pvd", "free_surface.pvd", "volume.pvd"}) {
        const std::string text = slurp(dir / "out" / pvd);
        EXPECT_NE(text.find("step_000012/"), std::string::npos) << pvd;
        EXPECT_NE(text.find("step_000024/"), std::string::npos) << pvd;
    }
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / "step_000012" / "volume.vts"));
    const nlohmann::json info = nlohmann::json::parse(slurp(dir / "out" / "run_info.json"));
    EXPECT_EQ(info["hull_forces"], "cfd");
    EXPECT_NEAR(info["froude_number"].get<double>(), 0.316, 1e-9);
}

TEST(CliTank, ScreenshotEveryWritesNumberedFrames) {
    const std::filesystem::path renderer = std::filesystem::path(SAILTANK_CLI).parent_path() / "sailtank-render";
    if (!std::filesystem::exists(renderer)) GTEST_SKIP() << "no sailtank-render (a build without the UI)";
    const auto dir = outDir("frames");
    const auto session = smallWigleySession(dir);
    const CliResult r = runCli("run '" + session.string() + "' --hull-forces cfd --steps 12 --screenshot-every 6 --out '" +
                               (dir / "out").string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* frame : {"frame_000006.png", "frame_000012.png"}) {
        const auto path = dir / "out" / "frames" / frame;
        ASSERT_TRUE(std::filesystem::exists(path)) << path << "\n" << r.err;
        const std::string png = slurp(path);
        std::printf("%s: %zu bytes\n", frame, png.size());
        EXPECT_EQ(png.substr(1, 3), "PNG");
        EXPECT_GT(png.size(), 10000u);  // a drawn picture, not an empty one
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "out" / "frames" / "frame_000003.png"));
}

TEST(CliTank, StoppedAndResumedRunMatchesTheUninterruptedOne) {
    const auto dir = outDir("resume");
    const auto session = smallWigleySession(dir);
    const std::string base = "run '" + session.string() + "' --hull-forces cfd --out '";
    CliResult r = runCli(base + (dir / "whole").string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // Asked to stop after step 7, the run goes on to the next restart point, step 10 (the AMG
    // hierarchy is renewed every 10th step: TowingTank::restartPoint), so that the resumed run
    // repeats the whole one bit for bit.
    r = runCli(base + (dir / "parts").string() + "' --stop-after-steps 7");
    ASSERT_EQ(r.exitCode, 130) << r.err;
    EXPECT_NE(r.err.find("--resume"), std::string::npos) << r.err;
    const nlohmann::json restart = nlohmann::json::parse(slurp(dir / "parts" / "restart.json"));
    EXPECT_EQ(restart["restart"]["step"].get<long>(), 10) << restart["restart"].dump();
    r = runCli(base + (dir / "parts").string() + "' --resume '" + (dir / "parts" / "restart.json").string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto whole = lines(dir / "whole" / "history.csv"), parts = lines(dir / "parts" / "history.csv");
    ASSERT_EQ(whole.size(), parts.size());
    int differing = 0;
    for (std::size_t n = 0; n < whole.size(); ++n) differing += withoutTimings(whole[n]) != withoutTimings(parts[n]);
    std::printf("%zu history rows, %d differ between the whole run and the run stopped at step 10 and resumed\n",
                whole.size(), differing);
    EXPECT_EQ(differing, 0);
}

TEST(CliTank, BadInputIsAClearError) {
    const auto dir = outDir("bad");
    const auto session = smallWigleySession(dir);
    // A restart file that is not a tank state.
    CliResult r = runCli("run '" + session.string() + "' --hull-forces cfd --out '" + dir.string() + "' --resume '" +
                         session.string() + "'");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("/restart/tank_state"), std::string::npos) << r.err;
    std::printf("resume from a session without a tank state: %s", r.err.c_str());
    // A free DOF.
    std::ifstream in(session);
    nlohmann::json s = nlohmann::json::parse(in);
    s["procedure"]["dofs"]["heave"]["mode"] = "free";
    std::ofstream(dir / "free-heave.json") << s.dump(2);
    r = runCli("run '" + (dir / "free-heave.json").string() + "' --hull-forces cfd --out '" + dir.string() + "'");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("/procedure/dofs"), std::string::npos) << r.err;
    std::printf("free heave: %s", r.err.c_str());
    // A water surface that is neither.
    s["procedure"]["dofs"]["heave"]["mode"] = "fixed";
    s["numerics"]["water_surface"] = "rigid_lid";
    std::ofstream(dir / "rigid-lid.json") << s.dump(2);
    r = runCli("run '" + (dir / "rigid-lid.json").string() + "' --hull-forces cfd --out '" + dir.string() + "'");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("/numerics/water_surface"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("double_body"), std::string::npos) << r.err;
    std::printf("water_surface rigid_lid: %s", r.err.c_str());
}

TEST(CliTank, ImplicitPoleLayersLiftTheTimeStepOfTheTowingRun) {
    // numerics.pole_layers: the first and last i layers (bow and stern poles), explicit, limit
    // the time step; implicit, a cell off the poles or the surface's nodes do.
    const auto dir = outDir("pole-layers");
    nlohmann::json s = nlohmann::json::parse(slurp(smallWigleySession(dir)));
    s["numerics"]["max_steps"] = 30;
    s["procedure"]["speed_ramp_time_s"] = 0.2;  // at speed well within the run
    std::map<std::string, double> lastStep;
    std::map<std::string, std::string> limit;
    for (const std::string layers : {"explicit", "implicit"}) {
        s["numerics"]["pole_layers"] = layers;
        const auto session = dir / (layers + ".json");
        std::ofstream(session) << s.dump(2);
        const auto out = dir / layers;
        const CliResult r = runCli("run '" + session.string() + "' --hull-forces cfd --out '" + out.string() + "'");
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const nlohmann::json info = nlohmann::json::parse(slurp(out / "run_info.json"));
        EXPECT_EQ(info["pole_layers"], layers);
        limit[layers] = info["time_step_limit"].get<std::string>();
        const std::vector<double> dt = readHistory(out / "history.csv").column("dt");
        ASSERT_GE(dt.size(), 2u);
        lastStep[layers] = dt.back();
        std::printf("pole layers %s: last step dt %.4g L/U, limit: %s\n", layers.c_str(), lastStep[layers],
                    limit[layers].c_str());
    }
    EXPECT_GT(lastStep["implicit"], 1.5 * lastStep["explicit"]);
    // A pole cell (i = 0 or ni - 1) or a surface node on a pole column (i = 0 or ni).
    const auto atPole = [](const std::string& why) {
        for (const std::string& at : {std::string("cell (0,"), "cell (" + std::to_string(kNi - 1) + ",", std::string("i = 0,"),
                                     "i = " + std::to_string(kNi) + ","})
            if (why.find(at) != std::string::npos) return true;
        return false;
    };
    EXPECT_TRUE(atPole(limit["explicit"])) << limit["explicit"];
    EXPECT_FALSE(atPole(limit["implicit"])) << limit["implicit"];
    // Neither explicit nor implicit: a clear error.
    s["numerics"]["pole_layers"] = "semi";
    std::ofstream(dir / "semi.json") << s.dump(2);
    const CliResult r = runCli("run '" + (dir / "semi.json").string() + "' --hull-forces cfd --out '" + dir.string() + "'");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("/numerics/pole_layers"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("implicit"), std::string::npos) << r.err;
    std::printf("pole_layers semi: %s", r.err.c_str());
}

TEST(CliTank, TheDoubleBodyRunReportsItsFormFactor) {
    // numerics.water_surface = double_body: the water plane z = 0 stays flat (a symmetry plane),
    // and run_info gives 1 + k = Ct / Cf_ITTC-1957 (ITTC-1978's form factor from the double body).
    const auto dir = outDir("double-body");
    std::ifstream in(smallWigleySession(dir));
    nlohmann::json s = nlohmann::json::parse(in);
    s["numerics"]["water_surface"] = "double_body";
    std::ofstream(dir / "double-body.json") << s.dump(2);
    const CliResult r =
        runCli("run '" + (dir / "double-body.json").string() + "' --hull-forces cfd --out '" + (dir / "out").string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("CFD towing tank (double body)"), std::string::npos) << r.err;
    const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "out" / "summary.json"));
    const nlohmann::json info = nlohmann::json::parse(slurp(dir / "out" / "run_info.json"));
    EXPECT_EQ(info["water_surface"], "double_body");
    const double ct = summary["ct"].get<double>(), cf0 = info["cf_ittc1957"].get<double>();
    const double formFactor = info["form_factor_1_plus_k"].get<double>();
    std::printf("double body after %d steps: Ct %.6g, Cf %.6g, Cp %.6g, Cf_ITTC %.6g, 1 + k %.6g (Ct / Cf_ITTC %.6g)\n",
                summary["steps"].get<int>(), ct, summary["cf"].get<double>(), summary["cp"].get<double>(), cf0,
                formFactor, ct / cf0);
    EXPECT_NEAR(formFactor, ct / cf0, 1e-12 * formFactor);
    EXPECT_EQ(info.count("cw_michell"), 0u) << "no wave resistance to compare in the double body";
    double largest = 0.0;
    const auto profile = lines(dir / "out" / "wave_profile.csv");
    ASSERT_EQ(profile.size(), std::size_t(kNi + 2));
    for (std::size_t n = 1; n < profile.size(); ++n) {
        std::istringstream row(profile[n]);
        std::string x, starboard, port;
        std::getline(row, x, ',');
        std::getline(row, starboard, ',');
        std::getline(row, port, ',');
        largest = std::max({largest, std::abs(std::stod(starboard)), std::abs(std::stod(port))});
    }
    std::printf("largest |h| / L along the hull: %.3g\n", largest);
    EXPECT_EQ(largest, 0.0) << "the double body's water plane moved";
}

namespace {

// The IACC session (an acceleration from rest, not a towing run) on a coarse grid with every DOF
// fixed: the coupled boat of SailingYacht with the CFD hull forces, a few steps.
std::filesystem::path smallIaccSession(const std::filesystem::path& dir) {
    std::ifstream in(kSessions + "iacc-upright-9kn.json");
    nlohmann::json s = nlohmann::json::parse(in);
    s["hull"]["file"] = std::string(SAILTANK_SOURCE_DIR) + "/hulls/iacc.hull";
    s["numerics"]["grid"] = {{"ni", 24}, {"nj", 10}, {"nk", 8}};
    s["numerics"]["reynolds_number"] = 1e5;
    s["numerics"]["turbulence_model"] = "baldwin_lomax";
    s["numerics"]["max_steps"] = 3;
    s["procedure"]["dofs"]["heave"]["mode"] = "fixed";
    const auto path = dir / "small-iacc.json";
    std::ofstream(path) << s.dump(2);
    return path;
}

}  // namespace

TEST(CliTank, CfdHullForcesRunTheCoupledBoatAndResumeBitForBit) {
    const auto dir = outDir("coupled");
    const auto session = smallIaccSession(dir);
    const auto whole = dir / "whole", part = dir / "part";
    CliResult r = runCli("run '" + session.string() + "' --hull-forces cfd --out '" + whole.string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::printf("%s", r.out.c_str());
    const std::vector<std::string> full = lines(whole / "history.csv");
    // The yacht path's history, labelled CFD: the comment, the header, t = 0 and three steps.
    ASSERT_EQ(full.size(), 6u);
    EXPECT_NE(full[0].find("hull forces: CFD"), std::string::npos) << full[0];
    const nlohmann::json summary = nlohmann::json::parse(slurp(whole / "summary.json"));
    EXPECT_NE(summary["hull_forces"].get<std::string>().find("CFD"), std::string::npos);
    EXPECT_EQ(summary["steps"].get<long>(), 3);
    std::printf("last row: %s\n", full.back().c_str());

    r = runCli("run '" + session.string() + "' --hull-forces cfd --out '" + part.string() + "' --stop-after-steps 2");
    ASSERT_EQ(r.exitCode, 130) << r.err;
    EXPECT_TRUE(std::filesystem::exists(part / "restart_tank.bin"));
    r = runCli("run '" + session.string() + "' --hull-forces cfd --out '" + part.string() + "' --resume '" +
               (part / "restart.json").string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::vector<std::string> resumed = lines(part / "history.csv");
    ASSERT_EQ(resumed.size(), full.size());
    for (std::size_t n = 0; n < full.size(); ++n) EXPECT_EQ(resumed[n], full[n]) << "history line " << n;

    // The double body has no hydrostatics for the coupled boat: a clear error, not a run.
    std::ifstream in(session);
    nlohmann::json s = nlohmann::json::parse(in);
    s["numerics"]["water_surface"] = "double_body";
    std::ofstream(dir / "double-body.json") << s.dump(2);
    r = runCli("run '" + (dir / "double-body.json").string() + "' --hull-forces cfd --out '" + (dir / "db").string() + "'");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("/numerics/water_surface"), std::string::npos) << r.err;
    std::printf("coupled boat in the double body: %s", r.err.c_str());
}

TEST(CliTank, AFailingCoupledRunKeepsItsLastGoodState) {
    // The small IACC rolled to 150 deg in 1.6 s: the grid or the flow fails some steps in. The
    // run says where it stopped and leaves the last good state as a restart, which fails again
    // in the same step when resumed.
    const auto dir = outDir("coupled-failing");
    const auto session = smallIaccSession(dir);
    nlohmann::json s = nlohmann::json::parse(slurp(session));
    s["procedure"]["dofs"]["roll"] = {{"mode", "forced"}, {"forced", {{"time_s", {0.0, 1.6}}, {"value_deg", {0.0, 150.0}}}}};
    s["numerics"]["max_steps"] = 25;
    // With the pole layers implicit (the default) the flow's own limit no longer keeps the first
    // sub-step short: the grid's limit at the sub-step's end, where the roll is fast, has to.
    const auto rolled = dir / "rolled.json";
    std::ofstream(rolled) << s.dump(2);
    const auto out = dir / "out";
    CliResult r = runCli("run '" + rolled.string() + "' --hull-forces cfd --out '" + out.string() + "'");
    std::printf("exit %d: %s", r.exitCode, r.err.c_str());
    ASSERT_EQ(r.exitCode, 1) << r.err;
    const std::size_t at = r.err.find("the coupled boat stopped in step ");
    ASSERT_NE(at, std::string::npos) << r.err;
    EXPECT_NE(r.err.find((out / "restart.json").string()), std::string::npos) << r.err;
    ASSERT_TRUE(std::filesystem::exists(out / "restart.json"));
    EXPECT_TRUE(std::filesystem::exists(out / "restart_tank.bin"));
    const long failed = std::stol(r.err.substr(at + std::string("the coupled boat stopped in step ").size()));
    EXPECT_GE(failed, 2);
    // The history holds t = 0 and every good step.
    EXPECT_EQ(lines(out / "history.csv").size(), std::size_t(2 + failed - 1 + 1));
    const CliResult again = runCli("run '" + rolled.string() + "' --hull-forces cfd --out '" + (dir / "again").string() +
                                   "' --resume '" + (out / "restart.json").string() + "'");
    std::printf("resumed: exit %d: %s", again.exitCode, again.err.c_str());
    EXPECT_EQ(again.exitCode, 1);
    EXPECT_NE(again.err.find("stopped in step " + std::to_string(failed) + " "), std::string::npos) << again.err;
}
