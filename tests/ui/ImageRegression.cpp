#include "ImageRegression.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <vtkImageData.h>
#include <vtkImageDifference.h>

#include "ui/scene/ImageFiles.hpp"

namespace sailtank::test {

namespace fs = std::filesystem;

ImageDifference compareImages(vtkImageData& actual, vtkImageData& expected,
                              vtkImageData* differenceOut) {
    ImageDifference d;
    int a[3], e[3];
    actual.GetDimensions(a);
    expected.GetDimensions(e);
    d.sameSize = a[0] == e[0] && a[1] == e[1];
    if (!d.sameSize) return d;
    vtkNew<vtkImageDifference> difference;
    difference->SetInputData(&actual);
    difference->SetImageData(&expected);
    difference->Update();
    d.error = difference->GetError();
    d.thresholdedError = difference->GetThresholdedError();
    if (differenceOut != nullptr) differenceOut->DeepCopy(difference->GetOutput());
    return d;
}

::testing::AssertionResult matchesBaseline(vtkImageData& actual, const std::string& name,
                                           double tolerance) {
    const fs::path baseline = fs::path(SAILTANK_SOURCE_DIR) / "tests/ui/baseline" / (name + ".png");
    const char* update = std::getenv("SAILTANK_UPDATE_BASELINES");
    if (update != nullptr && std::string(update) == "1") {
        writePng(actual, baseline);
        return ::testing::AssertionSuccess() << "baseline " << baseline << " rewritten";
    }
    if (!fs::exists(baseline))
        return ::testing::AssertionFailure() << "no baseline " << baseline;
    auto expected = readPng(baseline);
    vtkNew<vtkImageData> difference;
    const ImageDifference d = compareImages(actual, *expected, difference);
    std::printf("image %s: error %.4f, thresholded error %.4f (tolerance %.2f)\n", name.c_str(),
                d.error, d.thresholdedError, tolerance);
    if (d.sameSize && d.thresholdedError <= tolerance) return ::testing::AssertionSuccess();

    const fs::path out = fs::path(SAILTANK_TEST_OUTPUT_DIR) / "ui";
    writePng(actual, out / (name + ".actual.png"));
    if (d.sameSize) writePng(*difference, out / (name + ".diff.png"));
    auto failure = ::testing::AssertionFailure();
    if (!d.sameSize) return failure << name << ": image size differs from " << baseline;
    return failure << name << ": thresholded error " << d.thresholdedError << " > " << tolerance
                   << "; actual and diff images in " << out;
}

}  // namespace sailtank::test
