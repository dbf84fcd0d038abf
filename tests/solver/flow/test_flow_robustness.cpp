// Properties of the flow solver: moving rigid walls (Eqs. 4, 5, 8), thread-count independence,
// blow-up detection with the last good state kept, exact restart, and clear errors for
// incomplete boundary conditions.
#include <map>

#include <gtest/gtest.h>
#include <omp.h>

#include "FlowTestGrids.hpp"
#include "solver/flow/FlowSolver.hpp"

using namespace sailtank;
using namespace sailtank::flowtest;

namespace {

FlowModel closedBox(int n, double reynolds, int body) {
    FlowModel m;
    m.ni = m.nj = m.nk = n;
    m.reynolds = reynolds;
    for (int s = 0; s < 6; ++s) m.patches.push_back(patch(GridSide(s), std::make_shared<NoSlipWall>(body)));
    return m;
}

StructuredGrid distortedCube(int n, const Vec3& shift = Vec3::Zero()) {
    return mappedGrid(n, n, n, [&](double a, double b, double c) { return Vec3(distortedUnitCube(a, b, c) + shift); });
}

double maxDifference(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    double d = 0.0;
    for (std::size_t c = 0; c < a.size(); ++c) d = std::max(d, (a[c] - b[c]).cwiseAbs().maxCoeff());
    return d;
}

double maxDifference(const std::vector<double>& a, const std::vector<double>& b) {
    double d = 0.0;
    for (std::size_t c = 0; c < a.size(); ++c) d = std::max(d, std::abs(a[c] - b[c]));
    return d;
}

Vec3 swirl(const Vec3& x) {
    return Vec3(std::sin(3 * x.y()) * std::cos(2 * x.z()), std::sin(2 * x.z() + 1) * x.x(), std::cos(3 * x.x()) * x.y());
}

}  // namespace

TEST(FlowRobustness, AcceleratingRigidBoxCarriesTheFluidWithLinearPressure) {
    // A closed box translating with acceleration a: the fluid moves with it, u = v_G(t), and
    // the pressure balances the acceleration, grad P = -a (Eq. 8 on every wall).
    const int n = 8;
    const Vec3 a(0.6, -0.3, 0.2);
    FlowModel model = closedBox(n, 100.0, 0);
    model.scheme.pressureTolerance = 1e-13;  // a round-off property: solve the pressure fully
    FlowSolver solver(model);
    auto bodyAt = [&](double t) {
        RigidBodyMotion b;
        b.centreOfGravity = 0.5 * a * t * t + Vec3(0.5, 0.5, 0.5);
        b.velocity = a * t;
        b.acceleration = a;
        return b;
    };
    FlowState state = makeFlowState(model, distortedCube(n), [](const Vec3&) { return Vec3::Zero(); });
    state.bodies = {bodyAt(0.0)};
    const double dt = 0.05;
    for (int step = 0; step < 6; ++step) {
        const double t1 = state.time + dt;
        GridMotion next{distortedCube(n, 0.5 * a * t1 * t1), {bodyAt(t1)}};
        solver.step(state, dt, next);
    }
    const Vec3 v = a * state.time;
    double worstU = 0.0, worstGrad = 0.0;
    for (std::size_t c = 0; c < state.velocity.size(); ++c) worstU = std::max(worstU, (state.velocity[c] - v).norm());
    // P + a.x must be constant.
    double lo = 1e300, hi = -1e300;
    for (std::size_t c = 0; c < state.pressure.size(); ++c) {
        const double q = state.pressure[c] + a.dot(state.grid.centres()[c]);
        lo = std::min(lo, q);
        hi = std::max(hi, q);
    }
    worstGrad = hi - lo;
    std::printf("accelerating box (%d^3, moving distorted grid): max |u - v_G| = %.3e, spread of P + a.x = %.3e\n", n,
                worstU, worstGrad);
    EXPECT_LT(worstU, 1e-10);
    EXPECT_LT(worstGrad, 1e-9);
}

