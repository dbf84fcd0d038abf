// Verification of the flow solver against analytic and published solutions: the decaying
// Taylor-Green vortex, the lid-driven cavity of Ghia, Ghia & Shin (1982) and the Blasius
// boundary layer on a flat plate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "FlowTestGrids.hpp"
#include "solver/flow/FlowSolver.hpp"

using namespace sailtank;
using namespace sailtank::flowtest;

namespace {

double kineticEnergy(const FlowState& s) {
    double e = 0.0;
    for (std::size_t c = 0; c < s.velocity.size(); ++c) e += 0.5 * s.grid.volumes()[c] * s.velocity[c].squaredNorm();
    return e;
}

FlowModel twoDimensionalModel(int ni, int nj, double reynolds) {
    FlowModel m;
    m.ni = ni;
    m.nj = nj;
    m.nk = 1;
    m.reynolds = reynolds;
    m.patches.push_back(patch(GridSide::kMin, std::make_shared<PeriodicBoundary>()));
    m.patches.push_back(patch(GridSide::kMax, std::make_shared<PeriodicBoundary>()));
    return m;
}

}  // namespace

TEST(FlowCases, TaylorGreenVortexDecayRe100) {
    // u = sin x cos y, v = -cos x sin y on the periodic box [0, 2 pi]^2: the kinetic energy
    // decays as exp(-4 t / Re).
    const int n = 32;
    const double Re = 100.0, tEnd = 1.0, dt = 0.02, depth = 0.2;
    for (TimeScheme scheme : {TimeScheme::EulerExplicit, TimeScheme::AdamsBashforth2}) {
        FlowModel model = twoDimensionalModel(n, n, Re);
        model.scheme.timeScheme = scheme;
        for (GridSide s : {GridSide::iMin, GridSide::iMax, GridSide::jMin, GridSide::jMax})
            model.patches.push_back(patch(s, std::make_shared<PeriodicBoundary>()));
        FlowSolver solver(model);
        FlowState state = makeFlowState(model, boxGrid(n, n, 1, Vec3::Zero(), Vec3(2 * kPi, 2 * kPi, depth)),
                                        [](const Vec3& x) {
                                            return Vec3(std::sin(x.x()) * std::cos(x.y()), -std::cos(x.x()) * std::sin(x.y()), 0.0);
                                        });
        while (state.time < tEnd - 1e-12) solver.step(state, dt);
        const double exact = kPi * kPi * depth * std::exp(-4.0 * tEnd / Re);
        const double ke = kineticEnergy(state);
        std::printf("Taylor-Green Re %.0f, %d^2 cells, dt %.3f, %s: KE(t=%.2f) = %.6f, analytic %.6f, error %.3f%%\n", Re,
                    n, dt, scheme == TimeScheme::EulerExplicit ? "Euler" : "AB2", state.time, ke, exact,
                    100.0 * (ke - exact) / exact);
        EXPECT_NEAR(ke / exact, 1.0, 0.01);
    }
}

