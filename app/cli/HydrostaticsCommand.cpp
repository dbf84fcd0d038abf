// sailtank-cli hydrostatics SESSION: the hydrostatic particulars at the session's attitude.
#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/SessionHull.hpp"
#include "app/cli/Commands.hpp"
#include "app/cli/SessionArguments.hpp"
#include "solver/geometry/Hydrostatics.hpp"

namespace sailtank::cli {
namespace {

struct Particular {
    const char* key;  // the JSON key (unit-suffixed)
    const char* label;
    const char* unit;
    double value;
};

int runHydrostatics(const ParsedArguments& args, Streams& io) {
    const std::string& file = args.positional(0);
    const LoadedSession loaded = loadSessionArgument(args, io);
    const Session& s = loaded.session;
    const HullSurface hull = sessionHullSurface(s, file);
    const HullAttitude attitude = attitudeWithOverrides(s.hull.attitude, args);
    HydrostaticResult r;
    try {
        r = Hydrostatics(hull).compute(toAttitude(attitude), s.mass.cg_m);
    } catch (const std::exception& e) {
        throw ComputationError(std::string("hydrostatics failed: ") + e.what());
    }
    if (!(r.volume_m3 > 0.0)) {
        std::ostringstream m;
        m << "the hull is clear of the water at heel " << attitude.heel_deg << " deg, trim "
          << attitude.trim_deg << " deg, sinkage " << attitude.sinkage_m << " m: nothing is immersed";
        throw ComputationError(m.str());
    }
    const Particular table[] = {
        {"volume_m3", "displaced volume", "m^3", r.volume_m3},
        {"displacement_kg", "displacement", "kg", r.displacement_kg},
        {"lcb_m", "LCB (hull-fixed X)", "m", r.lcb_m},
        {"vcb_m", "VCB (hull-fixed Z)", "m", r.vcb_m},
        {"waterplane_area_m2", "waterplane area", "m^2", r.waterplaneArea_m2},
        {"wetted_area_m2", "wetted surface", "m^2", r.wettedArea_m2},
        {"lwl_m", "waterline length", "m", r.lwl_m},
        {"bwl_m", "waterline beam", "m", r.bwl_m},
        {"gm_t_m", "transverse GM", "m", r.gmTransverse_m},
        {"gm_l_m", "longitudinal GM", "m", r.gmLongitudinal_m}};
    for (const auto& p : table)
        if (!std::isfinite(p.value)) throw ComputationError(std::string("hydrostatics gave a non-finite ") + p.key);
    if (args.flag("--json")) {
        nlohmann::ordered_json j;
        for (const auto& p : table) j[p.key] = p.value;
        io.out << j.dump(2) << "\n";
        return kExitOk;
    }
    io.out << "hydrostatics of " << file << " (" << hull.name() << ") at heel " << attitude.heel_deg
           << " deg, trim " << attitude.trim_deg << " deg, sinkage " << attitude.sinkage_m << " m\n";
    for (const auto& p : table)
        io.out << "  " << std::left << std::setw(22) << p.label << std::right << std::setw(14)
               << std::setprecision(6) << p.value << " " << p.unit << "\n";
    return kExitOk;
}

std::vector<OptionSpec> options() {
    std::vector<OptionSpec> o = attitudeOptions();
    o.push_back({"--json", "", "print a JSON object instead of a table"});
    return o;
}

}  // namespace

const Command& hydrostaticsCommand() {
    static const Command command{
        "hydrostatics",
        "displaced volume, centres, waterplane, wetted surface and GM at the session's attitude",
        {"SESSION"},
        options(),
        "The hull is held at the attitude (heel, trim, sinkage) of the session or of the options,\n"
        "in a flat free surface; GM uses the session's centre of gravity.\n"
        "JSON keys: volume_m3, displacement_kg, lcb_m, vcb_m, waterplane_area_m2, wetted_area_m2,\n"
        "lwl_m, bwl_m, gm_t_m, gm_l_m.",
        runHydrostatics};
    return command;
}

}  // namespace sailtank::cli
