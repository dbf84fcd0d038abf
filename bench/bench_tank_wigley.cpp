// Benchmark: wall time of the steady towing run of the Wigley hull (L = 2 m, B/L = 0.1,
// T/L = 1/16) fixed at its rest attitude, Fn 0.316, until Ct changes by less than 0.5 % over one
// L/U. Prints the history every `print` steps, then Ct, Cf, Cp against ITTC-1957 and Michell,
// and where the convective Courant limit of the time step sits: the smallest limits with the
// shares of their cells' flux by face direction, and, with the pole layers explicit, the limit
// without the cells next to the bow and stern pole lines (docs/validation.md, "What sets dt on
// the finer grids").
//   bench_tank_wigley [ni nj nk [Re [Fn [maxSteps [historyCsv [firstCell/L [R/L [poleLayers [dtMax [reuse [turbulence]]]]]]]]]]]
//   (default 60 25 30 1e6 0.316 4000, no csv, first cell at y+ = 1, R = 3 L, the tank's
//   defaults; poleLayers "N" sets TankModel::implicitPoleLayers to N and the surface's local-step
//   pole columns to N + 1 (1, the default; 0 both explicit), "N/M" the first to N, the second to
//   M; dtMax the tank's maxTimeStep in L/U; reuse the steps an AMG hierarchy serves
//   (SchemeOptions::pressurePreconditionerReuse, 0: one per step); turbulence laminar (the tank's
//   default), baldwin_lomax, smagorinsky or hybrid (the validation runs' Eq. 11 blend); "-" for a
//   default)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <omp.h>
#include <string>
#include <vector>

#include "solver/flow/FlowSolver.hpp"
#include "solver/tank/FreeSurface.hpp"
#include "solver/tank/FreeSurfaceCoupling.hpp"
#include "solver/tank/MichellWaveResistance.hpp"
#include "solver/tank/TowingRun.hpp"

using namespace sailtank;

int run(const TankModel& m, double re, double fn, const TowingRunCriterion& criterion, const char* csvPath);
void printCourantLimits(const TowingTank& tank, const TankState& state);
void printSurfaceCourantLimits(const TowingTank& tank, const TankState& state);

int main(int argc, char** argv) {
    const double L = 2.0, B = 0.1 * L, T = L / 16.0;
    TankModel m;
    m.hull = HullSurface::wigley(L, B, T, 0.1 * L);
    m.grid.ni = argc > 3 ? std::atoi(argv[1]) : 60;
    m.grid.nj = argc > 3 ? std::atoi(argv[2]) : 25;
    m.grid.nk = argc > 3 ? std::atoi(argv[3]) : 30;
    const double re = argc > 4 ? std::atof(argv[4]) : 1e6;
    const double fn = argc > 5 ? std::atof(argv[5]) : 0.316;
    TowingRunCriterion criterion;
    criterion.maxSteps = argc > 6 ? std::atol(argv[6]) : 4000;
    m.scales.length_m = L;
    m.scales.speed_mps = fn * std::sqrt(m.scales.constants.gravity * L);
    // Re through the viscosity: the tank's Re is the scales' U L / nu.
    m.scales.constants.kinematic_viscosity = m.scales.speed_mps * L / re;
    // "-" keeps an argument's default.
    const auto given = [&](int n) { return argc > n && std::string(argv[n]) != "-"; };
    m.grid.firstCellHeight = given(8) ? std::atof(argv[8]) : firstCellHeightForYPlus(1.0, re);
    if (given(9)) m.grid.outerRadius = std::atof(argv[9]);
    if (given(10)) {
        // "N": N implicit pole layers and their cells' N + 1 node columns (none for 0); "N/M": N
        // implicit pole layers, M local-step columns.
        const std::string p = argv[10];
        const std::size_t slash = p.find('/');
        m.implicitPoleLayers = std::atoi(p.substr(0, slash).c_str());
        m.freeSurface.localStepPoleColumns = slash != std::string::npos ? std::atoi(p.c_str() + slash + 1)
                                             : m.implicitPoleLayers > 0 ? m.implicitPoleLayers + 1
                                                                        : 0;
    }
    if (given(11)) m.maxTimeStep = std::atof(argv[11]);
    if (given(12)) m.scheme.pressurePreconditionerReuse = std::atoi(argv[12]);
    if (given(13)) {
        const std::string t = argv[13];
        using turbulence::TurbulenceModel;
        if (t == "laminar") m.turbulence.model = TurbulenceModel::Laminar;
        else if (t == "baldwin_lomax") m.turbulence.model = TurbulenceModel::BaldwinLomax;
        else if (t == "smagorinsky") m.turbulence.model = TurbulenceModel::Smagorinsky;
        else if (t == "hybrid") m.turbulence.model = TurbulenceModel::Hybrid;
        else {
            std::fprintf(stderr, "bench_tank_wigley: turbulence (argument 13) must be laminar, baldwin_lomax, "
                                 "smagorinsky or hybrid, got %s\n", t.c_str());
            return 2;
        }
    }
    try {
        return run(m, re, fn, criterion, argc > 7 ? argv[7] : nullptr);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_tank_wigley: %s\n", e.what());
        return 1;
    }
}