TEST(FlowCases, LidDrivenCavityRe100MatchesGhia) {
    // Ghia's table: y, u along the vertical centreline (tests/data/reference, from the project's
    // shared reference data, so that a clean clone has it).
    const std::string path = std::string(SAILTANK_REFERENCE_DIR) + "/ghia-1982-re100-u-centreline.csv";
    std::ifstream in(path);
    ASSERT_TRUE(in.good()) << "Ghia reference data not found: " << path;
    std::vector<std::pair<double, double>> ghia;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#' || line[0] == 'y') continue;
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream row(line);
        double y = 0.0, u = 0.0;
        if (row >> y >> u) ghia.emplace_back(y, u);
    }
    ASSERT_GE(ghia.size(), 15u);

    const int n = 32;
    FlowModel model = twoDimensionalModel(n, n, 100.0);
    model.scheme.courantNumber = 0.5;
    for (GridSide s : {GridSide::iMin, GridSide::iMax, GridSide::jMin})
        model.patches.push_back(patch(s, std::make_shared<NoSlipWall>()));
    model.patches.push_back(patch(GridSide::jMax, std::make_shared<NoSlipWall>(0)));  // the lid: body 0
    FlowSolver solver(model);
    FlowState state = makeFlowState(model, boxGrid(n, n, 1, Vec3::Zero(), Vec3(1.0, 1.0, 0.1)),
                                    [](const Vec3&) { return Vec3::Zero(); });
    RigidBodyMotion lid;
    lid.velocity = Vec3(1.0, 0.0, 0.0);
    state.bodies = {lid};
    double change = 1.0;
    int steps = 0;
    while (state.time < 40.0 && change > 1e-4) {
        const std::vector<Vec3> before = state.velocity;
        const double dt = solver.stableTimeStep(state);
        solver.step(state, std::min(dt, 0.05));
        change = 0.0;
        for (std::size_t c = 0; c < before.size(); ++c) change = std::max(change, (state.velocity[c] - before[c]).norm() / dt);
        ++steps;
    }
    std::printf("cavity Re 100, %d^2 cells: steady after %d steps, t = %.2f, max |du/dt| = %.2e\n", n, steps, state.time, change);
    // u on x = 0.5 (between columns n/2-1 and n/2), interpolated linearly in y.
    std::vector<std::pair<double, double>> line;
    for (int j = 0; j < n; ++j) {
        const std::size_t a = state.grid.cellIndex(n / 2 - 1, j, 0), b = state.grid.cellIndex(n / 2, j, 0);
        line.emplace_back(0.5 * (state.grid.centres()[a].y() + state.grid.centres()[b].y()),
                          0.5 * (state.velocity[a].x() + state.velocity[b].x()));
    }
    line.insert(line.begin(), {0.0, 0.0});
    line.emplace_back(1.0, 1.0);
    double worst = 0.0;
    std::printf("  %8s %10s %10s %10s\n", "y", "u Ghia", "u here", "diff");
    for (const auto& [y, uRef] : ghia) {
        std::size_t q = 1;
        while (q + 1 < line.size() && line[q].first < y) ++q;
        const double w = (y - line[q - 1].first) / (line[q].first - line[q - 1].first);
        const double u = (1 - w) * line[q - 1].second + w * line[q].second;
        std::printf("  %8.4f %10.5f %10.5f %10.5f\n", y, uRef, u, u - uRef);
        worst = std::max(worst, std::abs(u - uRef));
    }
    std::printf("  max |u - u_Ghia| = %.4f (tolerance 0.02)\n", worst);
    EXPECT_LT(worst, 0.02);

    // No checkerboard: away from the walls (the lid corners are singular) the pressure's second
    // differences are small against its first differences; an odd-even mode would make them
    // larger (|d2 P| = 4 A against d1 P = 0).
    double d1 = 0.0, d2 = 0.0;
    for (int j = 3; j < n - 3; ++j)
        for (int i = 3; i < n - 3; ++i) {
            auto P = [&](int ii, int jj) { return state.pressure[state.grid.cellIndex(ii, jj, 0)]; };
            d1 = std::max({d1, std::abs(P(i + 1, j) - P(i - 1, j)), std::abs(P(i, j + 1) - P(i, j - 1))});
            d2 = std::max({d2, std::abs(P(i + 1, j) - 2 * P(i, j) + P(i - 1, j)), std::abs(P(i, j + 1) - 2 * P(i, j) + P(i, j - 1))});
        }
    std::printf("  pressure smoothness away from the walls: max |d2 P| / max |d1 P| = %.3f (odd-even mode: > 2)\n", d2 / d1);
    EXPECT_LT(d2 / d1, 0.3);
}

