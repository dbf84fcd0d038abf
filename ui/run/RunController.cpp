#include "ui/run/RunController.hpp"

#include <exception>

namespace sailtank {

RunController::RunController(Callbacks callbacks) : callbacks_(std::move(callbacks)) {}

RunController::~RunController() { stop(); }

const char* runStateName(RunController::State state) {
    switch (state) {
        case RunController::State::Idle: return "idle";
        case RunController::State::Running: return "running";
        case RunController::State::Paused: return "paused";
        case RunController::State::Finished: return "finished";
        case RunController::State::Stopped: return "stopped";
        case RunController::State::Failed: return "failed";
    }
    return "?";
}

void RunController::start(RunStepper stepper, long totalSteps, bool paused, RunPreparation prepare) {
    stop();
    stepper_ = std::move(stepper);
    prepare_ = std::move(prepare);
    totalSteps_ = totalSteps;
    {
        std::lock_guard lock(mutex_);
        stopRequested_ = false;
        stepRequests_ = 0;
        changes_.clear();
    }
    setState(paused ? State::Paused : State::Running);
    worker_ = std::thread(&RunController::work, this);
}

void RunController::pause() { changeState(State::Running, State::Paused); }

void RunController::resume() {
    if (changeState(State::Paused, State::Running)) wake_.notify_all();
}

void RunController::step() {
    {
        std::lock_guard lock(mutex_);
        if (state_ != State::Paused) return;
        ++stepRequests_;
    }
    wake_.notify_all();
}

void RunController::requestStop() {
    {
        std::lock_guard lock(mutex_);
        stopRequested_ = true;
    }
    wake_.notify_all();
}

void RunController::stop() {
    requestStop();
    if (worker_.joinable()) worker_.join();
}

void RunController::post(std::function<void()> change) {
    {
        std::lock_guard lock(mutex_);
        changes_.push_back(std::move(change));
    }
    wake_.notify_all();
}

RunController::State RunController::state() const {
    std::lock_guard lock(mutex_);
    return state_;
}

bool RunController::preparing() const {
    std::lock_guard lock(mutex_);
    return preparing_;
}

void RunController::setPreparing(bool preparing) {
    std::lock_guard lock(mutex_);
    preparing_ = preparing;
    if (callbacks_.preparing) callbacks_.preparing(preparing);
}

bool RunController::prepare() {
    if (!prepare_) return true;
    {
        std::lock_guard lock(mutex_);
        if (stopRequested_) return true;  // stopped before it began: nothing to build
    }
    setPreparing(true);
    try {
        prepare_();
    } catch (const std::exception& e) {
        setPreparing(false);
        setState(State::Failed, e.what());
        return false;
    }
    setPreparing(false);
    return true;
}

void RunController::setState(State s, const std::string& message) {
    std::lock_guard lock(mutex_);
    state_ = s;
    report(s, message);
}

bool RunController::changeState(State from, State to) {
    // Test and change under one lock: the worker may end the run between a separate test and
    // the change, and a pause must not turn a finished run into a paused one.
    std::lock_guard lock(mutex_);
    if (state_ != from) return false;
    state_ = to;
    report(to, {});
    return true;
}

void RunController::report(State s, const std::string& message) {
    // Under the lock: the receiver sees the changes in the order they were made, whichever
    // thread made them.
    if (callbacks_.stateChanged) callbacks_.stateChanged(s, message);
}

void RunController::work() {
    stepUntilTheEnd();
    // What the run built goes with it (on this thread, which built it), not at the next start.
    stepper_ = nullptr;
    prepare_ = nullptr;
}

void RunController::stepUntilTheEnd() {
    if (!prepare()) return;
    for (;;) {
        std::deque<std::function<void()>> changes;
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] {
                return stopRequested_ || state_ == State::Running || stepRequests_ > 0 ||
                       !changes_.empty();
            });
            if (stopRequested_) break;
            changes.swap(changes_);
        }
        for (auto& change : changes) change();
        {
            std::lock_guard lock(mutex_);
            if (state_ == State::Paused) {
                if (stepRequests_ == 0) continue;  // woken for a change only
                --stepRequests_;
            }
        }
        RunSample sample;
        bool more = false;
        try {
            more = stepper_(sample);
        } catch (const std::exception& e) {
            setState(State::Failed, e.what());
            return;
        }
        if (callbacks_.sample) callbacks_.sample(sample);
        if (!more) {
            setState(State::Finished);
            return;
        }
    }
    setState(State::Stopped);
}

}  // namespace sailtank