TEST(FlowRobustness, RotatingWallVelocityFollowsEquation4) {
    // A lid that is part of a body rotating about z: the dummy velocity of Eq. 5 makes the face
    // value exactly v_b = v_G + omega x (x_b - x_G) of Eq. 4.
    RigidBodyMotion body;
    body.centreOfGravity = Vec3(0.2, -0.1, 0.0);
    body.velocity = Vec3(0.3, 0.0, 0.0);
    body.angularVelocity = Vec3(0.0, 0.0, 0.7);
    NoSlipWall wall(0);
    std::vector<RigidBodyMotion> bodies{body};
    BoundaryFace face;
    face.centre = Vec3(1.0, 2.0, 0.5);
    face.area = Vec3(0.0, 0.0, 0.01);
    face.normal = Vec3(0.0, 0.0, 1.0);
    face.bodies = &bodies;
    const Vec3 u1(0.4, -0.2, 0.1);
    const VelocityGhost g = wall.velocityGhost(face);
    const Vec3 faceValue = 0.5 * (u1 + (g.weight * u1 + g.offset));
    const Vec3 vb = body.velocity + body.angularVelocity.cross(face.centre - body.centreOfGravity);
    std::printf("Eq. 4/5: face value (%.4f %.4f %.4f), v_b (%.4f %.4f %.4f)\n", faceValue.x(), faceValue.y(), faceValue.z(),
                vb.x(), vb.y(), vb.z());
    EXPECT_LT((faceValue - vb).norm(), 1e-15);
    // Eq. 8: dP/dn_b = -n_b . dv_b/dt with the centripetal acceleration of the rotation.
    const PressureGhost p = wall.pressureGhost(face, 0.02);
    const Vec3 acc = body.angularVelocity.cross(body.angularVelocity.cross(face.centre - body.centreOfGravity));
    EXPECT_NEAR(p.offset, -face.normal.dot(acc) * 0.02, 1e-15);
}

TEST(FlowRobustness, ResultsIndependentOfThreadCount) {
    const int n = 28;  // above the threshold where loops run on several threads
    FlowModel model = closedBox(n, 200.0, -1);
    model.patches[3] = patch(GridSide::jMax, std::make_shared<PrescribedPressure>(0.0));
    std::vector<std::vector<Vec3>> results;
    std::vector<std::vector<double>> pressures;
    for (int threads : {1, 2}) {
        omp_set_num_threads(threads);
        FlowSolver solver(model);
        FlowState state = makeFlowState(model, distortedCube(n), swirl);
        for (int step = 0; step < 3; ++step) solver.step(state, 0.01);
        results.push_back(state.velocity);
        pressures.push_back(state.pressure);
    }
    omp_set_num_threads(2);
    double dp = 0.0;
    for (std::size_t c = 0; c < pressures[0].size(); ++c) dp = std::max(dp, std::abs(pressures[0][c] - pressures[1][c]));
    const double du = maxDifference(results[0], results[1]);
    std::printf("1 vs 2 threads, %d^3 cells, 3 steps: max |du| = %.3e, max |dP| = %.3e\n", n, du, dp);
    EXPECT_LT(du, 1e-12);
    EXPECT_LT(dp, 1e-12);
}

TEST(FlowRobustness, BlowUpNamesStepCellAndQuantityAndKeepsLastGoodState) {
    const int n = 8;
    FlowModel model = closedBox(n, 100.0, -1);
    FlowSolver solver(model);
    FlowState state = makeFlowState(model, distortedCube(n), swirl);
    solver.step(state, 0.01);
    const FlowState good = state;
    const double huge = 50.0 * solver.stableTimeStep(state);
    try {
        solver.step(state, huge);
        FAIL() << "no blow-up detected at dt = " << huge;
    } catch (const FlowBlowUp& e) {
        std::printf("blow-up reported: %s\n", e.what());
        EXPECT_EQ(e.step, 2);
        EXPECT_FALSE(e.quantity.empty());
        EXPECT_GE(e.cell.i, 0);
        EXPECT_LT(e.cell.i, n);
    }
    EXPECT_EQ(state.step, good.step);
    EXPECT_EQ(maxDifference(state.velocity, good.velocity), 0.0);
    EXPECT_EQ(state.pressure, good.pressure);
}