int run(const TankModel& m, double re, double fn, const TowingRunCriterion& criterion, const char* csvPath) {
    const double L = m.scales.length_m, B = 0.1 * L, T = L / 16.0;
    TowingTank tank(m);
    TankState state = tank.initialState();
    std::ofstream csv;
    if (csvPath && *csvPath) {
        csv.open(csvPath);
        csv << towingHistoryHeader() << "\n";
    }
    const long print = std::max(1L, criterion.maxSteps / 40);
    const char* turbulenceNames[] = {"laminar", "baldwin_lomax", "smagorinsky", "hybrid"};
    std::printf("Wigley Fn %.3f Re %.3g, grid %dx%dx%d = %d cells, %s, %d threads\n", fn, re, m.grid.ni, m.grid.nj,
                m.grid.nk, m.grid.ni * m.grid.nj * m.grid.nk, turbulenceNames[int(m.turbulence.model)],
                omp_get_max_threads());
    std::printf("%6s %8s %10s %10s %10s %8s %10s %10s\n", "step", "t U/L", "Ct", "Cf", "Cp", "Courant", "max|h|/L",
                "s/step");
    TowingRunCallbacks cb;
    cb.history = [&](const TankHistoryRow& r) {
        if (csv) csv << towingHistoryLine(r) << "\n";
        const auto& s = r.report.seconds;
        if (r.step % print == 0)
            std::printf("%6ld %8.3f %10.5f %10.5f %10.5f %8.3f %10.3e %10.4f\n", r.step, r.time, r.report.forces.ct,
                        r.report.forces.cf, r.report.forces.cp, r.report.maxCourant, r.report.maxSurfaceHeight,
                        s.regenerateGrid + s.flowStep + s.updateFreeSurface + s.computeForces);
        if (r.step % print == 0) std::printf("       dt %.3e: %s\n", r.report.timeStep, r.report.timeStepLimit.c_str());
    };
    const auto start = std::chrono::steady_clock::now();
    const TowingRunResult r = runTowingTank(tank, state, criterion, cb);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double rho = m.scales.constants.water_density;
    const double U = m.scales.speed_mps;
    const double S = tank.computeForces(state).restWettedArea * L * L;
    const double cw = michellWaveResistanceWigley(L, B, T, U, rho) / (0.5 * rho * U * U * S);
    std::printf("%s after %ld steps, t = %.3f L/U, wall %.1f s (%.3f s/step)\n", r.stopReason.c_str(), r.steps,
                state.time, wall, wall / double(r.steps));
    std::printf("Ct %.5f  Cf %.5f (ITTC-1957 %.5f)  Cp %.5f (Michell Cw %.5f)  S = %.4f m^2\n", r.ct, r.cf,
                ittc1957Cf(re), r.cp, cw, S);
    std::printf("wave profile x/L, h/L starboard, h/L port:\n");
    for (const auto& p : waveProfile(state, L)) std::printf("%8.4f %10.5f %10.5f\n", p.x, p.starboard, p.port);
    printCourantLimits(tank, state);
    printSurfaceCourantLimits(tank, state);
    return 0;
}

