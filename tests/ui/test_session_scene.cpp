// The scene of a session: the hull from HullSurface at the session's attitude on flat water,
// and `render SESSION` against a baseline image.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <vtkImageData.h>

#include "ImageRegression.hpp"
#include "TestSessions.hpp"
#include "app/SessionFile.hpp"
#include "ui/headless/RenderCommand.hpp"
#include "ui/scene/ImageFiles.hpp"
#include "ui/scene/SessionScene.hpp"

namespace sailtank {
namespace {

namespace fs = std::filesystem;

const bool kDisplayCleared = (unsetenv("DISPLAY"), true);

// Upright, every shell point below the waterline lies on y = +-(B/2)(1-(2x/L)^2)(1-(z/T)^2).
TEST(SessionScene, UprightWigleyMeshLiesOnTheAnalyticSurface) {
    ASSERT_TRUE(kDisplayCleared);
    const double L = 4.0, B = 0.4, T = 0.25;
    const HullSurface hull = HullSurface::wigley(L, B, T, 0.15);
    const PlacedHull placed{&hull, Attitude{}};
    double worst = 0.0;
    int checked = 0;
    for (int n : {21, 41, 81}) {
        const SurfaceMesh mesh = hullSurfaceMesh(placed, n, 64);
        EXPECT_EQ(mesh.points.size(), static_cast<std::size_t>(n * 64));
        EXPECT_EQ(mesh.quads.size(), static_cast<std::size_t>((n - 1) * 64));
        double error = 0.0;
        for (const Vec3& p : mesh.points) {
            if (p.z() > -1e-9 || p.z() < -T || std::abs(p.y()) < 1e-12) continue;  // deck, keel line
            const double y = 0.5 * B * (1.0 - std::pow(2.0 * p.x() / L, 2)) *
                             (1.0 - std::pow(p.z() / T, 2));
            error = std::max(error, std::abs(std::abs(p.y()) - y));
            ++checked;
        }
        std::printf("stations %d: max |y - y_wigley| = %.3e m\n", n, error);
        worst = std::max(worst, error);
    }
    EXPECT_GT(checked, 1000);
    EXPECT_LT(worst, 1e-6);
}

// Heel is a rotation about the hull-fixed X axis, starboard down (solver/core/Attitude.hpp).
TEST(SessionScene, HeeledMeshIsTheUprightOneRotatedStarboardDown) {
    const HullSurface hull = HullSurface::wigley(4.0, 0.4, 0.25, 0.15);
    const double heel = degToRad(15.0);
    const SurfaceMesh upright = hullSurfaceMesh({&hull, Attitude{}}, 21, 32);
    const SurfaceMesh heeled = hullSurfaceMesh({&hull, Attitude::fromHeelTrimSinkage(heel, 0, 0)}, 21, 32);
    const Mat3 R = eulerRotation(heel, 0.0, 0.0);
    double error = 0.0, portDeckZ = -1e9;
    for (std::size_t i = 0; i < upright.points.size(); ++i) {
        error = std::max(error, (R * upright.points[i] - heeled.points[i]).norm());
        if (upright.points[i].y() > 0.19) portDeckZ = std::max(portDeckZ, heeled.points[i].z());
    }
    std::printf("heel 15 deg: max |R X - x| = %.3e m, port sheer rises to z = %.4f m\n", error,
                portDeckZ);
    EXPECT_LT(error, 1e-12);
    EXPECT_GT(portDeckZ, 0.15);  // the port (windward) side comes up
}

TEST(SessionScene, SessionGivesHullAndFlatWaterAroundIt) {
    const TankSceneData data = sessionSceneData(testsession::heeledWigley(), "wigley.json");
    ASSERT_TRUE(data.hull && data.freeSurface);
    EXPECT_FALSE(data.section.has_value());
    double xMin = 1e9, xMax = -1e9, hMax = 0.0;
    for (const Vec3& p : data.freeSurface->points) {
        xMin = std::min(xMin, p.x());
        xMax = std::max(xMax, p.x());
    }
    for (double h : data.freeSurface->pointScalars.at(kFieldWaveHeight)) hMax = std::max(hMax, std::abs(h));
    EXPECT_NEAR(xMin, -6.0, 1e-12);
    EXPECT_NEAR(xMax, 6.0, 1e-12);
    EXPECT_EQ(hMax, 0.0);
}

TEST(SessionScene, ViewSectionMapsToScenePresets) {
    EXPECT_EQ(sceneView(CameraPreset::Top), CameraView::Plan);
    EXPECT_EQ(sceneView(CameraPreset::Below), CameraView::Underwater);
    EXPECT_EQ(sceneField(ViewField::VelocityMagnitude), SceneField::Speed);
    EXPECT_FALSE(sceneField(ViewField::EddyViscosity).has_value());
}

TEST(SessionScene, RenderingASessionMatchesBaseline) {
    const fs::path dir = fs::path(SAILTANK_TEST_OUTPUT_DIR) / "ui" / "session-render";
    fs::create_directories(dir);
    const fs::path session = dir / "wigley.json";
    saveSession(testsession::heeledWigley(), session);
    const fs::path png = dir / "wigley_bow.png";
    std::string a0 = "render", a1 = session.string(), a2 = "--out", a3 = png.string(),
                a4 = "--width", a5 = "480", a6 = "--height", a7 = "320", a8 = "--view",
                a9 = "bow", a10 = "--field", a11 = "h", a12 = "--range", a13 = "-0.01",
                a14 = "0.01";
    char* argv[] = {a0.data(), a1.data(), a2.data(),  a3.data(),  a4.data(),
                    a5.data(), a6.data(), a7.data(),  a8.data(),  a9.data(),
                    a10.data(), a11.data(), a12.data(), a13.data(), a14.data()};
    ASSERT_EQ(runRenderCommand(15, argv), 0);
    auto image = readPng(png);
    EXPECT_TRUE(test::matchesBaseline(*image, "wigley_heel15_bow"));
}

TEST(SessionScene, RenderingABrokenSessionNamesTheField) {
    const fs::path dir = fs::path(SAILTANK_TEST_OUTPUT_DIR) / "ui" / "session-render";
    fs::create_directories(dir);
    Session s = testsession::heeledWigley();
    std::get<WigleyHull>(s.hull.shape).beam_m = -1.0;
    const fs::path session = dir / "broken.json";
    saveSession(s, session);
    std::string a0 = "render", a1 = session.string(), a2 = "--out", a3 = (dir / "b.png").string();
    char* argv[] = {a0.data(), a1.data(), a2.data(), a3.data()};
    testing::internal::CaptureStderr();
    EXPECT_EQ(runRenderCommand(4, argv), 1);
    const std::string err = testing::internal::GetCapturedStderr();
    std::printf("%s", err.c_str());
    EXPECT_NE(err.find("/hull/wigley/beam_m"), std::string::npos);
}

}  // namespace
}  // namespace sailtank