TEST(FlowRobustness, RestartFromCopiedStateIsBitwiseIdentical) {
    const int n = 8;
    FlowModel model = closedBox(n, 100.0, -1);
    model.scheme.timeScheme = TimeScheme::AdamsBashforth2;
    FlowSolver solver(model);
    FlowState state = makeFlowState(model, distortedCube(n), swirl);
    for (int step = 0; step < 3; ++step) solver.step(state, 0.01);
    FlowState restarted = state;  // what a restart file holds
    for (int step = 0; step < 3; ++step) solver.step(state, 0.01);
    FlowSolver fresh(model);
    for (int step = 0; step < 3; ++step) fresh.step(restarted, 0.01);
    const double du = maxDifference(state.velocity, restarted.velocity);
    std::printf("restart after 3 AB2 steps, 3 more: max |du| = %.3e\n", du);
    EXPECT_EQ(du, 0.0);
    EXPECT_EQ(state.pressure, restarted.pressure);
}

TEST(FlowRobustness, VelocityGradientForTurbulenceModelsIsExactForLinearFields) {
    // The hook for the eddy-viscosity models: grad u of every cell, dummy cells from the
    // boundary conditions (inflow of the same linear field), exact for a linear field.
    const int n = 6;
    Mat3 A;
    A << 0.3, -1.2, 0.5, 0.7, 0.1, -0.4, 0.2, 0.9, -0.4;
    FlowModel model;
    model.ni = model.nj = model.nk = n;
    for (int s = 0; s < 6; ++s)
        model.patches.push_back(patch(GridSide(s), std::make_shared<Inflow>(Inflow::Profile([&](const Vec3& x, double) {
            return Vec3(A * x);
        }))));
    FlowSolver solver(model);
    const FlowState state = makeFlowState(model, distortedCube(n), [&](const Vec3& x) { return Vec3(A * x); });
    double worst = 0.0;
    for (const Mat3& g : solver.velocityGradient(state)) worst = std::max(worst, (g - A).cwiseAbs().maxCoeff());
    std::printf("velocity gradient of a linear field on a distorted grid: max error %.3e\n", worst);
    EXPECT_LT(worst, 1e-12);
}

TEST(FlowRobustness, MissingBoundaryConditionIsAClearError) {
    FlowModel model = closedBox(4, 100.0, -1);
    model.patches.pop_back();  // k-max left without a condition
    try {
        FlowSolver solver(model);
        FAIL() << "accepted a grid side without boundary condition";
    } catch (const std::invalid_argument& e) {
        std::printf("error: %s\n", e.what());
        EXPECT_NE(std::string(e.what()).find("k-max"), std::string::npos);
    }
    BoundaryPatch half = patch(GridSide::kMax, std::make_shared<PeriodicBoundary>());
    FlowModel bad = closedBox(4, 100.0, -1);
    bad.patches.back() = half;  // periodic on one side only
    EXPECT_THROW(FlowSolver{bad}, std::invalid_argument);
}

// A grid regenerated every step (the interior breathes, walls fixed): the pressure matrix
// changes every step.
StructuredGrid breathingGrid(int n, double t) {
    return mappedGrid(n, n, n, [&](double a, double b, double c) {
        const double bump = 0.04 * std::sin(4.0 * t) * std::sin(kPi * a) * std::sin(kPi * b) * std::sin(kPi * c);
        return Vec3(distortedUnitCube(a, b, c) + Vec3(bump, -bump, 0.5 * bump));
    });
}

