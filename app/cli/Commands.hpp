#pragma once
// The command table of sailtank-cli. A new command is one function in its own file returning its
// Command, and one line in CommandTable.cpp.
#include <vector>

#include "app/cli/CommandLine.hpp"

namespace sailtank::cli {

const Command& validateCommand();
const Command& hydrostaticsCommand();
const Command& equilibriumCommand();
const Command& exportHullCommand();
const Command& upgradeCommand();

const std::vector<const Command*>& commandTable();

}  // namespace sailtank::cli
