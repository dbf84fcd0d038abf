// The towing run's steady-state test (updateSteadyWindow): time averages of Ct over the last three
// windows, against sums done by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/tank/TowingRun.hpp"

namespace sailtank {

TEST(SteadyWindow, StepNoiseAroundASteadyMeanIsSteady) {
    // Ct alternating +-10 % from step to step at a steady mean: the extremes stay 20 % apart,
    // the averages over windows of an even number of equal steps are equal.
    TowingRunCriterion c;
    c.windowSteps = 400;
    std::vector<std::array<double, 2>> history;
    SteadyWindow w;
    for (int n = 1; n <= 2000; ++n) {
        w = updateSteadyWindow(history, 1e-4 * n, 0.008 * (1.0 + (n % 2 ? 0.1 : -0.1)), c);
        EXPECT_EQ(w.full, n > 3 * c.windowSteps) << n;  // 3 W steps: 3 W + 1 entries
        EXPECT_LE(history.size(), std::size_t(3 * c.windowSteps + 1));
    }
    std::printf("alternating +-10 %%: means %.10f / %.10f / %.10f, relative change %.3e\n", w.means[0], w.means[1],
                w.means[2], w.relativeChange());
    for (double m : w.means) EXPECT_NEAR(m, 0.008, 1e-15);
    EXPECT_LT(w.relativeChange(), 1e-12);
}

TEST(SteadyWindow, DriftIsMeasuredOverOneWindow) {
    // Ct = 1 + a t sampled at the ends of steps of 0.01: held over each step, the average over
    // (t - 1, t] is 1 + a (t - 0.5 + 0.005); each window's is a above the one before.
    TowingRunCriterion c;
    c.window = 1.0;
    const double a = 0.004, dt = 0.01;
    std::vector<std::array<double, 2>> history;
    SteadyWindow w;
    for (int n = 1; n <= 600; ++n) {
        w = updateSteadyWindow(history, dt * n, 1.0 + a * dt * n, c);
        if (n < 300 || n > 301) EXPECT_EQ(w.full, n > 300) << n;  // the first entry is at t = dt
    }
    const double t = 6.0, last = 1.0 + a * (t - 0.5 + 0.5 * dt);
    std::printf("drift %.3f per L/U: means %.12f / %.12f / %.12f (by hand %.12f / %.12f / %.12f), change %.6e\n", a,
                w.means[0], w.means[1], w.means[2], last - 2 * a, last - a, last, w.relativeChange());
    for (int e = 0; e < 3; ++e) EXPECT_NEAR(w.means[e], last - (2 - e) * a, 1e-12);
    EXPECT_NEAR(w.relativeChange(), a / last, 1e-11);
    EXPECT_LE(history.size(), std::size_t(302));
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
    std::printf("unequal steps: means %.12f / %.12f / %.12f (by hand 1.75)\n", w.means[0], w.means[1], w.means[2]);
    EXPECT_TRUE(w.full);
    for (double m : w.means) EXPECT_NEAR(m, 1.75, 1e-10);
}

TEST(SteadyWindow, AnOscillationOfThreeWindowsIsNotSteady) {
    // Ct = 1 + 0.1 sin(2 pi t / 3) with windows of 1: at t = 4.75 the last two windows lie either
    // side of the crest at 3.75 and their means agree; the window before them does not.
    TowingRunCriterion c;
    c.window = 1.0;
    const double dt = 1e-3;
    std::vector<std::array<double, 2>> history;
    SteadyWindow w;
    for (int n = 1; n <= 4750; ++n) w = updateSteadyWindow(history, dt * n, 1.0 + 0.1 * std::sin(2.0 * kPi * dt * n / 3.0), c);
    // Exact means of the sine over [t0, t0 + 1]: 1 + 0.3 / (2 pi) (cos(2 pi t0 / 3) - cos(2 pi (t0 + 1) / 3)).
    auto mean = [](double t0) { return 1.0 + 0.3 / (2.0 * kPi) * (std::cos(2.0 * kPi * t0 / 3.0) - std::cos(2.0 * kPi * (t0 + 1.0) / 3.0)); };
    std::printf("oscillation: means %.6f / %.6f / %.6f (exact %.6f / %.6f / %.6f), last two apart %.2e, change %.3e\n",
                w.means[0], w.means[1], w.means[2], mean(1.75), mean(2.75), mean(3.75),
                std::abs(w.means[2] - w.means[1]) / w.means[2], w.relativeChange());
    for (int e = 0; e < 3; ++e) EXPECT_NEAR(w.means[e], mean(1.75 + e), 1e-4);  // O(dt) of the held samples
    EXPECT_LT(std::abs(w.means[2] - w.means[1]) / w.means[2], 1e-3);
    EXPECT_GT(w.relativeChange(), 0.05);
}

}  // namespace sailtank
