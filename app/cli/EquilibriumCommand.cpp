// sailtank-cli equilibrium SESSION: free-floating sinkage and trim (and heel) for the session's
// mass and centre of gravity.
#include <ostream>

#include <nlohmann/json.hpp>

#include "app/SessionHull.hpp"
#include "app/cli/Commands.hpp"
#include "app/cli/SessionArguments.hpp"
#include "solver/geometry/Hydrostatics.hpp"

namespace sailtank::cli {
namespace {

int runEquilibrium(const ParsedArguments& args, Streams& io) {
    const std::string& file = args.positional(0);
    if (args.flag("--free-heel") && args.flag("--heel"))
        throw UsageError("equilibrium: --heel and --free-heel exclude each other");
    const LoadedSession loaded = loadSessionArgument(args, io);
    const Session& s = loaded.session;
    const HullSurface hull = sessionHullSurface(s, file);
    std::optional<double> heldHeel_rad;
    if (!args.flag("--free-heel"))
        heldHeel_rad = degToRad(args.number("--heel").value_or(s.hull.attitude.heel_deg));
    EquilibriumResult r;
    try {
        r = solveEquilibrium(hull, s.mass.mass_kg, s.mass.cg_m, 0.0, heldHeel_rad);
    } catch (const std::exception& e) {
        throw ComputationError(std::string("equilibrium failed: ") + e.what());
    }
    if (args.flag("--json")) {
        nlohmann::ordered_json j;
        j["sinkage_m"] = r.sinkage_m;
        j["trim_deg"] = radToDeg(r.trim_rad);
        j["heel_deg"] = radToDeg(r.heel_rad);
        j["converged"] = r.converged;
        io.out << j.dump(2) << "\n";
    } else {
        io.out << "equilibrium of " << file << " (" << s.mass.mass_kg << " kg): sinkage " << r.sinkage_m
               << " m, trim " << radToDeg(r.trim_rad) << " deg, heel " << radToDeg(r.heel_rad) << " deg"
               << (heldHeel_rad ? " (held)" : "") << ", " << (r.converged ? "converged" : "NOT converged")
               << " in " << r.iterations << " iterations\n";
    }
    if (!r.converged) throw ComputationError("no equilibrium found: " + r.message);
    return kExitOk;
}

}  // namespace

const Command& equilibriumCommand() {
    static const Command command{
        "equilibrium",
        "free-floating sinkage and trim for the session's mass and centre of gravity",
        {"SESSION"},
        {{"--heel", "DEG", "hold the heel at DEG (default: the session's heel)"},
         {"--free-heel", "", "solve for the heel as well"},
         {"--json", "", "print a JSON object: sinkage_m, trim_deg, heel_deg, converged"}},
        "Newton iteration on buoyancy = weight and zero moments about the CG, in a flat free surface.\n"
        "Exit code 1 when it does not converge.",
        runEquilibrium};
    return command;
}

}  // namespace sailtank::cli
