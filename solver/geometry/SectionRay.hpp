#pragma once
// A ray from the hull axis against one segment of a section outline, in the section's (Y, Z)
// plane: the geometric primitive behind r(Xs, theta) (Eq. 22) for section tables and mesh cuts.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace sailtank {

// Ray parameter t >= 0 where a + t d meets the segment [p, p + e], or -1 if it does not. A
// segment lying along the ray counts with its far end.
inline double rayHitsSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& d,
                             const Eigen::Vector2d& p, const Eigen::Vector2d& e) {
    const Eigen::Vector2d ap = p - a;
    const double den = d.x() * e.y() - d.y() * e.x();
    const double scale = std::max(e.norm() + ap.norm(), 1e-300);
    if (std::abs(den) <= 1e-14 * scale) {
        if (std::abs(d.x() * ap.y() - d.y() * ap.x()) <= 1e-12 * scale)
            return std::max({-1.0, ap.dot(d), (ap + e).dot(d)});
        return -1.0;
    }
    const double t = (ap.x() * e.y() - ap.y() * e.x()) / den;
    const double u = (ap.x() * d.y() - ap.y() * d.x()) / den;
    return (t >= 0.0 && u >= -1e-12 && u <= 1.0 + 1e-12) ? t : -1.0;
}

// Direction of the ray at angle theta of Eq. 22: Y = r cos(theta), Z = Za - r sin(theta).
inline Eigen::Vector2d rayDirection(double theta) {
    return Eigen::Vector2d(std::cos(theta), -std::sin(theta));
}

}  // namespace sailtank
