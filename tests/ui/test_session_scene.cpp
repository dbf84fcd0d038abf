// The scene of a session: the hull from HullSurface at the session's attitude on flat water,
// and `render SESSION` against a baseline image.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkImageData.h>

#include "ImageRegression.hpp"
#include "TestSessions.hpp"
#include "app/SessionFile.hpp"
#include "ui/headless/OffscreenRender.hpp"
#include "ui/headless/RenderCommand.hpp"
#include "ui/scene/ImageFiles.hpp"
#include "ui/scene/SessionScene.hpp"
#include "ui/scene/TankScene.hpp"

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

// A CFD flow's scene is drawn in the tank that moves with the boat: every surface moved by the
// horizontal offset between the boat's pose and tankPose's, heights and depths kept; and the boat's
// own scene at that pose coincides with the moved flow hull.
TEST(SessionScene, FlowSceneMovesWithTheBoatAsTheBoatDoes) {
    const Session session = testsession::heeledWigley();
    const SessionBoat boat(session, "untitled");
    BoatPose pose = boat.sessionPose();
    pose.attitude.origin = Vec3(7.25, -1.5, -0.02);
    pose.attitude.heading_rad = degToRad(12.0);
    TankSceneData flow = boat.place(pose);  // as a flow would have it: the hull at its ground place
    flow.freeSurface->points = {Vec3(7.0, -1.0, 0.01), Vec3(9.0, 2.0, -0.03)};
    const TankSceneData moved = sceneInTank(flow, pose);
    const TankSceneData drawn = boat.place(tankPose(pose));
    double worst = 0.0;
    for (std::size_t n = 0; n < drawn.hull->points.size(); ++n)
        worst = std::max(worst, (moved.hull->points[n] - drawn.hull->points[n]).norm());
    std::printf("moved flow hull vs the boat drawn at tankPose: largest distance %.2e m over %zu points; "
                "free surface (7, -1, 0.01) -> (%.3f, %.3f, %.3f)\n",
                worst, drawn.hull->points.size(), moved.freeSurface->points[0].x(),
                moved.freeSurface->points[0].y(), moved.freeSurface->points[0].z());
    EXPECT_LT(worst, 1e-12);
    EXPECT_NEAR(moved.freeSurface->points[0].x(), -0.25, 1e-12);
    EXPECT_NEAR(moved.freeSurface->points[0].y(), 0.5, 1e-12);
    EXPECT_EQ(moved.freeSurface->points[0].z(), 0.01);
    EXPECT_EQ(moved.freeSurface->points[1].z(), -0.03);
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

// The IACC yacht of the course-change session: keel fin, bulb, rudder, trim tab and two sails.
const fs::path kIaccSession =
    fs::path(SAILTANK_SOURCE_DIR) / "resources/sessions/iacc-course-change-case2.json";

double lowestZ(const SurfaceMesh& mesh) {
    double z = 1e300;
    for (const Vec3& p : mesh.points) z = std::min(z, p.z());
    return z;
}

// Area of a planar polygon (points in order) from the cross products of its edges.
double polygonArea(const std::vector<Vec3>& points) {
    Vec3 sum = Vec3::Zero();
    for (std::size_t i = 0; i < points.size(); ++i)
        sum += points[i].cross(points[(i + 1) % points.size()]);
    return 0.5 * sum.norm();
}

// Root quarter chord at position_m, tip at span (cos rake down, sin rake aft) plus the sweep,
// chords of the session, and a deflection swinging the trailing edge to port.
TEST(SessionScene, FoilPlanformHasTheSessionsSpanChordsRakeAndSweep) {
    const Session s = loadSession(kIaccSession).session;
    const FoilSpec& rudder = *s.appendages.rudder;
    const SurfaceMesh m = foilPlanformMesh(rudder, 0.0);
    ASSERT_EQ(m.points.size(), 4u);
    const double b = rudder.span_m, rake = degToRad(rudder.rake_deg);
    const Vec3 root = rudder.position_m;
    const Vec3 tipQuarter = root + b * Vec3(-std::sin(rake), 0.0, -std::cos(rake)) +
                            b * std::tan(degToRad(rudder.sweep_deg)) *
                                Vec3(-std::cos(rake), 0.0, std::sin(rake));
    const Vec3 tipQuarterMesh = 0.75 * m.points[3] + 0.25 * m.points[2];
    const Vec3 rootQuarterMesh = 0.75 * m.points[0] + 0.25 * m.points[1];
    std::printf("rudder: root c/4 error %.2e m, tip c/4 error %.2e m, root chord %.4f (%.4f), "
                "tip chord %.4f (%.4f), area %.5f m2 (%.5f)\n",
                (rootQuarterMesh - root).norm(), (tipQuarterMesh - tipQuarter).norm(),
                (m.points[1] - m.points[0]).norm(), rudder.root_chord_m,
                (m.points[2] - m.points[3]).norm(), rudder.tip_chord_m, polygonArea(m.points),
                rudder.area_m2());
    EXPECT_LT((rootQuarterMesh - root).norm(), 1e-12);
    EXPECT_LT((tipQuarterMesh - tipQuarter).norm(), 1e-12);
    EXPECT_NEAR((m.points[1] - m.points[0]).norm(), rudder.root_chord_m, 1e-12);
    EXPECT_NEAR((m.points[2] - m.points[3]).norm(), rudder.tip_chord_m, 1e-12);
    EXPECT_NEAR(polygonArea(m.points), rudder.area_m2(), 1e-12);
    // Raked, the chord line climbs aft: the lowest point is the tip's leading edge.
    EXPECT_NEAR(lowestZ(m), tipQuarter.z() - 0.25 * rudder.tip_chord_m * std::sin(rake), 1e-12);

    const double delta = degToRad(10.0);
    const SurfaceMesh turned = foilPlanformMesh(rudder, delta);
    const double rootTrailingY = turned.points[1].y();
    std::printf("rudder at +10 deg: root trailing edge at y = %+.5f m (0.75 c sin 10 deg = %.5f)\n",
                rootTrailingY, 0.75 * rudder.root_chord_m * std::sin(delta));
    EXPECT_NEAR(rootTrailingY, 0.75 * rudder.root_chord_m * std::sin(delta), 1e-12);
    EXPECT_NEAR(polygonArea(turned.points), rudder.area_m2(), 1e-12);
}

// The bulb is the ellipsoid of its length and diameter: exact extremes, and the mesh's volume
// (divergence theorem over its faces) converging on 4/3 pi a r^2 at second order.
TEST(SessionScene, BulbMeshIsTheEllipsoidOfItsLengthAndDiameter) {
    const Session s = loadSession(kIaccSession).session;
    const BulbSpec& bulb = *s.appendages.bulb;
    const double a = 0.5 * bulb.length_m, r = 0.5 * bulb.diameter_m;
    const double exact = 4.0 / 3.0 * kPi * a * r * r;
    double previous = 0.0;
    for (int n : {12, 24, 48, 96}) {
        const SurfaceMesh m = bulbMesh(bulb, n, n);
        double volume = 0.0;
        auto tetra = [&](const Vec3& p, const Vec3& q, const Vec3& w) {
            volume += (p - bulb.position_m).dot((q - bulb.position_m).cross(w - bulb.position_m)) / 6.0;
        };
        for (const auto& t : m.triangles) tetra(m.points[t[0]], m.points[t[1]], m.points[t[2]]);
        for (const auto& q : m.quads) {
            tetra(m.points[q[0]], m.points[q[1]], m.points[q[2]]);
            tetra(m.points[q[0]], m.points[q[2]], m.points[q[3]]);
        }
        const double error = std::abs(volume - exact) / exact;
        std::printf("bulb mesh %2d x %2d: volume %.6f m3 (exact %.6f), relative error %.3e%s\n", n,
                    n, volume, exact, error,
                    previous > 0.0 ? (", order " + std::to_string(std::log2(previous / error))).c_str()
                                   : "");
        if (previous > 0.0) {
            EXPECT_GT(std::log2(previous / error), 1.8);
        }
        previous = error;
        EXPECT_GT(volume, 0.0);  // faces oriented outward
    }
    const SurfaceMesh m = bulbMesh(bulb);
    double xMin = 1e300, xMax = -1e300;
    for (const Vec3& p : m.points) {
        xMin = std::min(xMin, p.x());
        xMax = std::max(xMax, p.x());
    }
    EXPECT_NEAR(xMin, bulb.position_m.x() - a, 1e-12);
    EXPECT_NEAR(xMax, bulb.position_m.x() + a, 1e-12);
    EXPECT_NEAR(lowestZ(m), bulb.position_m.z() - r, 1e-12);
}

// Each sail is a triangle of the session's area with its centroid at the centre of effort; the
// main's head at the mast height the yacht model assumes (centre of effort at 0.4 of it).
TEST(SessionScene, SailTrianglesHaveTheSessionsAreasAndCentresOfEffort) {
    const Session s = loadSession(kIaccSession).session;
    ASSERT_TRUE(s.sails && s.sails->jib);
    const SurfaceMesh m = sailPlanMesh(*s.sails);
    ASSERT_EQ(m.triangles.size(), 2u);
    const SailSpec* specs[] = {&s.sails->main, &*s.sails->jib};
    for (int k = 0; k < 2; ++k) {
        const auto& t = m.triangles[static_cast<std::size_t>(k)];
        const Vec3 a = m.points[t[0]], b = m.points[t[1]], c = m.points[t[2]];
        const double area = 0.5 * (b - a).cross(c - a).norm();
        const Vec3 centroid = (a + b + c) / 3.0;
        std::printf("%s: area %.4f m2 (%.4f), centroid x %.4f (%.4f), z %.4f (%.4f)\n",
                    k == 0 ? "main" : "jib", area, specs[k]->area_m2, centroid.x(),
                    specs[k]->ce_x_m, centroid.z(), specs[k]->ce_height_m);
        EXPECT_NEAR(area, specs[k]->area_m2, 1e-9);
        EXPECT_NEAR(centroid.x(), specs[k]->ce_x_m, 1e-12);
        EXPECT_NEAR(centroid.z(), specs[k]->ce_height_m, 1e-12);
        EXPECT_NEAR(centroid.y(), 0.0, 1e-15);
        // Seen from port (+y) the triangle runs anticlockwise: its normal points to port.
        EXPECT_GT((b - a).cross(c - a).y(), 0.0);
    }
    double top = -1e300;
    for (const Vec3& p : m.points) top = std::max(top, p.z());
    EXPECT_NEAR(top, s.sails->main.ce_height_m / 0.4, 1e-12);
}

// In the scene the appendage and sail actors exist, placed with the boat: upright, the lowest
// point is the bulb's bottom and the keel fin's tip lies at its span below the root, both
// shifted by the sinkage; heeled 25 deg, the keel swings to port (windward) and comes up by
// cos(heel). The toggle hides and shows both actors.
TEST(SessionScene, AppendageAndSailActorsStandWhereTheSessionPutsThem) {
    Session s = loadSession(kIaccSession).session;
    const double sinkage = s.hull.attitude.sinkage_m;
    const FoilSpec keel = *s.appendages.keel;
    const BulbSpec bulb = *s.appendages.bulb;
    const double keelTip = keel.position_m.z() - keel.span_m * std::cos(degToRad(keel.rake_deg));

    Session upright = s;
    upright.hull.attitude = HullAttitude{0.0, 0.0, sinkage, 0.0};
    const SessionBoat boat(upright, kIaccSession);
    const RigMeshes rig = boat.rig(boat.sessionPose());
    ASSERT_TRUE(rig.appendages && rig.sails);
    TankScene scene;
    drawBoat(scene, boat, boat.sessionPose());
    vtkActor* appendages = scene.actor(SceneLayer::Appendages);
    vtkActor* sails = scene.actor(SceneLayer::Sails);
    ASSERT_TRUE(appendages->GetVisibility() && sails->GetVisibility());
    double bounds[6];
    appendages->GetBounds(bounds);
    const double draft = -(bulb.position_m.z() - 0.5 * bulb.diameter_m - sinkage);
    std::printf("upright: appendages reach z = %.6f m (draft %.6f m from the bulb), keel tip "
                "%.6f m (%.6f m)\n",
                bounds[4], draft, -sinkage + lowestZ(foilPlanformMesh(keel, 0.0)), keelTip - sinkage);
    EXPECT_NEAR(bounds[4], -draft, 1e-9);
    EXPECT_NEAR(lowestZ(foilPlanformMesh(keel, 0.0)), keelTip, 1e-12);
    double sailBounds[6];
    sails->GetBounds(sailBounds);
    EXPECT_NEAR(sailBounds[5], s.sails->main.ce_height_m / 0.4 - sinkage, 1e-9);
    EXPECT_NEAR(sailBounds[2], 0.0, 1e-12);  // in the centre plane, upright
    EXPECT_NEAR(sailBounds[3], 0.0, 1e-12);

    const SessionBoat heeled(s, kIaccSession);
    const RigMeshes heeledRig = heeled.rig(heeled.sessionPose());
    const SurfaceMesh keelHeeled = foilPlanformMesh(keel, 0.0);
    const Attitude attitude = toAttitude(s.hull.attitude);
    const double heel = degToRad(s.hull.attitude.heel_deg);
    const Vec3 tip = attitude.toGround(0.5 * (keelHeeled.points[2] + keelHeeled.points[3]));
    std::printf("heeled %.1f deg: keel tip at y = %+.4f m, z = %.4f m (depth below the root "
                "%.4f m, span cos(heel) %.4f m)\n",
                s.hull.attitude.heel_deg, tip.y(), tip.z(),
                attitude.toGround(keel.position_m).z() - tip.z(), keel.span_m * std::cos(heel));
    EXPECT_GT(tip.y(), 0.9 * keel.span_m * std::sin(heel));
    EXPECT_NEAR(attitude.toGround(keel.position_m).z() - tip.z(), keel.span_m * std::cos(heel), 2e-3);
    EXPECT_GT(lowestZ(*heeledRig.appendages), bounds[4] + 0.05);  // heel lifts the bulb

    scene.setAppendagesAndSailsShown(false);
    EXPECT_FALSE(appendages->GetVisibility() || sails->GetVisibility());
    scene.setAppendagesAndSailsShown(true);
    EXPECT_TRUE(appendages->GetVisibility() && sails->GetVisibility());
    // A session without them draws neither, shown or not.
    const SessionBoat wigley(testsession::heeledWigley(), "wigley.json");
    drawBoat(scene, wigley, wigley.sessionPose());
    EXPECT_TRUE(appendages->GetVisibility());  // the Wigley test session has a rudder
    EXPECT_FALSE(sails->GetVisibility());
}

// The IACC yacht upright, from the side: keel fin, trim tab, bulb and rudder under the hull,
// against a baseline; the same picture without them differs far beyond the tolerance.
TEST(SessionScene, TheAppendagesAreDrawnUnderTheHull) {
    Session s = loadSession(kIaccSession).session;
    s.hull.attitude = HullAttitude{};
    TankScene scene;
    const SessionBoat boat(s, kIaccSession);
    drawBoat(scene, boat, boat.sessionPose());
    scene.setColouredField(SceneField::WaveHeight);
    scene.setColourRange(SceneField::WaveHeight, ColourRange{-0.05, 0.05});
    scene.setView(CameraView::Side);
    auto withAppendages = renderOffscreen(scene, 480, 320);
    EXPECT_TRUE(test::matchesBaseline(*withAppendages, "iacc_appendages_side"));
    scene.setAppendagesAndSailsShown(false);
    auto bare = renderOffscreen(scene, 480, 320);
    const test::ImageDifference d = test::compareImages(*bare, *withAppendages);
    std::printf("without appendages: thresholded error %.1f against the picture with them "
                "(tolerance %.1f)\n",
                d.thresholdedError, test::kImageTolerance);
    EXPECT_GT(d.thresholdedError, 50.0 * test::kImageTolerance);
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
