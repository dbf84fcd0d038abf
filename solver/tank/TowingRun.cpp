#include "solver/tank/TowingRun.hpp"

#include <cmath>
#include <cstdio>
#include <deque>

namespace sailtank {

std::vector<WaveProfilePoint> waveProfile(const TankState& s) {
    // Sheet node (a = 0, b) is the waterline node of station i = b (FP at b = 0).
    std::vector<WaveProfilePoint> out(std::size_t(s.port.nb) + 1);
    for (int b = 0; b <= s.port.nb; ++b) {
        const std::size_t m = s.port.index(0, b);
        out[b] = {0.5 * (s.port.x[m] + s.starboard.x[m]), s.starboard.h[m], s.port.h[m]};
    }
    return out;
}

TowingRunResult runTowingTank(TowingTank& tank, TankState& state, const TowingRunCriterion& c,
                              const TowingRunCallbacks& cb) {
    TowingRunResult result;
    std::deque<std::pair<double, double>> ctHistory;  // (time, Ct) over the last window
    TankStepReport report;
    for (long n = 0; n < c.maxSteps; ++n) {
        report = tank.step(state, c.timeStep);
        ++result.steps;
        if (cb.history) cb.history({state.step, state.time, report});
        if (cb.snapshot && cb.snapshotInterval > 0 && state.step % cb.snapshotInterval == 0) cb.snapshot(state);
        ctHistory.emplace_back(state.time, report.forces.ct);
        while (ctHistory.size() > 2 && ctHistory[1].first <= state.time - c.window) ctHistory.pop_front();
        if (state.time >= c.minimumTime && ctHistory.front().first <= state.time - c.window) {
            double lo = ctHistory.front().second, hi = lo;
            for (const auto& e : ctHistory) lo = std::min(lo, e.second), hi = std::max(hi, e.second);
            if (hi - lo < c.ctTolerance * std::abs(report.forces.ct)) {
                result.steady = true;
                result.stopReason = "Ct steady within the tolerance over the window";
                break;
            }
        }
    }
    if (!result.steady) result.stopReason = "step limit";
    result.ct = report.forces.ct;
    result.cf = report.forces.cf;
    result.cp = report.forces.cp;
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
