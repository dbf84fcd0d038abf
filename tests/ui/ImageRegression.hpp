#pragma once
// Baseline comparison for rendered images, as VTK's own regression tests do it: vtkImageDifference
// with its per-pixel threshold and one-pixel shift allowance, then a bound on the thresholded
// error. A failed comparison leaves NAME.actual.png and NAME.diff.png in the test output folder.
// SAILTANK_UPDATE_BASELINES=1 rewrites the baselines under tests/ui/baseline instead.
#include <string>

#include <gtest/gtest.h>

class vtkImageData;

namespace sailtank::test {

struct ImageDifference {
    bool sameSize = false;
    double error = 0.0;             // vtkImageDifference::GetError
    double thresholdedError = 0.0;  // vtkImageDifference::GetThresholdedError, the criterion
};

ImageDifference compareImages(vtkImageData& actual, vtkImageData& expected,
                              vtkImageData* differenceOut = nullptr);

// The thresholded error a regression may reach (the numbers are in docs/rendering.md).
inline constexpr double kImageTolerance = 2.0;

::testing::AssertionResult matchesBaseline(vtkImageData& actual, const std::string& name,
                                           double tolerance = kImageTolerance);

}  // namespace sailtank::test
