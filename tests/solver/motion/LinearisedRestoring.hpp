#pragma once
// Test fixture only: linearised hydrostatic restoring of a hull with given displacement,
// waterplane area and metacentric heights, standing in for the geometric Hydrostatics:
//   F_z = rho g (V0 - A_wp (z_G - z_G,eq)),   M = Rz(heading) (-rho g V0 GM_T sin(heel),
//                                                               -rho g V0 GM_L sin(trim), 0).
#include "solver/motion/HullForces.hpp"

namespace sailtank::testing {

class LinearisedRestoring final : public HydrostaticRestoring {
public:
    double volume_m3 = 1.0;
    double waterplaneArea_m2 = 1.0;
    double gmTransverse_m = 1.0;
    double gmLongitudinal_m = 10.0;
    double equilibriumHeight_m = 0.0;  // CG height at rest
    double rho = 1025.0, g = 9.80665;

    std::string name() const override { return "linearised restoring (GM, A_wp; test fixture)"; }
    Wrench restoring(const RigidBodyState& s, const MassProperties&) const override {
        const Vec3 e = eulerAngles(s.orientation);
        Wrench w;
        w.force.z() = rho * g * (volume_m3 - waterplaneArea_m2 * (s.position.z() - equilibriumHeight_m));
        const Vec3 mHeading(-rho * g * volume_m3 * gmTransverse_m * std::sin(e.x()),
                            -rho * g * volume_m3 * gmLongitudinal_m * std::sin(e.y()), 0.0);
        w.moment = Eigen::AngleAxisd(e.z(), Vec3::UnitZ()) * mHeading;
        return w;
    }
};

}  // namespace sailtank::testing
