#pragma once
// Position and attitude of the boat: the hull-fixed -> ground-fixed transform E(X) of the paper
// (section "Surface modeling of the hull").
//
// Frames (both right-handed, SI):
//   ground-fixed x: along the tank, the direction of advance at zero heading; y: to port; z: up,
//                   z = 0 the still-water plane.
//   hull-fixed   X: forward (towards the bow); Y: to port; Z: up; origin where the hull file puts it.
// Angles, naval convention on these axes:
//   heel   phi   about X, positive = starboard side down;
//   trim   theta about Y, positive = bow down;
//   heading psi  about z, positive = bow turns to port (anticlockwise seen from above).
// The rotation is R = Rz(psi) Ry(theta) Rx(phi); x = R X + origin.
#include <Eigen/Dense>

namespace sailtank {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

struct Attitude {
    Vec3 origin{0.0, 0.0, 0.0};  // ground position of the hull-fixed origin [m]
    double heel_rad = 0.0;
    double trim_rad = 0.0;
    double heading_rad = 0.0;

    // Sinkage is positive downward: the hull origin at z = -sinkage.
    static Attitude fromHeelTrimSinkage(double heel_rad, double trim_rad, double sinkage_m,
                                        double heading_rad = 0.0);
    double sinkage() const { return -origin.z(); }

    Mat3 rotation() const;
    Vec3 toGround(const Vec3& X) const { return rotation() * X + origin; }
    Vec3 toHull(const Vec3& x) const { return rotation().transpose() * (x - origin); }
    Vec3 directionToGround(const Vec3& D) const { return rotation() * D; }
};

// A rotation in the same Euler convention (heel, trim, heading), for use without an origin.
Mat3 eulerRotation(double heel_rad, double trim_rad, double heading_rad);

constexpr double kPi = 3.14159265358979323846;
constexpr double degToRad(double deg) { return deg * kPi / 180.0; }
constexpr double radToDeg(double rad) { return rad * 180.0 / kPi; }

}  // namespace sailtank
