// Every malformed session in tests/app/data/bad/ gives exit code 2 from the real sailtank-cli and
// one message naming the file, the JSON pointer (or line and column) and what was expected.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <set>

#include "CliRunner.hpp"

namespace fs = std::filesystem;
using sailtank::test::runCli;

namespace {

const fs::path kBad = fs::path(SAILTANK_SOURCE_DIR) / "tests" / "app" / "data" / "bad";

struct BadSession {
    const char* file;      // in tests/app/data/bad/
    const char* location;  // JSON pointer or line/column
    const char* expected;  // fragment of what was expected
};

const BadSession kCases[] = {
    {"malformed-missing-comma.json", "line 19, column 13", "malformed JSON"},
    {"empty-file.json", "line 1, column 1", "malformed JSON"},
    {"not-an-object.json", "/", "expected a JSON object, got array"},
    {"negative-mass.json", "/mass/mass_kg", "expected a number in (0, 1e+09] [kg], got -5"},
    {"mass-wrong-type.json", "/mass/mass_kg", "got string \"heavy\""},
    {"missing-hull-section.json", "/hull",
     "missing section; expected an object with file or wigley"},
    {"missing-format-version.json", "/format_version", "missing; expected an integer in [1, 2]"},
    {"newer-format-version.json", "/format_version", "this build reads up to 2), got 7"},
    {"unknown-hull-file.json", "/hull/file",
     "expected an existing hull file; \"no-such-hull.hull\" is not in"},
    {"hull-file-unreadable.json", "/hull/file", "expected a readable hull file; "},
    {"hull-file-extension.json", "/hull/file", "expected a .hull or .stl file, got \"boat.obj\""},
    {"hull-file-and-wigley.json", "/hull", "expected only one of file, wigley"},
    {"procedure-type-unknown.json", "/procedure/type",
     "expected one of towing | acceleration | free_running | forced_motion | leeway_heel, got "
     "string \"sailing\""},
    {"cg-two-components.json", "/mass/cg_m", "expected an array of 3 numbers [x, y, z] [m]"},
    {"heel-out-of-range.json", "/hull/attitude/heel_deg",
     "expected a number in [-180, 180] [deg], got 200"},
    {"forced-dof-without-history.json", "/procedure/dofs/roll/forced",
     "missing section; expected an object with time_s and value_deg"},
    {"forced-times-not-increasing.json", "/procedure/dofs/roll/forced/time_s/2",
     "expected times increasing strictly, got 1 after 2"},
    {"wind-two-speeds.json", "/wind",
     "expected only one of true_wind_speed_kn, true_wind_speed_mps"},
    {"autopilot-without-rudder.json", "/autopilot",
     "expected a rudder to steer with in /appendages/rudder"},
    {"grid-cells-not-integer.json", "/numerics/grid/cells",
     "expected an integer in [1000, 100000000], got number 45000.5"},
    {"inertia-not-positive-definite.json", "/mass/inertia_kgm2",
     "expected a symmetric positive-definite 3x3"},
    {"speed-missing.json", "/procedure",
     "missing; expected one of froude_number, speed_kn, speed_mps"},
    {"release-time-negative.json", "/procedure/dofs/pitch/released_at_s",
     "expected a number >= 0 [s], got -2"},
    {"steady-window-twice.json", "/numerics/steady_state",
     "expected only one of window_steps, window_s, got window_steps and window_s"},
};

}  // namespace

TEST(CliBadSessions, EachNamesFileFieldAndExpectation) {
    std::set<std::string> covered;
    for (const BadSession& c : kCases) {
        SCOPED_TRACE(c.file);
        const fs::path file = kBad / c.file;
        const auto r = runCli("validate '" + file.string() + "'");
        std::printf("exit %d: %s", r.exitCode, r.err.c_str());
        EXPECT_EQ(r.exitCode, 2);
        EXPECT_TRUE(r.out.empty()) << r.out;
        const std::string expectedStart = file.string() + ": " + c.location + ": ";
        EXPECT_EQ(r.err.rfind(expectedStart, 0), 0u) << r.err;  // the file and field come first
        EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one message: " << r.err;
        covered.insert(c.file);
    }
    // Every file in the folder has its case here.
    for (const auto& e : fs::directory_iterator(kBad))
        EXPECT_TRUE(covered.count(e.path().filename().string()))
            << "no expectation for " << e.path();
    EXPECT_GE(covered.size(), 10u);
}

