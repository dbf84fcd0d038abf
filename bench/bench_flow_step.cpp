// Cost of a full flow-solver time step (momentum predictor, pressure equation, projection) on a
// distorted box of walls with a prescribed-pressure top, and of the pressure solvers: hypre
// BoomerAMG against Eigen's preconditioned Krylov solvers. Prints a table.
//   bench_flow_step            45k and 360k cells
//   bench_flow_step --large    also 1.5M cells
//   bench_flow_step --eigen    also Eigen's solvers (slow on the large grids)
//   bench_flow_step --n 36 --tol 1e-8   one grid size, another pressure tolerance
//   bench_flow_step --moving [--reuse K]  a grid regenerated every step (interior breathing),
//                              the AMG hierarchy kept for up to K steps (SchemeOptions)
#include <omp.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "solver/flow/FlowSolver.hpp"

using namespace sailtank;

namespace {

// The interior breathes with time t (boundary nodes fixed): a grid regenerated every step, as the
// towing tank's, whose pressure matrix changes a little from step to step.
StructuredGrid distortedBox(int n, double t = 0.0) {
    StructuredGrid g(n, n, n);
    const double amplitude = 0.04 * (1.0 + 0.05 * std::sin(5.0 * t));
    for (int k = 0; k <= n; ++k)
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) {
                const double a = double(i) / n, b = double(j) / n, c = double(k) / n;
                const double s = amplitude * std::sin(2 * kPi * a) * std::sin(2 * kPi * b) * std::sin(2 * kPi * c);
                g.node(i, j, k) = Vec3(a + s, b + 0.05 * std::sin(kPi * a) - 0.5 * s, c + 0.7 * s);
            }
    g.computeMetrics();
    return g;
}

FlowModel boxModel(int n) {
    FlowModel m;
    m.ni = m.nj = m.nk = n;
    m.reynolds = 1000.0;
    for (int s = 0; s < 6; ++s) {
        BoundaryPatch p;
        p.side = GridSide(s);
        p.condition = std::make_shared<NoSlipWall>(s == 2 ? 0 : -1);
        m.patches.push_back(p);
    }
    m.patches[5].condition = std::make_shared<PrescribedPressure>(0.0);
    return m;
}

double processCpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

double median(std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
    return v[v.size() / 2];
}

struct Row {
    std::string solver;
    int n = 0;
    double secondsPerStep = 0.0;
    double cpuPerStep = 0.0;  // CPU seconds of all threads: the machine is shared
    double firstStep = 0.0;
    double iterations = 0.0;
    double momentum = 0.0, pressure = 0.0, projection = 0.0;  // seconds per step
};

Row run(int n, const char* which, int steps, double tolerance, bool moving, int reuse) {
    FlowModel model = boxModel(n);
    model.scheme.pressureTolerance = tolerance;
    model.scheme.pressurePreconditionerReuse = reuse;
    FlowSolver solver(model);
    if (std::strcmp(which, "eigen-diag") == 0)
        solver.setPressureSolver(std::make_unique<EigenPressureSolver>(model.scheme.pressureTolerance, 5000,
                                                                       EigenPressureSolver::Preconditioner::Diagonal));
    if (std::strcmp(which, "eigen-ilut") == 0)
        solver.setPressureSolver(std::make_unique<EigenPressureSolver>(model.scheme.pressureTolerance, 5000,
                                                                       EigenPressureSolver::Preconditioner::IncompleteLUT));
    FlowState state = makeFlowState(model, distortedBox(n), [](const Vec3& x) {
        return Vec3(std::sin(3 * x.y()) * std::cos(2 * x.z()), std::sin(2 * x.z() + 1) * x.x(), std::cos(3 * x.x()) * x.y());
    });
    RigidBodyMotion lid;
    lid.velocity = Vec3(1.0, 0.0, 0.0);
    state.bodies = {lid};
    const double dt = 0.5 * solver.stableTimeStep(state);
    using clock = std::chrono::steady_clock;
    Row row;
    row.n = n;
    auto t0 = clock::now();
    solver.step(state, dt);  // first step: metrics, matrix, solver set-up (the same on a moving grid)
    row.firstStep = std::chrono::duration<double>(clock::now() - t0).count();
    row.solver = solver.pressureSolver().name();
    // Medians over the steps: the machine is shared, a mean would carry the other jobs' spikes.
    std::vector<double> wall, cpu, iterations, momentum, pressure, projection;
    for (int s = 0; s < steps; ++s) {
        GridMotion next;
        if (moving) next = {distortedBox(n, state.time + dt), state.bodies};
        t0 = clock::now();
        const double cpu0 = processCpuSeconds();
        const StepReport r = moving ? solver.step(state, dt, next) : solver.step(state, dt);
        cpu.push_back(processCpuSeconds() - cpu0);
        wall.push_back(std::chrono::duration<double>(clock::now() - t0).count());
        iterations.push_back(r.pressure.iterations);
        momentum.push_back(r.momentumSeconds);
        pressure.push_back(r.pressureSeconds);
        projection.push_back(r.projectionSeconds);
    }
    row.secondsPerStep = median(wall);
    row.cpuPerStep = median(cpu);
    row.iterations = median(iterations);
    row.momentum = median(momentum);
    row.pressure = median(pressure);
    row.projection = median(projection);
    return row;
}

}  // namespace

