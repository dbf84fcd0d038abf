#pragma once
// The Wigley model of the tank tests (L = 2 m, B/L = 0.1, T/L = 1/16, freeboard 0.1 L) and its
// coarse towing tank.
#include <cmath>

#include "solver/tank/TowingTank.hpp"

namespace sailtank::tanktest {

constexpr double kLength = 2.0;
inline HullSurface wigley() { return HullSurface::wigley(kLength, 0.1 * kLength, kLength / 16.0, 0.1 * kLength); }

inline TankModel coarseWigleyTank(const HullSurface& hull, double froude, double towSpeed, int ni = 24, int nj = 10,
                                  int nk = 12) {
    TankModel m;
    m.hull = hull;
    m.scales.length_m = kLength;
    m.scales.speed_mps = froude * std::sqrt(m.scales.constants.gravity * kLength);
    m.towSpeed = towSpeed;
    m.grid.ni = ni;
    m.grid.nj = nj;
    m.grid.nk = nk;
    m.grid.outerRadius = 2.0;
    m.grid.firstCellHeight = 5e-3;
    // Cosine station spacing, the grid's own: nothing flows, so the cells at the stem do not
    // limit the step (the tank's default spaces the end stations wider for towing).
    m.grid.waterline.endStationSpacing = 0.0;
    return m;
}

}  // namespace sailtank::tanktest
