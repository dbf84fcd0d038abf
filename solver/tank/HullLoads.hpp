#pragma once
// Hull forces and moments from the flow solution (paper Eqs. 14, 15) and the friction scaling to
// full size (Eq. 16). Non-dimensional (L, U, rho) like the flow solver: forces on rho U^2 L^2,
// moments on rho U^2 L^3.
#include <vector>

#include "solver/core/Attitude.hpp"

namespace sailtank {

// One face of the wetted hull surface as the flow solver sees it.
struct HullFaceSample {
    Vec3 centre = Vec3::Zero();    // x / L, ground frame
    Vec3 area = Vec3::Zero();      // area vector / L^2, pointing out of the hull into the water
    double pressure = 0.0;         // kinematic pressure P (gravity folded in: P = 0 in still water)
    Vec3 viscousTraction = Vec3::Zero();  // D . n on the face (the fluid's shear on the hull)
};

struct HullLoads {
    Vec3 pressureForce = Vec3::Zero();   // -Int (P - z/Fn^2) dS: includes buoyancy and added mass
    Vec3 viscousForce = Vec3::Zero();    // Int D . dS
    Vec3 pressureMoment = Vec3::Zero();  // about the CG
    Vec3 viscousMoment = Vec3::Zero();
    double wettedArea = 0.0;

    Vec3 force() const { return pressureForce + viscousForce; }
    Vec3 moment() const { return pressureMoment + viscousMoment; }
};

// Eqs. 14-15 without the hull's own weight (the rigid-body equations add gravity once, for the whole
// boat): surface integrals over the wetted faces, moments about centreOfGravity (x / L).
HullLoads integrateHullLoads(const std::vector<HullFaceSample>& faces, double froudeNumber,
                             const Vec3& centreOfGravity);

// Eq. 16: the viscous part scaled from the simulation's Reynolds number to the full-size boat's by
// the ratio of ITTC-1957 friction coefficients; the pressure part is kept as computed.
struct FrictionScaling {
    double reynoldsSimulation = 1e6;
    double reynoldsFullScale = 1e8;
    double cfSimulation() const;
    double cfFullScale() const;
    double ratio() const { return cfFullScale() / cfSimulation(); }
};
HullLoads scaleFrictionToFullSize(const HullLoads& loads, const FrictionScaling& scaling);

}  // namespace sailtank
