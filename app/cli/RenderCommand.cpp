// sailtank-cli render ...: carried out by the sailtank-render executable next to sailtank-cli.
// The OSMesa renderer stays in its own program: linked into this one, its GL symbols would
// interpose on any other GL in the process.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <ostream>

#include "app/cli/Commands.hpp"

namespace sailtank::cli {

std::optional<std::filesystem::path> rendererExecutable() {
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    const std::filesystem::path renderer = self.parent_path() / "sailtank-render";
    if (ec || access(renderer.c_str(), X_OK) != 0) return std::nullopt;
    return renderer;
}

namespace {

int forwardRender(const std::vector<std::string>& args, Streams& io) {
    const auto found = rendererExecutable();
    if (!found) {
        io.err << "sailtank-cli render: the renderer sailtank-render next to sailtank-cli is missing "
                  "(build with -DSAILTANK_BUILD_UI=ON to get sailtank-render)\n";
        return kExitBadInput;
    }
    const std::filesystem::path renderer = *found;
    std::vector<std::string> argv = {renderer.string()};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> cargv;
    for (std::string& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    io.out.flush();
    io.err.flush();
    std::cout.flush();
    std::cerr.flush();
    execv(renderer.c_str(), cargv.data());
    io.err << "sailtank-cli render: cannot run " << renderer.string() << ": "
           << std::strerror(errno) << "\n";
    return kExitBadInput;
}

}  // namespace

const Command& renderCommand() {
    static const Command command{
        "render",
        "an image of a session or a result directory (runs sailtank-render, OSMesa)",
        {},
        {},
        "All arguments go to sailtank-render, e.g.\n"
        "  sailtank-cli render SESSION --out X.png --width 320 --height 240\n"
        "'sailtank-cli render --help' shows its options.",
        nullptr,
        forwardRender};
    return command;
}

}  // namespace sailtank::cli
