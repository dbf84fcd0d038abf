#pragma once
// Six-degree-of-freedom rigid body of the boat (paper Eqs. 12-13):
//   m dv_G/dt = sum F                       (ground frame)
//   dh_G/dt   = sum M,  h_G = R I omega     (angular momentum about the CG; I in body axes)
// Orientation is a unit quaternion (hull-fixed -> ground), reported as the Euler angles of
// solver/core/Attitude.hpp. Each DOF can be free (optionally with artificial damping, the paper's
// F_damp / M_damp), fixed or forced along a prescribed history; constrained DOFs are handled as
// holonomic constraints on the generalised coordinates (x, y, z, heel, trim, heading) so the free
// ones obey Lagrange's equations with the constraint reactions reported separately.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "solver/core/Attitude.hpp"

namespace sailtank {

struct MassProperties {
    double mass_kg = 1.0;
    Mat3 inertia_kgm2 = Mat3::Identity();   // about the CG, hull-fixed (body) axes
    Vec3 centreOfGravity = Vec3::Zero();    // hull-fixed position of the CG [m]
};

// Everything that evolves: with the model it resumes a run exactly.
struct RigidBodyState {
    double time_s = 0.0;
    Vec3 position = Vec3::Zero();                                 // CG, ground frame [m]
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity(); // hull-fixed -> ground
    Vec3 velocity = Vec3::Zero();                                 // CG, ground frame [m/s]
    Vec3 angularVelocity = Vec3::Zero();                          // body axes [rad/s]

    Mat3 rotation() const { return orientation.toRotationMatrix(); }
    Vec3 angularVelocityGround() const { return orientation * angularVelocity; }
    // Ground velocity of a hull-fixed point: paper Eq. 17, v = v_G + omega x (x - x_G).
    Vec3 pointVelocity(const Vec3& hullPoint, const MassProperties& mass) const;
    Vec3 pointPosition(const Vec3& hullPoint, const MassProperties& mass) const;
    // The hull placed in the ground frame, for geometry and hydrostatics.
    Attitude attitude(const MassProperties& mass) const;
};

// Force on the body (ground frame) and moment about the CG (ground frame).
struct Wrench {
    Vec3 force = Vec3::Zero();
    Vec3 moment = Vec3::Zero();
    Wrench& operator+=(const Wrench& o) {
        force += o.force;
        moment += o.moment;
        return *this;
    }
};
// The wrench of a force applied at a ground point, about the CG.
Wrench forceAtPoint(const Vec3& force, const Vec3& point, const Vec3& centreOfGravity);

// Generalised coordinates: CG position in the ground (tank) frame and the Euler angles.
enum class Dof { Surge = 0, Sway = 1, Heave = 2, Roll = 3, Pitch = 4, Yaw = 5 };
constexpr int kDofCount = 6;
const char* dofName(Dof dof);
using DofVector = Eigen::Matrix<double, 6, 1>;

// heel, trim, heading of a quaternion in the convention R = Rz(heading) Ry(trim) Rx(heel).
Vec3 eulerAngles(const Eigen::Quaterniond& q);
Eigen::Quaterniond quaternionFromEuler(double heel, double trim, double heading);
// Generalised coordinates q and their rates qdot of a state.
DofVector generalisedCoordinates(const RigidBodyState& s);
DofVector generalisedRates(const RigidBodyState& s);

enum class DofMode { Free, Fixed, Forced };

// A prescribed history for a forced DOF, measured from the value and rate the DOF had when the
// procedure phase began (the anchor), or, for a piecewise-linear history, given in absolute time
// and value. Angles in rad, lengths in m, times in s.
struct ForcedMotion {
    enum class Kind {
        RampTo,     // q goes smoothly from q0 to `target` in `duration` (zero rate at both ends)
        Rate,       // qdot goes smoothly from qdot0 to `rate` in `duration`, then stays
        Harmonic,   // q = q0 + amplitude sin(2 pi (t - t0) / period)
        Piecewise,  // q(t) linear between the knots (knotTime_s, knotValue), held beyond them
    };
    Kind kind = Kind::RampTo;
    double target = 0.0;
    double rate = 0.0;
    double duration = 0.0;
    double amplitude = 0.0;
    double period = 1.0;
    // Piecewise: a knot falls between two rigid-body steps as often as not, so the history is
    // followed in absolute time rather than restarted from each phase's anchor, which would let
    // each late start shift the rest of the history.
    std::vector<double> knotTime_s{};
    std::vector<double> knotValue{};
};

struct DofSetting {
    DofMode mode = DofMode::Free;
    // Artificial linear damping for a free DOF (paper's F_damp, M_damp): generalised force
    // -damping * qdot [N s/m or N m s/rad]. Zero for a rigorous unsteady run.
    double damping = 0.0;
    ForcedMotion forced{};

    static DofSetting free(double damping = 0.0) { return {DofMode::Free, damping, {}}; }
    static DofSetting fixed() { return {DofMode::Fixed, 0.0, {}}; }
    static DofSetting forcedBy(ForcedMotion m) { return {DofMode::Forced, 0.0, m}; }
};
using DofSettings = std::array<DofSetting, kDofCount>;
DofSettings allFree();

// Value and rate of each DOF at the start of the current phase, and that start time.
struct DofAnchor {
    DofVector q0 = DofVector::Zero();
    DofVector qdot0 = DofVector::Zero();
    double t0 = 0.0;
};

struct DofKinematics {
    double q = 0.0, rate = 0.0, accel = 0.0;
};
// Prescribed coordinate, rate and acceleration of a fixed or forced DOF at time t.
DofKinematics prescribedKinematics(const DofSetting& setting, int dof, const DofAnchor& anchor,
                                   double t);

struct MotionConstraints {
    DofSettings settings = allFree();
    DofAnchor anchor{};
    bool isFree(int dof) const { return settings[dof].mode == DofMode::Free; }
};

using LoadFunction = std::function<Wrench(const RigidBodyState&)>;

// Accelerations of a state under given applied loads, and the reactions of the constraints:
// the ground force needed to hold the constrained translations (e.g. the towing force) and the
// generalised moments [N m] holding the constrained Euler angles.
struct RigidBodyAcceleration {
    Vec3 linear = Vec3::Zero();        // dv_G/dt, ground
    Vec3 angular = Vec3::Zero();       // d omega/dt, body
    Vec3 constraintForce = Vec3::Zero();
    Vec3 constraintMoment = Vec3::Zero();  // ground
    Vec3 dampingForce = Vec3::Zero();      // ground
    Vec3 dampingMoment = Vec3::Zero();     // ground
};
RigidBodyAcceleration accelerations(const MassProperties& mass, const RigidBodyState& s,
                                    const MotionConstraints& constraints, const Wrench& applied);

// One classical RK4 step from `state` over dt with quaternion renormalisation; afterwards the
// constrained DOFs are set exactly to their prescribed values and rates. Pure: the same
// arguments give the same result, so coupling iterations can repeat it from the same state.
RigidBodyState step(const MassProperties& mass, const RigidBodyState& state,
                    const MotionConstraints& constraints, const LoadFunction& loads, double dt);

// Kinetic energy and ground-frame angular momentum about the CG (diagnostics, tests).
double kineticEnergy(const MassProperties& mass, const RigidBodyState& s);
Vec3 angularMomentum(const MassProperties& mass, const RigidBodyState& s);

}  // namespace sailtank