TEST(FlowCases, LaminarFlatPlateSkinFrictionMatchesBlasius) {
    // Plate from x = 0 to 1.5 at Re = 1e5 per unit length; a slip plane ahead of it, a
    // prescribed-pressure top that lets the displacement flow out, an outflow at x = 1.5 (started impulsively; steady enough at x = 1 by t = 4).
    const double Re = 1e5, x0 = -0.3, x1 = 1.5, height = 0.12;
    const int nLead = 10, nPlate = 48, ny = 32;
    const int ni = nLead + nPlate;
    auto xOf = [&](double a) {
        const double s = a * ni;
        if (s <= nLead) {
            const double t = 1.0 - s / nLead;  // 1 at the inlet, 0 at the leading edge
            return x0 * (std::exp(2.5 * t) - 1.0) / (std::exp(2.5) - 1.0);
        }
        const double t = (s - nLead) / nPlate;
        return x1 * (std::exp(1.8 * t) - 1.0) / (std::exp(1.8) - 1.0);
    };
    auto yOf = [&](double b) { return height * (std::exp(3.2 * b) - 1.0) / (std::exp(3.2) - 1.0); };
    FlowModel model = twoDimensionalModel(ni, ny, Re);
    model.scheme.courantNumber = 0.7;
    model.patches.push_back(patch(GridSide::iMin, std::make_shared<Inflow>(Vec3(1.0, 0.0, 0.0))));
    model.patches.push_back(patch(GridSide::iMax, std::make_shared<Outflow>()));
    model.patches.push_back(patch(GridSide::jMax, std::make_shared<PrescribedPressure>(0.0)));
    // The j-min side in two index ranges: slip ahead of the plate, no-slip on it.
    BoundaryPatch ahead = patch(GridSide::jMin, std::make_shared<SlipWall>());
    BoundaryPatch plate = patch(GridSide::jMin, std::make_shared<NoSlipWall>());
    // j-min's tangential directions are (d+1)%3 = k (a) and (d+2)%3 = i (b).
    ahead.aBegin = 0;
    ahead.aEnd = 1;
    ahead.bBegin = 0;
    ahead.bEnd = nLead;
    plate.aBegin = 0;
    plate.aEnd = 1;
    plate.bBegin = nLead;
    plate.bEnd = ni;
    model.patches.push_back(ahead);
    model.patches.push_back(plate);
    FlowSolver solver(model);
    FlowState state = makeFlowState(model, mappedGrid(ni, ny, 1, [&](double a, double b, double c) {
                                        return Vec3(xOf(a), yOf(b), 0.02 * c);
                                    }),
                                    [](const Vec3&) { return Vec3(1.0, 0.0, 0.0); });
    int steps = 0;
    while (state.time < 4.0) {
        solver.step(state, solver.stableTimeStep(state));
        ++steps;
    }
    std::printf("flat plate Re %.0e, %dx%d cells: %d steps to t = %.2f\n", Re, ni, ny, steps, state.time);
    std::printf("  %8s %10s %10s %10s %8s\n", "x", "Re_x", "Cf", "Blasius", "error");
    double errorAt1 = 1.0;
    for (int i = nLead; i < ni; i += 4) {
        const std::size_t c = state.grid.cellIndex(i, 0, 0);
        const Vec3& xc = state.grid.centres()[c];
        const double yWall = xc.y();  // the plate is y = 0
        const double cf = 2.0 * (state.velocity[c].x() / yWall) / Re;
        const double blasius = 0.664 / std::sqrt(Re * xc.x());
        std::printf("  %8.4f %10.0f %10.6f %10.6f %7.2f%%\n", xc.x(), Re * xc.x(), cf, blasius, 100.0 * (cf - blasius) / blasius);
    }
    // Cf at Re_x = 1e5 (x = 1), interpolated between the cells around it.
    for (int i = nLead; i + 1 < ni; ++i) {
        const Vec3& xa = state.grid.centres()[state.grid.cellIndex(i, 0, 0)];
        const Vec3& xb = state.grid.centres()[state.grid.cellIndex(i + 1, 0, 0)];
        if (xa.x() <= 1.0 && xb.x() > 1.0) {
            auto cfAt = [&](int ii) {
                const std::size_t c = state.grid.cellIndex(ii, 0, 0);
                return 2.0 * state.velocity[c].x() / state.grid.centres()[c].y() / Re;
            };
            const double w = (1.0 - xa.x()) / (xb.x() - xa.x());
            const double cf = (1 - w) * cfAt(i) + w * cfAt(i + 1);
            const double blasius = 0.664 / std::sqrt(Re);
            errorAt1 = (cf - blasius) / blasius;
            std::printf("  Re_x = 1e5: Cf = %.6f, Blasius %.6f, error %.2f%% (tolerance 3%%)\n", cf, blasius, 100.0 * errorAt1);
        }
    }
    EXPECT_LT(std::abs(errorAt1), 0.03);
}

