// Regeneration time of the O-O grid (waterline search, surface, volume grid, metrics), fresh and
// in place (reusing the storage of the grid two steps back, as a time step does), and of the
// swept volumes between two successive grids, for the default 45k-cell grid and for 360k (and
// with --large 1.5M) cells; then the same against one flow step of the towing tank on the default
// grid and on 360k cells, in the same process: the headline is (regeneration + swept volumes) /
// flow step, which the grid issue wants below 5 % at both sizes; each with the volume nodes
// mapped by h at the node and by the transfinite interpolation (the default; OOGridOptions).
// Median of repeats, wall clock, all OpenMP threads.
//   bench_grid_regeneration            45k and 360k cells, then the tank at both
//   bench_grid_regeneration --large    also 1.5M cells
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "solver/geometry/HullSurface.hpp"
#include "solver/geometry/WaterlineSearch.hpp"
#include "solver/grid/OOGrid.hpp"
#include "solver/tank/TowingTank.hpp"

using namespace sailtank;

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

template <class F>
double timeMs(F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Wigley model, L = 2 m, B/L = 0.1, T/L = 1/16, freeboard 0.1 L.
constexpr double kLength = 2.0;
HullSurface wigley() { return HullSurface::wigley(kLength, 0.1 * kLength, kLength / 16.0, 0.1 * kLength); }

// The generator alone, heeled 20 deg in a travelling wave of amplitude 0.01 L.
void generatorTable(bool large) {
    const double L = kLength;
    const HullSurface hull = wigley();
    auto wave = [L](double t) -> FreeSurfaceHeight {
        return [L, t](double x, double y) {
            return 0.01 * L * std::cos(2.0 * kPi / (0.5 * L) * (0.866 * x + 0.5 * y) - 2.0 * kPi * t);
        };
    };
    struct Size {
        int ni, nj, nk, repeats;
    };
    std::vector<Size> sizes{{60, 25, 30, 9}, {120, 50, 60, 5}};
    if (large) sizes.push_back({200, 75, 100, 3});
    std::printf("generator: Wigley L = 2 m, heel 20 deg, wave 0.01 L, %d threads\n", omp_get_max_threads());
    std::printf("%10s %14s %14s %16s %12s %14s\n", "cells", "grid", "fresh [ms]", "in place [ms]", "swept [ms]",
                "quality [ms]");
    for (const Size& s : sizes) {
        OOGridOptions opt;
        opt.referenceLength_m = L;
        opt.ni = s.ni;
        opt.nj = s.nj;
        opt.nk = s.nk;
        const OOGridGenerator gen(hull, opt);
        std::vector<double> tFresh, tInPlace, tSwept, tQuality;
        OOGrid previous = gen.generate(Attitude::fromHeelTrimSinkage(degToRad(20.0), 0.0, 0.0), wave(0.0));
        OOGrid next = previous;
        for (int r = 1; r <= s.repeats; ++r) {
            const Attitude att = Attitude::fromHeelTrimSinkage(degToRad(20.0 + 0.3 * r), 0.0, 0.0);
            const double t = 0.01 * r;
            tFresh.push_back(timeMs([&] { (void)gen.generate(att, wave(t)); }));
            // The time-stepping path: regenerate into the older of two grids.
            tInPlace.push_back(timeMs([&] { gen.generate(att, wave(t), next); }));
            tSwept.push_back(timeMs([&] { (void)sweptVolumes(previous.grid, next.grid); }));
            tQuality.push_back(timeMs([&] { (void)measureGridQuality(next); }));
            std::swap(previous, next);
        }
        char grid[32];
        std::snprintf(grid, sizeof grid, "%dx%dx%d", s.ni, s.nj, s.nk);
        std::printf("%10zu %14s %14.1f %16.1f %12.1f %14.1f\n", previous.grid.cellCount(), grid, median(tFresh),
                    median(tInPlace), median(tSwept), median(tQuality));
        std::fflush(stdout);
    }
}

// The towing tank on the default grid (45k cells) and on 360k: the Wigley hull towed at Fn 0.316,
// Re 1e6 (first cell at y+ = 1), heeled 20 deg, over the first steps of the start-up (the free
// surface no longer flat). Per step: TowingTank's regenerateGrid and flowStep phases, and the swept volumes between
// the step's old and new grids (the call FlowSolver makes inside flowStep, timed on its own).
// Then where the regeneration goes, with a generator of the tank's options on the tank's free
// surface: the height field's set-up, the waterline search and the whole generation, and the
// number of free-surface heights h(x, y) one generation asks for.
void tankRatio(int cells, VolumeSurfaceMap map) {
    const double re = 1e6, fn = 0.316;
    TankModel m;
    m.hull = wigley();
    m.scales.length_m = kLength;
    m.scales.speed_mps = fn * std::sqrt(m.scales.constants.gravity * kLength);
    m.scales.constants.kinematic_viscosity = m.scales.speed_mps * kLength / re;
    m.grid.firstCellHeight = firstCellHeightForYPlus(1.0, re);
    m.attitude = Attitude::fromHeelTrimSinkage(degToRad(20.0), 0.0, 0.0);
    splitCellCount(cells, m.grid);
    m.grid.volumeSurfaceMap = map;
    TowingTank tank(m);
    TankState state = tank.initialState();
    const int warmUp = 3, repeats = 7;  // the first step sets up the pressure solver
    OOGridOptions gridOptions = tank.model().grid;  // referenceLength_m and nondimensional set by the tank
    const OOGridGenerator generator(m.hull, gridOptions);
    OOGrid grid;
    WaterlineOptions waterlineOptions = gridOptions.waterline;
    waterlineOptions.stations = gridOptions.ni + 1;  // as the generator does
    std::vector<double> tRegenerate, tSwept, tFlow, tHeightField, tWaterline, tGenerate;
    long heights = 0;
    for (int s = 0; s < warmUp + repeats; ++s) {
        const StructuredGrid before = state.flow.grid;
        const TankStepReport r = tank.step(state);
        const double swept = timeMs([&] { (void)sweptVolumes(before, state.flow.grid); });
        if (s < warmUp) continue;
        tRegenerate.push_back(1e3 * r.seconds.regenerateGrid);
        tFlow.push_back(1e3 * r.seconds.flowStep);
        tSwept.push_back(swept);
        FreeSurfaceHeight h;
        SurfaceHeightRange range;
        tHeightField.push_back(timeMs([&] { h = tank.surfaceHeight(state), range = tank.surfaceHeightRange(state); }));
        tWaterline.push_back(timeMs([&] { (void)WaterlineSearch(PlacedHull{&m.hull, state.attitude}, h, waterlineOptions, range).search(); }));
        tGenerate.push_back(timeMs([&] { generator.generate(state.attitude, h, grid, range); }));
        std::atomic<long> counted = 0;
        generator.generate(state.attitude, [&](double x, double y) { ++counted; return h(x, y); }, grid, range);
        heights = counted;
    }
    const double regenerate = median(tRegenerate), swept = median(tSwept), flow = median(tFlow);
    std::printf("towing tank: Wigley Fn %.3f Re %.0e heel 20 deg, grid %dx%dx%d = %zu cells, volume nodes "
                "mapped with %s, %d threads, median of %d steps after %d\n",
                fn, re, m.grid.ni, m.grid.nj, m.grid.nk, state.flow.grid.cellCount(),
                map == VolumeSurfaceMap::AtNode ? "h at the node" : "the transfinite interpolation",
                omp_get_max_threads(), repeats, warmUp);
    std::printf("  regenerateGrid %.1f ms + swept volumes %.1f ms = %.1f ms; flowStep %.1f ms\n", regenerate, swept,
                regenerate + swept, flow);
    std::printf("  (regeneration + swept volumes) / flow step = %.1f %% (target < 5 %%)\n",
                100.0 * (regenerate + swept) / flow);
    std::printf("  regeneration: height field set-up %.1f ms, waterline search %.1f ms, generation (with the "
                "search) %.1f ms; %ld evaluations of h(x, y)\n",
                median(tHeightField), median(tWaterline), median(tGenerate), heights);
}

}  // namespace

int main(int argc, char** argv) {
    bool large = false;
    for (int a = 1; a < argc; ++a) large = large || std::strcmp(argv[a], "--large") == 0;
    try {
        generatorTable(large);
        for (int cells : {45000, 360000})
            for (VolumeSurfaceMap map : {VolumeSurfaceMap::AtNode, VolumeSurfaceMap::Transfinite}) tankRatio(cells, map);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_grid_regeneration: %s\n", e.what());
        return 1;
    }
    return 0;
}
