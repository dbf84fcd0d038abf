// Result directories (.vtp/.vts as the towing-tank runs write them) and the `render` command.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkDoubleArray.h>
#include <vtkStructuredGrid.h>
#include <vtkXMLStructuredGridWriter.h>

#include "AnalyticScene.hpp"
#include "ui/headless/RenderCommand.hpp"
#include "ui/scene/ImageFiles.hpp"
#include "app/results/ResultDirectory.hpp"

namespace sailtank {
namespace {

namespace fs = std::filesystem;

const bool kDisplayCleared = (unsetenv("DISPLAY"), true);

fs::path freshDir(const std::string& name) {
    const fs::path dir = fs::path(SAILTANK_TEST_OUTPUT_DIR) / "ui" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

int render(std::vector<std::string> args) {
    args.insert(args.begin(), "render");
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    return runRenderCommand(static_cast<int>(argv.size()), argv.data());
}

TEST(ResultDirectory, WriteThenReadReturnsTheSameMeshesAndFields) {
    ASSERT_TRUE(kDisplayCleared);
    const fs::path dir = freshDir("roundtrip");
    const TankSceneData written = testscene::analyticScene();
    writeResultDirectory(dir, written);
    for (const char* f : {kHullFile, kFreeSurfaceFile, kSectionFile}) EXPECT_TRUE(fs::exists(dir / f));
    const TankSceneData read = readResultDirectory(dir);
    ASSERT_TRUE(read.hull && read.freeSurface && read.section);
    EXPECT_EQ(read.hull->points.size(), written.hull->points.size());
    EXPECT_EQ(read.hull->quads.size(), written.hull->quads.size());
    EXPECT_EQ(read.freeSurface->quads, written.freeSurface->quads);
    double maxError = 0.0;
    const auto& hw = written.freeSurface->pointScalars.at(kFieldWaveHeight);
    const auto& hr = read.freeSurface->pointScalars.at(kFieldWaveHeight);
    ASSERT_EQ(hw.size(), hr.size());
    for (std::size_t i = 0; i < hw.size(); ++i) maxError = std::max(maxError, std::abs(hw[i] - hr[i]));
    const auto& uw = written.section->pointVectors.at(kFieldVelocity);
    const auto& ur = read.section->pointVectors.at(kFieldVelocity);
    ASSERT_EQ(uw.size(), ur.size());
    for (std::size_t i = 0; i < uw.size(); ++i) maxError = std::max(maxError, (uw[i] - ur[i]).norm());
    std::printf("largest difference after write/read: %.3e (doubles, binary: expect 0)\n", maxError);
    EXPECT_EQ(maxError, 0.0);
}

TEST(ResultDirectory, StepFoldersPickTheLastOrTheAskedStep) {
    const fs::path dir = freshDir("steps");
    TankSceneData data = testscene::analyticScene();
    data.section.reset();
    writeResultDirectory(dir / "step_000010", data);
    for (double& h : data.freeSurface->pointScalars.at(kFieldWaveHeight)) h *= 2.0;
    writeResultDirectory(dir / "step_000020", data);
    EXPECT_EQ(resultSteps(dir), (std::vector<int>{10, 20}));
    auto maxH = [](const TankSceneData& d) {
        double m = 0.0;
        for (double h : d.freeSurface->pointScalars.at(kFieldWaveHeight)) m = std::max(m, h);
        return m;
    };
    const double last = maxH(readResultDirectory(dir));
    const double first = maxH(readResultDirectory(dir, 10));
    std::printf("max h: step 10 %.5f, last (20) %.5f\n", first, last);
    EXPECT_NEAR(last, 2.0 * first, 1e-15);
    EXPECT_THROW(readResultDirectory(dir, 15), std::runtime_error);
}

TEST(ResultDirectory, StructuredFreeSurfaceGridIsRead) {
    const fs::path dir = freshDir("vts");
    TankSceneData data;
    data.hull = testscene::sphereHull(8, 12);
    writeResultDirectory(dir, data);
    vtkNew<vtkStructuredGrid> grid;
    vtkNew<vtkPoints> points;
    vtkNew<vtkDoubleArray> h;
    h->SetName(kFieldWaveHeight);
    const int nx = 5, ny = 4;
    grid->SetDimensions(nx, ny, 1);
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            points->InsertNextPoint(i, j, 0.0);
            h->InsertNextValue(0.01 * i);
        }
    grid->SetPoints(points);
    grid->GetPointData()->AddArray(h);
    vtkNew<vtkXMLStructuredGridWriter> writer;
    writer->SetFileName((dir / kFreeSurfaceGridFile).c_str());
    writer->SetInputData(grid);
    ASSERT_EQ(writer->Write(), 1);
    const TankSceneData read = readResultDirectory(dir);
    ASSERT_TRUE(read.freeSurface.has_value());
    EXPECT_EQ(read.freeSurface->points.size(), static_cast<std::size_t>(nx * ny));
    EXPECT_EQ(read.freeSurface->quads.size(), static_cast<std::size_t>((nx - 1) * (ny - 1)));
}

TEST(ResultDirectory, MissingFilesAndFieldsAreNamed) {
    const fs::path dir = freshDir("broken");
    try {
        readResultDirectory(dir);
        FAIL() << "an empty directory was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("hull.vtp"), std::string::npos) << e.what();
    }
    TankSceneData data;
    data.hull = testscene::sphereHull(8, 12);
    data.freeSurface = testscene::wavyFreeSurface(4, 4);
    data.freeSurface->pointScalars.clear();
    writeResultDirectory(dir, data);
    try {
        readResultDirectory(dir);
        FAIL() << "a free surface without h was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("'h'"), std::string::npos) << e.what();
    }
    std::ofstream(dir / kHullFile) << "not xml";
    EXPECT_THROW(readResultDirectory(dir), std::runtime_error);
}

TEST(RenderCommand, WritesAPngOfTheAskedSizeFromAResultDirectory) {
    const fs::path dir = freshDir("render");
    writeResultDirectory(dir / "result", testscene::analyticScene());
    const fs::path png = dir / "waves.png";
    ASSERT_EQ(render({(dir / "result").string(), "--out", png.string(), "--width", "200",
                      "--height", "120", "--view", "plan", "--field", "h"}),
              0);
    auto image = readPng(png);
    int dims[3];
    image->GetDimensions(dims);
    EXPECT_EQ(dims[0], 200);
    EXPECT_EQ(dims[1], 120);
}

TEST(RenderCommand, BadArgumentsAreUsageErrorsAndBadInputIsAFailure) {
    const fs::path dir = freshDir("render-errors");
    EXPECT_EQ(render({}), 2);
    EXPECT_EQ(render({dir.string()}), 2);                                 // no --out
    EXPECT_EQ(render({dir.string(), "--out", "x.png", "--view", "aloft"}), 2);
    EXPECT_EQ(render({dir.string(), "--out", "x.png", "--width", "12a"}), 2);
    EXPECT_EQ(render({dir.string(), "--out", "x.png", "--range", "1", "0"}), 2);
    EXPECT_EQ(render({dir.string(), "--out", (dir / "x.png").string()}), 1);  // no hull.vtp
    EXPECT_FALSE(fs::exists(dir / "x.png"));
}

}  // namespace
}  // namespace sailtank
