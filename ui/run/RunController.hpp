#pragma once
// Runs a simulation on a worker thread, one step at a time, with run / pause / resume / step /
// stop. No Qt: the desktop reacts through callbacks (called on the worker thread), and a
// headless driver could use it too (a candidate for app/ once the coupled solver lands).
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/results/BoatPose.hpp"
#include "app/results/SceneData.hpp"

namespace sailtank {

// The values a user may change while a run goes on, as the session has them: the autopilot gains
// of paper Eq. 23 per non-dimensional time t U / L (Gp', Gd'), its target heading relative to the
// initial heading, and the true wind. SI, angles in degrees.
struct LiveControls {
    double gp = 0.0;
    double gd = 0.0;
    double target_heading_deg = 0.0;
    double true_wind_speed_mps = 0.0;
    double true_wind_angle_deg = 0.0;
};

// The live controls the user changed during a run: only these take effect, from the next step
// on; the others stay as the session and its procedure have them (as `sailtank-cli run` runs it).
struct LiveControlChange {
    std::optional<double> gp, gd, target_heading_deg, true_wind_speed_mps, true_wind_angle_deg;
};

// What one step reports for the live time-history plots: quantities with units in their names,
// e.g. {"heel [deg]", 12.3}.
struct RunSample {
    long step = 0;
    double time_s = 0.0;
    std::vector<std::pair<std::string, double>> values;
    std::optional<BoatPose> pose;  // where the boat is after the step, where the run knows it
    // The flow's fields after the step (CFD runs, a few times a second): a copy made on the
    // worker, handed over with the sample, never shared with the solver's state.
    std::optional<TankSceneData> scene;
    // The autopilot and wind in effect for the step (the true wind angle off the heading after
    // it), where the run has them: the record of the live controls.
    std::optional<LiveControls> controls;
};

// Advances the run by one step and fills the sample; returns false once the run is complete.
// Throws to fail the run (the message is shown).
using RunStepper = std::function<bool(RunSample&)>;
// Builds what the steps need (a grid, a flow, a hull model: seconds on a fine grid) on the worker
// thread before the first step, so that the thread that started the run never waits for it.
// Throws to fail the run.
using RunPreparation = std::function<void()>;

class RunController {
public:
    enum class State { Idle, Running, Paused, Finished, Stopped, Failed };

    // Called on the thread that made the change (the worker, or the caller of pause/resume);
    // stateChanged with the controller's lock held, so the changes arrive in the order they
    // were made: neither may call back into the controller.
    struct Callbacks {
        std::function<void(const RunSample&)> sample;                 // after every step
        std::function<void(State, const std::string&)> stateChanged;  // message when Failed
        // A run with a preparation: true as the worker begins it, false once it has ended
        // (before the Failed of a preparation that throws); with the lock held, as stateChanged.
        std::function<void(bool)> preparing;
    };

    explicit RunController(Callbacks callbacks);
    ~RunController();  // stops a run and joins its thread
    RunController(const RunController&) = delete;
    RunController& operator=(const RunController&) = delete;

    // Starts a new run (a previous, finished one is joined first); totalSteps > 0 for progress.
    // The worker runs `prepare` (if given) before the first step. The state is Running or Paused
    // meanwhile, and pause, resume, step and stop act as ever: they take effect when the
    // preparation has ended (it cannot be interrupted), and a run stopped during it takes no step.
    void start(RunStepper stepper, long totalSteps, bool paused = false, RunPreparation prepare = {});
    void pause();
    void resume();
    void step();  // one step while paused
    void requestStop();  // returns at once; the run ends after the step under way
    void stop();         // returns once the worker has ended
    // A change (e.g. a new rudder gain) applied on the worker thread between two steps.
    void post(std::function<void()> change);

    State state() const;
    bool preparing() const;  // the worker is in the run's preparation
    long totalSteps() const { return totalSteps_; }

private:
    void work();
    void stepUntilTheEnd();
    void setState(State s, const std::string& message = {});
    bool changeState(State from, State to);  // false (and no change) unless in `from`
    void report(State s, const std::string& message);  // with mutex_ held
    void setPreparing(bool preparing);
    bool prepare();  // false when the preparation failed (and the run with it)

    Callbacks callbacks_;
    RunStepper stepper_;
    RunPreparation prepare_;
    long totalSteps_ = 0;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    State state_ = State::Idle;
    bool preparing_ = false;
    int stepRequests_ = 0;
    bool stopRequested_ = false;
    std::deque<std::function<void()>> changes_;
    std::thread worker_;
};

const char* runStateName(RunController::State state);

// A run made from a session by whichever solver drives it: what it builds before its first step,
// the stepper, how changed live controls reach it (called on the worker thread, between steps)
// and its length for the progress bar. Making one builds nothing: `prepare` does, on the worker,
// and the other members are called only after it has succeeded.
struct SimulationRun {
    std::string preparation;  // what `prepare` does, for the status line
    RunPreparation prepare;
    RunStepper step;
    std::function<void(const LiveControlChange&)> applyControls;
    // The restart section of the run as it stands between two steps, for the session saved as
    // `sessionFile` (a CFD flow is written beside it), as `sailtank-cli run` writes it when
    // interrupted; called on the worker thread. Empty where the run cannot be resumed.
    std::function<nlohmann::ordered_json(const std::filesystem::path& sessionFile)> restart;
    long totalSteps = 0;
};

}  // namespace sailtank
