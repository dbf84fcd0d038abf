// Validation (heavy, not a unit test): the turbulent flat plate with the Baldwin-Lomax closure
// coupled to the flow solver (tests/solver/flow/TurbulentFlatPlate.hpp), at the resolution of a
// y+ ~ 1 first cell and 60 cells along the plate. The plate's friction coefficient C_F is
// compared with the ITTC-1957 line (paper Eq. 16); exit status 1 when it is off by more than 10%.
//   bench_flow_turbulent_plate [--time T] [--peak-cutoff C] [--explicit] [--cells NX NY] [Re ...]
//     default Re 1e6 and 1e7, T 3, C 0 (F_max over the whole line, Baldwin & Lomax), the
//     wall-normal viscous term implicit (--explicit: the paper's fully explicit step)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "solver/core/Scales.hpp"
#include "tests/solver/flow/TurbulentFlatPlate.hpp"

using namespace sailtank;

int main(int argc, char** argv) {
    std::vector<double> reynolds;
    flowtest::TurbulentPlateSetup setup;
    for (int a = 1; a < argc; ++a) {
        const std::string arg = argv[a];
        if (arg == "--time" && a + 1 < argc) setup.endTime = std::atof(argv[++a]);
        else if (arg == "--peak-cutoff" && a + 1 < argc) setup.peakCutoff = std::atof(argv[++a]);
        else if (arg == "--explicit") setup.implicitWallNormal = false;
        else if (arg == "--cells" && a + 2 < argc) {
            setup.plateCells = std::atoi(argv[++a]);
            setup.normalCells = std::atoi(argv[++a]);
        } else reynolds.push_back(std::atof(argv[a]));
    }
    if (reynolds.empty()) reynolds = {1e6, 1e7};
    bool ok = true;
    std::printf("turbulent flat plate, Baldwin-Lomax from the leading edge (peak cut-off %.2f), wall-normal "
                "viscosity %s, against ITTC-1957\n",
                setup.peakCutoff, setup.implicitWallNormal ? "implicit" : "explicit");
    for (double re : reynolds) {
        setup.reynolds = re;
        const auto r = flowtest::runTurbulentFlatPlate(setup);
        flowtest::printLocalFriction(r, re);
        const double ittc = ittc1957Cf(re);
        const double error = (r.frictionCoefficient - ittc) / ittc;
        std::printf("  Re %.1e: %d x %d cells, %d steps to t = %.2f in %.1f s, max nu_t / nu = %.1f\n", re,
                    setup.leadCells + setup.plateCells, setup.normalCells, r.steps, setup.endTime, r.seconds,
                    r.maxEddyViscosityRatio);
        std::printf("  Re %.1e: C_F = %.5f (%.5f at t - 1), ITTC-1957 %.5f, error %+.1f%% (tolerance 10%%), "
                    "first-cell y+ at x = 1: %.2f\n",
                    re, r.frictionCoefficient, r.earlierCoefficient, ittc, 100.0 * error, r.firstCellYPlus);
        std::fflush(stdout);
        ok = ok && std::abs(error) < 0.10;
    }
    return ok ? 0 : 1;
}
