#pragma once
// The session: everything that defines one virtual towing-tank test, as plain structs. It is the
// constant model of a run; the mutable state needed to resume one is the optional `restart`
// object, kept verbatim. SI units throughout; docs/session-format.md describes every field, its
// unit, default and range, and app/SessionJson.hpp reads and writes it.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "solver/core/Attitude.hpp"
#include "solver/motion/RigidBody.hpp"

namespace sailtank {

// The session-file layout this build writes; older ones are upgraded on load.
constexpr int kSessionFormatVersion = 2;

// ---- hull ----------------------------------------------------------------------------------

struct HullFileRef {
    std::string path;                // as written in the session (relative or absolute)
    std::filesystem::path resolved;  // where it was found on load; not saved
    // Two sessions are the same when they name the same file; where it was found is context.
    bool operator==(const HullFileRef& other) const { return path == other.path; }
};

// The defaults are the usual 4 m model: L/B = 10, B/T = 1.6.
struct WigleyHull {
    double length_m = 4.0;
    double beam_m = 0.4;
    double draft_m = 0.25;
    std::optional<double> freeboard_m;  // wall-sided topsides above z = 0; absent: the draft
    double freeboard() const { return freeboard_m.value_or(draft_m); }
    bool operator==(const WigleyHull&) const = default;
};

// The attitude at which the model is set (fixed-model tests) or starts (free ones).
struct HullAttitude {
    double heel_deg = 0.0;
    double trim_deg = 0.0;
    double sinkage_m = 0.0;
    double leeway_deg = 0.0;
    bool operator==(const HullAttitude&) const = default;
};

struct HullSpec {
    std::variant<HullFileRef, WigleyHull> shape = WigleyHull{};
    double reference_length_m = 4.0;  // L of Fn = U/sqrt(gL) and Re = UL/nu
    HullAttitude attitude;
    bool operator==(const HullSpec&) const = default;
};

// The ground-frame attitude of the hull: leeway is the heading relative to the direction of
// advance (ground x), beta = psi - atan2(v_y, v_x) with v along x (docs/conventions.md).
Attitude toAttitude(const HullAttitude& attitude);

// ---- mass ----------------------------------------------------------------------------------

struct MassSpec {
    double mass_kg = 182.22;           // the default Wigley model's rho 4LBT/9
    Vec3 cg_m = Vec3(0.0, 0.0, -0.1);  // hull-fixed
    // At most one of the two; neither: kxx = 0.12 L, kyy = kzz = 0.25 L about the CG.
    std::optional<Vec3> radii_of_gyration_m;
    std::optional<Mat3> inertia_kgm2;  // about the CG, hull-fixed axes
    bool operator==(const MassSpec&) const = default;
};

// The inertia tensor about the CG in hull-fixed axes [kg m^2], with the defaults above.
Mat3 inertiaTensor(const MassSpec& mass, double reference_length_m);

// ---- appendages ----------------------------------------------------------------------------

// A wing-like appendage (keel fin, rudder, trim tab) in the quasi-steady wing model of paper
// Eqs. 17-22. The span hangs down from the root; rake tilts it aft about the hull-fixed Y axis.
struct FoilSpec {
    double span_m = 0.0;
    double root_chord_m = 0.0;
    double tip_chord_m = 0.0;
    double sweep_deg = 0.0;         // quarter-chord sweep, tip aft positive
    double thickness_ratio = 0.12;  // t/c
    std::string section = "NACA0012";
    Vec3 position_m = Vec3::Zero();  // hull-fixed root quarter-chord point
    double rake_deg = 0.0;           // tip aft positive
    double deflection_deg = 0.0;     // initial angle (rudder, trim tab), trailing edge to port +
    double lift_curve_slope_per_rad = 2.0 * kPi;  // dC_L/dalpha of the section (Eq. 22)
    std::optional<double> three_d_factor;         // C_3D of Eq. 22; absent: lambda/(lambda + 2)
    double stall_angle_deg = 15.0;
    double cd0 = 0.008;  // C_D0 of Eq. 22, on the planform area

