// sailtank-cli: the headless entry point. Commands are added by app/Cli.
#include <cstring>
#include <iostream>

#include "app/Version.hpp"

int main(int argc, char** argv) {
    if (argc > 1 && std::strcmp(argv[1], "--version") == 0) {
        std::cout << sailtank::versionString() << "\n";
        return 0;
    }
    std::cout << "usage: sailtank-cli --version\n";
    return argc > 1 ? 2 : 0;
}
