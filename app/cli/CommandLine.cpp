#include "app/cli/CommandLine.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ostream>
#include <sstream>

#include "app/SessionError.hpp"
#include "app/Version.hpp"
#include "app/cli/Commands.hpp"

namespace sailtank::cli {

std::optional<std::string> ParsedArguments::text(const std::string& name) const {
    const auto it = options_.find(name);
    if (it == options_.end()) return std::nullopt;
    return it->second;
}

std::optional<double> ParsedArguments::number(const std::string& name) const {
    const auto value = text(name);
    if (!value) return std::nullopt;
    char* end = nullptr;
    const double x = std::strtod(value->c_str(), &end);
    if (value->empty() || *end != '\0' || !std::isfinite(x))
        throw UsageError(command_ + ": " + name + ": expected a number, got '" + *value + "'");
    return x;
}

std::optional<int> ParsedArguments::integer(const std::string& name, int lo, int hi) const {
    const auto x = number(name);
    if (!x) return std::nullopt;
    if (*x != std::floor(*x) || *x < lo || *x > hi)
        throw UsageError(command_ + ": " + name + ": expected an integer in [" + std::to_string(lo) +
                         ", " + std::to_string(hi) + "], got '" + *text(name) + "'");
    return static_cast<int>(*x);
}

ParsedArguments parseArguments(const Command& command, const std::vector<std::string>& args) {
    std::vector<std::string> positionals;
    std::map<std::string, std::string> options;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a.rfind("--", 0) == 0) {
            std::string name = a, value;
            const auto eq = a.find('=');
            const bool inlineValue = eq != std::string::npos;
            if (inlineValue) {
                name = a.substr(0, eq);
                value = a.substr(eq + 1);
            }
            const OptionSpec* spec = nullptr;
            for (const auto& o : command.options)
                if (o.name == name) spec = &o;
            if (!spec) throw UsageError(command.name + ": unknown option " + name);
            if (!spec->valueName.empty() && !inlineValue) {
                if (i + 1 >= args.size())
                    throw UsageError(command.name + ": " + name + ": expected a value " + spec->valueName);
                value = args[++i];
            } else if (spec->valueName.empty() && inlineValue) {
                throw UsageError(command.name + ": " + name + " takes no value");
            }
            options[name] = value;
        } else {
            positionals.push_back(a);
        }
    }
    if (positionals.size() != command.positionals.size()) {
        std::string expected;
        for (const auto& p : command.positionals) expected += " " + p;
        throw UsageError(command.name + ": expected" + (expected.empty() ? " no arguments" : expected) +
                         ", got " + std::to_string(positionals.size()) + " argument(s)");
    }
    return ParsedArguments(command.name, std::move(positionals), std::move(options));
}

std::string commandHelp(const Command& command) {
    std::ostringstream s;
    s << "usage: sailtank-cli " << command.name;
    for (const auto& p : command.positionals) s << " " << p;
    for (const auto& o : command.options)
        s << " [" << o.name << (o.valueName.empty() ? "" : " " + o.valueName) << "]";
    s << "\n\n" << command.summary << "\n";
    if (!command.details.empty()) s << "\n" << command.details << "\n";
    if (!command.options.empty()) {
        s << "\noptions:\n";
        for (const auto& o : command.options) {
            std::string left = o.name + (o.valueName.empty() ? "" : " " + o.valueName);
            left.resize(std::max<std::size_t>(left.size() + 2, 20), ' ');
            s << "  " << left << o.help << "\n";
        }
    }
    return s.str();
}

namespace {

std::string programHelp() {
    std::ostringstream s;
    s << "usage: sailtank-cli COMMAND [ARGS] [OPTIONS]\n"
         "       sailtank-cli --version | --help | help COMMAND\n\n"
         "A virtual towing tank for sailing yachts (headless).\n\ncommands:\n";
    for (const Command* c : commandTable()) {
        std::string name = c->name;
        name.resize(std::max<std::size_t>(name.size() + 2, 16), ' ');
        s << "  " << name << c->summary << "\n";
    }
    s << "\nexit codes: 0 ok, 1 a computation failed, 2 bad input or usage.\n"
         "'sailtank-cli COMMAND --help' describes one command.\n";
    return s.str();
}

const Command* findCommand(const std::string& name) {
    for (const Command* c : commandTable())
        if (c->name == name) return c;
    return nullptr;
}

}  // namespace

int runCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    if (args.empty()) {
        err << programHelp();
        return kExitBadInput;
    }
    const std::string& first = args.front();
    if (first == "--version") {
        out << versionString() << "\n";
        return kExitOk;
    }
    if (first == "--help" || first == "-h" || (first == "help" && args.size() == 1)) {
        out << programHelp();
        return kExitOk;
    }
    const bool helpCommand = first == "help";
    const std::string name = helpCommand ? args[1] : first;
    const Command* command = findCommand(name);
    if (!command) {
        err << "sailtank-cli: unknown command '" << name << "'\n" << programHelp();
        return kExitBadInput;
    }
    const std::vector<std::string> rest(args.begin() + (helpCommand ? 2 : 1), args.end());
    const bool wantsHelp = std::any_of(rest.begin(), rest.end(),
                                       [](const std::string& a) { return a == "--help" || a == "-h"; });
    if (helpCommand || wantsHelp) {
        out << commandHelp(*command);
        return kExitOk;
    }
    try {
        Streams streams{out, err};
        return command->run(parseArguments(*command, rest), streams);
    } catch (const UsageError& e) {
        err << "sailtank-cli " << e.what() << "\n" << "see 'sailtank-cli " << name << " --help'\n";
        return kExitBadInput;
    } catch (const SessionError& e) {
        err << e.what() << "\n";
        return kExitBadInput;
    } catch (const ComputationError& e) {
        err << "sailtank-cli " << name << ": " << e.what() << "\n";
        return kExitComputationFailed;
    } catch (const std::exception& e) {
        err << "sailtank-cli " << name << ": failed: " << e.what() << "\n";
        return kExitComputationFailed;
    }
}

}  // namespace sailtank::cli
