#include "solver/tank/TowingRun.hpp"

#include <cmath>
#include <cstdio>
#include <algorithm>

namespace sailtank {

std::vector<WaveProfilePoint> waveProfile(const TankState& s, double referenceLength_m) {
    // Sheet node (a = 0, b) is the waterline node of station i = b (FP at b = 0); x along the
    // hull from its origin, in the horizontal plane of its heading.
    const Vec3 axis(std::cos(s.attitude.heading_rad), std::sin(s.attitude.heading_rad), 0.0);
    const Vec3 origin = s.attitude.origin / referenceLength_m;
    std::vector<WaveProfilePoint> out(std::size_t(s.port.nb) + 1);
    for (int b = 0; b <= s.port.nb; ++b) {
        const std::size_t m = s.port.index(0, b);
        const Vec3 mid(0.5 * (s.port.x[m] + s.starboard.x[m]), 0.5 * (s.port.y[m] + s.starboard.y[m]), 0.0);
        out[b] = {axis.dot(mid - Vec3(origin.x(), origin.y(), 0.0)), s.starboard.h[m], s.port.h[m]};
    }
    return out;
}

SteadyWindow updateSteadyWindow(std::vector<std::array<double, 2>>& window, double time, double ct,
                                const TowingRunCriterion& c) {
    window.push_back({time, ct});
    // The window boundaries edge[0] < edge[1] < edge[2] < edge[3] = time: by steps, or by time
    // with the entry at or before the first kept as the first interval's left end.
    std::array<double, 4> edge{};
    SteadyWindow w;
    if (c.windowSteps > 0) {
        const std::size_t n = std::size_t(3 * c.windowSteps + 1);
        if (window.size() > n) window.erase(window.begin(), window.end() - long(n));
        w.full = window.size() == n;
        for (int e = 0; e < 3; ++e) {
            const std::size_t back = std::min(window.size() - 1, std::size_t((3 - e) * c.windowSteps));
            edge[e] = window[window.size() - 1 - back][0];
        }
    } else {
        const double start = time - 3.0 * c.window;
        std::size_t first = 0;
        while (first + 1 < window.size() && window[first + 1][0] <= start) ++first;
        window.erase(window.begin(), window.begin() + long(first));
        w.full = window.front()[0] <= start;
        for (int e = 0; e < 3; ++e) edge[e] = std::max(time - (3 - e) * c.window, window.front()[0]);
    }
    edge[3] = time;
    // The average of Ct over [a, b], Ct_n held on (t_n-1, t_n].
    auto average = [&](double a, double b) {
        double sum = 0.0;
        for (std::size_t n = 1; n < window.size(); ++n) {
            const double lo = std::max(a, window[n - 1][0]), hi = std::min(b, window[n][0]);
            if (hi > lo) sum += window[n][1] * (hi - lo);
        }
        return b > a ? sum / (b - a) : window.back()[1];
    };
    for (int e = 0; e < 3; ++e) w.means[e] = average(edge[e], edge[e + 1]);
    return w;
}

TowingRunResult runTowingTank(TowingTank& tank, TankState& state, const TowingRunCriterion& c,
                              const TowingRunCallbacks& cb) {
    TowingRunResult result;
    TankStepReport report;
    bool stepped = false;
    while (state.step < c.maxSteps && state.time < c.maxTime) {
        if (cb.stopRequested && cb.stopRequested()) {
            result.interrupted = true;
            break;
        }
        report = tank.step(state, c.timeStep);
        stepped = true;
        ++result.steps;
        if (cb.history) cb.history({state.step, state.time, report});
        if (cb.snapshot && cb.snapshotInterval > 0 && state.step % cb.snapshotInterval == 0) cb.snapshot(state);
        result.window = updateSteadyWindow(state.resistanceWindow, state.time, report.forces.ct, c);
        if (state.time >= c.minimumTime && result.window.full && result.window.relativeChange() < c.ctTolerance) {
            result.steady = true;
            result.stopReason = "mean Ct steady within the tolerance from one window to the next";
            break;
        }
    }
    if (!result.steady)
        result.stopReason = result.interrupted ? "interrupted"
                            : state.time >= c.maxTime ? "time limit"
                                                       : "step limit";
    const TankForces forces = stepped ? report.forces : tank.computeForces(state);
    result.ct = forces.ct;
    result.cf = forces.cf;
    result.cp = forces.cp;
    if (cb.snapshot) cb.snapshot(state);
    return result;
}

std::string towingHistoryHeader() {
    return "step,time,Fx_N,Fy_N,Fz_N,Mx_Nm,My_Nm,Mz_Nm,Ct,Cf,Cp,dt,max_courant,max_divergence,"
           "pressure_iterations,max_u,max_h,mean_h,s_grid,s_flow,s_free_surface,s_forces";
}

std::string towingHistoryLine(const TankHistoryRow& r) {
    const TankStepReport& p = r.report;
    const TankForces& f = p.forces;
    char line[640];
    std::snprintf(line, sizeof line,
                  "%ld,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.6g,%.6g,%.6g,%d,%.6g,%.6g,%.6g,%.4g,%.4g,"
                  "%.4g,%.4g",
                  r.step, r.time, f.force_n.x(), f.force_n.y(), f.force_n.z(), f.moment_nm.x(), f.moment_nm.y(),
                  f.moment_nm.z(), f.ct, f.cf, f.cp, p.timeStep, p.maxCourant, p.maxDivergence,
                  p.pressureIterations, p.maxVelocity, p.maxSurfaceHeight, p.meanSurfaceLevel, p.seconds.regenerateGrid,
                  p.seconds.flowStep, p.seconds.updateFreeSurface, p.seconds.computeForces);
    return line;
}

}  // namespace sailtank
