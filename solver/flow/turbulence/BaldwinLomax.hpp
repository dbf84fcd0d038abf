#pragma once
// The Baldwin-Lomax (1978) algebraic eddy-viscosity model (the paper's nu_t^BL of Eq. 11) on one
// wall-normal grid line, incompressible and non-dimensional (L, U; kinematic viscosity 1/Re).
//
// Inner layer:  nu_i = l^2 |omega|,  l = kappa y (1 - exp(-y+/A+)).
// Outer layer:  nu_o = K C_cp F_wake F_kleb(y),
//               F(y) = y |omega| (1 - exp(-y+/A+)), F_max = F(y_max) its maximum on the line,
//               F_wake = min(y_max F_max, C_wk y_max U_dif^2 / F_max),
//               F_kleb(y) = 1 / (1 + 5.5 (C_kleb y / y_max)^6) (Klebanoff's intermittency),
//               U_dif = the largest speed relative to the wall on the line (zero at the wall).
// nu_t = nu_i from the wall out to the first sample where nu_i >= nu_o, nu_o from there on.
// As in the paper (section "Model of turbulence") there is no laminar treatment: the boundary
// layer is turbulent from x_FP on, so no small-nu_t cut-off is applied.
#include <cstddef>
#include <span>

#include "solver/core/Attitude.hpp"

namespace sailtank::turbulence {

struct BaldwinLomaxConstants {
    double kappa = 0.4;
    double aPlus = 26.0;
    double cCp = 1.6;
    double cKleb = 0.3;
    // Baldwin & Lomax's 0.25. It matters only where C_wk U_dif^2 < F_max^2, i.e. in wakes; on
    // the hull's attached boundary layer (x_FP..x_AP, the only place Eq. 11 uses BL) F_wake is
    // y_max F_max for any C_wk above ~0.05 (see the test), and the wake past x_AP is SGS.
    double cWk = 0.25;
    double k = 0.0168;
    // F_max is the first peak of F going out from the wall: the search stops once F has fallen
    // below this fraction of the running maximum (Degani & Schiff's 0.9), so that a far-field
    // vorticity (a free-surface wave, a neighbouring wake) is not taken for the boundary layer's
    // peak. 0 searches the whole line.
    double peakCutoff = 0.9;
};

// The outer scales the model found on the line, for diagnostics and tests.
struct BaldwinLomaxScales {
    double yMax = 0.0, fMax = 0.0, fWake = 0.0, uDif = 0.0;
    std::size_t crossover = 0;  // first sample given the outer value; the sample count if none
};

// Samples m = 0..n-1 of a line ordered outwards from the wall: wall distance y[m] > 0 increasing,
// vorticity magnitude |omega|[m], speed relative to the wall[m]; the wall's friction velocity
// uTau. Writes nu_t of each sample into nuT (size n).
BaldwinLomaxScales baldwinLomax(std::span<const double> y, std::span<const double> vorticity,
                                std::span<const double> speed, double uTau, double reynolds,
                                const BaldwinLomaxConstants& c, std::span<double> nuT);

// |omega| = |curl u| from the velocity gradient G(r, c) = d u_r / d x_c.
double vorticityMagnitude(const Mat3& gradU);

}  // namespace sailtank::turbulence
