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

TowingRunResult runTowingTank(TowingTank& tank, TankState& state, const TowingRunCriterion& c,
                              const TowingRunCallbacks& cb) {
    TowingRunResult result;
    auto& window = state.resistanceWindow;  // (time, Ct)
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
        window.push_back({state.time, report.forces.ct});
        bool windowFull = false;
        if (c.windowSteps > 0) {
            while (long(window.size()) > c.windowSteps + 1) window.erase(window.begin());
            windowFull = long(window.size()) == c.windowSteps + 1;
        } else {
            while (window.size() > 2 && window[1][0] <= state.time - c.window) window.erase(window.begin());
            windowFull = window.front()[0] <= state.time - c.window;
        }
        if (state.time >= c.minimumTime && windowFull) {
            double lo = window.front()[1], hi = lo;
            for (const auto& e : window) lo = std::min(lo, e[1]), hi = std::max(hi, e[1]);
            if (hi - lo < c.ctTolerance * std::abs(report.forces.ct)) {
                result.steady = true;
                result.stopReason = "Ct steady within the tolerance over the window";
                break;
            }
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
           "pressure_iterations,max_u,max_h,s_grid,s_flow,s_free_surface,s_forces";
}

std::string towingHistoryLine(const TankHistoryRow& r) {
    const TankStepReport& p = r.report;
    const TankForces& f = p.forces;
    char line[640];
    std::snprintf(line, sizeof line,
                  "%ld,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.6g,%.6g,%.6g,%d,%.6g,%.6g,%.4g,%.4g,"
                  "%.4g,%.4g",
                  r.step, r.time, f.force_n.x(), f.force_n.y(), f.force_n.z(), f.moment_nm.x(), f.moment_nm.y(),
                  f.moment_nm.z(), f.ct, f.cf, f.cp, p.timeStep, p.maxCourant, p.maxDivergence,
                  p.pressureIterations, p.maxVelocity, p.maxSurfaceHeight, p.seconds.regenerateGrid,
                  p.seconds.flowStep, p.seconds.updateFreeSurface, p.seconds.computeForces);
    return line;
}

}  // namespace sailtank
