#include "ui/run/RunReportQueue.hpp"

#include <utility>

namespace sailtank {

RunReportQueue::RunReportQueue(std::function<void()> wake) : wake_(std::move(wake)) {}

RunController::Callbacks RunReportQueue::callbacks() {
    return {[this](const RunSample& sample) { push({sample, std::nullopt, {}, std::nullopt}); },
            [this](RunController::State state, const std::string& message) {
                push({std::nullopt, state, message, std::nullopt});
            },
            [this](bool preparing) { push({std::nullopt, std::nullopt, {}, preparing}); }};
}

void RunReportQueue::push(RunReport report) {
    bool wasEmpty = false;
    {
        std::lock_guard lock(mutex_);
        wasEmpty = reports_.empty();
        reports_.push_back(std::move(report));
    }
    if (wasEmpty && wake_) wake_();
}

std::vector<RunReport> RunReportQueue::take() {
    std::vector<RunReport> out;
    std::lock_guard lock(mutex_);
    out.swap(reports_);
    return out;
}

}  // namespace sailtank