FlowModel breathingBox(int n, int reuse) {
    FlowModel model = closedBox(n, 200.0, -1);
    model.patches[5] = patch(GridSide::kMax, std::make_shared<PrescribedPressure>(0.0));
    model.scheme.pressureTolerance = 1e-10;
    model.scheme.pressurePreconditionerReuse = reuse;
    return model;
}

TEST(FlowRobustness, KeptPressurePreconditionerOnMovingGridMatchesRebuiltOne) {
    // Keeping the AMG hierarchy of an earlier matrix (SchemeOptions::pressurePreconditionerReuse)
    // must give the flow of a hierarchy rebuilt every step to the pressure tolerance, in about as
    // many iterations, with far fewer set-ups.
    const int n = 16, steps = 12;
    const auto gridAt = [&](double t) { return breathingGrid(n, t); };
    std::vector<std::vector<Vec3>> velocity;
    std::vector<int> setups, iterations, worstIterations;
    for (const int reuse : {0, 8}) {
        const FlowModel model = breathingBox(n, reuse);
        FlowSolver solver(model);
        FlowState state = makeFlowState(model, gridAt(0.0), swirl);
        int total = 0, worst = 0;
        for (int s = 0; s < steps; ++s) {
            const StepReport r = solver.step(state, 0.01, GridMotion{gridAt(state.time + 0.01), {}});
            EXPECT_TRUE(r.pressure.converged) << "step " << s << ", reuse " << reuse;
            total += r.pressure.iterations;
            worst = std::max(worst, r.pressure.iterations);
        }
        velocity.push_back(state.velocity);
        setups.push_back(dynamic_cast<const HyprePressureSolver&>(solver.pressureSolver()).hierarchiesBuilt());
        iterations.push_back(total);
        worstIterations.push_back(worst);
        std::printf("hierarchy kept for up to %d matrices: %d set-ups in %d steps, %d iterations (at most %d a step)\n",
                    reuse, setups.back(), steps, total, worst);
    }
    const double du = maxDifference(velocity[0], velocity[1]);
    std::printf("max |u(kept) - u(rebuilt)| after %d steps = %.3e\n", steps, du);
    EXPECT_LT(du, 1e-8);
    EXPECT_EQ(setups[0], steps + 1);  // one for the first grid, one per new grid
    EXPECT_LE(setups[1], 3);
    EXPECT_LE(iterations[1], iterations[0] + iterations[0] / 4);
}

TEST(FlowRobustness, RunResumedFromARestartPointOfTheKeptPreconditionerIsBitwiseIdentical) {
    // With the hierarchy kept for 4 steps, the steps from step 4 on follow from the state at step
    // 4 alone (FlowSolver::restartPoint): a new solver resumed from a copy of it ends bit for bit
    // where the uninterrupted run does. Resumed from step 6, its first step builds a hierarchy
    // on step 7's matrix where the uninterrupted run kept step 5's: the same flow to the pressure
    // tolerance, not the same bits.
    const int n = 12, steps = 10, reuse = 4;
    const FlowModel model = breathingBox(n, reuse);
    const auto run = [&](FlowSolver& solver, FlowState& state, int until, std::map<int, FlowState>* kept) {
        while (state.step < until) {
            solver.step(state, 0.01, GridMotion{breathingGrid(n, state.time + 0.01), {}});
            if (kept) (*kept)[int(state.step)] = state;
        }
    };
    FlowSolver whole(model);
    FlowState reference = makeFlowState(model, breathingGrid(n, 0.0), swirl);
    std::map<int, FlowState> states;
    run(whole, reference, steps, &states);
    EXPECT_TRUE(whole.restartPoint(states.at(4).step));
    EXPECT_FALSE(whole.restartPoint(states.at(6).step));
    std::map<int, double> difference;
    for (const int from : {4, 6}) {
        FlowSolver resumed(model);
        FlowState state = states.at(from);
        run(resumed, state, steps, nullptr);
        difference[from] = std::max(maxDifference(state.velocity, reference.velocity),
                                    maxDifference(state.pressure, reference.pressure));
        std::printf("resumed from step %d: max |u, P - the uninterrupted run's| at step %d = %.3e\n", from, steps,
                    difference[from]);
    }
    EXPECT_EQ(difference[4], 0.0);
    EXPECT_GT(difference[6], 0.0);
    EXPECT_LT(difference[6], 1e-7);
}

