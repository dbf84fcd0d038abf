#include "app/cli/SessionArguments.hpp"

#include <ostream>

namespace sailtank::cli {

LoadedSession loadSessionArgument(const ParsedArguments& args, Streams& io) {
    LoadedSession loaded = loadSession(args.positional(0));
    for (const auto& w : loaded.warnings) io.err << w << "\n";
    return loaded;
}

const std::vector<OptionSpec>& attitudeOptions() {
    static const std::vector<OptionSpec> options = {
        {"--heel", "DEG", "heel angle, starboard down + (default: the session's)"},
        {"--trim", "DEG", "trim angle, bow down + (default: the session's)"},
        {"--sinkage", "M", "sinkage of the hull origin, down + (default: the session's)"}};
    return options;
}

HullAttitude attitudeWithOverrides(const HullAttitude& session, const ParsedArguments& args) {
    HullAttitude a = session;
    a.heel_deg = args.number("--heel").value_or(a.heel_deg);
    a.trim_deg = args.number("--trim").value_or(a.trim_deg);
    a.sinkage_m = args.number("--sinkage").value_or(a.sinkage_m);
    return a;
}

}  // namespace sailtank::cli
