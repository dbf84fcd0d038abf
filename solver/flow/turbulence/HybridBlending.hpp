#pragma once
// The hybrid eddy viscosity of the paper's Eq. 11 along the hull, with x the coordinate of a cell
// along the hull's longitudinal axis:
//   nu_t = 0                              upstream of the fore end point x_FP,
//   nu_t = nu_BL                          from x_FP to midship x_MID,
//   nu_t = b nu_BL + (1 - b) nu_SGS       from x_MID to the aft end point x_AP,
//   nu_t = nu_SGS                         downstream of x_AP (the wake),
// with b = sqrt(s(x) / s(x_MID)), s(x) the sectional area of the upright hull below the still
// water plane: b = 1 at midship and falls to 0 at x_AP, so the blend is continuous at both ends.
//
// The stations may increase either way along `axis` (the paper's x runs from FP to AP; the hull
// frame of solver/core/Attitude.hpp has x forward, where x_FP > x_MID > x_AP): "upstream" and
// "downstream" are decided by the order of x_FP and x_AP.
#include <functional>

#include "solver/core/Attitude.hpp"

namespace sailtank::turbulence {

enum class HybridRegion { Upstream, BaldwinLomax, Blend, Subgrid };

struct HullStations {
    double xFP = 0.5, xMID = 0.0, xAP = -0.5;
    // Unit vector along which the stations are measured: a cell's x is axis . centre.
    Vec3 axis{1.0, 0.0, 0.0};
    // s(x) at the same coordinate, in any unit (only the ratio to s(x_MID) enters).
    std::function<double(double)> sectionalArea;

    // Throws std::invalid_argument unless x_MID lies strictly between x_FP and x_AP, s is given
    // and s(x_MID) > 0.
    void validate() const;
    HybridRegion region(double x) const;
    // b(x) of Eq. 11: 1 ahead of midship, sqrt(s(x)/s(x_MID)) aft of it, 0 past x_AP. Clipped to
    // [0, 1] so that a hull whose largest section lies aft of midship never gets a negative SGS
    // weight.
    double blendFactor(double x) const;
    // Eq. 11 at x from the two models' values there.
    double eddyViscosity(double x, double nuBaldwinLomax, double nuSubgrid) const;
};

}  // namespace sailtank::turbulence