// The convective limit C 2 V / sum |F - dV/dt| of each cell over its explicit faces (the flow
// solver's; the implicit wall-normal faces next to the hull left out), with the share of the flux
// through the i-, j- and k-faces.
void printCourantLimits(const TowingTank& tank, const TankState& state) {
    const FlowState& f = state.flow;
    const StructuredGrid& g = f.grid;
    const FlowSolver& flow = tank.flowSolver();
    struct Limit {
        double dt;
        std::array<double, 3> share;
        int i, j, k;
    };
    std::vector<Limit> limits;
    for (int k = 0; k < g.nk(); ++k)
        for (int j = 0; j < g.nj(); ++j)
            for (int i = 0; i < g.ni(); ++i) {
                if (flow.implicitEndCell(i)) continue;
                std::array<double, 3> flux{0.0, 0.0, 0.0};
                for (int d = 0; d < 3; ++d)
                    for (int e = 0; e < 2; ++e) {
                        std::array<int, 3> face{i, j, k};
                        face[d] += e;
                        if (!flow.explicitConvection(d, face[d])) continue;
                        const std::size_t fi = g.faceIndex(d, face[0], face[1], face[2]);
                        flux[d] += std::abs(f.faceFlux[d][fi] - (f.gridFlux[d].empty() ? 0.0 : f.gridFlux[d][fi]));
                    }
                const double total = flux[0] + flux[1] + flux[2];
                if (total <= 0.0) continue;
                const double V = g.volumes()[g.cellIndex(i, j, k)];
                limits.push_back({tank.model().scheme.courantNumber * 2.0 * V / total,
                                  {flux[0] / total, flux[1] / total, flux[2] / total}, i, j, k});
            }
    std::sort(limits.begin(), limits.end(), [](const Limit& a, const Limit& b) { return a.dt < b.dt; });
    const int poleLayers = tank.model().implicitPoleLayers;
    std::printf("convective Courant limits (%d implicit wall-normal faces, %d implicit pole layers), the smallest:\n",
                tank.implicitWallNormalConvectionFaces(), poleLayers);
    for (std::size_t n = 0; n < std::min<std::size_t>(10, limits.size()); ++n) {
        const Limit& l = limits[n];
        std::printf("  dt %.3e L/U  cell (%d, %d, %d)  flux shares i %.2f j %.2f k %.2f\n", l.dt, l.i, l.j, l.k,
                    l.share[0], l.share[1], l.share[2]);
    }
    if (poleLayers > 0) return;
    double away = std::numeric_limits<double>::infinity();
    for (const Limit& l : limits)
        if (l.i > 0 && l.i < g.ni() - 1) away = std::min(away, l.dt);
    std::printf("the limit without the pole rings i = 0 and i = ni - 1: dt %.3e L/U (%.2f x)\n", away,
                away / limits.front().dt);
}

// The free surface's limit C / (|c_a| + |c_b|) at the sheets' nodes (Eq. 9's explicit transport,
// as TowingTank::timeStepLimit takes it, the wall layer's rows left out): the smallest, and the
// smallest off the pole lines i = 0 and i = ni.
void printSurfaceCourantLimits(const TowingTank& tank, const TankState& state) {
    const FlowState& f = state.flow;
    const Vec3 carriage = f.bodies.empty() ? Vec3::Zero() : f.bodies.front().velocity;
    const double C = tank.model().scheme.courantNumber;
    struct Limit {
        double dt;
        const char* sheet;
        int i, k;
        double x, y;
    };
    std::vector<Limit> limits;
    for (GridSide side : {GridSide::jMin, GridSide::jMax}) {
        const FreeSurfaceSheet& sheet = side == GridSide::jMin ? state.starboard : state.port;
        const auto u = surfaceNodeVelocity(f.grid, side, f.velocity, f.faceFlux);
        const auto courant = surfaceCourantNumbers(sheet, u, std::vector<Vec3>(u.size(), carriage), 1.0,
                                                   wallLayerRows(sheet, tank.model().freeSurface.wallLayer));
        for (int b = 0; b <= sheet.nb; ++b)
            for (int a = 0; a <= sheet.na; ++a) {
                const std::size_t n = sheet.index(a, b);
                if (courant[n] > 0.0)
                    limits.push_back({C / courant[n], side == GridSide::jMin ? "starboard" : "port", b, a, sheet.x[n],
                                      sheet.y[n]});
            }
    }
    std::sort(limits.begin(), limits.end(), [](const Limit& a, const Limit& b) { return a.dt < b.dt; });
    std::printf("free-surface Courant limits, the smallest (sheet node i, k; x, y / L):\n");
    for (std::size_t n = 0; n < std::min<std::size_t>(8, limits.size()); ++n) {
        const Limit& l = limits[n];
        std::printf("  dt %.3e L/U  %s node (%d, %d) at (%.4f, %.4f)\n", l.dt, l.sheet, l.i, l.k, l.x, l.y);
    }
    const int ni = f.grid.ni();
    for (const Limit& l : limits)
        if (l.i > 0 && l.i < ni) {
            std::printf("the smallest off the pole lines: dt %.3e L/U, %s node (%d, %d) (%.2f x)\n", l.dt, l.sheet, l.i,
                        l.k, l.dt / limits.front().dt);
            break;
        }
}
