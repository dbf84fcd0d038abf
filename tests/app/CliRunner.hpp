#pragma once
// Runs the real sailtank-cli binary (its path from the build: SAILTANK_CLI) and captures its
// exit code, stdout and stderr.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace sailtank::test {

struct CliResult {
    int exitCode = -1;
    std::string out;
    std::string err;
};

inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// `arguments` is passed to the shell as written; quote paths with spaces.
inline CliResult runCli(const std::string& arguments) {
    static int counter = 0;
    const std::filesystem::path dir = std::filesystem::path(SAILTANK_TEST_OUTPUT_DIR) / "app" / "cli-runs";
    std::filesystem::create_directories(dir);
    const std::string stem = (dir / ("run-" + std::to_string(::getpid()) + "-" + std::to_string(counter++))).string();
    const std::string command = std::string("'") + SAILTANK_CLI + "' " + arguments + " >'" + stem +
                                ".out' 2>'" + stem + ".err'";
    const int status = std::system(command.c_str());
    CliResult r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(stem + ".out");
    r.err = slurp(stem + ".err");
    std::filesystem::remove(stem + ".out");
    std::filesystem::remove(stem + ".err");
    return r;
}

}  // namespace sailtank::test
