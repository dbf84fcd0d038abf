#pragma once
// Sail forces from the apparent wind with the IMS / Hazen (1980) aerodynamic model as given by
// Larsson & Eliasson, "Principles of Yacht Design" (the IMS VPP sail coefficient tables):
//   per sail i: C_L,i(beta), C_Dp,i(beta) from the tables below (linear interpolation in beta,
//   the apparent wind angle), combined with areas A_i into C_L = sum C_L,i A_i / A_n;
//   flattening:  C_L -> flat C_L;
//   induced drag: C_Di = (flat C_L)^2 A_n / (pi h_eff^2), h_eff the effective rig height
//   (IMS: 1.1 (mast height above deck + freeboard) upwind);
//   reefing (ORC/IMS 'reef'): rig dimensions scale by `reef`, areas by reef^2.
// Here each sail's force acts at its own centre of effort with the apparent wind of that point
// (true wind with optional power-law gradient, minus the velocity of the point, Eq. 17), so the
// combined centre of effort follows from the moments; the induced drag is shared in proportion to
// each sail's lift. The wind is resolved in the heeled sail plane (hull X-Y): the component
// along the mast does not drive the sails.
#include <string>
#include <vector>

#include "solver/motion/RigidBody.hpp"

namespace sailtank {

struct Wind {
    double trueSpeed_mps = 0.0;       // at the reference height
    double fromDirection_rad = 0.0;   // ground direction the wind blows FROM (heading convention)
    double referenceHeight_m = 10.0;
    double gradientExponent = 0.0;    // V(z) = V_ref (z / z_ref)^a; 0 uniform, ~1/7 over sea

    // True wind angle for a boat heading (+ wind from port), and the wind for a given one.
    double trueWindAngle(double heading_rad) const;
    static Wind fromTrueWindAngle(double speed_mps, double twa_rad, double heading_rad);
    Vec3 velocityAt(double height_m) const;  // ground velocity of the air
};

struct ApparentWind {
    double speed_mps = 0.0;   // in the heeled sail plane
    double angle_rad = 0.0;   // from the bow, + from port
    Vec3 velocityBody = Vec3::Zero();  // air relative to the point, hull axes
};
ApparentWind apparentWind(const Wind& wind, const RigidBodyState& state, const MassProperties& mass,
                          const Vec3& hullPoint);

// Coefficients against apparent wind angle [deg], 0..180.
struct SailCoefficientTable {
    std::vector<double> angle_deg, lift, drag;
    double liftAt(double beta_deg) const;
    double dragAt(double beta_deg) const;
    // Larsson & Eliasson, Principles of Yacht Design, IMS (Hazen) mainsail and jib tables.
    static SailCoefficientTable imsMainsail();
    static SailCoefficientTable imsJib();
};

struct Sail {
    std::string name = "main";
    double area_m2 = 0.0;
    Vec3 centreOfEffort = Vec3::Zero();  // hull-fixed, full hoist
    SailCoefficientTable table{};
};

struct SailPlan {
    std::vector<Sail> sails;
    double deckHeight_m = 0.0;       // hull-fixed Z of the deck at the mast (reef scales above it)
    double effectiveRigHeight_m = 1.0;  // h_eff above the water, full hoist
    double flat = 1.0;               // 0 < flat <= 1
    double reef = 1.0;               // 0 < reef <= 1
    double airDensity = 1.225;

    double nominalArea() const;  // reefed
    Vec3 centreOfEffort(const Sail& s) const;  // reefed, hull-fixed
};

struct SailLoad {
    Wrench wrench;               // ground, about the CG
    double drive_n = 0.0;        // along hull X
    double sideForce_n = 0.0;    // along hull Y (+ to port)
    double heelingMoment_nm = 0.0;  // about hull X through the CG (+ heels to starboard)
    double yawingMoment_nm = 0.0;   // about ground z (+ bow to port)
    ApparentWind apparent;       // at the first sail's centre of effort
    double liftCoefficient = 0.0, dragCoefficient = 0.0;  // combined (Hazen)
};
SailLoad sailLoad(const SailPlan& plan, const Wind& wind, const RigidBodyState& state,
                  const MassProperties& mass);

// Checks the plan; throws std::invalid_argument naming the field and the expected value.
void validate(const SailPlan& plan);

}  // namespace sailtank
