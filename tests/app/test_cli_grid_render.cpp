// sailtank-cli grid on the Wigley session (the JSON keys, the cell count of the session's
// numerics, positive volumes, the .vts read back by VTK; a hull lifted out of the water is exit 1)
// and sailtank-cli render forwarded to sailtank-render (a PNG of the asked size) when it is built.
#include <gtest/gtest.h>
#include <vtkNew.h>
#include <vtkStructuredGrid.h>
#include <vtkXMLStructuredGridReader.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "CliRunner.hpp"

namespace fs = std::filesystem;
using sailtank::test::runCli;
using sailtank::test::slurp;

namespace {

const fs::path kSessions = fs::path(SAILTANK_SOURCE_DIR) / "resources" / "sessions";
const std::string kWigley = (kSessions / "wigley-fn0316.json").string();

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(SAILTANK_TEST_OUTPUT_DIR) / "app" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::uint32_t bigEndian32(const std::string& s, std::size_t at) {
    return (std::uint32_t(std::uint8_t(s[at])) << 24) |
           (std::uint32_t(std::uint8_t(s[at + 1])) << 16) |
           (std::uint32_t(std::uint8_t(s[at + 2])) << 8) | std::uint32_t(std::uint8_t(s[at + 3]));
}

}  // namespace

TEST(CliGrid, WigleySessionGridHasTheSessionsCellsAndPositiveVolumes) {
    const fs::path vts = scratch("grid") / "wigley.vts";
    const auto r = runCli("grid '" + kWigley + "' --out '" + vts.string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    std::printf("grid of the Wigley session: %s\n", j.dump().c_str());
    ASSERT_EQ(j.size(), 5u);
    for (const char* key : {"cells", "min_volume", "max_skew_deg", "max_aspect", "build_ms"})
        EXPECT_TRUE(j.contains(key)) << key;
    // numerics.grid of the session: ni 80, nj 40, nk 30.
    const nlohmann::json session = nlohmann::json::parse(slurp(kWigley));
    const auto& g = session["numerics"]["grid"];
    const long cells = g["ni"].get<long>() * g["nj"].get<long>() * g["nk"].get<long>();
    EXPECT_EQ(j["cells"].get<long>(), cells);
    EXPECT_GT(j["min_volume"].get<double>(), 0.0);
    EXPECT_LT(j["max_skew_deg"].get<double>(), 90.0);
    EXPECT_GE(j["max_aspect"].get<double>(), 1.0);

    vtkNew<vtkXMLStructuredGridReader> reader;
    reader->SetFileName(vts.c_str());
    reader->Update();
    vtkStructuredGrid* grid = reader->GetOutput();
    std::printf("read back: %lld cells, %lld points\n", (long long)grid->GetNumberOfCells(),
                (long long)grid->GetNumberOfPoints());
    EXPECT_EQ(grid->GetNumberOfCells(), cells);
    EXPECT_EQ(grid->GetNumberOfPoints(),
              (g["ni"].get<long>() + 1) * (g["nj"].get<long>() + 1) * (g["nk"].get<long>() + 1));
}

TEST(CliGrid, CellsOptionAndAttitudeOptions) {
    const fs::path vts = scratch("grid-cells") / "heeled.vts";
    const auto r = runCli("grid '" + kWigley + "' --out '" + vts.string() +
                          "' --cells 12000 --heel 10 --leeway 2");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    std::printf("--cells 12000, heel 10, leeway 2: %s\n", j.dump().c_str());
    // 12000 split as 60 : 25 : 30 scaled by (12000 / 45000)^(1/3): 39 x 16 x 19.
    EXPECT_EQ(j["cells"].get<long>(), 39 * 16 * 19);
    EXPECT_GT(j["min_volume"].get<double>(), 0.0);
}

TEST(CliGrid, HullOutOfTheWaterIsExitOne) {
    const fs::path vts = scratch("grid-dry") / "dry.vts";
    // Sinkage -1 m lifts the 0.25 m draft hull clear of the water.
    const auto r = runCli("grid '" + kWigley + "' --out '" + vts.string() + "' --sinkage -1");
    std::printf("lifted hull: exit %d, %s", r.exitCode, r.err.c_str());
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("out of the water"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(vts));
}

TEST(CliRender, ForwardsToSailtankRender) {
    const fs::path renderer = fs::path(SAILTANK_CLI).parent_path() / "sailtank-render";
    if (!fs::exists(renderer)) {
        const auto r = runCli("render '" + kWigley + "' --out x.png");
        std::printf("no sailtank-render (UI off): exit %d, %s", r.exitCode, r.err.c_str());
        EXPECT_EQ(r.exitCode, 2);
        EXPECT_NE(r.err.find("sailtank-render"), std::string::npos) << r.err;
        GTEST_SKIP() << "sailtank-render not built (SAILTANK_BUILD_UI off)";
    }
    const fs::path png = scratch("render") / "wigley.png";
    const auto r =
        runCli("render '" + kWigley + "' --out '" + png.string() + "' --width 320 --height 240");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string bytes = slurp(png);
    ASSERT_GE(bytes.size(), 24u);
    EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    EXPECT_EQ(bytes.substr(12, 4), "IHDR");
    std::printf("render: %zu bytes, IHDR %u x %u\n", bytes.size(), bigEndian32(bytes, 16),
                bigEndian32(bytes, 20));
    EXPECT_EQ(bigEndian32(bytes, 16), 320u);
    EXPECT_EQ(bigEndian32(bytes, 20), 240u);
}
