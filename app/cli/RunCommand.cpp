// sailtank-cli run SESSION --out DIR: the session's procedure with the coupled boat of
// solver/motion and the fast hull model (not CFD); history.csv, summary.json, and on SIGINT (or
// --stop-after-steps) restart.json, from which --resume continues bit for bit.
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "app/SessionError.hpp"
#include "app/SessionFile.hpp"
#include "app/SessionRestart.hpp"
#include "app/SessionYacht.hpp"
#include "app/cli/Commands.hpp"
#include "app/cli/SessionArguments.hpp"

namespace sailtank::cli {
namespace {

volatile std::sig_atomic_t gInterrupted = 0;
extern "C" void onInterrupt(int) { gInterrupted = 1; }

// SIGINT sets a flag that the step loop reads between steps, so the state written is the state
// after a whole step; the previous handler comes back when the run ends.
class InterruptFlag {
public:
    InterruptFlag() {
        gInterrupted = 0;
        struct sigaction action {};
        action.sa_handler = onInterrupt;
        sigemptyset(&action.sa_mask);
        sigaction(SIGINT, &action, &previous_);
    }
    ~InterruptFlag() { sigaction(SIGINT, &previous_, nullptr); }
    bool raised() const { return gInterrupted != 0; }

private:
    struct sigaction previous_ {};
};

// History rows appended to DIR/history.csv; a resumed run continues the file without a second
// header.
class HistoryFile {
public:
    HistoryFile(const std::filesystem::path& path, const std::string& source, bool append)
        : file_(path, append ? std::ios::app : std::ios::trunc),
          writer_(buffer_, source),
          skipHeader_(append) {
        if (!file_) throw ComputationError("cannot write " + path.string());
    }
    void write(const HistoryRow& row) {
        writer_.write(row);
        std::string text = buffer_.str();
        buffer_.str("");
        if (skipHeader_) {  // keep only the row, the last line
            text.erase(0, text.rfind('\n', text.size() - 2) + 1);
            skipHeader_ = false;
        }
        file_ << text;
    }
    void flush() { file_.flush(); }

private:
    std::ofstream file_;
    std::ostringstream buffer_;
    HistoryCsvWriter writer_;
    bool skipHeader_;
};

nlohmann::ordered_json summary(const HistoryRow& last, long steps, double wall_s,
                               const std::string& source, bool interrupted) {
    nlohmann::ordered_json j;
    j["hull_forces"] = source;
    j["steps"] = steps;
    j["time_s"] = last.time_s;
    j["wall_s"] = wall_s;
    j["interrupted"] = interrupted;
    j["phase"] = last.phase;
    j["speed_mps"] = last.speed_mps;
    j["speed_kn"] = mpsToKnots(last.speed_mps);
    j["heel_deg"] = radToDeg(last.euler_rad.x());
    j["trim_deg"] = radToDeg(last.euler_rad.y());
    j["heading_deg"] = radToDeg(last.euler_rad.z());
    j["leeway_deg"] = radToDeg(last.leeway_rad);
    j["rudder_deg"] = radToDeg(last.rudder_rad);
    j["heading_error_deg"] = radToDeg(last.headingError_rad);
    return j;
}

void writeJson(const std::filesystem::path& path, const nlohmann::ordered_json& j) {
    std::ofstream f(path);
    f << j.dump(2) << "\n";
    if (!f) throw ComputationError("cannot write " + path.string());
}

// The session without its run state: what a restart file must share with the session resumed.
Session withoutRestart(Session s) {
    s.restart.reset();
    return s;
}

int runRun(const ParsedArguments& args, Streams& io) {
    const InterruptFlag interrupt;
    const std::string source = args.text("--hull-forces").value_or("fast");
    if (source == "cfd")
        throw UsageError(
            "run: --hull-forces cfd: not available yet: the CFD towing tank (issue 5) is not "
            "implemented; use --hull-forces fast");
    if (source != "fast")
        throw UsageError("run: --hull-forces: expected fast or cfd, got '" + source + "'");
    const auto outText = args.text("--out");
    if (!outText) throw UsageError("run: --out DIR is required");
    if (args.flag("--steps") && args.flag("--duration"))
        throw UsageError("run: --steps and --duration exclude each other");
    const std::filesystem::path out(*outText);
    const std::filesystem::path file = args.positional(0);

    const Session session = loadSessionArgument(args, io).session;
    YachtModel model = sessionYachtModel(session, file);
    std::vector<std::string> warnings;
    SailingYacht yacht(std::move(model), sessionFastHullModel(session, file, warnings));
    for (const std::string& w : warnings) io.err << w << "\n";
    YachtState state = initialYachtState(session);
    double dt = sessionTimeStep(session);
    const auto resume = args.text("--resume");
    std::optional<long> resumedLastStep;
    if (resume) {
        const LoadedSession restart = loadSession(*resume);
        for (const std::string& w : restart.warnings) io.err << w << "\n";
        if (!restart.session.restart)
            throw SessionError(*resume, "/restart",
                               "a restart section (written by an interrupted run)");
        if (!(withoutRestart(restart.session) == withoutRestart(session)))
            throw SessionError(*resume, "",
                               "the restart state of " + file.string() +
                                   " (this file was written for another session)");
        state = yachtStateFromRestart(*restart.session.restart, *resume);
        const auto& section = *restart.session.restart;
        if (section.contains("last_step") && section["last_step"].is_number_integer())
            resumedLastStep = section["last_step"].get<long>();
        dt = restartTimeStep(*restart.session.restart, *resume);
    }

    // Where to stop: --steps (a total, counted from the start of the run), --duration, the
    // session's duration, or its max_steps.
    long lastStep = sessionLastStep(session, dt);
    if (const auto n = args.integer("--steps", 1, 1000000000))
        lastStep = *n;
    else if (const auto d = args.number("--duration"))
        lastStep = std::lround(*d / dt);
    // A resumed run goes on to where the interrupted one was going unless told otherwise.
    if (resumedLastStep && !args.flag("--steps") && !args.flag("--duration"))
        lastStep = *resumedLastStep;
    const std::optional<int> stopAfter = args.integer("--stop-after-steps", 0, 1000000000);

    std::filesystem::create_directories(out);
    const std::filesystem::path historyPath = out / "history.csv";
    const std::string hullSource = yacht.hullForces().name();
    HistoryFile history(historyPath, hullSource, resume && std::filesystem::exists(historyPath));
    HistoryRow last = yacht.record(state);
    if (!resume) history.write(last);

    using Clock = std::chrono::steady_clock;
    const auto started = Clock::now();
    auto reported = started;
    const long firstStep = state.stepCount;
    bool interrupted = false;
    while (state.stepCount < lastStep) {
        if (interrupt.raised() || (stopAfter && state.stepCount >= *stopAfter)) {
            interrupted = true;
            break;
        }
        last = yacht.advance(state, dt);
        history.write(last);
        const auto now = Clock::now();
        if (now - reported >= std::chrono::seconds(1)) {
            reported = now;
            const double wall = std::chrono::duration<double>(now - started).count();
            const double eta =
                wall / double(state.stepCount - firstStep) * double(lastStep - state.stepCount);
            io.err << "step " << state.stepCount << "/" << lastStep << "  t = " << state.body.time_s
                   << " s  ETA " << std::lround(eta) << " s\n";
        }
    }
    history.flush();
    const double wall = std::chrono::duration<double>(Clock::now() - started).count();
    writeJson(out / "summary.json", summary(last, state.stepCount, wall, hullSource, interrupted));
    if (interrupted) {
        Session restart = session;
        restart.restart = restartSection(state, dt);
        (*restart.restart)["last_step"] = lastStep;
        saveSession(restart, out / "restart.json");
        io.err << "run: interrupted at step " << state.stepCount << " (t = " << state.body.time_s
               << " s); resume with: sailtank-cli run " << file.string() << " --out "
               << out.string() << " --resume " << (out / "restart.json").string() << "\n";
        return kExitInterrupted;
    }
    io.out << "run: " << state.stepCount << " steps to t = " << last.time_s << " s in " << wall
           << " s: speed " << mpsToKnots(last.speed_mps) << " kn, heel "
           << radToDeg(last.euler_rad.x()) << " deg, leeway " << radToDeg(last.leeway_rad)
           << " deg, heading " << radToDeg(last.euler_rad.z()) << " deg, rudder "
           << radToDeg(last.rudder_rad) << " deg; " << historyPath.string() << "\n";
    return kExitOk;
}

}  // namespace

const Command& runCommand() {
    static const Command command{
        "run",
        "run the session's procedure with the coupled boat (fast hull model, not CFD)",
        {"SESSION"},
        {{"--out", "DIR", "write DIR/history.csv, DIR/summary.json (and DIR/restart.json)"},
         {"--hull-forces", "SOURCE", "fast (DSYHS + ITTC-57 + hydrostatics; default) or cfd"},
         {"--steps", "N", "stop at step N (counted from the start of the run)"},
         {"--duration", "S", "stop at time S seconds"},
         {"--resume", "FILE", "continue from FILE, the restart.json of an interrupted run"},
         {"--stop-after-steps", "K", "stop at step K as SIGINT would (restart.json, exit 130)"}},
        "Runs free-running, forced-motion and towed procedures with SailingYacht. Without\n"
        "--steps or --duration it stops at the session's procedure duration_s, else at its\n"
        "numerics max_steps. The time step is numerics time_step_s, or the Courant number times\n"
        "L / ni over U. Progress on stderr at most once a second. SIGINT stops after the current\n"
        "step: DIR/restart.json is the session with its restart section filled, exit code 130.",
        runRun};
    return command;
}

}  // namespace sailtank::cli
