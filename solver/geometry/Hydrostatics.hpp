#pragma once
// Hydrostatics of a hull at any attitude in a flat free surface z = 0 (ground frame), SI units.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "solver/geometry/HullSurface.hpp"

namespace sailtank {

struct HydrostaticResult {
    double volume_m3 = 0.0;
    double displacement_kg = 0.0;
    Vec3 centreOfBuoyancy = Vec3::Zero();   // ground frame [m]
    double lcb_m = 0.0;                     // hull-fixed X of the centre of buoyancy
    double vcb_m = 0.0;                     // hull-fixed Z of the centre of buoyancy
    double waterplaneArea_m2 = 0.0;
    Vec3 waterplaneCentroid = Vec3::Zero(); // ground frame, z = 0
    double wettedArea_m2 = 0.0;             // the Eq. 22 surface below z = 0 (end faces, if a
                                            // hull file has any, are not part of it)
    double lwl_m = 0.0;
    double bwl_m = 0.0;
    double gmTransverse_m = 0.0;            // BM_T + KB - KG, with the CG given to compute()
    double gmLongitudinal_m = 0.0;
};

struct HydrostaticsOptions {
    double waterDensity = 1025.0;
    int stations = 201;    // integration resolution along the hull
    int girthPoints = 241; // and round each section
};

struct EquilibriumResult {
    double sinkage_m = 0.0;
    double trim_rad = 0.0;
    double heel_rad = 0.0;
    bool converged = false;
    int iterations = 0;
    std::string message;  // why it failed, if it did
};

class Hydrostatics {
public:
    explicit Hydrostatics(const HullSurface& hull, HydrostaticsOptions options = {});

    // centreOfGravity in hull-fixed coordinates, for GM.
    HydrostaticResult compute(const Attitude& attitude, const Vec3& centreOfGravity) const;
    // Righting arm GZ [m] at each heel angle (free in sinkage and trim so that the displaced mass
    // equals `mass_kg` with the longitudinal centres aligned), CG hull-fixed.
    std::vector<double> gzCurve(const std::vector<double>& heel_rad, double mass_kg,
                                const Vec3& centreOfGravity) const;
    // Volume of the whole closed hull [m^3].
    double totalVolume() const;
    // As solveEquilibrium, with this hull and these options.
    EquilibriumResult equilibrium(double mass_kg, const Vec3& centreOfGravity,
                                  double heelingMoment_nm = 0.0,
                                  std::optional<double> fixedHeel_rad = std::nullopt) const;

private:
    // Volume and CB; with surfaceTerms also waterplane, wetted area and GM.
    HydrostaticResult integrate(const Attitude& attitude, const Vec3& cg, bool surfaceTerms) const;
    std::pair<double, double> wettedRange(const Attitude& attitude) const;
    bool stationWet(const Attitude& attitude, double xs) const;
    Vec3 waterlineCrossing(const Attitude& attitude, double xs, int k, bool kWet) const;
    // Newton on (sinkage, trim[, heel]) from `start` (sinkage, trim), or from the upright float.
    EquilibriumResult balance(double mass_kg, const Vec3& cg, double heelingMoment_nm,
                              std::optional<double> fixedHeel_rad,
                              std::optional<Eigen::Vector2d> start) const;
    double girthTheta(int k) const;

    const HullSurface* hull_;
    HydrostaticsOptions options_;
};

// Free-floating equilibrium by Newton iteration: sinkage and trim (and heel, unless fixed) such
// that buoyancy balances weight and the moments about the CG vanish, with an optional external
// heeling moment [N m] about the ground x axis.
EquilibriumResult solveEquilibrium(const HullSurface& hull, double mass_kg,
                                   const Vec3& centreOfGravity, double heelingMoment_nm = 0.0,
                                   std::optional<double> fixedHeel_rad = std::nullopt,
                                   HydrostaticsOptions options = {});

}  // namespace sailtank
