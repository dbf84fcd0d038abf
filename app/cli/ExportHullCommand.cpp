// sailtank-cli export-hull SESSION --out FILE.vtp|FILE.stl: the hull surface in ground
// coordinates at the session's attitude, for ParaView or any STL viewer.
#include <ostream>

#include "app/HullExport.hpp"
#include "app/SessionHull.hpp"
#include "app/cli/Commands.hpp"
#include "app/cli/SessionArguments.hpp"

namespace sailtank::cli {
namespace {

int runExportHull(const ParsedArguments& args, Streams& io) {
    const std::string& file = args.positional(0);
    const auto out = args.text("--out");
    if (!out) throw UsageError("export-hull: --out FILE is required (FILE.vtp or FILE.stl)");
    const std::filesystem::path outPath(*out);
    const auto format = surfaceFileFormat(outPath);
    if (!format) throw UsageError("export-hull: --out: expected a .vtp or .stl file name, got '" + *out + "'");
    const int stations = args.integer("--stations", 3, 4001).value_or(161);
    const int girth = args.integer("--girth", 8, 4001).value_or(120);
    const LoadedSession loaded = loadSessionArgument(args, io);
    const Session& s = loaded.session;
    const HullSurface hull = sessionHullSurface(s, file);
    const HullAttitude attitude = attitudeWithOverrides(s.hull.attitude, args);
    const PlacedHull placed{&hull, toAttitude(attitude)};
    const SurfaceTriangulation surface = triangulateHull(placed, stations, girth);
    try {
        writeSurface(surface, outPath, *format, hull.name());
    } catch (const std::exception& e) {
        throw UsageError(std::string("export-hull: --out: ") + e.what());
    }
    io.out << "wrote " << outPath.string() << ": " << surface.triangles.size() << " triangles, "
           << surface.points.size() << " points, heel " << attitude.heel_deg << " deg, trim "
           << attitude.trim_deg << " deg, sinkage " << attitude.sinkage_m << " m, leeway "
           << attitude.leeway_deg << " deg\n";
    return kExitOk;
}

std::vector<OptionSpec> options() {
    std::vector<OptionSpec> o = {{"--out", "FILE", "output file, .vtp (VTK XML poly data) or .stl (ASCII)"}};
    for (const auto& a : attitudeOptions()) o.push_back(a);
    o.push_back({"--stations", "N", "stations along the hull (default 161)"});
    o.push_back({"--girth", "N", "points round each section (default 120)"});
    return o;
}

}  // namespace

const Command& exportHullCommand() {
    static const Command command{
        "export-hull",
        "write the hull surface, triangulated in ground coordinates at the session's attitude",
        {"SESSION"},
        options(),
        "Ground frame: x along the tank, y to port, z up, z = 0 the still water; the hull placed by\n"
        "heel, trim, sinkage and leeway (heading = leeway). A closed, outward-oriented surface.",
        runExportHull};
    return command;
}

}  // namespace sailtank::cli
