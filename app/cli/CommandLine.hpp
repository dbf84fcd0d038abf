#pragma once
// The command line of sailtank-cli, parsed once for every command: each command is a table entry
// (name, arguments, options, one run function in its own file; see app/cli/Commands.hpp).
#include <iosfwd>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sailtank::cli {

// Bad usage (unknown option, missing argument, a number that is not one): exit code 2.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A computation that did not succeed on valid input (no equilibrium, hull out of the water):
// exit code 1.
class ComputationError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum ExitCode { kExitOk = 0, kExitComputationFailed = 1, kExitBadInput = 2 };

struct OptionSpec {
    std::string name;       // "--heel"
    std::string valueName;  // "DEG"; empty for a flag
    std::string help;
};

class ParsedArguments {
public:
    ParsedArguments(std::string command, std::vector<std::string> positionals,
                    std::map<std::string, std::string> options)
        : command_(std::move(command)), positionals_(std::move(positionals)), options_(std::move(options)) {}

    const std::string& positional(std::size_t i) const { return positionals_.at(i); }
    bool flag(const std::string& name) const { return options_.count(name) > 0; }
    std::optional<std::string> text(const std::string& name) const;
    // A finite number; UsageError naming the option otherwise.
    std::optional<double> number(const std::string& name) const;
    std::optional<int> integer(const std::string& name, int lo, int hi) const;

private:
    std::string command_;
    std::vector<std::string> positionals_;
    std::map<std::string, std::string> options_;
};

struct Streams {
    std::ostream& out;
    std::ostream& err;
};

struct Command {
    std::string name;
    std::string summary;                   // one line for the command list
    std::vector<std::string> positionals;  // required, in order (e.g. "SESSION")
    std::vector<OptionSpec> options;
    std::string details;                   // more lines for `COMMAND --help`
    int (*run)(const ParsedArguments&, Streams&);
};

// Throws UsageError. `--help` is handled by runCli before this.
ParsedArguments parseArguments(const Command& command, const std::vector<std::string>& args);
std::string commandHelp(const Command& command);

// The whole program: dispatches to the command table and maps errors to exit codes (0 ok,
// 2 bad input or usage, 1 failed computation), messages on `err`. Never throws.
int runCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace sailtank::cli
