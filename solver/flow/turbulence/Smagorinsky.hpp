#pragma once
// The Smagorinsky (1963) sub-grid-scale eddy viscosity with van Driest's wall damping, the
// paper's nu_t^SGS (section "Model of turbulence", after Eq. 11), non-dimensional (L, U):
//   nu_t = [C_s Delta (1 - exp(-y+/25))]^2 |S|,  |S| = sqrt(2 S_ij S_ij),
// Delta the minimum grid spacing of the control volume.
//
// C_s = 0.5, the value the paper states ("The Smagorinsky constant C_s is 0.5 in this
// calculation"). It is larger than the 0.1-0.2 of LES because Delta here is the smallest spacing,
// not the cube root of the volume: on a cell a x a x a/AR, C_s Delta_min = 0.5 AR^(-2/3) V^(1/3),
// i.e. 0.11 V^(1/3) at AR = 10, and the hull's cells are flatter than that near the wall.
#include "solver/core/Attitude.hpp"

namespace sailtank::turbulence {

struct SmagorinskyConstants {
    double cs = 0.5;
    double aPlus = 25.0;  // the paper's van Driest constant of the SGS damping
};

// |S| = sqrt(2 S_ij S_ij), S = (G + G^T)/2, from the velocity gradient G(r, c) = d u_r / d x_c.
double strainRateMagnitude(const Mat3& gradU);

// nu_t^SGS for filter width delta, strain rate magnitude |S| and wall distance y+ (infinity: no
// wall, no damping).
double smagorinskyViscosity(double delta, double strainRate, double yPlus,
                            const SmagorinskyConstants& c);

}  // namespace sailtank::turbulence
