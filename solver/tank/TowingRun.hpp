#pragma once
// A towing run: TowingTank steps until a steady resistance or a step limit, with the history rows
// and the wave profile along the hull handed to the caller (the CLI writes them to files).
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "solver/tank/TowingTank.hpp"

namespace sailtank {

struct TankHistoryRow {
    long step = 0;
    double time = 0.0;  // t U / L
    TankStepReport report;
};

// Wave height along the hull: the waterline nodes of both sheets (x / L from the hull's origin
// along its heading, h / L), bow to stern.
struct WaveProfilePoint {
    double x = 0.0;
    double starboard = 0.0;
    double port = 0.0;
};
std::vector<WaveProfilePoint> waveProfile(const TankState& state, double referenceLength_m);

struct TowingRunCriterion {
    long maxSteps = 1000;
    double maxTime = 1e300;  // stop at this time (L / U) too
    // Steady when the time averages of Ct over the last three windows of `window` (in L / U)
    // differ from one window to the next by less than ctTolerance (relative), after at least
    // minimumTime (the start-up transient): averages, because the step-to-step noise of the
    // pressure at a moving end point of the waterline and the slow oscillations of the wave
    // pattern keep the extremes apart long after the mean has settled; three windows, because two
    // consecutive means of an oscillation lasting about three windows coincide where its extreme
    // lies between them (the towed IACC's Ct would have passed with two, in the start-up).
    double ctTolerance = 0.005;
    double window = 1.0;
    long windowSteps = 0;  // > 0: the window is this many steps instead of `window`
    double minimumTime = 2.0;
    double timeStep = 0.0;  // <= 0: TowingTank's stable step
};

// The steady-state test on the (t U / L, Ct) history of the last three windows (each Ct held over
// the step that ends at its t): time averages, oldest first.
struct SteadyWindow {
    bool full = false;  // three whole windows are in the history
    std::array<double, 3> means{};
    // The larger change from one window to the next, relative to the last mean.
    double relativeChange() const {
        return std::max(std::abs(means[2] - means[1]), std::abs(means[1] - means[0])) / std::abs(means[2]);
    }
};
// Appends (time, ct) to `window`, drops what lies before the last three windows, and averages.
SteadyWindow updateSteadyWindow(std::vector<std::array<double, 2>>& window, double time, double ct,
                                const TowingRunCriterion& criterion);

struct TowingRunCallbacks {
    std::function<void(const TankHistoryRow&)> history;      // every step
    std::function<void(const TankState&)> snapshot;           // every snapshotInterval steps, and at the end
    long snapshotInterval = 0;                                // 0: only at the end
    std::function<bool()> stopRequested;                      // checked before every step
};

struct TowingRunResult {
    long steps = 0;          // steps taken by this call
    bool steady = false;
    bool interrupted = false;  // stopRequested said so
    double ct = 0.0, cf = 0.0, cp = 0.0;  // at the last step
    SteadyWindow window;                  // Ct averaged over the last three windows
    std::string stopReason;
};

// Steps `state` until the criterion holds, its step count reaches maxSteps or its time maxTime,
// or stopRequested; FlowBlowUp and grid failures propagate with their messages (the state is then
// the last good one). The steady-state window lives in state.resistanceWindow, so a run resumed
// from a saved state stops where the uninterrupted one would.
TowingRunResult runTowingTank(TowingTank& tank, TankState& state, const TowingRunCriterion& criterion,
                              const TowingRunCallbacks& callbacks = {});

// History CSV: the header and one row (time, forces [N], moments [N m], Ct, Cf, Cp, residuals,
// phase seconds).
std::string towingHistoryHeader();
std::string towingHistoryLine(const TankHistoryRow& row);

}  // namespace sailtank
