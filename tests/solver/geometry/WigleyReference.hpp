#pragma once
// The analytic Wigley hull for the geometry tests: half-breadth, residual of a point against the
// surface, sections sampled from it, and the exact integrals.
#include <algorithm>
#include <cmath>
#include <vector>

#include "solver/geometry/HullSurface.hpp"

namespace sailtank::testing {

struct WigleyReference {
    double L = 1.0, B = 0.1, T = 0.0625, F = 0.08;

    double halfBeam(double x) const {
        const double xi = 2.0 * x / L;
        return std::max(0.0, 0.5 * B * (1.0 - xi * xi));
    }
    // Half-breadth of the analytic surface at hull-fixed (x, z): lens below z = 0, wall above.
    double halfBreadth(double x, double z) const {
        const double zeta = std::min(z, 0.0) / T;
        return halfBeam(x) * std::max(0.0, 1.0 - zeta * zeta);
    }
    // Distance-like residual of a hull-fixed point from the closed analytic surface: the smallest
    // of the side residual |Y| - y(x, z) (an upper bound of the distance within the side's slope)
    // and the deck and keel plane distances where those faces apply.
    double residual(const Vec3& X) const {
        double side = std::abs(std::abs(X.y()) - halfBreadth(X.x(), X.z()));
        // The side surface's slope dy/dz bounds how far the normal distance is below |dY|.
        const double dz = std::abs(X.z() - F);
        if (std::abs(X.y()) <= halfBeam(X.x()) + 1e-15) side = std::min(side, dz);
        return side;
    }
    double volume(double waterline) const {  // below hull-fixed z = waterline <= 0
        const double z = waterline;
        return (2.0 * L * B / 3.0) * (z - z * z * z / (3.0 * T * T) + 2.0 * T / 3.0);
    }
    std::vector<SectionPoints> sections(int nx, int nGirth) const {
        std::vector<SectionPoints> out;
        for (int i = 0; i < nx; ++i) {
            // Cosine spacing: the sections crowd at the ends where the shape changes fastest.
            const double x = -0.5 * L * std::cos(kPi * i / (nx - 1));
            SectionPoints s;
            // Port sheer -> keel -> starboard sheer; wall points then the lens in z, uniform in angle.
            const int nSide = nGirth / 2;
            for (int k = 0; k <= nSide; ++k) {  // port: deck edge down to keel
                const double u = double(k) / nSide;  // 0 sheer .. 1 keel
                const double z = u < 0.3 ? F * (1.0 - u / 0.3) : -T * std::sin(0.5 * kPi * (u - 0.3) / 0.7);
                s.points.emplace_back(x, halfBreadth(x, z), z);
            }
            for (int k = nSide - 1; k >= 0; --k) {
                Vec3 p = s.points[k];
                s.points.emplace_back(x, -p.y(), p.z());
            }
            out.push_back(std::move(s));
        }
        return out;
    }
};

}  // namespace sailtank::testing
