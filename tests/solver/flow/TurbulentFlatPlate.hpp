#pragma once
// The turbulent flat plate with the Baldwin-Lomax closure coupled to the flow solver: a 2-D
// (one periodic cell in z) plate x in [0, 1] behind a slip lead-in from x = -0.2, outflow at
// x = 1.3, a prescribed-pressure top at 2.4 turbulent thicknesses of x = 1, the first cell at
// y+ ~ 1. The eddy viscosity is recomputed before every step through FlowSolver::velocityGradient,
// turbulent from the leading edge as the paper assumes from x_FP. The plate's friction
// coefficient C_F = 2 int_0^1 tau_w dx is what the ITTC-1957 line (paper Eq. 16) is compared
// with. One case for the CI test (coarse) and bench/bench_flow_turbulent_plate (fine, Re 1e7).
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "solver/flow/FlowSolver.hpp"
#include "solver/flow/turbulence/EddyViscosity.hpp"

namespace sailtank::flowtest {

struct TurbulentPlateSetup {
    double reynolds = 1e6;
    int leadCells = 10, plateCells = 60, normalCells = 56;
    double endTime = 3.0;
    double peakCutoff = 0.0;  // BaldwinLomaxConstants::peakCutoff (0: F_max over the whole line)
    // The wall-normal viscous term implicit (SchemeOptions::implicitViscousDirection = 1): the
    // step is then set by the Courant limit instead of the y+ ~ 1 cells' viscous limit.
    bool implicitWallNormal = true;
};

struct TurbulentPlateResult {
    double frictionCoefficient = 0.0;  // C_F at endTime
    double earlierCoefficient = 0.0;   // C_F one time unit before endTime (steadiness)
    double firstCellYPlus = 0.0;       // at x = 1
    double maxEddyViscosityRatio = 0.0;  // max nu_t / nu
    int steps = 0;
    double seconds = 0.0;
    std::vector<std::array<double, 2>> localFriction;  // (x, c_f) of every plate cell
};

inline TurbulentPlateResult runTurbulentFlatPlate(const TurbulentPlateSetup& setup) {
    const double reynolds = setup.reynolds;
    const int nLead = setup.leadCells, nPlate = setup.plateCells, ny = setup.normalCells, ni = nLead + nPlate;
    const double x0 = -0.2, x1 = 1.3;
    const double height = 2.4 * 0.37 * std::pow(reynolds, -0.2);  // 2.4 turbulent thicknesses at x = 1
    // First cell at y+ ~ 1 (u_tau ~ 0.04): y_1 = 1 / (Re u_tau) at its centre.
    const double firstCell = 2.0 / (reynolds * 0.04);
    double beta = 1.0;  // stretching exponent that gives that first cell
    for (int it = 0; it < 200; ++it) {
        const double f = height * (std::exp(beta / ny) - 1.0) / (std::exp(beta) - 1.0);
        beta *= f > firstCell ? 1.02 : 0.99;
    }
    StructuredGrid g(ni, ny, 1);
    for (int k = 0; k <= 1; ++k)
        for (int j = 0; j <= ny; ++j)
            for (int i = 0; i <= ni; ++i) {
                double x;  // clustered at the leading edge from both sides
                if (i <= nLead) {
                    const double t = 1.0 - double(i) / nLead;
                    x = x0 * (std::exp(2.0 * t) - 1.0) / (std::exp(2.0) - 1.0);
                } else {
                    const double t = double(i - nLead) / nPlate;
                    x = x1 * (std::exp(2.0 * t) - 1.0) / (std::exp(2.0) - 1.0);
                }
                const double y = height * (std::exp(beta * j / ny) - 1.0) / (std::exp(beta) - 1.0);
                g.node(i, j, k) = Vec3(x, y, 0.02 * k);
            }
    g.computeMetrics();

    auto side = [](GridSide s, std::shared_ptr<const BoundaryCondition> c, int b0 = 0, int b1 = -1) {
        BoundaryPatch p;
        p.side = s;
        p.condition = std::move(c);
        p.bBegin = b0;
        p.bEnd = b1;
        return p;
    };
    FlowModel model;
    model.ni = ni;
    model.nj = ny;
    model.nk = 1;
    model.reynolds = reynolds;
    if (setup.implicitWallNormal) model.scheme.implicitViscousDirection = 1;
    model.patches = {side(GridSide::iMin, std::make_shared<Inflow>(Vec3(1.0, 0.0, 0.0))),
                     side(GridSide::iMax, std::make_shared<Outflow>()),
                     side(GridSide::jMax, std::make_shared<PrescribedPressure>(0.0)),
                     side(GridSide::jMin, std::make_shared<SlipWall>(), 0, nLead),
                     side(GridSide::jMin, std::make_shared<NoSlipWall>(), nLead, ni),
                     side(GridSide::kMin, std::make_shared<PeriodicBoundary>()),
                     side(GridSide::kMax, std::make_shared<PeriodicBoundary>())};
    FlowSolver solver(model);
    FlowState state = makeFlowState(model, g, [](const Vec3&) { return Vec3(1.0, 0.0, 0.0); });

    turbulence::WallSide wall;
    wall.direction = 1;
    wall.isWall.assign(std::size_t(ni), 0);  // j-min faces: a = k (1 cell), b = i
    for (int i = nLead; i < ni; ++i) wall.isWall[std::size_t(i)] = 1;
    turbulence::TurbulenceOptions options;
    options.model = turbulence::TurbulenceModel::BaldwinLomax;
    options.baldwinLomax.peakCutoff = setup.peakCutoff;
    const std::vector<Vec3> wallVelocity(std::size_t(ni), Vec3::Zero());

    // C_F = 2 int_0^1 tau_w dx, tau_w = u_1 / (Re y_1) from the first cell (y+ ~ 1: sublayer).
    auto plateFriction = [&](std::vector<std::array<double, 2>>* local) {
        double cF = 0.0;
        for (int i = nLead; i < ni; ++i) {
            const std::size_t c = state.grid.cellIndex(i, 0, 0);
            const double xa = state.grid.node(i, 0, 0).x(), xb = state.grid.node(i + 1, 0, 0).x();
            const double tau = state.velocity[c].x() / (reynolds * state.grid.centres()[c].y());
            const double lo = std::max(xa, 0.0), hi = std::min(xb, 1.0);
            if (hi > lo) cF += 2.0 * tau * (hi - lo);
            if (local) local->push_back({state.grid.centres()[c].x(), 2.0 * tau});
        }
        return cF;
    };

    TurbulentPlateResult r;
    const auto start = std::chrono::steady_clock::now();
    const double earlierTime = setup.endTime - 1.0;
    bool earlierTaken = false;
    while (state.time < setup.endTime) {
        const auto field = turbulence::computeEddyViscosity(state.grid, wall, solver.velocityGradient(state),
                                                            state.velocity, wallVelocity, reynolds, options);
        state.eddyViscosity = field.nuT;
        solver.step(state, std::min(solver.stableTimeStep(state), setup.endTime - state.time + 1e-12));
        ++r.steps;
        if (!earlierTaken && state.time >= earlierTime) {
            r.earlierCoefficient = plateFriction(nullptr);
            earlierTaken = true;
        }
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (double v : state.eddyViscosity) r.maxEddyViscosityRatio = std::max(r.maxEddyViscosityRatio, v * reynolds);
    r.frictionCoefficient = plateFriction(&r.localFriction);
    for (int i = nLead; i < ni; ++i) {
        const double xa = state.grid.node(i, 0, 0).x(), xb = state.grid.node(i + 1, 0, 0).x();
        if (xa <= 1.0 && xb > 1.0) {
            const std::size_t c = state.grid.cellIndex(i, 0, 0);
            const double y1 = state.grid.centres()[c].y();
            r.firstCellYPlus = y1 * std::sqrt(state.velocity[c].x() / (reynolds * y1)) * reynolds;
        }
    }
    return r;
}

// The local c_f table against 0.0576 Re_x^-0.2 (Schlichting's turbulent plate), every sixth cell.
inline void printLocalFriction(const TurbulentPlateResult& r, double reynolds, int every = 6) {
    std::printf("  %8s %10s %16s %8s\n", "x", "c_f", "0.0576 Re_x^-0.2", "ratio");
    for (std::size_t q = 3; q < r.localFriction.size(); q += std::size_t(every)) {
        const auto [x, cf] = r.localFriction[q];
        const double law = 0.0576 * std::pow(reynolds * x, -0.2);
        std::printf("  %8.4f %10.6f %16.6f %8.3f\n", x, cf, law, cf / law);
    }
}

}  // namespace sailtank::flowtest
