// sailtank-cli run SESSION --out DIR: the session's procedure with the coupled boat of
// solver/motion and the fast hull model (not CFD); with --hull-forces cfd a towing procedure runs
// the CFD towing tank (solver/tank), any other the coupled boat with the CFD hull forces
// (CfdHullForces), set up by app/SessionRun as the desktop's runs are; history.csv, summary.json,
// and on SIGINT (or --stop-after-steps) restart.json, from which --resume continues bit for bit.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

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
#include "app/SessionRun.hpp"
#include "app/SessionTank.hpp"
#include "app/SessionYacht.hpp"
#include "app/results/BoatScene.hpp"
#include "app/results/ResultDirectory.hpp"
#include "app/results/TankResults.hpp"
#include "solver/tank/MichellWaveResistance.hpp"
#include "app/cli/Commands.hpp"
#include "app/cli/SessionArguments.hpp"

extern char** environ;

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

void writeWaveProfile(const std::filesystem::path& path, const TankState& state, const ReferenceScales& scales) {
    std::ofstream f(path);
    f << "x_over_L,h_over_L_starboard,h_over_L_port\n";
    char line[128];
    for (const WaveProfilePoint& p : waveProfile(state, scales.length_m)) {
        std::snprintf(line, sizeof line, "%.8g,%.8g,%.8g\n", p.x, p.starboard, p.port);
        f << line;
    }
    if (!f) throw ComputationError("cannot write " + path.string());
}

