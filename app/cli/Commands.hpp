#pragma once
// The command table of sailtank-cli. A new command is one function in its own file returning its
// Command, and one line in CommandTable.cpp.
#include <filesystem>
#include <optional>
#include <vector>

#include "app/cli/CommandLine.hpp"

namespace sailtank::cli {

const Command& validateCommand();
const Command& hydrostaticsCommand();
const Command& equilibriumCommand();
const Command& exportHullCommand();
const Command& upgradeCommand();
const Command& runCommand();
const Command& gridCommand();
const Command& renderCommand();

const std::vector<const Command*>& commandTable();
// The OSMesa renderer sailtank-render next to this executable; nullopt when it is missing (a
// build without the UI).
std::optional<std::filesystem::path> rendererExecutable();

}  // namespace sailtank::cli
