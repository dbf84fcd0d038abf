#pragma once
// Hulls, free surfaces and attitudes shared by the O-O grid tests and the benchmark.
#include <cmath>
#include <string>
#include <vector>

#include "solver/geometry/HullSurface.hpp"
#include "solver/geometry/WaterlineSearch.hpp"
#include "solver/grid/OOGrid.hpp"

namespace sailtank::gridcases {

// Wigley model: L = 2 m, B/L = 0.1, T/L = 1/16, freeboard 0.1 L (the deck edge stays dry at 30 deg
// heel with 0.02 L sinkage and 0.01 L waves).
constexpr double kWigleyLength = 2.0;
inline HullSurface wigley() {
    return HullSurface::wigley(kWigleyLength, 0.1 * kWigleyLength, kWigleyLength / 16.0,
                               0.1 * kWigleyLength);
}

inline FreeSurfaceHeight flatSurface() {
    return [](double, double) { return 0.0; };
}

// A travelling oblique wave of amplitude 0.01 L and length 0.5 L at time t (one period per unit time).
inline FreeSurfaceHeight wavySurface(double length, double t = 0.0) {
    const double a = 0.01 * length, k = 2.0 * kPi / (0.5 * length);
    const double cx = std::cos(degToRad(30.0)), cy = std::sin(degToRad(30.0));
    return [=](double x, double y) { return a * std::cos(k * (cx * x + cy * y) - 2.0 * kPi * t); };
}

// Heel, trim in degrees, sinkage / L, leeway (the heading in a tank with the flow along x) in
// degrees.
inline Attitude attitude(double heel_deg, double trim_deg, double sinkageOverL, double leeway_deg,
                         double length) {
    return Attitude::fromHeelTrimSinkage(degToRad(heel_deg), degToRad(trim_deg),
                                         sinkageOverL * length, degToRad(leeway_deg));
}

// The volume nodes at h (VolumeSurfaceMap::AtNode, the default until session 7): the
// map the transfinite one is checked against (test_oo_grid's transfinite()).
inline OOGridOptions options(double length, int ni, int nj, int nk) {
    OOGridOptions o;
    o.volumeSurfaceMap = VolumeSurfaceMap::AtNode;
    o.referenceLength_m = length;
    o.ni = ni;
    o.nj = nj;
    o.nk = nk;
    return o;
}

}  // namespace sailtank::gridcases
