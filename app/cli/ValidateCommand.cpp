// sailtank-cli validate SESSION: load the session and its hull; report the test's scales.
#include <ostream>

#include "app/SessionHull.hpp"
#include "app/cli/Commands.hpp"
#include "app/cli/SessionArguments.hpp"
#include "solver/core/Scales.hpp"

namespace sailtank::cli {
namespace {

int runValidate(const ParsedArguments& args, Streams& io) {
    const std::string& file = args.positional(0);
    const LoadedSession loaded = loadSessionArgument(args, io);
    const Session& s = loaded.session;
    const HullSurface hull = sessionHullSurface(s, file);
    ReferenceScales scales;
    scales.length_m = s.hull.reference_length_m;
    scales.speed_mps = s.procedure.speed.metresPerSecond(scales.length_m, scales.constants.gravity);
    io.out << file << ": valid (format_version " << kSessionFormatVersion << ", " << loaded.warnings.size()
           << " warning(s))\n"
           << "  hull " << hull.name() << ", L = " << scales.length_m << " m, mass " << s.mass.mass_kg
           << " kg\n"
           << "  speed " << scales.speed_mps << " m/s, Fn = " << scales.froudeNumber()
           << ", full-scale Re = " << scales.reynoldsNumber() << ", simulation Re = "
           << s.numerics.reynolds_number << "\n";
    return kExitOk;
}

}  // namespace

const Command& validateCommand() {
    static const Command command{
        "validate",
        "check a session file and its hull; print the test's Froude and Reynolds numbers",
        {"SESSION"},
        {},
        "Exit code 0 when the session and its hull file load; 2 with one message naming the file,\n"
        "the field (a JSON pointer such as /mass/mass_kg) and what was expected otherwise.\n"
        "Unknown fields are warnings on stderr.",
        runValidate};
    return command;
}

}  // namespace sailtank::cli
