#pragma once
// Test fixture: an IACC-like yacht (the paper's JN32/JN35 class; lines not public). Particulars
// from /work/shared/reference/README.md: LWL 17.8 m, 24.5 t with a ~19 t bulb, draft 4 m,
// mast ~35 m, main ~200 m^2 + genoa ~110 m^2. Inertias are estimates (bulb, hull shell, rig).
// Hull-fixed origin at midship on the design waterline.
#include <memory>

#include "LinearisedRestoring.hpp"
#include "solver/motion/SailingYacht.hpp"

namespace sailtank::testing {

constexpr double kIaccLwl = 17.8;
constexpr double kIaccMass = 24500.0;

inline MassProperties iaccMass() {
    MassProperties m;
    m.mass_kg = kIaccMass;
    // Roll: bulb 19 t ~1 m below the CG, hull shell, mast and rig up to 35 m: ~5e5 kg m^2.
    m.inertia_kgm2 = Vec3(5.0e5, 7.0e5, 2.8e5).asDiagonal();
    m.centreOfGravity = Vec3(-0.6, 0.0, -2.7);
    return m;
}

inline CanoeBody iaccCanoeBody() {
    CanoeBody h;
    h.lwl_m = kIaccLwl;
    h.bwl_m = 3.6;
    h.draft_m = 0.6;
    h.volume_m3 = 21.9;  // 24.5 t / 1025 less the fin and the lead bulb
    h.waterplaneArea_m2 = 44.0;
    h.wettedArea_m2 = 46.0;
    h.prismaticCoefficient = 0.55;
    h.lcbFraction = 0.53;
    h.lcfFraction = 0.56;
    h.resistanceCentre = Vec3(0.0, 0.0, -0.3);
    h.sideForceCentre = Vec3(3.0, 0.0, -0.3);  // forward: slender-body lift and Munk moment
    return h;
}

inline std::shared_ptr<LinearisedRestoring> iaccRestoring() {
    auto r = std::make_shared<LinearisedRestoring>();
    r->volume_m3 = kIaccMass / 1025.0;
    r->waterplaneArea_m2 = 44.0;
    r->gmTransverse_m = 3.2;
    r->gmLongitudinal_m = 40.0;
    r->equilibriumHeight_m = -2.7;
    return r;
}

inline Appendages iaccAppendages() {
    Appendages a;
    a.keel.name = "keel";
    a.keel.planform = {3.0, 1.1, 0.9, 0.0, 0.12, "NACA 0012"};
    a.keel.root = Vec3(0.0, 0.0, -0.6);
    a.keel.flapChordFraction = 0.25;  // trim tab
    LiftingSurface bulb;
    bulb.name = "bulb";
    bulb.planform = {0.6, 4.0, 4.0, 0.0, 0.15, "bulb (low-aspect body)"};
    bulb.root = Vec3(0.0, 0.0, -3.6);
    bulb.rootAgainstHull = false;
    bulb.stallAngle_rad = degToRad(25.0);
    bulb.profileDrag = 0.02;  // on its 2.4 m^2 planform: ~7 m^2 wetted at C_F 0.003, form 1.2
    a.bulb = bulb;
    a.rudder.name = "rudder";
    a.rudder.planform = {1.7, 0.75, 0.45, 0.0, 0.12, "NACA 0012"};
    a.rudder.root = Vec3(-7.0, 0.0, -0.35);
    a.rudder.rake_rad = degToRad(5.0);
    return a;
}

inline SailPlan iaccSails() {
    SailPlan p;
    p.sails = {{"main", 200.0, Vec3(-2.0, 0.0, 14.6), SailCoefficientTable::imsMainsail()},
               {"genoa", 110.0, Vec3(3.0, 0.0, 11.5), SailCoefficientTable::imsJib()}};
    p.deckHeight_m = 1.0;
    p.effectiveRigHeight_m = 1.1 * 35.0;
    return p;
}

inline YachtModel iaccModel(Procedure procedure) {
    YachtModel m;
    m.mass = iaccMass();
    m.appendages = iaccAppendages();
    m.sails = iaccSails();
    m.procedure = std::move(procedure);
    return m;
}

inline std::shared_ptr<FastHullModel> iaccFastHull() {
    return std::make_shared<FastHullModel>(iaccCanoeBody(), iaccMass(), iaccRestoring());
}

}  // namespace sailtank::testing
