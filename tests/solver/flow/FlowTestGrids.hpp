#pragma once
// Grids and model set-ups shared by the flow solver tests.
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>

#include "solver/flow/FlowModel.hpp"
#include "solver/grid/StructuredGrid.hpp"

namespace sailtank::flowtest {


// Nodes x(xi, eta, zeta) for xi, eta, zeta in [0, 1].
inline StructuredGrid mappedGrid(int ni, int nj, int nk, const std::function<Vec3(double, double, double)>& map) {
    StructuredGrid g(ni, nj, nk);
    for (int k = 0; k <= nk; ++k)
        for (int j = 0; j <= nj; ++j)
            for (int i = 0; i <= ni; ++i) g.node(i, j, k) = map(double(i) / ni, double(j) / nj, double(k) / nk);
    g.computeMetrics();
    return g;
}

inline StructuredGrid boxGrid(int ni, int nj, int nk, const Vec3& lo, const Vec3& hi) {
    return mappedGrid(ni, nj, nk, [&](double a, double b, double c) {
        return Vec3(lo.x() + a * (hi.x() - lo.x()), lo.y() + b * (hi.y() - lo.y()), lo.z() + c * (hi.z() - lo.z()));
    });
}

// A smooth, strongly non-orthogonal map of the unit cube with curved boundaries.
inline Vec3 distortedUnitCube(double a, double b, double c, double amplitude = 0.06) {
    return Vec3(a + amplitude * std::sin(2 * kPi * b + 0.5) * std::cos(kPi * c),
                b + 0.8 * amplitude * std::sin(2 * kPi * a + 0.3) * std::cos(kPi * c),
                c + 0.5 * amplitude * std::sin(2 * kPi * a) * std::sin(2 * kPi * b) + 0.1 * a);
}

inline BoundaryPatch patch(GridSide side, std::shared_ptr<const BoundaryCondition> bc) {
    BoundaryPatch p;
    p.side = side;
    p.condition = std::move(bc);
    return p;
}

inline double observedOrder(double eCoarse, double eFine, double ratio = 2.0) {
    return std::log(eCoarse / eFine) / std::log(ratio);
}

}  // namespace sailtank::flowtest