// One frame of a --screenshot-every sequence: sailtank-render draws the snapshot folder (the wave
// height) into frames/frame_NNNNNN.png; a failed frame is reported and the run goes on.
void renderFrame(const std::filesystem::path& snapshot, const std::filesystem::path& frame, Streams& io) {
    const auto renderer = rendererExecutable();
    if (!renderer) {
        io.err << "run: --screenshot-every: sailtank-render is missing (a build without the UI); no frame\n";
        return;
    }
    std::vector<std::string> argv = {renderer->string(), snapshot.string(), "--out", frame.string(), "--field", "h",
                                     "--width", "960", "--height", "600"};
    std::vector<char*> cargv;
    for (std::string& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, renderer->c_str(), &actions, nullptr, cargv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    int status = 0;
    if (spawned != 0 || waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
        io.err << "run: could not render " << frame.string() << " from " << snapshot.string() << "\n";
}

// Frame `step` of a --screenshot-every sequence, frames/frame_NNNNNN.png, drawn from the step's
// snapshot folder, whichever run wrote it (the CFD flow, or the boat at its pose on flat water).
void writeFrame(const std::filesystem::path& out, long step, Streams& io) {
    std::filesystem::create_directories(out / "frames");
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06ld.png", step);
    renderFrame(out / snapshotFolder(step), out / "frames" / name, io);
}

// The CFD towing tank: the hull towed at the session's attitude (issue 5).
int runTank(const ParsedArguments& args, Streams& io, const InterruptFlag& interrupt, const Session& session) {
    const auto outText = args.text("--out");
    if (!outText) throw UsageError("run: --out DIR is required");
    const std::filesystem::path out(*outText);
    const std::filesystem::path file = args.positional(0);
    SessionTowingTank run(session, file);
    const auto resume = args.text("--resume");
    if (resume) {
        std::vector<std::string> warnings;
        run.resume(*resume, warnings);
        for (const std::string& w : warnings) io.err << w << "\n";
    }
    const TankModel& model = run.model();
    TowingRunCriterion& criterion = run.criterion();
    TowingTank& tank = run.tank();
    TankState& state = run.state();
    if (const auto n = args.integer("--steps", 1, 1000000000)) criterion.maxSteps = *n;
    if (const auto d = args.number("--duration")) criterion.maxTime = *d / model.scales.timeScale_s();
    const std::optional<int> stopAfter = args.integer("--stop-after-steps", 0, 1000000000);
    const std::optional<int> screenshotEvery = args.integer("--screenshot-every", 1, 1000000000);
    std::optional<int> snapshotEvery = args.integer("--snapshot-every", 1, 1000000000);
    if (screenshotEvery && !snapshotEvery) snapshotEvery = screenshotEvery;

    std::filesystem::create_directories(out);
    const std::filesystem::path historyPath = out / "history.csv";
    const bool append = resume && std::filesystem::exists(historyPath);
    std::ofstream history(historyPath, append ? std::ios::app : std::ios::trunc);
    if (!history) throw ComputationError("cannot write " + historyPath.string());
    if (!append) history << towingHistoryHeader() << "\n";
    const ReferenceScales& scales = model.scales;
    io.err << "run: CFD towing tank" << (model.freeSurface.enabled ? "" : " (double body)") << ", Fn "
           << tank.froudeNumber() << ", Re " << scales.reynoldsNumber() << ", " << model.grid.ni << " x "
           << model.grid.nj << " x " << model.grid.nk << " = " << model.grid.ni * model.grid.nj * model.grid.nk
           << " cells\n";

    using Clock = std::chrono::steady_clock;
    const auto started = Clock::now();
    auto reported = started;
    const long firstStep = state.step;
    std::vector<SnapshotEntry> snapshots;
    TankStepReport last;
    TowingRunCallbacks cb;
    cb.history = [&](const TankHistoryRow& row) {
        history << towingHistoryLine(row) << "\n";
        last = row.report;
        const auto now = Clock::now();
        if (now - reported >= std::chrono::seconds(1)) {
            reported = now;
            history.flush();
            const double wall = std::chrono::duration<double>(now - started).count();
            const double eta = wall / double(row.step - firstStep) * double(criterion.maxSteps - row.step);
            io.err << "step " << row.step << "/" << criterion.maxSteps << "  t = " << row.time << " L/U  Ct "
                   << row.report.forces.ct << "  div " << row.report.maxDivergence << "  Courant "
                   << row.report.maxCourant << "  dt " << row.report.timeStep << " (" << row.report.timeStepLimit
                   << ")  ETA <= " << std::lround(eta) << " s\n";
        }
    };
    if (snapshotEvery) {
        cb.snapshotInterval = *snapshotEvery;
        cb.snapshot = [&](const TankState& s) {
            if (!snapshots.empty() && snapshots.back().step == s.step) return;
            writeTankSnapshot(out / snapshotFolder(s.step), s, scales);
            snapshots.push_back({s.step, s.time * scales.timeScale_s()});
            writeSnapshotCollections(out, snapshots);
            if (screenshotEvery && s.step % *screenshotEvery == 0) writeFrame(out, s.step, io);
        };
    }
    // A stop waits for the next restart point (at most 9 steps with the default scheme), so that
    // the resumed run repeats the uninterrupted one bit for bit.
    cb.stopRequested = [&] {
        return (interrupt.raised() || (stopAfter && state.step >= *stopAfter)) && tank.restartPoint(state.step);
    };
    TowingRunResult result;
    try {
        result = runTowingTank(tank, state, criterion, cb);
    } catch (const std::exception& e) {
        // The state is the last good one: keep it for a look (and a resume with other numerics).
        history.flush();
        writeTankSnapshot(out, state, scales);
        throw ComputationError(std::string("run: the CFD towing tank stopped at step ") + std::to_string(state.step) +
                               ": " + e.what() + " (last good state in " + out.string() + ")");
    }
    history.flush();
    const double wall = std::chrono::duration<double>(Clock::now() - started).count();
    writeTankSnapshot(out, state, scales);
    writeWaveProfile(out / "wave_profile.csv", state, scales);

    const TankForces forces = tank.computeForces(state);
    nlohmann::ordered_json summary;
    summary["ct"] = forces.ct;
    summary["cf"] = forces.cf;
    summary["cp"] = forces.cp;
    summary["fx_n"] = forces.force_n.x();
    summary["fy_n"] = forces.force_n.y();
    summary["fz_n"] = forces.force_n.z();
    summary["mx_nm"] = forces.moment_nm.x();
    summary["my_nm"] = forces.moment_nm.y();
    summary["mz_nm"] = forces.moment_nm.z();
    summary["steps"] = state.step;
    summary["cells"] = model.grid.ni * model.grid.nj * model.grid.nk;
    summary["wall_s"] = wall;
    summary["converged"] = result.steady;
    writeJson(out / "summary.json", summary);
    // The rest of what a naval architect asks for, beside the fixed summary keys.
    const FrictionScaling friction = sessionFrictionScaling(session);
    nlohmann::ordered_json info;
    info["hull_forces"] = "cfd";
    info["froude_number"] = tank.froudeNumber();
    info["reynolds_number"] = scales.reynoldsNumber();
    info["time_L_over_U"] = state.time;
    info["stop_reason"] = result.stopReason;
    // The steady-state test: Ct averaged over each of the last three windows (in L / U or in
    // steps, numerics.steady_state), oldest first, and the larger change between them.
    info["ct_window_means"] = result.window.means;
    info["ct_window_change"] = result.window.full ? nlohmann::ordered_json(result.window.relativeChange())
                                                  : nlohmann::ordered_json(nullptr);
    info["time_step_limit"] = last.timeStepLimit;
    info["implicit_wall_normal_convection_faces"] = tank.implicitWallNormalConvectionFaces();
    info["pole_layers"] = model.implicitPoleLayers > 0 ? "implicit" : "explicit";
    info["wetted_area_rest_m2"] = forces.restWettedArea * scales.length_m * scales.length_m;
    info["cf_ittc1957"] = friction.cfSimulation();
    info["cf_over_ittc1957"] = forces.cf / friction.cfSimulation();
    info["reynolds_number_full_scale"] = friction.reynoldsFullScale;
    info["cf_full_scale_ittc1957"] = friction.cfFullScale();
    info["ct_full_scale"] = forces.cp + forces.cf * friction.ratio();  // Eq. 16
    if (!model.freeSurface.enabled) {
        // The double body: its Ct is the viscous resistance, and on the ITTC-1957 line the form
        // factor (ITTC-1978's 1 + k = Ct_db / Cf0).
        info["water_surface"] = "double_body";
        info["form_factor_1_plus_k"] = forces.ct / friction.cfSimulation();
    } else if (const auto* w = std::get_if<WigleyHull>(&session.hull.shape)) {
        // Michell's thin-ship wave resistance of the same Wigley hull, on the same 0.5 rho U^2 S.
        const double rho = scales.constants.water_density, U = scales.speed_mps;
        const double cw = michellWaveResistanceWigley(w->length_m, w->beam_m, w->draft_m, U, rho) /
                          (0.5 * rho * U * U * forces.restWettedArea * scales.length_m * scales.length_m);
        info["cw_michell"] = cw;
        // The viscous resistance (Ct less the thin-ship wave part) on the ITTC-1957 line.
        info["form_factor_1_plus_k"] = (forces.ct - cw) / friction.cfSimulation();
    }
    writeJson(out / "run_info.json", info);

    if (result.interrupted) {
        Session restart = session;
        restart.restart = run.restartSection(out / "restart.json");
        saveSession(restart, out / "restart.json");
        io.err << "run: interrupted at step " << state.step << " (t = " << state.time
               << " L/U); resume with: sailtank-cli run " << file.string() << " --hull-forces cfd --out " << out.string()
               << " --resume " << (out / "restart.json").string() << "\n";
        return kExitInterrupted;
    }
    io.out << "run: CFD towing tank, " << result.stopReason << " after " << state.step << " steps (t = " << state.time
           << " L/U, " << wall << " s): Ct " << forces.ct << ", Cf " << forces.cf << " (ITTC-1957 "
           << friction.cfSimulation() << "), Cp " << forces.cp << "; " << (out / "summary.json").string() << "\n";
    return kExitOk;
}

int runRun(const ParsedArguments& args, Streams& io) {
    const InterruptFlag interrupt;
    const Session session = loadSessionArgument(args, io).session;
    HullForceSource source = sessionHullForceSource(session);
    if (const auto name = args.text("--hull-forces")) {
        const auto s = hullForceSourceFromName(*name);
        if (!s) throw UsageError("run: --hull-forces: expected fast or cfd, got '" + *name + "'");
        source = *s;
    }
    if (runsInTowingTank(session, source)) return runTank(args, io, interrupt, session);
    const bool cfd = source == HullForceSource::Cfd;
    const auto outText = args.text("--out");
    if (!outText) throw UsageError("run: --out DIR is required");
    if (args.flag("--steps") && args.flag("--duration"))
        throw UsageError("run: --steps and --duration exclude each other");
    const std::filesystem::path out(*outText);
    const std::filesystem::path file = args.positional(0);

    SessionYacht run(session, file, source);
    for (const std::string& w : run.warnings()) io.err << w << "\n";
    const auto resume = args.text("--resume");
    if (resume) {
        std::vector<std::string> warnings;
        run.resume(*resume, warnings);
        for (const std::string& w : warnings) io.err << w << "\n";
    }
    SailingYacht& yacht = run.yacht();
    YachtState& state = run.state();
    const double dt = run.timeStep();
    const std::shared_ptr<CfdHullForces>& cfdHull = run.cfdHullForces();
    if (cfdHull)
        io.err << "run: coupled boat with CFD hull forces, Fn " << cfdHull->tank().froudeNumber() << ", Re "
               << cfdHull->tank().model().scales.reynoldsNumber() << ", " << cfdHull->tank().model().grid.ni << " x "
               << cfdHull->tank().model().grid.nj << " x " << cfdHull->tank().model().grid.nk << " cells, dt " << dt
               << " s\n";

    // Where to stop: --steps (a total, counted from the start of the run), --duration, else
    // where an interrupted run was going, else the session's duration or its max_steps.
    long lastStep = run.lastStep();
    if (const auto n = args.integer("--steps", 1, 1000000000))
        lastStep = *n;
    else if (const auto d = args.number("--duration"))
        lastStep = std::lround(*d / dt);
    const std::optional<int> stopAfter = args.integer("--stop-after-steps", 0, 1000000000);
    const std::optional<int> screenshotEvery = args.integer("--screenshot-every", 1, 1000000000);
    std::optional<int> snapshotEvery = args.integer("--snapshot-every", 1, 1000000000);
    if (screenshotEvery && !snapshotEvery) snapshotEvery = screenshotEvery;
    // Snapshots of the boat: the CFD flow round it, or (fast model) the boat at its pose.
    const std::optional<SessionBoat> boat =
        snapshotEvery && !cfdHull ? std::optional<SessionBoat>(std::in_place, session, file) : std::nullopt;
    std::vector<SnapshotEntry> snapshots;
    const auto snapshot = [&](const HistoryRow& row) {
        const std::filesystem::path folder = out / snapshotFolder(state.stepCount);
        if (cfdHull) {
            const ReferenceScales& scales = cfdHull->tank().model().scales;
            writeTankSnapshot(folder, cfdHull->flow(), scales);
            snapshots.push_back({state.stepCount, row.time_s});
            writeSnapshotCollections(out, snapshots);
        } else {
            writeResultDirectory(folder, boat->place(tankPose(historyPose(row, session.mass.cg_m))));
        }
        if (screenshotEvery && state.stepCount % *screenshotEvery == 0) writeFrame(out, state.stepCount, io);
    };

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
        const YachtState good = state;
        try {
            last = yacht.advance(state, dt);
        } catch (const std::exception& e) {
            // Keep the last good state (the CFD flow with it) as a restart: for a look, and for a
            // resume with other numerics.
            state = good;
            history.flush();
            Session restart = session;
            restart.restart = run.restartSection(out / "restart.json", lastStep);
            saveSession(restart, out / "restart.json");
            throw ComputationError("run: the coupled boat stopped in step " + std::to_string(state.stepCount + 1) +
                                   " (t = " + std::to_string(state.body.time_s) + " s): " + e.what() +
                                   " (the last good state is in " + (out / "restart.json").string() + ")");
        }
        history.write(last);
        if (snapshotEvery && state.stepCount % *snapshotEvery == 0) snapshot(last);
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
        restart.restart = run.restartSection(out / "restart.json", lastStep);
        saveSession(restart, out / "restart.json");
        io.err << "run: interrupted at step " << state.stepCount << " (t = " << state.body.time_s
               << " s); resume with: sailtank-cli run " << file.string() << (cfd ? " --hull-forces cfd" : "")
               << " --out " << out.string() << " --resume " << (out / "restart.json").string() << "\n";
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
        "run the session's procedure: the coupled boat (fast or CFD hull forces) or the CFD towing tank",
        {"SESSION"},
        {{"--out", "DIR", "write DIR/history.csv, DIR/summary.json (and DIR/restart.json)"},
         {"--hull-forces", "SOURCE", "fast (DSYHS + ITTC-57 + hydrostatics) or cfd; default: the restart section's, else fast"},
         {"--steps", "N", "stop at step N (counted from the start of the run)"},
         {"--duration", "S", "stop at time S seconds"},
         {"--resume", "FILE", "continue from FILE, the restart.json of an interrupted run"},
         {"--stop-after-steps", "K", "stop at step K as SIGINT would (restart.json, exit 130)"},
         {"--snapshot-every", "N", "snapshots DIR/step_NNNNNN/ every N steps (cfd: the flow, *.pvd; fast: the boat)"},
         {"--screenshot-every", "N", "also DIR/frames/frame_NNNNNN.png every N steps (OSMesa)"}},
        "Runs free-running, forced-motion and towed procedures with SailingYacht. Without\n"
        "--steps or --duration it stops at the session's procedure duration_s, else at its\n"
        "numerics max_steps. The time step is numerics time_step_s, or the Courant number times\n"
        "L / ni over U. Progress on stderr at most once a second. SIGINT stops after the current\n"
        "step: DIR/restart.json is the session with its restart section filled, exit code 130.\n"
        "--hull-forces cfd runs the other procedures with SailingYacht and the CFD hull forces\n"
        "(the flow of the towing tank driven by the rigid body, paper Fig. 2; history.csv as\n"
        "with the fast model, labelled CFD; restart.json with the flow in restart_tank.bin),\n"
        "and a towing procedure in the CFD towing tank (every DOF fixed):\n"
        "DIR/history.csv every step, summary.json (ct, cf, cp, forces, moments, steps, cells,\n"
        "wall_s, converged), run_info.json (Fn, Re, ITTC-1957, form factor, full scale),\n"
        "wave_profile.csv, and hull.vtp, free_surface.vtp, volume.vts for ParaView.",
        runRun};
    return command;
}

}  // namespace sailtank::cli
