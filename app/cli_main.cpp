// sailtank-cli: the headless entry point; the commands are in app/cli/.
#include <iostream>
#include <string>
#include <vector>

#include "app/cli/CommandLine.hpp"

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    return sailtank::cli::runCli(args, std::cout, std::cerr);
}