    double area_m2() const { return 0.5 * (root_chord_m + tip_chord_m) * span_m; }
    double aspectRatio() const { return span_m * span_m / area_m2(); }
    // Lifting-line reduction of a 2-pi section slope: a = a0 lambda / (lambda + 2).
    double threeDFactor() const {
        return three_d_factor.value_or(aspectRatio() / (aspectRatio() + 2.0));
    }
    bool operator==(const FoilSpec&) const = default;
};

struct BulbSpec {
    double length_m = 0.0;
    double diameter_m = 0.0;
    Vec3 position_m = Vec3::Zero();  // hull-fixed centre
    double cd0 = 0.06;               // on the frontal area pi d^2 / 4
    bool operator==(const BulbSpec&) const = default;
};

// Keel-rudder interaction factors of paper Eq. 22: the rudder sees the keel's downwash
// C1 C_Lkeel / (pi lambda_keel) and its induced drag is (1 + C2) C_L^2 / (pi lambda_rudder).
struct KeelRudderInteractionSpec {
    double c1 = 1.5;  // between the lifting-line value at the keel (1) and the far wake (2)
    double c2 = 0.1;  // span efficiency about 0.9
    bool operator==(const KeelRudderInteractionSpec&) const = default;
};

struct AppendageSpec {
    std::optional<FoilSpec> keel;
    std::optional<BulbSpec> bulb;
    std::optional<FoilSpec> rudder;
    std::optional<FoilSpec> trim_tab;
    KeelRudderInteractionSpec interaction;
    bool operator==(const AppendageSpec&) const = default;
};

// ---- sails and wind ------------------------------------------------------------------------

struct SailSpec {
    double area_m2 = 0.0;
    double ce_height_m = 0.0;  // hull-fixed Z of the centre of effort
    double ce_x_m = 0.0;       // hull-fixed X of the centre of effort
    bool operator==(const SailSpec&) const = default;
};

struct SailPlanSpec {
    SailSpec main;
    std::optional<SailSpec> jib;
    double flat = 1.0;  // flattening: lift coefficient scale, 1 = full power
    double reef = 1.0;  // reefing: height scale of the sail plan, 1 = full hoist
    bool operator==(const SailPlanSpec&) const = default;
};

// A speed given in the unit the user chose, kept in that unit so the file saves as written.
struct SpeedValue {
    enum class Unit { FroudeNumber, Knots, MetresPerSecond };
    Unit unit = Unit::MetresPerSecond;
    double value = 0.0;
    // In m/s; a Froude number needs the reference length and gravity.
    double metresPerSecond(double reference_length_m, double gravity) const;
    bool operator==(const SpeedValue&) const = default;
};

struct WindSpec {
    SpeedValue true_wind_speed;        // kn or m/s (not a Froude number)
    double true_wind_angle_deg = 0.0;  // off the bow; + wind from port (port tack, heel +)
    double gradient_exponent = 0.0;    // U(z) = U_ref (z / z_ref)^n; 0 = uniform
    double reference_height_m = 10.0;  // z_ref
    bool operator==(const WindSpec&) const = default;
};

// ---- autopilot (paper Eq. 23) --------------------------------------------------------------

struct AutopilotSpec {
    double target_heading_deg = 0.0;  // relative to the initial heading, + to port
    double gp = 0.0;                  // d(delta)/dt = Gp psi_e + Gd d(psi_e)/dt, t in L/U units
    double gd = 0.0;
    double rudder_limit_deg = 30.0;
    double rudder_rate_limit_deg_per_s = 10.0;
    double start_time_s = 0.0;
    bool operator==(const AutopilotSpec&) const = default;
};

// ---- procedure -----------------------------------------------------------------------------

enum class ProcedureType { Towing, Acceleration, FreeRunning, ForcedMotion, LeewayHeel };
// How the session binds a DOF (Dof and kDofCount are the rigid body's of
// solver/motion/RigidBody.hpp); the run maps it to the rigid body's free / fixed / forced setting with its damping.
enum class DofBinding { Fixed, Free, Forced, Damped };
constexpr bool isRotation(Dof dof) {
    return dof == Dof::Roll || dof == Dof::Pitch || dof == Dof::Yaw;
}

// A prescribed motion: piecewise linear in time, held at the last value after the last time.
// Values in m (surge, sway, heave) or deg (roll, pitch, yaw) from the initial attitude.
struct ForcedHistory {
    std::vector<double> time_s;
    std::vector<double> value;
    double at(double t_s) const;
    bool operator==(const ForcedHistory&) const = default;
};

struct DofSpec {
    DofBinding mode = DofBinding::Fixed;
    // Damped: linear artificial damping (paper Eqs. 12-13, F_damp), N s/m or N m s/rad.
    double damping = 0.0;
    ForcedHistory forced;  // forced mode only
    // Free or damped: held fixed until this time, then released (the towing tank's release of a
    // DOF once the flow has developed, paper "Simulation procedure"), s.
    double released_at_s = 0.0;
    bool operator==(const DofSpec&) const = default;
};

struct ProcedureSpec {
    ProcedureType type = ProcedureType::Towing;
    SpeedValue speed{SpeedValue::Unit::FroudeNumber, 0.316};  // target (towing) or initial speed
    std::array<DofSpec, kDofCount> dofs;                      // indexed by Dof
    double speed_ramp_time_s = 10.0;                          // acceleration from rest to `speed`
    double attitude_ramp_time_s = 0.0;  // leeway-heel test: time to reach the set attitude
    std::optional<double> duration_s;   // absent: until steady (numerics) or max_steps
    const DofSpec& dof(Dof d) const { return dofs[static_cast<int>(d)]; }
    DofSpec& dof(Dof d) { return dofs[static_cast<int>(d)]; }
    bool operator==(const ProcedureSpec&) const = default;
};

// The paper's binding of the degrees of freedom for each procedure (section "Simulation
// procedure"): towing holds all six; acceleration and forced motion free heave only; the
// leeway-heel test frees heave and pitch; free running frees all.
std::array<DofBinding, kDofCount> defaultDofModes(ProcedureType type);

// ---- numerics ------------------------------------------------------------------------------

enum class TurbulenceModel { Laminar, BaldwinLomax, Smagorinsky, Hybrid };
// The water plane of the CFD towing tank: the free surface, or the double-body flow (z = 0 a
// symmetry plane; Ct is then the viscous resistance, Ct / Cf_ITTC the form factor 1 + k).
enum class WaterSurface { Free, DoubleBody };
// The cells at the bow and stern poles of the O-O grid (the first and last i layers), whose
// small extent along the hull's axis sets the explicit time step: explicit as the rest, or
// implicit (TankModel::implicitPoleLayers, the surface's two node columns of those cells at a
// local step).
enum class PoleLayers { Explicit, Implicit };

struct GridCells {
    int cells = 45000;  // the paper's 45,000 control volumes; split into ni, nj, nk by the grid
    bool operator==(const GridCells&) const = default;
};
struct GridDimensions {
    int ni = 0, nj = 0, nk = 0;  // along the hull, round it (girth), outward
    bool operator==(const GridDimensions&) const = default;
};

struct TimeStepSpec {
    enum class Kind { Fixed, Cfl };
    Kind kind = Kind::Cfl;
    double value = 0.5;  // time_step_s or the Courant number
    bool operator==(const TimeStepSpec&) const = default;
};

struct SteadyStateCriterion {
    // Relative change of the resistance, averaged over a window, from one window to the next.
    double force_tolerance = 1.0e-3;
    int window_steps = 200;
    std::optional<double> window_s;  // a window of this time [s] instead of window_steps
    bool operator==(const SteadyStateCriterion&) const = default;
};

struct NumericsSpec {
    std::variant<GridCells, GridDimensions> grid = GridCells{};
    TimeStepSpec time_step;
    double reynolds_number = 1.0e6;  // of the simulation; friction scaled to full size (Eq. 16)
    TurbulenceModel turbulence_model = TurbulenceModel::Hybrid;
    WaterSurface water_surface = WaterSurface::Free;
    PoleLayers pole_layers = PoleLayers::Implicit;
    SteadyStateCriterion steady_state;
    int max_steps = 20000;
    bool operator==(const NumericsSpec&) const = default;
};

// ---- view ----------------------------------------------------------------------------------

enum class CameraPreset { Perspective, Side, Top, Bow, Stern, Below };
enum class ViewField { WaveHeight, PressureCoefficient, VelocityMagnitude, EddyViscosity };

struct ViewSpec {
    CameraPreset camera = CameraPreset::Perspective;
    ViewField field = ViewField::WaveHeight;
    std::optional<std::array<double, 2>> colour_range;  // absent: automatic
    bool operator==(const ViewSpec&) const = default;
};

// ---- the session ---------------------------------------------------------------------------

// A default-constructed Session is a valid new session: the 4 m Wigley model, floating at its
// design waterline, towed at Fn 0.316 (resources/sessions/wigley-fn0316.json without its view).
struct Session {
    std::string description;
    HullSpec hull;
    MassSpec mass;
    AppendageSpec appendages;
    std::optional<SailPlanSpec> sails;
    std::optional<WindSpec> wind;
    std::optional<AutopilotSpec> autopilot;
    ProcedureSpec procedure;
    NumericsSpec numerics;
    ViewSpec view;
    std::optional<nlohmann::ordered_json> restart;  // the run state, kept verbatim
    bool operator==(const Session&) const = default;
};

}  // namespace sailtank
