// The towing run's steady-state test (updateSteadyWindow): time averages of Ct over the last two
// windows, against sums done by hand.
#include <gtest/gtest.h>

#include <cstdio>

#include "solver/tank/TowingRun.hpp"

namespace sailtank {

TEST(SteadyWindow, StepNoiseAroundASteadyMeanIsSteady) {
    // Ct alternating +-10 % from step to step at a steady mean: the extremes stay 20 % apart,
    // the averages over two windows of an even number of equal steps are equal.
    TowingRunCriterion c;
    c.windowSteps = 400;
    std::vector<std::array<double, 2>> history;
    SteadyWindow w;
    for (int n = 1; n <= 2000; ++n) {
        w = updateSteadyWindow(history, 1e-4 * n, 0.008 * (1.0 + (n % 2 ? 0.1 : -0.1)), c);
        EXPECT_EQ(w.full, n > 2 * c.windowSteps) << n;  // 2 W steps: 2 W + 1 entries
        EXPECT_LE(history.size(), std::size_t(2 * c.windowSteps + 1));
    }
    std::printf("alternating +-10 %%: means %.10f / %.10f, relative change %.3e\n", w.meanLast, w.meanPrevious,
                w.relativeChange());
    EXPECT_NEAR(w.meanLast, 0.008, 1e-15);
    EXPECT_NEAR(w.meanPrevious, 0.008, 1e-15);
    EXPECT_LT(w.relativeChange(), 1e-12);
}

TEST(SteadyWindow, DriftIsMeasuredOverOneWindow) {
    // Ct = 1 + a t sampled at the ends of steps of 0.01: held over each step, the average over
    // (t - 1, t] is 1 + a (t - 0.5 + 0.005); one window later it has risen by a.
    TowingRunCriterion c;
    c.window = 1.0;
    const double a = 0.004, dt = 0.01;
    std::vector<std::array<double, 2>> history;
    SteadyWindow w;
    for (int n = 1; n <= 600; ++n) {
        w = updateSteadyWindow(history, dt * n, 1.0 + a * dt * n, c);
        if (n < 200 || n > 201) EXPECT_EQ(w.full, n > 200) << n;  // the first entry is at t = dt
    }
    const double t = 6.0, last = 1.0 + a * (t - 0.5 + 0.5 * dt), previous = last - a;
    std::printf("drift %.3f per L/U: means %.12f / %.12f (by hand %.12f / %.12f), change %.6e\n", a, w.meanLast,
                w.meanPrevious, last, previous, w.relativeChange());
    EXPECT_NEAR(w.meanLast, last, 1e-12);
    EXPECT_NEAR(w.meanPrevious, previous, 1e-12);
    EXPECT_NEAR(w.relativeChange(), a / last, 1e-11);
    EXPECT_LE(history.size(), std::size_t(202));
}

TEST(SteadyWindow, UnequalStepsAreWeightedByTheirLength) {
    // Steps of 0.01 at Ct 1 and 0.03 at Ct 2 in turn: 25 pairs a window, time average
    // (0.01 + 0.06) / 0.04 = 1.75 where a count of steps would give 1.5.
    TowingRunCriterion c;
    c.window = 1.0;
    std::vector<std::array<double, 2>> history;
    SteadyWindow w;
    double t = 0.0;
    for (int n = 0; n < 200; ++n) {
        const bool shortStep = n % 2 == 0;
        t += shortStep ? 0.01 : 0.03;
        w = updateSteadyWindow(history, t, shortStep ? 1.0 : 2.0, c);
    }
    std::printf("unequal steps: means %.12f / %.12f (by hand 1.75)\n", w.meanLast, w.meanPrevious);
    EXPECT_TRUE(w.full);
    EXPECT_NEAR(w.meanLast, 1.75, 1e-10);
    EXPECT_NEAR(w.meanPrevious, 1.75, 1e-10);
}

}  // namespace sailtank
