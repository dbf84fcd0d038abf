// Validation (heavy, not a unit test): the turbulent flat plate with the Baldwin-Lomax closure
// coupled to the flow solver, the eddy viscosity recomputed before every step through
// FlowSolver::velocityGradient. The plate's friction coefficient C_F = 2 int_0^1 tau_w dx is
// compared with the ITTC-1957 line (paper Eq. 16); exit status 1 when it is off by more than 10%.
//   bench_flow_turbulent_plate [--time T] [--peak-cutoff C] [Re ...]
//     default Re 1e6, T 3, C the model's (Degani-Schiff) default
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "solver/core/Scales.hpp"
#include "solver/flow/FlowSolver.hpp"
#include "solver/flow/turbulence/EddyViscosity.hpp"

using namespace sailtank;

namespace {

BoundaryPatch side(GridSide s, std::shared_ptr<const BoundaryCondition> c, int b0 = 0, int b1 = -1) {
    BoundaryPatch p;
    p.side = s;
    p.condition = std::move(c);
    p.bBegin = b0;
    p.bEnd = b1;
    return p;
}

// C_F of the plate x in [0, 1] and the first cell's y+ at x = 1.
std::pair<double, double> plateFriction(double reynolds, double endTime, double peakCutoff) {
    const int nLead = 10, nPlate = 60, ny = 56, ni = nLead + nPlate;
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
                double x;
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

    FlowModel model;
    model.ni = ni;
    model.nj = ny;
    model.nk = 1;
    model.reynolds = reynolds;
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
    if (peakCutoff >= 0.0) options.baldwinLomax.peakCutoff = peakCutoff;
    const std::vector<Vec3> wallVelocity(std::size_t(ni), Vec3::Zero());

    const auto start = std::chrono::steady_clock::now();
    int steps = 0;
    while (state.time < endTime) {
        const auto field = turbulence::computeEddyViscosity(state.grid, wall, solver.velocityGradient(state),
                                                            state.velocity, wallVelocity, reynolds, options);
        state.eddyViscosity = field.nuT;
        solver.step(state, solver.stableTimeStep(state));
        ++steps;
    }
    double cF = 0.0, yPlusAt1 = 0.0, nuTMax = 0.0;
    for (double v : state.eddyViscosity) nuTMax = std::max(nuTMax, v * reynolds);
    std::printf("  %8s %10s %10s %12s\n", "x", "cf", "0.0576 Re_x^-0.2", "ratio");
    for (int i = nLead; i < ni; ++i) {
        const std::size_t c = state.grid.cellIndex(i, 0, 0);
        const double xa = state.grid.node(i, 0, 0).x(), xb = state.grid.node(i + 1, 0, 0).x();
        const double y1 = state.grid.centres()[c].y();
        const double tau = state.velocity[c].x() / (reynolds * y1);
        const double lo = std::max(xa, 0.0), hi = std::min(xb, 1.0);
        if (hi > lo) cF += 2.0 * tau * (hi - lo);
        const double xc = state.grid.centres()[c].x();
        if ((i - nLead) % 6 == 3) {
            const double law = 0.0576 * std::pow(reynolds * xc, -0.2);
            std::printf("  %8.4f %10.6f %10.6f %12.3f\n", xc, 2.0 * tau, law, 2.0 * tau / law);
        }
        if (xa <= 1.0 && xb > 1.0) yPlusAt1 = y1 * std::sqrt(tau) * reynolds;
    }
    std::printf("  Re %.1e: %d x %d cells, %d steps to t = %.2f in %.0f s, max nu_t / nu = %.1f\n", reynolds, ni, ny,
                steps, state.time, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), nuTMax);
    return {cF, yPlusAt1};
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<double> reynolds;
    double endTime = 3.0, peakCutoff = -1.0;
    for (int a = 1; a < argc; ++a) {
        if (std::string(argv[a]) == "--time" && a + 1 < argc) endTime = std::atof(argv[++a]);
        else if (std::string(argv[a]) == "--peak-cutoff" && a + 1 < argc) peakCutoff = std::atof(argv[++a]);
        else reynolds.push_back(std::atof(argv[a]));
    }
    if (reynolds.empty()) reynolds = {1e6};
    bool ok = true;
    std::printf("turbulent flat plate, Baldwin-Lomax from the leading edge, against ITTC-1957\n");
    for (double re : reynolds) {
        const auto [cF, yPlus] = plateFriction(re, endTime, peakCutoff);
        const double ittc = ittc1957Cf(re);
        const double error = (cF - ittc) / ittc;
        std::printf("  Re %.1e: C_F = %.5f, ITTC-1957 %.5f, error %+.1f%% (tolerance 10%%), first-cell y+ at x = 1: %.2f\n",
                    re, cF, ittc, 100.0 * error, yPlus);
        ok = ok && std::abs(error) < 0.10;
    }
    return ok ? 0 : 1;
}
