#pragma once
// The reports of a run (samples and changes of state), handed from the worker thread to a
// receiver on another thread, the GUI's. The worker never waits for the receiver; the receiver is
// woken once per batch, not once per step: `wake` is called only when a report arrives in an
// empty queue, and take() returns all reports waiting, in order. So a receiver that falls behind
// a fast run sees a bounded rate of wake-ups and catches up in one go. The hand-over is a plain
// mutex (no Qt): ThreadSanitizer sees it, as it cannot see Qt's event queue.
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "ui/run/RunController.hpp"

namespace sailtank {

struct RunReport {
    std::optional<RunSample> sample;               // after a step
    std::optional<RunController::State> state;     // a change of state
    std::string message;                           // with State::Failed
    std::optional<bool> preparing;                 // the preparation began (true) or ended
};

class RunReportQueue {
public:
    // `wake` runs on the reporting thread; it must not call take() itself (a receiver posts an
    // event to its own thread and takes the reports there).
    explicit RunReportQueue(std::function<void()> wake);

    RunController::Callbacks callbacks();  // for the RunController whose reports these are
    std::vector<RunReport> take();

private:
    void push(RunReport report);

    std::function<void()> wake_;
    std::mutex mutex_;
    std::vector<RunReport> reports_;
};

}  // namespace sailtank
