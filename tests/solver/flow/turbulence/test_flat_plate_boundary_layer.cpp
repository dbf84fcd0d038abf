// Skin friction of a flat plate, turbulent from the leading edge as the paper assumes from x_FP,
// with the Baldwin-Lomax closure: the thin-layer (boundary-layer) equations
//   u du/dx + v du/dy = d/dy[(1/Re + nu_t) du/dy],  du/dx + dv/dy = 0,
// marched implicitly in x from x = 1e-5 L, with nu_t from baldwinLomax() and the friction velocity
// from frictionVelocity() at every station, as the flow solver calls them. Compared:
//  - local c_f with the Coles-Fernholz relation c_f = 2 [ln(Re_theta)/0.384 + 4.127]^-2 at the
//    same Re_theta >= 2000 (the model's equilibrium layer, free of the leading-edge history);
//  - the plate's C_F = 2 theta(L) with the flat-plate friction lines: between Hughes (1952),
//    0.066/(log10 Re - 2.03)^2, and Schoenherr (1932), 0.242/sqrt(C_F) = log10(Re C_F);
//  - C_F with the ITTC-1957 line at Re 1e7 (within 10 %). At Re 1e6 the ITTC line, a model-ship
//    correlation line made steeper than the flat-plate lines at low Re, lies 6 % above Schoenherr;
//    the ratio is printed there, not asserted (see the report);
//  - the momentum balance: int_0^L c_f dx = 2 theta(L).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "solver/core/Scales.hpp"
#include "solver/flow/turbulence/EddyViscosity.hpp"
#include "tests/solver/flow/FrictionLines.hpp"
#include "tests/solver/flow/turbulence/ThinLayerFlatPlate.hpp"

using namespace sailtank;
using namespace sailtank::turbulence;
using namespace sailtank::flowtest;

TEST(FlatPlateBaldwinLomax, SkinFrictionAgainstFlatPlateLines) {
    for (double re : {1e6, 1e7}) {
        std::printf("\nRe = %.0e, turbulent from the leading edge\n", re);
        const FlatPlateResult r = marchFlatPlate(re, true);
        const double ittc = ittc1957Cf(re), lo = hughes1952(re), hi = schoenherr(re);
        std::printf("C_F = 2 theta(L) %.5e, int c_f dx %.5e; y1+ at L %.2f\n", r.dragCoefficient,
                    r.integratedFriction, r.firstCellYPlus);
        std::printf("Hughes %.5e (ratio %.4f), Schoenherr %.5e (ratio %.4f), ITTC-1957 %.5e (ratio %.4f)\n",
                    lo, r.dragCoefficient / lo, hi, r.dragCoefficient / hi, ittc, r.dragCoefficient / ittc);
        std::printf("local c_f vs Coles-Fernholz at Re_theta >= 2000: worst deviation %.4f\n",
                    r.worstColesFernholz);
        EXPECT_GT(r.dragCoefficient, lo);
        EXPECT_LT(r.dragCoefficient, hi);
        if (re >= 1e7) {
            EXPECT_NEAR(r.dragCoefficient / ittc, 1.0, 0.10);
        }
        EXPECT_LT(r.worstColesFernholz, 0.03);
        EXPECT_NEAR(r.integratedFriction / r.dragCoefficient, 1.0, 0.01);
        // The discretisation is converged: twice coarser in y and in x changes C_F by < 0.5 %.
        const FlatPlateResult coarse = marchFlatPlate(re, false, 1.0816, 1500);
        std::printf("coarse (8 %% growth, 1500 stations) C_F %.5e, change %.2e\n", coarse.dragCoefficient,
                    coarse.dragCoefficient / r.dragCoefficient - 1.0);
        EXPECT_NEAR(coarse.dragCoefficient / r.dragCoefficient, 1.0, 0.005);
    }
}
