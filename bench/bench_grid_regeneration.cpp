// Regeneration time of the O-O grid (waterline search, surface, volume grid, metrics), fresh and
// in place (reusing the storage of the grid two steps back, as a time step does), and of the
// swept volumes between two successive grids, for the default 45k-cell grid and for 360k and
// 1.5M cells. Median of repeats, wall clock, all OpenMP threads.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "solver/geometry/HullSurface.hpp"
#include "solver/grid/OOGrid.hpp"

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

}  // namespace

int main() {
    // Wigley model, L = 2 m, heeled 20 deg in a travelling wave of amplitude 0.01 L.
    const double L = 2.0;
    const HullSurface hull = HullSurface::wigley(L, 0.1 * L, L / 16.0, 0.1 * L);
    auto wave = [L](double t) -> FreeSurfaceHeight {
        return [L, t](double x, double y) {
            return 0.01 * L * std::cos(2.0 * kPi / (0.5 * L) * (0.866 * x + 0.5 * y) - 2.0 * kPi * t);
        };
    };
    struct Size {
        int ni, nj, nk, repeats;
    };
    const Size sizes[] = {{60, 25, 30, 9}, {120, 50, 60, 5}, {200, 75, 100, 3}};
    std::printf("bench_grid_regeneration: Wigley L = 2 m, heel 20 deg, wave 0.01 L, %d threads\n",
                omp_get_max_threads());
    std::printf("%10s %14s %14s %16s %12s %14s\n", "cells", "grid", "fresh [ms]", "in place [ms]",
                "swept [ms]", "quality [ms]");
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
            tSwept.push_back(timeMs([&] { (void)gridMotion(previous.grid, next.grid, 0.01); }));
            tQuality.push_back(timeMs([&] { (void)measureGridQuality(next); }));
            std::swap(previous, next);
        }
        char grid[32];
        std::snprintf(grid, sizeof grid, "%dx%dx%d", s.ni, s.nj, s.nk);
        std::printf("%10zu %14s %14.1f %16.1f %12.1f %14.1f\n", previous.grid.cellCount(), grid,
                    median(tFresh), median(tInPlace), median(tSwept), median(tQuality));
        std::fflush(stdout);
    }
    return 0;
}