TEST(CliBadSessions, MissingFileAndBadUsageExitWith2) {
    const auto missing = runCli("validate /no/such/session.json");
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.err.find("/no/such/session.json: cannot open: No such file or directory"),
              std::string::npos)
        << missing.err;
    const auto folder = runCli("validate '" + kBad.string() + "'");
    EXPECT_EQ(folder.exitCode, 2);
    EXPECT_NE(folder.err.find("cannot open: a folder"), std::string::npos) << folder.err;
    const std::string good =
        (fs::path(SAILTANK_SOURCE_DIR) / "resources/sessions/wigley-fn0316.json").string();
    struct Usage {
        std::string args;
        std::string fragment;
    };
    const Usage usage[] = {
        {"", "usage: sailtank-cli COMMAND"},
        {"sail-away", "unknown command 'sail-away'"},
        {"validate", "validate: expected SESSION, got 0 argument(s)"},
        {"hydrostatics '" + good + "' --heel abc",
         "hydrostatics: --heel: expected a number, got 'abc'"},
        {"hydrostatics '" + good + "' --colour red", "hydrostatics: unknown option --colour"},
        {"export-hull '" + good + "'", "export-hull: --out FILE is required"},
        {"export-hull '" + good + "' --out hull.obj", "expected a .vtp or .stl file name"},
        {"equilibrium '" + good + "' --heel 5 --free-heel",
         "--heel and --free-heel exclude each other"},
    };
    for (const auto& u : usage) {
        const auto r = runCli(u.args);
        std::printf("[%s] exit %d: %s", u.args.c_str(), r.exitCode, r.err.c_str());
        EXPECT_EQ(r.exitCode, 2) << u.args;
        EXPECT_NE(r.err.find(u.fragment), std::string::npos) << u.args << ": " << r.err;
    }
}

TEST(CliBadSessions, UnknownFieldsAreWarningsOnStderr) {
    const fs::path file =
        fs::path(SAILTANK_SOURCE_DIR) / "tests" / "app" / "data" / "unknown-fields.json";
    const auto r = runCli("validate '" + file.string() + "'");
    std::printf("exit %d, stderr:\n%s", r.exitCode, r.err.c_str());
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 3);
    EXPECT_NE(r.err.find(file.string() + ": warning: /skipper: unknown field, ignored"),
              std::string::npos);
    EXPECT_NE(r.out.find("valid (format_version 2, 3 warning(s))"), std::string::npos) << r.out;
}

TEST(CliBadSessions, VersionAndHelp) {
    const auto v = runCli("--version");
    EXPECT_EQ(v.exitCode, 0);
    EXPECT_EQ(v.out, std::string("sailtank ") + SAILTANK_VERSION + "\n");
    const auto h = runCli("--help");
    EXPECT_EQ(h.exitCode, 0);
    for (const char* c : {"validate", "hydrostatics", "equilibrium", "export-hull", "upgrade"})
        EXPECT_NE(h.out.find(std::string("  ") + c), std::string::npos) << c;
    const auto ch = runCli("hydrostatics --help");
    EXPECT_EQ(ch.exitCode, 0);
    EXPECT_NE(ch.out.find("usage: sailtank-cli hydrostatics SESSION [--heel DEG] [--trim DEG] "
                          "[--sinkage M] [--json]"),
              std::string::npos)
        << ch.out;
    EXPECT_EQ(runCli("help export-hull").out, runCli("export-hull --help").out);
}
