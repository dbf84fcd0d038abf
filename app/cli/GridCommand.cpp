// sailtank-cli grid SESSION --out grid.vts: the O-O grid of the session's hull at its attitude in
// a flat free surface, written as VTK XML, with its size, quality and build time as JSON.
#include <chrono>
#include <nlohmann/json.hpp>
#include <ostream>

#include "app/SessionGrid.hpp"
#include "app/SessionHull.hpp"
#include "app/cli/Commands.hpp"
#include "app/cli/SessionArguments.hpp"
#include "solver/grid/OOGrid.hpp"

namespace sailtank::cli {
namespace {

int runGrid(const ParsedArguments& args, Streams& io) {
    const auto out = args.text("--out");
    if (!out) throw UsageError("grid: --out FILE.vts is required");
    const std::string& file = args.positional(0);
    const Session s = loadSessionArgument(args, io).session;
    HullAttitude attitude = attitudeWithOverrides(s.hull.attitude, args);
    attitude.leeway_deg = args.number("--leeway").value_or(attitude.leeway_deg);
    NumericsSpec numerics = s.numerics;
    if (const auto cells = args.integer("--cells", 1000, 100000000))
        numerics.grid = GridCells{*cells};
    const GridDimensions d = sessionGridDimensions(numerics);

    const HullSurface hull = sessionHullSurface(s, file);
    OOGridOptions options;
    options.ni = d.ni;
    options.nj = d.nj;
    options.nk = d.nk;
    options.referenceLength_m = s.hull.reference_length_m;
    const auto started = std::chrono::steady_clock::now();
    OOGrid grid;
    try {
        const OOGridGenerator generator(hull, options);
        grid = generator.generate(toAttitude(attitude), [](double, double) { return 0.0; });
    } catch (const std::exception& e) {
        throw ComputationError(std::string("no grid for ") + file + ": " + e.what());
    }
    const double build_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
            .count();
    const GridQuality q = measureGridQuality(grid);
    try {
        writeVtkStructuredGrid(grid.grid, *out);
    } catch (const std::runtime_error& e) {
        throw ComputationError(e.what());
    }
    nlohmann::ordered_json j;
    j["cells"] = q.cells;
    j["min_volume"] = q.minVolume;
    j["max_skew_deg"] = q.maxSkew_deg;
    j["max_aspect"] = q.maxAspect;
    j["build_ms"] = build_ms;
    io.out << j.dump(2) << "\n";
    return kExitOk;
}

}  // namespace

const Command& gridCommand() {
    static const Command command{
        "grid",
        "the O-O grid of the session's hull at its attitude, as a .vts file",
        {"SESSION"},
        [] {
            std::vector<OptionSpec> o = {{"--out", "FILE", "the VTK XML structured grid (.vts)"}};
            o.insert(o.end(), attitudeOptions().begin(), attitudeOptions().end());
            o.push_back({"--leeway", "DEG", "leeway (heading off the x axis, + to port)"});
            o.push_back({"--cells", "N", "about N cells (default: the session's numerics grid)"});
            return o;
        }(),
        "Builds the grid in a flat free surface z = 0 and prints JSON: cells, min_volume [m^3],\n"
        "max_skew_deg, max_aspect, build_ms. Exit code 1 when no grid can be built (hull out of\n"
        "the water, submerged, deck edge or a transom under water).",
        runGrid};
    return command;
}

}  // namespace sailtank::cli
