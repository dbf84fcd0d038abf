#include "solver/tank/HullLoads.hpp"

#include "solver/core/Scales.hpp"

namespace sailtank {

HullLoads integrateHullLoads(const std::vector<HullFaceSample>& faces, double fn, const Vec3& cg) {
    HullLoads loads;
    const double gravityPotential = 1.0 / (fn * fn);
    for (const auto& f : faces) {
        // The static pressure p / (rho U^2) = P - z / Fn^2 (Eq. 14): buoyancy is in this integral.
        const Vec3 pressure = -(f.pressure - gravityPotential * f.centre.z()) * f.area;
        const Vec3 viscous = f.viscousTraction * f.area.norm();
        const Vec3 arm = f.centre - cg;
        loads.pressureForce += pressure;
        loads.viscousForce += viscous;
        loads.pressureMoment += arm.cross(pressure);
        loads.viscousMoment += arm.cross(viscous);
        loads.wettedArea += f.area.norm();
    }
    return loads;
}

double FrictionScaling::cfSimulation() const { return ittc1957Cf(reynoldsSimulation); }
double FrictionScaling::cfFullScale() const { return ittc1957Cf(reynoldsFullScale); }

HullLoads scaleFrictionToFullSize(const HullLoads& loads, const FrictionScaling& scaling) {
    HullLoads out = loads;
    out.viscousForce *= scaling.ratio();
    out.viscousMoment *= scaling.ratio();
    return out;
}

}  // namespace sailtank
