#include "ui/headless/RenderCommand.hpp"

#include <charconv>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>

#include <vtkImageData.h>

#include "app/SessionFile.hpp"
#include "ui/headless/OffscreenRender.hpp"
#include "ui/scene/ImageFiles.hpp"
#include "app/results/ResultDirectory.hpp"
#include "ui/scene/SessionScene.hpp"
#include "ui/scene/TankScene.hpp"

namespace sailtank {

namespace fs = std::filesystem;

namespace {

constexpr const char* kUsage =
    "usage: render (SESSION.json | RESULT_DIR) --out FILE.png [--width W] [--height H]\n"
    "              [--view bow|stern|side|plan|underwater] [--field cp|h|speed] [--step N]\n"
    "              [--range MIN MAX]\n";

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct RenderOptions {
    fs::path input;
    fs::path out;
    int width = 1280;
    int height = 800;
    // Unset: from the session's view section, else the bow view coloured by Cp.
    std::optional<CameraView> view;
    std::optional<SceneField> field;
    std::optional<int> step;
    std::optional<ColourRange> range;
};

template <typename T>
T parseNumber(const std::string& option, const std::string& text) {
    T value{};
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size())
        throw UsageError(option + " '" + text + "': expected a number");
    return value;
}

RenderOptions parseRenderOptions(int argc, char** argv) {
    RenderOptions o;
    auto value = [&](int& i, const std::string& option) -> std::string {
        if (i + 1 >= argc) throw UsageError(option + ": a value is missing");
        return argv[++i];
    };
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--out") {
            o.out = value(i, arg);
        } else if (arg == "--width") {
            o.width = parseNumber<int>(arg, value(i, arg));
        } else if (arg == "--height") {
            o.height = parseNumber<int>(arg, value(i, arg));
        } else if (arg == "--view") {
            const std::string name = value(i, arg);
            const auto view = cameraViewFromName(name);
            if (!view)
                throw UsageError("--view '" + name +
                                 "': expected bow, stern, side, plan or underwater");
            o.view = *view;
        } else if (arg == "--field") {
            const std::string name = value(i, arg);
            const auto field = sceneFieldFromName(name);
            if (!field) throw UsageError("--field '" + name + "': expected cp, h or speed");
            o.field = *field;
        } else if (arg == "--step") {
            o.step = parseNumber<int>(arg, value(i, arg));
        } else if (arg == "--range") {
            const double lo = parseNumber<double>(arg, value(i, arg));
            const double hi = parseNumber<double>(arg, value(i, arg));
            if (!(hi > lo)) throw UsageError("--range: expected MIN < MAX");
            o.range = ColourRange{lo, hi};
        } else if (!arg.empty() && arg[0] == '-') {
            throw UsageError("unknown option '" + arg + "'");
        } else if (o.input.empty()) {
            o.input = arg;
        } else {
            throw UsageError("more than one input given ('" + o.input.string() + "', '" + arg +
                             "')");
        }
    }
    if (o.input.empty()) throw UsageError("a SESSION file or RESULT_DIR is missing");
    if (o.out.empty()) throw UsageError("--out FILE.png is missing");
    if (o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192)
        throw UsageError("--width/--height: expected 16 to 8192 pixels");
    return o;
}

// A result directory as it is; a session file: its hull, appendages and sails at its attitude
// on flat water, with the session's view settings wherever the command line leaves them open.
void loadScene(RenderOptions& o, TankScene& scene) {
    if (fs::is_directory(o.input)) {
        scene.setData(readResultDirectory(o.input, o.step));
        return;
    }
    if (!fs::exists(o.input))
        throw std::runtime_error(o.input.string() + ": no such session file or result directory");
    if (o.step)
        throw std::runtime_error(o.input.string() + ": --step needs a result directory");
    const Session session = loadSession(o.input).session;
    if (!o.view) o.view = sceneView(session.view.camera);
    if (!o.field) o.field = sceneField(session.view.field);
    if (!o.range) o.range = sceneColourRange(session.view);
    const SessionBoat boat(session, o.input);
    drawBoat(scene, boat, boat.sessionPose());
}

}  // namespace

int runRenderCommand(int argc, char** argv) {
    RenderOptions options;
    try {
        options = parseRenderOptions(argc, argv);
    } catch (const UsageError& e) {
        std::cerr << "render: " << e.what() << "\n" << kUsage;
        return 2;
    }
    try {
        TankScene scene;
        loadScene(options, scene);
        const CameraView view = options.view.value_or(CameraView::Bow);
        const SceneField field = options.field.value_or(SceneField::PressureCoefficient);
        scene.setColouredField(field);
        scene.setColourRange(field, options.range);
        scene.setView(view);
        auto image = renderOffscreen(scene, options.width, options.height);
        writePng(*image, options.out);
        const ColourRange range = scene.colourRange(field);
        std::cout << "wrote " << options.out.string() << " (" << options.width << "x"
                  << options.height << ", view " << cameraViewName(view) << ", "
                  << sceneFieldTitle(field) << " from " << range.min << " to "
                  << range.max << ")\n";
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "render: " << e.what() << "\n";
        return 1;
    }
}

}  // namespace sailtank
