// The run controller: a stepping callable on a worker thread with run, pause, step, resume,
// stop, failure, and live changes applied between steps.
#include <atomic>
#include <cmath>
#include <memory>
#include <string>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "ui/run/RunController.hpp"
#include "ui/run/RunReportQueue.hpp"

namespace sailtank {
namespace {

using State = RunController::State;
using namespace std::chrono_literals;

// Records what the controller reports, and waits for a state with a timeout.
struct Recorder {
    std::mutex mutex;
    std::condition_variable changed;
    std::vector<RunSample> samples;
    std::vector<State> states;
    std::string message;

    RunController::Callbacks callbacks() {
        return {[this](const RunSample& s) {
                    std::lock_guard lock(mutex);
                    samples.push_back(s);
                    changed.notify_all();
                },
                [this](State s, const std::string& m) {
                    std::lock_guard lock(mutex);
                    states.push_back(s);
                    message = m;
                    changed.notify_all();
                }};
    }
    bool waitFor(State s) {
        std::unique_lock lock(mutex);
        return changed.wait_for(lock, 10s, [&] { return !states.empty() && states.back() == s; });
    }
    bool waitForSamples(std::size_t n) {
        std::unique_lock lock(mutex);
        return changed.wait_for(lock, 10s, [&] { return samples.size() >= n; });
    }
    std::size_t sampleCount() {
        std::lock_guard lock(mutex);
        return samples.size();
    }
};

// Explicit Euler on dx/dt = -x with dt = 0.01 for n steps: x_n = (1 - dt)^n up to rounding.
RunStepper decay(int n, std::atomic<double>* gain = nullptr) {
    auto x = std::make_shared<double>(1.0);
    auto k = std::make_shared<int>(0);
    return [=](RunSample& s) {
        *x += 0.01 * (-*x);
        ++*k;
        s.step = *k;
        s.time_s = 0.01 * *k;
        s.values = {{"x [-]", *x}};
        if (gain != nullptr) s.values.push_back({"gain [-]", gain->load()});
        return *k < n;
    };
}

TEST(RunController, RunsToTheEndOnTheWorkerThread) {
    Recorder r;
    RunController c(r.callbacks());
    c.start(decay(200), 200);
    ASSERT_TRUE(r.waitFor(State::Finished));
    ASSERT_EQ(r.sampleCount(), 200u);
    const double x = r.samples.back().values[0].second;
    const double exact = std::pow(0.99, 200);
    std::printf("x after 200 steps %.15f, (0.99)^200 = %.15f, relative difference %.2e\n", x,
                exact, std::abs(x - exact) / exact);
    EXPECT_NEAR(x, exact, 1e-13 * exact);  // 200 roundings of x - 0.01 x: all steps were taken
    EXPECT_EQ(r.samples.back().step, 200);
}

TEST(RunController, PauseStepResumeStop) {
    Recorder r;
    RunController c(r.callbacks());
    c.start(decay(1000000), 0, /*paused=*/true);
    ASSERT_TRUE(r.waitFor(State::Paused));
    std::this_thread::sleep_for(20ms);
    EXPECT_EQ(r.sampleCount(), 0u);  // paused: nothing runs
    c.step();
    c.step();
    c.step();
    ASSERT_TRUE(r.waitForSamples(3));
    std::this_thread::sleep_for(20ms);
    EXPECT_EQ(r.sampleCount(), 3u);  // exactly one step per request
    c.resume();
    ASSERT_TRUE(r.waitForSamples(50));
    c.pause();
    const std::size_t atPause = r.sampleCount();
    std::this_thread::sleep_for(30ms);
    EXPECT_LE(r.sampleCount(), atPause + 1);  // at most the step in progress
    c.stop();
    EXPECT_EQ(c.state(), State::Stopped);
    std::printf("steps: 3 single, %zu in all when stopped\n", r.sampleCount());
}

TEST(RunController, AFailingStepFailsTheRunWithItsMessage) {
    Recorder r;
    RunController c(r.callbacks());
    int calls = 0;
    c.start(
        [&](RunSample&) {
            if (++calls == 5) throw std::runtime_error("pressure solver diverged at step 5");
            return true;
        },
        0);
    ASSERT_TRUE(r.waitFor(State::Failed));
    EXPECT_EQ(r.message, "pressure solver diverged at step 5");
    EXPECT_EQ(r.sampleCount(), 4u);
}

TEST(RunController, PostedChangesReachTheStepperBetweenSteps) {
    Recorder r;
    RunController c(r.callbacks());
    std::atomic<double> gain{1.0};
    c.start(decay(1000000, &gain), 0, /*paused=*/true);
    ASSERT_TRUE(r.waitFor(State::Paused));
    c.post([&] { gain = 3.75; });
    c.step();
    ASSERT_TRUE(r.waitForSamples(1));
    EXPECT_EQ(r.samples[0].values[1].second, 3.75);
    c.stop();
}

TEST(RunController, RequestStopReturnsWhileAStepIsUnderWay) {
    Recorder r;
    RunController c(r.callbacks());
    std::atomic<bool> gate{false}, entered{false};
    c.start(
        [&](RunSample&) {
            entered = true;
            while (!gate) std::this_thread::sleep_for(1ms);
            return true;
        },
        0);
    while (!entered) std::this_thread::sleep_for(1ms);
    c.requestStop();  // must not block on the step waiting at the gate
    EXPECT_EQ(r.sampleCount(), 0u);
    gate = true;
    ASSERT_TRUE(r.waitFor(State::Stopped));
    EXPECT_EQ(r.sampleCount(), 1u);  // the step under way completes, no further one starts
}

TEST(RunController, DestroyingARunningControllerStopsIt) {
    Recorder r;
    {
        RunController c(r.callbacks());
        c.start(decay(100000000), 0);
        ASSERT_TRUE(r.waitForSamples(10));
    }
    EXPECT_EQ(r.states.back(), State::Stopped);
}

// Pause and resume test and change the state under one lock: once the worker has finished the
// run, a late Pause leaves it finished and reports nothing.
TEST(RunController, APauseAfterTheEndLeavesTheRunFinished) {
    Recorder r;
    RunController c(r.callbacks());
    c.start(decay(5), 5);
    ASSERT_TRUE(r.waitFor(State::Finished));
    c.pause();
    c.resume();
    EXPECT_EQ(c.state(), State::Finished);
    std::lock_guard lock(r.mutex);
    EXPECT_EQ(r.states, (std::vector<State>{State::Running, State::Finished}));
}

// A run's preparation: on the worker thread (not the caller's), reported as it begins and ends,
// before the first step; the caller goes on meanwhile.
TEST(RunController, ThePreparationRunsOnTheWorkerBeforeTheFirstStep) {
    Recorder r;
    std::vector<bool> preparing;
    RunController::Callbacks callbacks = r.callbacks();
    callbacks.preparing = [&](bool p) {
        std::lock_guard lock(r.mutex);
        preparing.push_back(p);
        // Ordered with the samples: none before the preparation has ended.
        EXPECT_TRUE(r.samples.empty());
    };
    RunController c(callbacks);
    std::atomic<bool> gate{false};
    std::thread::id preparedOn;
    c.start(decay(10), 10, false, [&] {
        preparedOn = std::this_thread::get_id();
        while (!gate) std::this_thread::sleep_for(1ms);
    });
    // start() returned while the preparation waits at the gate.
    while (!c.preparing()) std::this_thread::sleep_for(1ms);
    EXPECT_EQ(c.state(), State::Running);
    EXPECT_EQ(r.sampleCount(), 0u);
    gate = true;
    ASSERT_TRUE(r.waitFor(State::Finished));
    EXPECT_FALSE(c.preparing());
    EXPECT_NE(preparedOn, std::this_thread::get_id());
    EXPECT_NE(preparedOn, std::thread::id());
    EXPECT_EQ(preparing, (std::vector<bool>{true, false}));
    EXPECT_EQ(r.sampleCount(), 10u);
}

// Pause, Step and Stop during the preparation take effect when it has ended: paused, one step
// per request; stopped, no step at all.
TEST(RunController, PauseStepAndStopDuringThePreparation) {
    Recorder r;
    RunController c(r.callbacks());
    std::atomic<bool> gate{false};
    const auto held = [&] {
        while (!gate) std::this_thread::sleep_for(1ms);
    };
    c.start(decay(1000), 1000, false, held);
    while (!c.preparing()) std::this_thread::sleep_for(1ms);
    c.pause();
    c.step();
    gate = true;
    ASSERT_TRUE(r.waitForSamples(1));
    std::this_thread::sleep_for(30ms);
    EXPECT_EQ(r.sampleCount(), 1u);  // the one step asked for, then paused
    EXPECT_EQ(c.state(), State::Paused);
    c.stop();

    Recorder s;
    RunController d(s.callbacks());
    gate = false;
    d.start(decay(1000), 1000, false, held);
    while (!d.preparing()) std::this_thread::sleep_for(1ms);
    d.requestStop();  // returns at once, the preparation still under way
    EXPECT_TRUE(d.preparing());
    gate = true;
    ASSERT_TRUE(s.waitFor(State::Stopped));
    EXPECT_EQ(s.sampleCount(), 0u);
    std::printf("stopped during the preparation: %zu steps taken\n", s.sampleCount());
}

// What the run built (held by its stepper and preparation) is released when the run ends, not
// kept until the next start.
TEST(RunController, WhatARunBuiltIsReleasedWhenItEnds) {
    Recorder r;
    RunController c(r.callbacks());
    auto built = std::make_shared<int>(0);
    const std::weak_ptr<int> watch = built;
    c.start([built](RunSample& s) { return ++*built < 3 && (s.step = *built); }, 3, false, [built] { *built = 0; });
    built.reset();
    ASSERT_TRUE(r.waitFor(State::Finished));
    c.stop();  // joined: the worker has let go
    std::printf("after the run: %ld owner(s) of what it built\n", watch.use_count());
    EXPECT_TRUE(watch.expired());
}

TEST(RunController, AFailingPreparationFailsTheRunWithItsMessage) {
    Recorder r;
    RunController c(r.callbacks());
    bool stepped = false;
    c.start([&](RunSample&) { return stepped = true; }, 0, false,
            [] { throw std::runtime_error("hull.hull: /hull/file: expected a readable hull file"); });
    ASSERT_TRUE(r.waitFor(State::Failed));
    EXPECT_EQ(r.message, "hull.hull: /hull/file: expected a readable hull file");
    EXPECT_FALSE(stepped);
    EXPECT_FALSE(c.preparing());
}

// The GUI's hand-over: one wake-up per batch however many steps the worker makes before the
// receiver takes them, all reports in order, and a wake-up again for the next batch.
TEST(RunReportQueue, WakesOncePerBatchAndKeepsTheOrder) {
    std::atomic<int> wakes{0};
    RunReportQueue queue([&] { ++wakes; });
    constexpr int kSteps = 1000;
    {
        RunController c(queue.callbacks());
        c.start(decay(kSteps), kSteps);
        while (c.state() == State::Running) std::this_thread::sleep_for(1ms);
    }  // joined
    const std::vector<RunReport> first = queue.take();
    std::printf("%d steps: %zu reports, %d wake-up(s) while nobody took them\n", kSteps,
                first.size(), wakes.load());
    EXPECT_EQ(wakes.load(), 1);
    ASSERT_EQ(first.size(), static_cast<std::size_t>(kSteps + 2));  // Running, samples, Finished
    EXPECT_EQ(first.front().state, State::Running);
    EXPECT_EQ(first.back().state, State::Finished);
    for (int k = 1; k <= kSteps; ++k) {
        ASSERT_TRUE(first[k].sample.has_value());
        EXPECT_EQ(first[k].sample->step, k);
    }
    EXPECT_TRUE(queue.take().empty());
    // The next report finds the queue empty: it wakes the receiver again.
    RunController again(queue.callbacks());
    again.start(decay(1), 1);
    while (again.state() == State::Running) std::this_thread::sleep_for(1ms);
    again.stop();
    EXPECT_EQ(wakes.load(), 2);
    EXPECT_EQ(queue.take().size(), 3u);
}

}  // namespace
}  // namespace sailtank
