#pragma once
// Reference scales: the one place where SI quantities become the flow solver's non-dimensional
// (L, U) ones and back. Inside the flow solver lengths are x/L, velocities u/U, time t U/L and
// the kinematic pressure P = p/(rho U^2) + z/Fn^2 (paper Eq. 3, with z up): gravity folded into P,
// so P = 0 in still water and P = h/Fn^2 on the free surface (Eq. 10), p = rho U^2 (P - z/Fn^2).
#include <cmath>

namespace sailtank {

struct PhysicalConstants {
    double water_density = 1025.0;          // kg/m^3, sea water (ITTC 15 C: 1025.9)
    double kinematic_viscosity = 1.1892e-6;  // m^2/s, sea water at 15 C (ITTC 7.5-02-01-03)
    double air_density = 1.225;             // kg/m^3
    double gravity = 9.80665;               // m/s^2
};

struct ReferenceScales {
    double length_m = 1.0;   // L: the waterline length the session names
    double speed_mps = 1.0;  // U
    PhysicalConstants constants{};

    double froudeNumber() const { return speed_mps / std::sqrt(constants.gravity * length_m); }
    double reynoldsNumber() const { return speed_mps * length_m / constants.kinematic_viscosity; }
    double timeScale_s() const { return length_m / speed_mps; }
    double dynamicPressure_pa() const {
        return 0.5 * constants.water_density * speed_mps * speed_mps;
    }
    // Force and moment scales for non-dimensional integrals over x/L surfaces: rho U^2 L^2.
    double forceScale_n() const {
        return constants.water_density * speed_mps * speed_mps * length_m * length_m;
    }
    double momentScale_nm() const { return forceScale_n() * length_m; }
};

constexpr double kKnot_mps = 1852.0 / 3600.0;
constexpr double knotsToMps(double kn) { return kn * kKnot_mps; }
constexpr double mpsToKnots(double v) { return v / kKnot_mps; }

// ITTC-1957 model-ship correlation line (the friction line of paper Eq. 16).
inline double ittc1957Cf(double reynolds) {
    const double d = std::log10(reynolds) - 2.0;
    return 0.075 / (d * d);
}

}  // namespace sailtank