TEST(FlowCases, CouetteFlowOnCylindricalOGrid) {
    // Circular Couette flow between an inner cylinder turning at omega (a rigid body rotating
    // about z: Eq. 4 on the wall) and a fixed outer one, on an O-grid whose i-seam is periodic:
    // u_theta = A r + B / r.
    const double r1 = 0.5, r2 = 1.5, omega = 1.0, Re = 5.0;
    const int nTheta = 48, nR = 16;
    FlowModel model = twoDimensionalModel(nTheta, nR, Re);
    model.patches.push_back(patch(GridSide::iMin, std::make_shared<PeriodicBoundary>()));
    model.patches.push_back(patch(GridSide::iMax, std::make_shared<PeriodicBoundary>()));
    model.patches.push_back(patch(GridSide::jMin, std::make_shared<NoSlipWall>(0)));
    model.patches.push_back(patch(GridSide::jMax, std::make_shared<NoSlipWall>()));
    FlowSolver solver(model);
    FlowState state = makeFlowState(model, mappedGrid(nTheta, nR, 1, [&](double a, double b, double c) {
                                        const double r = r1 + (r2 - r1) * b, th = -2 * kPi * a;  // j outwards
                                        return Vec3(r * std::cos(th), r * std::sin(th), 0.1 * c);
                                    }),
                                    [](const Vec3&) { return Vec3::Zero(); });
    RigidBodyMotion cylinder;
    cylinder.angularVelocity = Vec3(0.0, 0.0, omega);
    state.bodies = {cylinder};
    const double A = -omega * r1 * r1 / (r2 * r2 - r1 * r1), B = omega * r1 * r1 * r2 * r2 / (r2 * r2 - r1 * r1);
    while (state.time < 4.0) solver.step(state, solver.stableTimeStep(state));  // 8 diffusion times
    double worst = 0.0, worstRadial = 0.0;
    for (std::size_t c = 0; c < state.velocity.size(); ++c) {
        const Vec3& x = state.grid.centres()[c];
        const double r = std::hypot(x.x(), x.y());
        const Vec3 eTheta(-x.y() / r, x.x() / r, 0.0);
        worst = std::max(worst, std::abs(state.velocity[c].dot(eTheta) - (A * r + B / r)));
        worstRadial = std::max(worstRadial, std::abs(state.velocity[c].dot(Vec3(x.x() / r, x.y() / r, 0.0))));
    }
    std::printf("Couette flow on an O-grid %dx%d, Re %.0f, t = %.1f: max |u_theta - exact| = %.4f, max |u_r| = %.2e "
                "(inner wall speed %.2f)\n",
                nTheta, nR, Re, state.time, worst, worstRadial, omega * r1);
    EXPECT_LT(worst, 0.015 * omega * r1);
    EXPECT_LT(worstRadial, 1e-3 * omega * r1);
}

