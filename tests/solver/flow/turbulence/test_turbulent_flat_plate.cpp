// The turbulent flat plate at Re 1e6 with the Baldwin-Lomax closure coupled to the flow solver
// (tests/solver/flow/TurbulentFlatPlate.hpp), on a coarse grid sized for CI: 40 x 32 cells, the
// first cell at y+ ~ 1, the wall-normal viscous term implicit so that the Courant limit sets the
// step (1300 steps to t = 3). bench/bench_flow_turbulent_plate runs the 70 x 56 grid at Re 1e6
// and 1e7.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/core/Scales.hpp"
#include "tests/solver/flow/FrictionLines.hpp"
#include "tests/solver/flow/TurbulentFlatPlate.hpp"
#include "tests/solver/flow/turbulence/ThinLayerFlatPlate.hpp"

using namespace sailtank;
using namespace sailtank::flowtest;

TEST(TurbulentFlatPlate, CoupledBaldwinLomaxFrictionAgainstITTC1957AtRe1e6) {
    TurbulentPlateSetup setup;
    setup.reynolds = 1e6;
    setup.plateCells = 30;
    setup.normalCells = 32;
    setup.endTime = 3.0;
    const TurbulentPlateResult r = runTurbulentFlatPlate(setup);
    printLocalFriction(r, setup.reynolds, 4);
    const double ittc = ittc1957Cf(setup.reynolds), lo = hughes1952(setup.reynolds), hi = schoenherr(setup.reynolds);
    const double thinLayer = marchFlatPlate(setup.reynolds, false).dragCoefficient;
    std::printf("Re %.0e, %d x %d cells, %d steps to t = %.1f (%.1f s), max nu_t / nu %.1f, first-cell y+ at x = 1: %.2f\n",
                setup.reynolds, setup.leadCells + setup.plateCells, setup.normalCells, r.steps, setup.endTime,
                r.seconds, r.maxEddyViscosityRatio, r.firstCellYPlus);
    std::printf("C_F %.5f (t - 1: %.5f); thin-layer march of the same model %.5f (ratio %.4f, tolerance 2%%)\n",
                r.frictionCoefficient, r.earlierCoefficient, thinLayer, r.frictionCoefficient / thinLayer);
    std::printf("ITTC-1957 %.5f (ratio %.4f, tolerance 12%%), Hughes %.5f, Schoenherr %.5f\n", ittc,
                r.frictionCoefficient / ittc, lo, hi);
    // The same closure, grid-converged by the thin-layer march (0.5 % between its two
    // resolutions): the coupled solver on this coarse grid is 1.0 % above it, on 70 x 56 cells
    // 1.0 %, on 130 x 80 cells 0.6 %, hence 2 %.
    EXPECT_NEAR(r.frictionCoefficient / thinLayer, 1.0, 0.02);
    // Against ITTC-1957: the grid-converged Baldwin-Lomax plate lies 10.0 % below it at Re 1e6
    // (the ITTC line, a model-ship correlation line, lies 6 % above the flat-plate line of
    // Schoenherr there; the model's plate lies between Hughes and Schoenherr), and the coarse grid
    // may move C_F by the 2 % above: 12 %. (The 70 x 56 grid of bench_flow_turbulent_plate gives
    // -9.2 %, its Re 1e7 run -5.1 %.)
    EXPECT_NEAR(r.frictionCoefficient / ittc, 1.0, 0.12);
    EXPECT_GT(r.frictionCoefficient, lo);
    EXPECT_LT(r.frictionCoefficient, hi);
    // Steady: the last time unit (2/3 of a flow-through of the 1.5 L long domain) changes C_F by
    // less than 0.5 %.
    EXPECT_NEAR(r.earlierCoefficient / r.frictionCoefficient, 1.0, 0.005);
    // The wall shear is taken from the first cell as u_1 / (Re y_1): the cell must lie in the
    // viscous sublayer.
    EXPECT_LT(r.firstCellYPlus, 2.0);
}
