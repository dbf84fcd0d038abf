#include "solver/core/Attitude.hpp"

namespace sailtank {

Mat3 eulerRotation(double heel, double trim, double heading) {
    const Mat3 rx = Eigen::AngleAxisd(heel, Vec3::UnitX()).toRotationMatrix();
    const Mat3 ry = Eigen::AngleAxisd(trim, Vec3::UnitY()).toRotationMatrix();
    const Mat3 rz = Eigen::AngleAxisd(heading, Vec3::UnitZ()).toRotationMatrix();
    return rz * ry * rx;
}

Mat3 Attitude::rotation() const { return eulerRotation(heel_rad, trim_rad, heading_rad); }

Attitude Attitude::fromHeelTrimSinkage(double heel, double trim, double sinkage, double heading) {
    Attitude a;
    a.heel_rad = heel;
    a.trim_rad = trim;
    a.heading_rad = heading;
    a.origin = Vec3(0.0, 0.0, -sinkage);
    return a;
}

}  // namespace sailtank