TEST(FlowCases, StokesFirstProblemWithImplicitWallNormalViscosity) {
    // A plate started impulsively to U = 1 under fluid at rest: u = U erfc(y / (2 sqrt(nu t))).
    // First cell 1e-4 (the y+ ~ 1 spacing of Re 1e6): explicit diffusion would need dt < 5e-6;
    // here dt is 1e3-4e3 times that with the wall-normal term implicit (scheme option), and the
    // error at t = 1 falls at first order with dt (backward Euler) until the grid's own error
    // (about 5e-4 at 48 cells) shows.
    const double Re = 1000.0, tEnd = 1.0, h1 = 1e-4;
    const int nx = 4, ny = 48;
    auto wallNormal = [&](double b) {  // tanh stretching from h1 at the wall to y = 1
        double lo = 0.0, hi = 20.0;
        for (int it = 0; it < 200; ++it) {
            const double B = 0.5 * (lo + hi);
            (1.0 + std::tanh(B * (1.0 / ny - 1.0)) / std::tanh(B) > h1 ? lo : hi) = B;
        }
        return 1.0 + std::tanh(lo * (b - 1.0)) / std::tanh(lo);
    };
    std::printf("%10s %12s %14s %8s\n", "dt", "dt / limit", "max |u - exact|", "order");
    double previous = 0.0, finest = 1.0, coarseOrder = 0.0;
    for (const double dt : {0.02, 0.01, 0.005}) {
        FlowModel model = twoDimensionalModel(nx, ny, Re);
        model.scheme.implicitViscousDirection = 1;
        model.patches.push_back(patch(GridSide::iMin, std::make_shared<PeriodicBoundary>()));
        model.patches.push_back(patch(GridSide::iMax, std::make_shared<PeriodicBoundary>()));
        model.patches.push_back(patch(GridSide::jMin, std::make_shared<NoSlipWall>(0)));
        model.patches.push_back(patch(GridSide::jMax, std::make_shared<SlipWall>()));
        FlowSolver solver(model);
        FlowState state = makeFlowState(
            model, mappedGrid(nx, ny, 1, [&](double a, double b, double c) { return Vec3(0.1 * a, wallNormal(b), 0.1 * c); }),
            [](const Vec3&) { return Vec3::Zero(); });
        RigidBodyMotion plate;
        plate.velocity = Vec3(1.0, 0.0, 0.0);
        state.bodies = {plate};
        FlowModel explicitModel = model;
        explicitModel.scheme.implicitViscousDirection = -1;
        const double limit = FlowSolver(explicitModel).stableTimeStep(state);
        const int steps = int(std::lround(tEnd / dt));
        for (int n = 0; n < steps; ++n) solver.step(state, dt);
        double worst = 0.0;
        for (std::size_t c = 0; c < state.velocity.size(); ++c) {
            const double y = state.grid.centres()[c].y();
            worst = std::max(worst, std::abs(state.velocity[c].x() - std::erfc(y / (2.0 * std::sqrt(tEnd / Re)))));
        }
        const double order = previous > 0.0 ? observedOrder(previous, worst) : 0.0;
        if (dt == 0.01) coarseOrder = order;
        std::printf("%10.4f %12.0f %14.3e %8s\n", dt, dt / limit, worst,
                    previous > 0.0 ? std::to_string(order).substr(0, 5).c_str() : "-");
        EXPECT_GT(dt / limit, 500.0);
        previous = worst;
        finest = worst;
    }
    EXPECT_LT(finest, 1.5e-3);
    EXPECT_GT(coarseOrder, 0.8);
}

