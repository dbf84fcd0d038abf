// The tank scene: colour ranges, names, and rendered images against committed baselines
// (OSMesa, no display: DISPLAY is cleared before any test runs, as on a CI runner).
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

#include "AnalyticScene.hpp"
#include "ImageRegression.hpp"
#include "ui/headless/OffscreenRender.hpp"
#include "ui/scene/TankScene.hpp"

namespace sailtank {
namespace {

// Before main: the renderer must not depend on an X server being around.
const bool kDisplayCleared = (unsetenv("DISPLAY"), true);

constexpr int kWidth = 480;
constexpr int kHeight = 320;

double maxAbs(const std::vector<double>& v) {
    double m = 0.0;
    for (double x : v) m = std::max(m, std::abs(x));
    return m;
}

TEST(TankScene, AutomaticRangeIsSymmetricAboutZeroForSignedFields) {
    ASSERT_TRUE(kDisplayCleared);
    const TankSceneData data = testscene::analyticScene();
    TankScene scene;
    scene.setData(data);
    // Sphere potential flow: Cp from 1 at the stagnation points to -1.25 at the equator; the
    // section's Cp is smaller in magnitude, so the hull sets the range.
    const ColourRange cp = scene.colourRange(SceneField::PressureCoefficient);
    std::printf("Cp range [%.6f, %.6f], expected [-1.25, 1.25]\n", cp.min, cp.max);
    EXPECT_NEAR(cp.min, -1.25, 1e-12);
    EXPECT_NEAR(cp.max, 1.25, 1e-12);
    const double hMax = maxAbs(data.freeSurface->pointScalars.at(kFieldWaveHeight));
    const ColourRange h = scene.colourRange(SceneField::WaveHeight);
    std::printf("h range [%.6f, %.6f], expected +-%.6f\n", h.min, h.max, hMax);
    EXPECT_NEAR(h.max, hMax, 1e-15);
    EXPECT_NEAR(h.min, -hMax, 1e-15);
    EXPECT_GT(hMax, 0.9 * testscene::kWaveAmplitude);
    // Speed has no sign: from the data's minimum to its maximum, >= 1 (the stream) here.
    const ColourRange speed = scene.colourRange(SceneField::Speed);
    std::printf("speed range [%.6f, %.6f]\n", speed.min, speed.max);
    EXPECT_NEAR(speed.min, 1.0, 1e-3);
    EXPECT_GT(speed.max, 1.0);
}

TEST(TankScene, FixedRangeOverridesTheDataAndIsChecked) {
    TankScene scene;
    scene.setData(testscene::analyticScene());
    scene.setColourRange(SceneField::WaveHeight, ColourRange{-0.2, 0.1});
    EXPECT_EQ(scene.colourRange(SceneField::WaveHeight).min, -0.2);
    EXPECT_EQ(scene.colourRange(SceneField::WaveHeight).max, 0.1);
    scene.setColourRange(SceneField::WaveHeight, std::nullopt);
    EXPECT_LT(scene.colourRange(SceneField::WaveHeight).max, 0.1);
    EXPECT_THROW(scene.setColourRange(SceneField::Speed, ColourRange{1.0, 1.0}),
                 std::invalid_argument);
}

TEST(TankScene, UniformFieldGetsAFallbackRange) {
    TankSceneData data;
    data.freeSurface = testscene::wavyFreeSurface(4, 4);
    for (double& h : data.freeSurface->pointScalars.at(kFieldWaveHeight)) h = 0.0;
    TankScene scene;
    scene.setData(data);
    const ColourRange h = scene.colourRange(SceneField::WaveHeight);
    EXPECT_LT(h.min, 0.0);
    EXPECT_GT(h.max, 0.0);
}

TEST(TankScene, NamesRoundTrip) {
    for (auto v : {CameraView::Bow, CameraView::Stern, CameraView::Side, CameraView::Plan,
                   CameraView::Underwater})
        EXPECT_EQ(cameraViewFromName(cameraViewName(v)), v);
    for (auto f : {SceneField::PressureCoefficient, SceneField::WaveHeight, SceneField::Speed})
        EXPECT_EQ(sceneFieldFromName(sceneFieldName(f)), f);
    EXPECT_FALSE(cameraViewFromName("aloft").has_value());
    EXPECT_FALSE(sceneFieldFromName("Cp").has_value());  // command-line names are lower case
    EXPECT_EQ(sceneFieldTitle(SceneField::WaveHeight), "h [m]");
}

// The fixed scene of the image tests: fixed size, camera and colour ranges.
vtkSmartPointer<vtkImageData> renderFixed(SceneField field, CameraView view,
                                          ColourRange range, int contourLevels = 8) {
    TankScene scene;
    scene.setData(testscene::analyticScene());
    scene.setColouredField(field);
    scene.setColourRange(field, range);
    scene.setContourLevels(contourLevels);
    scene.setView(view);
    return renderOffscreen(scene, kWidth, kHeight);
}

constexpr ColourRange kCpRange{-1.25, 1.25};
constexpr ColourRange kWaveRange{-0.05, 0.05};
constexpr ColourRange kSpeedRange{1.0, 1.4};

TEST(TankSceneImage, RendersTheRequestedSizeWithoutADisplay) {
    auto image = renderFixed(SceneField::PressureCoefficient, CameraView::Bow, kCpRange);
    int dims[3];
    image->GetDimensions(dims);
    EXPECT_EQ(dims[0], kWidth);
    EXPECT_EQ(dims[1], kHeight);
    EXPECT_EQ(image->GetNumberOfScalarComponents(), 3);
    // Not a blank frame: the hull's colours span most of the map.
    double r[2];
    image->GetPointData()->GetScalars()->GetRange(r, 0);
    std::printf("red channel range [%g, %g]\n", r[0], r[1]);
    EXPECT_GT(r[1] - r[0], 150.0);
}

TEST(TankSceneImage, BowViewCpMatchesBaseline) {
    auto image = renderFixed(SceneField::PressureCoefficient, CameraView::Bow, kCpRange);
    EXPECT_TRUE(test::matchesBaseline(*image, "sphere_cp_bow"));
}

TEST(TankSceneImage, PlanViewWaveHeightMatchesBaseline) {
    auto image = renderFixed(SceneField::WaveHeight, CameraView::Plan, kWaveRange);
    EXPECT_TRUE(test::matchesBaseline(*image, "waves_h_plan"));
}

TEST(TankSceneImage, SternViewSectionSpeedMatchesBaseline) {
    auto image = renderFixed(SceneField::Speed, CameraView::Stern, kSpeedRange);
    EXPECT_TRUE(test::matchesBaseline(*image, "section_speed_stern"));
}

// The comparison must be able to fail: a different colour range, or half the contour lines,
// against the same baseline.
TEST(TankSceneImage, DifferentColourRangeFailsTheComparison) {
    auto baseline = renderFixed(SceneField::PressureCoefficient, CameraView::Bow, kCpRange);
    auto other = renderFixed(SceneField::PressureCoefficient, CameraView::Bow, {-0.6, 0.6});
    const test::ImageDifference d = test::compareImages(*other, *baseline);
    std::printf("Cp range +-0.6 vs +-1.25: thresholded error %.3f (tolerance %.2f)\n",
                d.thresholdedError, test::kImageTolerance);
    ASSERT_TRUE(d.sameSize);
    EXPECT_GT(d.thresholdedError, 5.0 * test::kImageTolerance);
}

TEST(TankSceneImage, FewerContourLinesFailTheComparison) {
    auto baseline = renderFixed(SceneField::WaveHeight, CameraView::Plan, kWaveRange);
    auto other = renderFixed(SceneField::WaveHeight, CameraView::Plan, kWaveRange, 4);
    const test::ImageDifference d = test::compareImages(*other, *baseline);
    std::printf("4 vs 8 contour levels: thresholded error %.3f (tolerance %.2f)\n",
                d.thresholdedError, test::kImageTolerance);
    EXPECT_GT(d.thresholdedError, test::kImageTolerance);
}

TEST(TankSceneImage, SameSceneTwiceIsIdentical) {
    auto a = renderFixed(SceneField::WaveHeight, CameraView::Underwater, kWaveRange);
    auto b = renderFixed(SceneField::WaveHeight, CameraView::Underwater, kWaveRange);
    const test::ImageDifference d = test::compareImages(*a, *b);
    std::printf("same scene twice: error %.4f, thresholded %.4f\n", d.error, d.thresholdedError);
    EXPECT_EQ(d.thresholdedError, 0.0);
}

}  // namespace
}  // namespace sailtank
