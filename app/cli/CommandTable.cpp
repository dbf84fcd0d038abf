#include "app/cli/Commands.hpp"

namespace sailtank::cli {

const std::vector<const Command*>& commandTable() {
    static const std::vector<const Command*> table = {
        &validateCommand(), &hydrostaticsCommand(), &equilibriumCommand(), &exportHullCommand(),
        &upgradeCommand()};
    return table;
}

}  // namespace sailtank::cli