int main(int argc, char** argv) {
    bool large = false, eigen = false, moving = false;
    int reuse = SchemeOptions{}.pressurePreconditionerReuse;
    int only = 0;
    double tolerance = SchemeOptions{}.pressureTolerance;
    for (int a = 1; a < argc; ++a) {
        large = large || std::strcmp(argv[a], "--large") == 0;
        eigen = eigen || std::strcmp(argv[a], "--eigen") == 0;
        if (std::strcmp(argv[a], "--n") == 0 && a + 1 < argc) only = std::atoi(argv[++a]);
        if (std::strcmp(argv[a], "--tol") == 0 && a + 1 < argc) tolerance = std::atof(argv[++a]);
        moving = moving || std::strcmp(argv[a], "--moving") == 0;
        if (std::strcmp(argv[a], "--reuse") == 0 && a + 1 < argc) reuse = std::atoi(argv[++a]);
    }
    std::vector<int> sizes{36, 71};  // 46,656 and 357,911 cells
    if (large) sizes.push_back(115);  // 1,520,875 cells
    if (only > 0) sizes = {only};
    std::printf("flow step benchmark, %d OpenMP threads, distorted box%s, walls + prescribed-pressure top, "
                "pressure tolerance %.1e, AMG hierarchy kept for up to %d steps\n",
                omp_get_max_threads(), moving ? " regenerated every step" : "", tolerance, reuse);
    // Medians over the timed steps; cell-steps per wall second and per CPU second of all threads
    // (on a shared machine the wall clock carries the other jobs).
    std::printf("%10s %-32s %10s %9s %10s %13s %13s %8s %9s %9s %9s\n", "cells", "pressure solver", "1st step s",
                "step s", "cpu s/step", "cell-steps/s", "per cpu-s", "p-iters", "moment s", "press s", "proj s");
    for (int n : sizes) {
        std::vector<const char*> solvers{"hypre"};
        if (eigen && n < 100) solvers.push_back("eigen-diag");
        if (eigen && n < 50) solvers.push_back("eigen-ilut");  // its set-up alone takes minutes beyond
        for (const char* which : solvers) {
            const Row r = run(n, which, n < 50 ? 15 : 3, tolerance, moving, reuse);
            const double cells = double(n) * n * n;
            std::printf("%10.0f %-32s %10.3f %9.4f %10.4f %13.3e %13.3e %8.1f %9.4f %9.4f %9.4f\n", cells,
                        r.solver.c_str(), r.firstStep, r.secondsPerStep, r.cpuPerStep, cells / r.secondsPerStep,
                        cells / r.cpuPerStep, r.iterations, r.momentum, r.pressure, r.projection);
            std::fflush(stdout);
        }
    }
    return 0;
}
