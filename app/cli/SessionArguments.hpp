#pragma once
// What the session commands share: the SESSION argument, its warnings, the attitude overrides.
#include <vector>

#include "app/SessionFile.hpp"
#include "app/cli/CommandLine.hpp"

namespace sailtank::cli {

// Loads positional 0, printing its warnings on err.
LoadedSession loadSessionArgument(const ParsedArguments& args, Streams& io);

// --heel DEG, --trim DEG, --sinkage M: override the session's hull attitude.
const std::vector<OptionSpec>& attitudeOptions();
HullAttitude attitudeWithOverrides(const HullAttitude& session, const ParsedArguments& args);

}  // namespace sailtank::cli