// The implicit end layers (SchemeOptions::implicitEndLayers): a stream along i through a box
// whose first and last cells are `thin` times thinner than the rest, at the time step of the
// interior cells' Courant number 0.5, so that the end cells run far beyond their explicit limit.
// Explicit, the run blows up; with the end layers implicit it stays bounded, and its steady state
// is the explicit scheme's: the explicit run at the end cells' own stable step reaches the same
// flow.
TEST(FlowRobustness, ImplicitEndLayersRunBeyondTheirExplicitLimitToTheExplicitSteadyState) {
    const int ni = 16, n = 6;
    const double h = 1.0 / n, thin = 8.0, U = 1.0;
    StructuredGrid g(ni, n, n);
    // i nodes: a cell of h / thin at each end, h between.
    const auto x = [&](int i) { return i == 0 ? 0.0 : i == ni ? (ni - 2 + 2.0 / thin) * h : (i - 1 + 1.0 / thin) * h; };
    for (int k = 0; k <= n; ++k)
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= ni; ++i) {
                const double y = j * h, z = k * h;
                g.node(i, j, k) = Vec3(x(i), y + 0.02 * std::sin(2 * kPi * z), z + 0.02 * std::sin(kPi * y));
            }
    g.computeMetrics();
    const auto model = [&](int layers) {
        FlowModel m;
        m.ni = ni, m.nj = m.nk = n;
        m.reynolds = 200.0;
        m.scheme.implicitEndLayers = layers;
        m.patches.push_back(patch(GridSide::iMin, std::make_shared<Inflow>(Vec3(U, 0.0, 0.0))));
        m.patches.push_back(patch(GridSide::iMax, std::make_shared<Outflow>()));
        for (GridSide s : {GridSide::jMin, GridSide::jMax, GridSide::kMin, GridSide::kMax})
            m.patches.push_back(patch(s, std::make_shared<SlipWall>()));
        return m;
    };
    const auto initial = [&](const Vec3& p) { return Vec3(U, 0.0, 0.0) + 0.3 * swirl(p); };
    const double dt = 0.5 * h / U;  // Courant ~ 0.5 thin at the ends
    // Explicit at that step: a blow-up.
    {
        FlowSolver explicitFlow(model(0));
        FlowState s = makeFlowState(explicitFlow.model(), g, initial);
        long blewUp = -1;
        try {
            for (int step = 0; step < 400; ++step) explicitFlow.step(s, dt);
        } catch (const FlowBlowUp& e) {
            blewUp = e.step;
        }
        std::printf("explicit at dt %.4f (end cells' Courant ~%.1f): blew up in step %ld\n", dt, 0.5 * thin, blewUp);
        EXPECT_GT(blewUp, 0);
    }
    // Implicit end layers at that step, and explicit at the end cells' own limit, to t = 40.
    FlowSolver implicitFlow(model(1));
    FlowState a = makeFlowState(implicitFlow.model(), g, initial);
    double largest = 0.0;
    const double end = 40.0;
    while (a.time < end - 1e-9) {
        implicitFlow.step(a, std::min(dt, end - a.time));
        for (const Vec3& v : a.velocity) largest = std::max(largest, v.norm());
    }
    FlowSolver explicitFlow(model(0));
    FlowState b = makeFlowState(explicitFlow.model(), g, initial);
    while (b.time < end - 1e-9) explicitFlow.step(b, std::min(explicitFlow.stableTimeStep(b), end - b.time));
    const double change = maxDifference(a.velocity, b.velocity);
    std::printf("implicit end layers: %ld steps of %.4f, largest |u| %.3f; explicit at its stable step: %ld steps; "
                "the flows at t = %.0f differ by %.3e\n", a.step, dt, largest, b.step, end, change);
    EXPECT_LT(largest, 2.0 * U);
    EXPECT_LT(change, 1e-6);
}