TEST(FlowCases, TwoImplicitViscousDirectionsDiffuseAProductSolution) {
    // u = erf(y / (2 sqrt(nu t))) (1 + A exp(-nu k^2 t) cos(k z)), a product of two solutions of
    // the diffusion equation: a no-slip wall at rest at y = 0 and a slip wall at z = 0 (k = 2 pi,
    // slip at z = 1 too), started from the exact field at t0 = 0.25 and compared at t0 + 1. Both
    // directions are graded to a first cell of 1e-4 at their low wall (the y+ ~ 1 wall spacing, and
    // the girth lines crowding to the waterline under a free surface), and both viscous terms are
    // implicit (implicitViscousDirection, then secondImplicitViscousDirection: a sequential
    // splitting): the step is 10^4 to 10^5 times the explicit limit left by either direction alone.
    // The change from halving dt falls at first order (the splitting's error included), and the
    // finest step is within the grid's own error of the exact solution.
    const double Re = 100.0, t0 = 0.25, duration = 1.0, h1 = 1e-4, A = 0.5, kz = 2.0 * M_PI;
    const int nx = 4, n = 40;
    auto graded = [&](double b) {  // tanh stretching from h1 at 0 to 1
        double lo = 0.0, hi = 20.0;
        for (int it = 0; it < 200; ++it) {
            const double B = 0.5 * (lo + hi);
            (1.0 + std::tanh(B * (1.0 / n - 1.0)) / std::tanh(B) > h1 ? lo : hi) = B;
        }
        return 1.0 + std::tanh(lo * (b - 1.0)) / std::tanh(lo);
    };
    const auto exact = [&](const Vec3& x, double t) {
        return std::erf(x.y() / (2.0 * std::sqrt(t / Re))) * (1.0 + A * std::exp(-kz * kz * t / Re) * std::cos(kz * x.z()));
    };
    std::printf("%10s %14s %14s %16s %16s %8s\n", "dt", "dt / limit y", "dt / limit z", "max |u - exact|",
                "max |u - u(2dt)|", "order");
    std::vector<Vec3> coarser;
    double previousChange = 0.0, lowestOrder = 10.0, finestError = 1.0;
    for (const double dt : {0.04, 0.02, 0.01, 0.005}) {
        FlowModel model;
        model.ni = nx, model.nj = n, model.nk = n;
        model.reynolds = Re;
        model.scheme.implicitViscousDirection = 1;
        model.scheme.secondImplicitViscousDirection = 2;
        model.patches.push_back(patch(GridSide::iMin, std::make_shared<PeriodicBoundary>()));
        model.patches.push_back(patch(GridSide::iMax, std::make_shared<PeriodicBoundary>()));
        model.patches.push_back(patch(GridSide::jMin, std::make_shared<NoSlipWall>(0)));
        model.patches.push_back(patch(GridSide::jMax, std::make_shared<SlipWall>()));
        model.patches.push_back(patch(GridSide::kMin, std::make_shared<SlipWall>()));
        model.patches.push_back(patch(GridSide::kMax, std::make_shared<SlipWall>()));
        FlowSolver solver(model);
        FlowState state = makeFlowState(
            model, mappedGrid(nx, n, n, [&](double a, double b, double c) { return Vec3(0.1 * a, graded(b), graded(c)); }),
            [&](const Vec3& x) { return Vec3(exact(x, t0), 0.0, 0.0); });
        state.bodies = {RigidBodyMotion{}};  // the wall at rest
        // The limits with only one of the two directions implicit.
        FlowModel yOnly = model, zOnly = model;
        yOnly.scheme.secondImplicitViscousDirection = -1;
        zOnly.scheme.implicitViscousDirection = 2;
        zOnly.scheme.secondImplicitViscousDirection = -1;
        const double limitY = FlowSolver(zOnly).stableTimeStep(state), limitZ = FlowSolver(yOnly).stableTimeStep(state);
        const int steps = int(std::lround(duration / dt));
        for (int s = 0; s < steps; ++s) solver.step(state, dt);
        double error = 0.0, change = 0.0;
        for (std::size_t c = 0; c < state.velocity.size(); ++c) {
            error = std::max(error, std::abs(state.velocity[c].x() - exact(state.grid.centres()[c], t0 + duration)));
            if (!coarser.empty()) change = std::max(change, (state.velocity[c] - coarser[c]).norm());
        }
        const double order = previousChange > 0.0 ? observedOrder(previousChange, change) : 0.0;
        if (previousChange > 0.0) lowestOrder = std::min(lowestOrder, order);
        std::printf("%10.4f %14.0f %14.0f %16.3e %16s %8s\n", dt, dt / limitY, dt / limitZ, error,
                    coarser.empty() ? "-" : std::to_string(change).substr(0, 8).c_str(),
                    previousChange > 0.0 ? std::to_string(order).substr(0, 5).c_str() : "-");
        EXPECT_GT(dt / limitY, 1e4);
        EXPECT_GT(dt / limitZ, 1e4);
        coarser = state.velocity;
        previousChange = change;
        finestError = error;
    }
    EXPECT_GT(lowestOrder, 0.8);
    EXPECT_LT(previousChange, 1e-2);  // the finest step's change
    EXPECT_LT(finestError, 1e-2);
}
