// sailtank-cli upgrade SESSION [--out FILE]: rewrite a session in the current format_version and
// its canonical layout (older versions upgraded, defaults written out), atomically.
#include <ostream>

#include "app/cli/Commands.hpp"
#include "app/cli/SessionArguments.hpp"

namespace sailtank::cli {
namespace {

int runUpgrade(const ParsedArguments& args, Streams& io) {
    const std::string& file = args.positional(0);
    const LoadedSession loaded = loadSessionArgument(args, io);
    const std::string out = args.text("--out").value_or(file);
    saveSession(loaded.session, out);
    io.out << "wrote " << out << " (format_version " << kSessionFormatVersion << ")\n";
    return kExitOk;
}

}  // namespace

const Command& upgradeCommand() {
    static const Command command{
        "upgrade",
        "rewrite a session in the current format version and canonical layout",
        {"SESSION"},
        {{"--out", "FILE", "write FILE instead of replacing SESSION"}},
        "Unknown fields are dropped (with a warning). The write is atomic: a failure leaves the\n"
        "old file as it was.",
        runUpgrade};
    return command;
}

}  // namespace sailtank::cli