// The implicit parts are a deferred correction: at one time step their steady state is the
// explicit scheme's, also where the flow has a pressure gradient. A developing channel flow (inlet,
// outlet, no-slip walls in j) has one everywhere; the end layers in i and the wall-normal lines in
// j are implicit. Without the lagged pressure gradient in their right-hand side their steady state
// would satisfy R = grad P - dt A grad P instead of R = grad P.
TEST(FlowRobustness, ImplicitPartsKeepTheExplicitSteadyStateUnderAPressureGradient) {
    const int ni = 16, nj = 10, nk = 3;
    const double U = 1.0, length = 2.0;
    // j nodes clustered at both walls (tanh), the wall cells about a fifth of the mean.
    const StructuredGrid g = mappedGrid(ni, nj, nk, [&](double a, double b, double c) {
        const double y = 0.5 * (1.0 + std::tanh(2.0 * (2.0 * b - 1.0)) / std::tanh(2.0));
        return Vec3(length * a + 0.03 * std::sin(kPi * b), y, 0.3 * c + 0.02 * std::sin(2 * kPi * a));
    });
    const auto model = [&](bool implicitParts) {
        FlowModel m;
        m.ni = ni, m.nj = nj, m.nk = nk;
        m.reynolds = 40.0;
        if (implicitParts) {
            m.scheme.implicitEndLayers = 1;
            m.scheme.implicitViscousDirection = 1;
        }
        m.patches.push_back(patch(GridSide::iMin, std::make_shared<Inflow>(Vec3(U, 0.0, 0.0))));
        m.patches.push_back(patch(GridSide::iMax, std::make_shared<Outflow>()));
        m.patches.push_back(patch(GridSide::jMin, std::make_shared<NoSlipWall>()));
        m.patches.push_back(patch(GridSide::jMax, std::make_shared<NoSlipWall>()));
        for (GridSide s : {GridSide::kMin, GridSide::kMax}) m.patches.push_back(patch(s, std::make_shared<SlipWall>()));
        return m;
    };
    FlowSolver explicitFlow(model(false)), implicitFlow(model(true));
    const auto initial = [&](const Vec3&) { return Vec3(U, 0.0, 0.0); };
    FlowState a = makeFlowState(explicitFlow.model(), g, initial);
    FlowState b = makeFlowState(implicitFlow.model(), g, initial);
    const double dt = 0.8 * explicitFlow.stableTimeStep(a);
    double change = 1.0;
    for (int step = 0; step < 40000 && change > 1e-10; ++step) {
        const std::vector<Vec3> beforeA = a.velocity, beforeB = b.velocity;
        explicitFlow.step(a, dt);
        implicitFlow.step(b, dt);
        change = std::max(maxDifference(beforeA, a.velocity), maxDifference(beforeB, b.velocity));
    }
    double pressureRange = 0.0;
    for (double p : a.pressure) pressureRange = std::max(pressureRange, std::abs(p - a.pressure.front()));
    double pressureDifference = 0.0;
    for (std::size_t q = 0; q < a.pressure.size(); ++q)
        pressureDifference = std::max(pressureDifference, std::abs((a.pressure[q] - a.pressure.front()) -
                                                                   (b.pressure[q] - b.pressure.front())));
    const double difference = maxDifference(a.velocity, b.velocity);
    std::printf("channel at dt %.4f, %ld steps (last change %.1e): pressure range %.3f; implicit parts against "
                "explicit: velocity differs by %.3e, pressure by %.3e\n",
                dt, a.step, change, pressureRange, difference, pressureDifference);
    EXPECT_LT(change, 1e-10);
    EXPECT_GT(pressureRange, 0.1);
    EXPECT_LT(difference, 1e-6);
    EXPECT_LT(pressureDifference, 1e-6);
}
