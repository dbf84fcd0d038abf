#pragma once
// The hull surface in local cylindrical coordinates about a fictitious hull axis (paper Eq. 22):
//   X = ( Xs,  r(Xs, theta) cos(theta),  Za(Xs) - r(Xs, theta) sin(theta) )   (hull-fixed frame)
// The axis runs along X at Y = 0 and height Za(Xs) (a straight axis has Za constant; a curved one
// keeps every section star-shaped about it near overhanging ends). theta runs once round the
// section: -pi/2 deck centre, 0 port, pi/2 keel, pi starboard, 3pi/2 deck centre again, so one
// closed surface covers bottom, topsides and deck. r comes from the data points by second-order
// interpolation in Xs and theta.
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "solver/core/Attitude.hpp"

namespace sailtank {

// One hull section as a CAD program exports it: hull-fixed points from the sheer on one side,
// round the keel, to the sheer on the other, at (nearly) constant X.
struct SectionPoints {
    std::vector<Vec3> points;
};

// theta range of the closed parametrisation.
constexpr double kThetaDeckStart = -kPi / 2.0;
constexpr double kThetaDeckEnd = 3.0 * kPi / 2.0;
// Any angle mapped into [kThetaDeckStart, kThetaDeckEnd).
inline double wrapTheta(double theta) {
    double t = std::fmod(theta - kThetaDeckStart, 2.0 * kPi);
    if (t < 0.0) t += 2.0 * kPi;
    return kThetaDeckStart + t;
}

class HullSurface {
public:
    // From sections (any count >= 3, ordered by X). The deck closes each section between sheers.
    // The axis runs midway between keel and sheer of each section (smoothed), or at a given
    // constant height, which must see every section whole (star-shaped about it).
    static HullSurface fromSections(const std::vector<SectionPoints>& sections, std::string name,
                                    std::optional<double> axisHeight = std::nullopt);
    // Analytic Wigley hull y = (B/2)(1 - (2x/L)^2)(1 - (z/T)^2), -L/2 <= x <= L/2, -T <= z <= 0,
    // wall-sided above z = 0 up to the freeboard, flat deck; origin at midship on the design
    // waterline. r(Xs, theta) is evaluated exactly (closed-form ray/section intersection), with a
    // straight axis midway between keel and deck; the end sections are the stem and stern lines.
    static HullSurface wigley(double length, double beam, double draft, double freeboard);

    const std::string& name() const;

    double xsMin() const;  // aftmost and foremost axis stations [m]
    double xsMax() const;
    double axisHeight(double xs) const;            // Za(Xs)
    double radius(double xs, double theta) const;  // r(Xs, theta), Eq. 22
    Vec3 point(double xs, double theta) const;     // hull-fixed position
    Vec3 normal(double xs, double theta) const;    // hull-fixed outward unit normal
    // The deck-edge (sheer) angles of the section at xs: theta in [portSheer, starboardSheer] is
    // the hull shell, the rest is deck.
    double portSheerTheta(double xs) const;
    double starboardSheerTheta(double xs) const;
    // Whether hull-fixed point X is inside the closed hull.
    bool contains(const Vec3& X) const;
    // Whether r is the exact analytic surface (wigley) rather than interpolated tables.
    bool isAnalytic() const;

    struct Data;  // the interpolation tables, defined in HullSurface.cpp

private:
    std::shared_ptr<const Data> data_;
};

// A hull placed in the ground frame by an attitude: the paper's x = E(X(Xs, theta)).
struct PlacedHull {
    PlacedHull(const HullSurface* hull_, const Attitude& attitude_)
        : hull(hull_), attitude(attitude_), rotation(attitude_.rotation()) {}

    const HullSurface* hull = nullptr;
    Attitude attitude;
    Mat3 rotation;  // attitude.rotation(), once: the waterline search asks for ~1e5 points

    Vec3 point(double xs, double theta) const { return rotation * hull->point(xs, theta) + attitude.origin; }
    Vec3 normal(double xs, double theta) const { return rotation * hull->normal(xs, theta); }
    bool contains(const Vec3& x) const { return hull->contains(rotation.transpose() * (x - attitude.origin)); }
};

}  // namespace sailtank
