// Waves in an empty tank: the free-surface coupling (Eq. 9 kinematic update of the sheet, Eq. 10
// prescribed pressure P = z / Fn^2 on the lid, zero normal velocity gradient there) on a box whose
// lid follows h(x, t), slip walls elsewhere, independently of the hull.
//   1. A small standing wave (kA = 0.01) oscillates with the linear dispersion relation
//      omega^2 = g k tanh(k d) (non-dimensional: omega^2 = k tanh(k d) / Fn^2).
//   2. The damping zone absorbs an outgoing wave group: the wave energy left in the tank after the
//      groups have run into the zones, against the same run without damping.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "solver/flow/FlowSolver.hpp"
#include "solver/tank/FreeSurface.hpp"
#include "solver/tank/FreeSurfaceCoupling.hpp"

namespace sailtank {
namespace {

// Two cells across: the sheet's height gradient needs three nodes a side.
constexpr int kBasinCellsY = 2;

struct Basin {
    double x0, x1, y1, depth;
    int ni, nk;
};

// Lid nodes at z = h(x) of the sheet, vertical node lines, uniform spacing over the depth.
StructuredGrid basinGrid(const Basin& b, const FreeSurfaceSheet& sheet) {
    StructuredGrid g(b.ni, kBasinCellsY, b.nk);
    for (int k = 0; k <= b.nk; ++k)
        for (int j = 0; j <= kBasinCellsY; ++j)
            for (int i = 0; i <= b.ni; ++i) {
                const double x = b.x0 + (b.x1 - b.x0) * i / b.ni;
                const double top = sheet.h[sheet.index(i, j)];
                g.node(i, j, k) = Vec3(x, b.y1 * j / kBasinCellsY, -b.depth + (b.depth + top) * double(k) / b.nk);
            }
    g.computeMetrics();
    return g;
}

struct BasinRun {
    std::vector<double> time, wallHeight;
    double finalEnergy = 0.0;
    double initialEnergy = 0.0;
};

// Wave energy: potential (1/2) Int h^2 dA / Fn^2 over the lid plus kinetic (1/2) Int |u|^2 dV.
double waveEnergy(const FlowState& s, const FreeSurfaceSheet& sheet, double fn) {
    double potential = 0.0;
    for (int j = 0; j < sheet.nb; ++j)
        for (int i = 0; i < sheet.na; ++i) {
            const double dx = sheet.x[sheet.index(i + 1, j)] - sheet.x[sheet.index(i, j)];
            const double dy = sheet.y[sheet.index(i, j + 1)] - sheet.y[sheet.index(i, j)];
            const double h0 = sheet.h[sheet.index(i, j)], h1 = sheet.h[sheet.index(i + 1, j)];
            potential += 0.5 * dx * dy * (h0 * h0 + h0 * h1 + h1 * h1) / 3.0 / (fn * fn);
        }
    double kinetic = 0.0;
    for (std::size_t c = 0; c < s.velocity.size(); ++c)
        kinetic += 0.5 * s.grid.volumes()[c] * s.velocity[c].squaredNorm();
    return potential + kinetic;
}

BasinRun runBasin(const Basin& b, double fn, double reynolds, const std::function<double(double)>& h0,
                  const WaveDampingZone& damping, double dt, int steps) {
    FreeSurfaceSheet sheet(b.ni, kBasinCellsY);
    for (int j = 0; j <= kBasinCellsY; ++j)
        for (int i = 0; i <= b.ni; ++i) {
            const std::size_t m = sheet.index(i, j);
            sheet.x[m] = b.x0 + (b.x1 - b.x0) * i / b.ni;
            sheet.y[m] = b.y1 * j / kBasinCellsY;
            sheet.h[m] = h0(sheet.x[m]);
        }
    FlowModel model;
    model.ni = b.ni;
    model.nj = kBasinCellsY;
    model.nk = b.nk;
    model.reynolds = reynolds;
    auto slip = std::make_shared<SlipWall>();
    for (GridSide s : {GridSide::iMin, GridSide::iMax, GridSide::jMin, GridSide::jMax, GridSide::kMin})
        model.patches.push_back({s, slip});
    model.patches.push_back({GridSide::kMax, std::make_shared<PrescribedPressure>()});
    const std::size_t lid = model.patches.size() - 1;

    FlowSolver solver(model);
    FlowState state = makeFlowState(model, basinGrid(b, sheet), [](const Vec3&) { return Vec3::Zero(); });
    BasinRun run;
    run.initialEnergy = waveEnergy(state, sheet, fn);
    const std::vector<Vec3> fixedNodes(sheet.nodeCount(), Vec3::Zero());  // lid nodes move vertically
    for (int n = 0; n < steps; ++n) {
        GridMotion next{basinGrid(b, sheet), {}};
        state.patchPressure[lid] = surfacePressure(next.grid, GridSide::kMax, fn);
        solver.step(state, dt, next);
        const auto u = surfaceNodeVelocity(state.grid, GridSide::kMax, state.velocity, state.faceFlux);
        advanceFreeSurface(sheet, u, fixedNodes, damping, dt);
        run.time.push_back(state.time);
        run.wallHeight.push_back(sheet.h[sheet.index(0, 0)]);
    }
    run.finalEnergy = waveEnergy(state, sheet, fn);
    return run;
}

// Mean period from the upward and downward zero crossings (linear interpolation).
double measuredPeriod(const BasinRun& r) {
    std::vector<double> crossings;
    for (std::size_t n = 1; n < r.wallHeight.size(); ++n) {
        const double a = r.wallHeight[n - 1], b = r.wallHeight[n];
        if ((a > 0.0) != (b > 0.0))
            crossings.push_back(r.time[n - 1] + (r.time[n] - r.time[n - 1]) * a / (a - b));
    }
    if (crossings.size() < 3) return 0.0;
    return 2.0 * (crossings.back() - crossings.front()) / double(crossings.size() - 1);
}

TEST(WaveBasin, StandingWavePeriodFollowsLinearDispersion) {
    // Half a wavelength in a basin of length 1 and depth 0.5 (k d = pi / 2), Fn = 1 on the basin
    // length (g = 1): cos(k x) between slip walls, amplitude k A = 0.01.
    const double fn = 1.0, depth = 0.5, k = kPi;
    const double omega = std::sqrt(k * std::tanh(k * depth)) / fn;
    const double exact = 2.0 * kPi / omega;
    const double amplitude = 0.01 / k;
    std::printf("standing wave k d = %.4f, exact period %.5f\n", k * depth, exact);
    std::printf("%6s %6s %8s %12s %12s\n", "ni", "nk", "dt/T", "period", "rel error");
    double finestError = 1.0;
    for (int level = 0; level < 2; ++level) {
        const int ni = 16 << level, nk = 8 << level;
        const int stepsPerPeriod = 40 << level;
        const Basin b{0.0, 1.0, 0.1, depth, ni, nk};
        const double dt = exact / stepsPerPeriod;
        const auto run = runBasin(b, fn, 1e5, [&](double x) { return amplitude * std::cos(k * x); },
                                  WaveDampingZone{}, dt, int(2.3 * stepsPerPeriod));
        const double period = measuredPeriod(run);
        const double err = std::abs(period - exact) / exact;
        std::printf("%6d %6d %8.4f %12.5f %12.3e\n", ni, nk, 1.0 / stepsPerPeriod, period, err);
        finestError = err;
    }
    EXPECT_LT(finestError, 0.01);
}

TEST(WaveBasin, DampingZoneAbsorbsOutgoingWaves) {
    // A wave packet (k = 2 pi, kA = 0.01, deep water k d = pi) in the middle of a tank of
    // length 8 splits into two groups that run at c_g = 0.2 into damping zones 2 < |x| < 4. The
    // packet is even in x: the half tank 0 < x < 4 with a slip wall (symmetry plane) at x = 0.
    const double fn = 1.0, k = 2.0 * kPi, depth = 0.5;
    const double amplitude = 0.01 / k;
    const Basin b{0.0, 4.0, 0.1, depth, 64, 12};
    const double omega = std::sqrt(k * std::tanh(k * depth)) / fn;
    const double dt = 2.0 * kPi / omega / 32.0;
    const double duration = 30.0;  // groups travel 6 at c_g = 0.2: through the zones and back
    const int steps = int(duration / dt);
    auto packet = [&](double x) { return amplitude * std::cos(k * x) * std::exp(-x * x / 0.5); };
    WaveDampingZone zone;
    zone.centre = Eigen::Vector2d(0.0, 0.05);
    zone.innerRadius = 2.0;
    zone.outerRadius = 4.0;
    zone.strength = omega;
    const auto damped = runBasin(b, fn, 1e5, packet, zone, dt, steps);
    const auto free = runBasin(b, fn, 1e5, packet, WaveDampingZone{}, dt, steps);
    const double removed = 1.0 - damped.finalEnergy / free.finalEnergy;
    std::printf("wave energy: initial %.4e, after t = %.1f without damping %.4e, with damping %.4e "
                "(%d steps of %.4f)\n",
                damped.initialEnergy, duration, free.finalEnergy, damped.finalEnergy, steps, dt);
    std::printf("energy removed by the damping zone: %.2f %%\n", 100.0 * removed);
    // The undamped tank keeps a good part of its waves (viscous and numerical decay take the rest),
    // so the absorption is the zones' doing.
    EXPECT_GT(free.finalEnergy, 0.25 * free.initialEnergy);
    EXPECT_GT(removed, 0.95);
}

}  // namespace
}  // namespace sailtank
