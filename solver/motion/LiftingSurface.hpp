#pragma once
// Keel fin, bulb, rudder and trim tab as quasi-steady lifting surfaces (paper Eqs. 17-21).
//   v_app = v_G + omega x (x_app - x_G)                       (17)
//   v_a   = u - v_app                                          (18)  u: induced flow at the surface
//   X_r = v_a/|v_a|,  Y_r = n_r x X_r,  Z_r = X_r x Y_r        (19)  (normalised)
//   alpha = pi/2 - acos(X_r . n_r)                             (20)  positive for lift along Z_r
//   F = 1/2 rho |v_a|^2 S (C_L Z_r + C_D X_r)                  (21)
// Coefficients (paper's empirical equations after Eq. 21):
//   C_L = dC_L/dalpha (alpha - alpha_induced), lift slope of lifting-line theory with the
//   Helmbold / DATCOM aspect-ratio correction (the "Helmholtz" formula)
//     dC_L/dalpha = 2 pi A / (2 + sqrt(A^2 (1 + tan^2 Lambda_c/2) / kappa^2 + 4))
//   (kappa = section slope / 2 pi), A the effective aspect ratio: a surface whose root is
//   against the hull is mirrored in it (end-plate image), so A = 2 b^2 / S;
//   C_D = C_D0 + C_L^2 / (pi A) attached, with C_D0 the section's profile drag.
//   Stall: above |alpha| = stallAngle the lift falls to postStallLiftRatio of the flat-plate
//   shape C_L ~ sin(2 alpha) scaled to the stall value, and the drag rises by 1.2 sin^2 alpha
//   (Hoerner, Fluid-Dynamic Drag, ch. 3: flat plate normal-force coefficient ~1.2 at low A).
// Keel downwash at the rudder (the paper's C1, C2, "induced velocity of the forward-mounted
// keel"): the rudder's angle of attack is reduced by
//   alpha_induced = C1 C_L,keel / (pi A_keel)
// (C1 = 1 the lifting-line value at the wing, C1 = 2 the far wake; default 2, rudder several keel
// chords behind) and the inflow speed at the rudder is (1 - C2) |v_a| (keel wake; default 0).
// Trim tab: a plain flap of chord fraction E on the keel; thin-aerofoil theory (Glauert; Abbott
// & von Doenhoff, Theory of Wing Sections, sec. 8.4) gives an equivalent angle-of-attack change
//   delta_alpha = tau(E) delta_tab,  tau = 1 - (theta_f - sin theta_f)/pi,  cos theta_f = 2E - 1.
// Deflections (rudder angle, trim tab) turn the surface about its span axis (root to tip) by the
// right-hand rule: for a fin hanging down a positive angle moves the trailing edge to port and
// gives lift to starboard, so a positive rudder angle turns the bow to port (heading +).
#include <optional>
#include <string>

#include "solver/motion/RigidBody.hpp"

namespace sailtank {

struct Planform {
    double span_m = 1.0;          // root to tip, along the span axis
    double rootChord_m = 1.0;
    double tipChord_m = 1.0;
    double sweepQuarterChord_rad = 0.0;  // aft sweep of the quarter-chord line
    double thicknessRatio = 0.12;        // t/c, for the profile drag
    std::string section = "NACA 0012";   // section name (documentation; C_D0 from t/c)

    double area() const { return 0.5 * span_m * (rootChord_m + tipChord_m); }
    double taper() const { return tipChord_m / rootChord_m; }
    double geometricAspectRatio() const { return span_m * span_m / area(); }
    double meanAerodynamicChord() const;
    // Spanwise distance of the mean aerodynamic chord from the root.
    double meanAerodynamicChordStation() const;
    double halfChordSweep() const;
};

struct LiftingSurface {
    std::string name = "rudder";
    Planform planform{};
    // Hull-fixed quarter-chord point of the root section [m].
    Vec3 root = Vec3::Zero();
    // Rake: the span axis leans aft from straight down by this angle (about hull Y) [rad].
    double rake_rad = 0.0;
    // Root against the hull (keel fin, rudder): effective aspect ratio doubled by the mirror image.
    bool rootAgainstHull = true;
    double sectionSlopeFactor = 0.95;   // kappa: 2-D lift slope / 2 pi (NACA 00xx at Re ~ 1e6)
    double stallAngle_rad = degToRad(15.0);
    double postStallLiftRatio = 0.6;
    // Profile drag C_D0; if unset, 2 C_f (1 + 2 t/c + 60 (t/c)^4) (Hoerner's form factor) at
    // the chord Reynolds number.
    std::optional<double> profileDrag{};
    // Trim tab (keel only): chord fraction E of the flap, 0 for none.
    double flapChordFraction = 0.0;

    // Unit vectors in hull axes: span (root to tip) and the normal (port side for a vertical fin).
    Vec3 spanAxis() const;
    Vec3 normal(double deflection_rad) const;  // deflection about the span axis (right hand)
    Vec3 centreOfPressure() const;            // quarter chord of the mean aerodynamic chord
    double effectiveAspectRatio() const;
    double liftSlope() const;                 // dC_L/dalpha per rad, with aspect-ratio correction
    double flapEffectiveness() const;         // tau(E)
    double profileDragCoefficient(double speed_mps, double kinematicViscosity) const;
};

struct SurfaceCoefficients {
    double alpha_rad = 0.0;   // geometric angle of attack (Eq. 20) before induced corrections
    double alphaEffective_rad = 0.0;
    double lift = 0.0;        // C_L
    double drag = 0.0;        // C_D
    bool stalled = false;
};
// C_L, C_D at an effective angle of attack (induced and flap corrections already applied).
SurfaceCoefficients surfaceCoefficients(const LiftingSurface& s, double alphaEffective_rad,
                                        double profileDrag);

struct SurfaceLoad {
    Wrench wrench;                 // ground frame, about the CG
    SurfaceCoefficients coefficients;
    Vec3 inflow = Vec3::Zero();    // v_a at the surface, ground frame (Eq. 18)
};

struct FlowAtSurface {
    double deflection_rad = 0.0;      // rudder angle (rotation about the span axis)
    double flapDeflection_rad = 0.0;  // trim tab angle
    double inducedAngle_rad = 0.0;    // downwash from a surface ahead, reduces alpha
    double speedFactor = 1.0;         // (1 - C2) for a surface in a wake
};

// Eqs. 17-21 for one surface in calm water.
SurfaceLoad surfaceLoad(const LiftingSurface& s, const MassProperties& mass,
                        const RigidBodyState& state, const FlowAtSurface& flow,
                        double waterDensity, double kinematicViscosity);

struct KeelRudderInteraction {
    double c1 = 2.0;  // downwash factor
    double c2 = 0.0;  // wake speed deficit
    FlowAtSurface atRudder(double keelLiftCoefficient, double keelAspectRatio,
                           double rudderAngle_rad) const;
};

}  // namespace sailtank
