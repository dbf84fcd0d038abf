#include "solver/motion/LiftingSurface.hpp"

#include <algorithm>
#include <cmath>

#include "solver/core/Scales.hpp"

namespace sailtank {

double Planform::meanAerodynamicChord() const {
    const double l = taper();
    return (2.0 / 3.0) * rootChord_m * (1.0 + l + l * l) / (1.0 + l);
}

double Planform::meanAerodynamicChordStation() const {
    const double l = taper();
    return span_m / 3.0 * (1.0 + 2.0 * l) / (1.0 + l);
}

double Planform::halfChordSweep() const {
    // Sweep of the half-chord line from the quarter-chord one for a straight-tapered planform.
    const double l = taper();
    return std::atan(std::tan(sweepQuarterChord_rad) -
                     (1.0 / geometricAspectRatio()) * (1.0 - l) / (1.0 + l));
}

namespace {
// The surface's own frame (chord forward, span down, normal to port) raked aft about hull Y.
Mat3 rakeRotation(double rake) { return Eigen::AngleAxisd(rake, Vec3::UnitY()).toRotationMatrix(); }
}  // namespace

Vec3 LiftingSurface::spanAxis() const { return rakeRotation(rake_rad) * Vec3(0.0, 0.0, -1.0); }

Vec3 LiftingSurface::normal(double deflection) const {
    return Eigen::AngleAxisd(deflection, spanAxis()) * (rakeRotation(rake_rad) * Vec3::UnitY());
}

Vec3 LiftingSurface::centreOfPressure() const {
    const Vec3 chordAft = rakeRotation(rake_rad) * Vec3(-1.0, 0.0, 0.0);
    const double y = planform.meanAerodynamicChordStation();
    return root + y * spanAxis() + y * std::tan(planform.sweepQuarterChord_rad) * chordAft;
}

double LiftingSurface::effectiveAspectRatio() const {
    return (rootAgainstHull ? 2.0 : 1.0) * planform.geometricAspectRatio();
}

double LiftingSurface::liftSlope() const {
    const double a = effectiveAspectRatio();
    const double t = std::tan(planform.halfChordSweep());
    const double k = sectionSlopeFactor;
    return 2.0 * kPi * a / (2.0 + std::sqrt(a * a * (1.0 + t * t) / (k * k) + 4.0));
}

double LiftingSurface::flapEffectiveness() const {
    if (flapChordFraction <= 0.0) return 0.0;
    const double thetaF = std::acos(std::clamp(2.0 * flapChordFraction - 1.0, -1.0, 1.0));
    return 1.0 - (thetaF - std::sin(thetaF)) / kPi;
}

double LiftingSurface::profileDragCoefficient(double speed, double nu) const {
    if (profileDrag) return *profileDrag;
    const double re = std::max(speed * planform.meanAerodynamicChord() / nu, 1e5);
    const double tc = planform.thicknessRatio;
    return 2.0 * ittc1957Cf(re) * (1.0 + 2.0 * tc + 60.0 * std::pow(tc, 4));
}

SurfaceCoefficients surfaceCoefficients(const LiftingSurface& s, double alphaEff, double cd0) {
    SurfaceCoefficients c;
    c.alphaEffective_rad = alphaEff;
    const double slope = s.liftSlope();
    const double a = s.effectiveAspectRatio();
    if (std::abs(alphaEff) <= s.stallAngle_rad) {
        c.lift = slope * alphaEff;
        c.drag = cd0 + c.lift * c.lift / (kPi * a);
        return c;
    }
    c.stalled = true;
    const double clStall = slope * s.stallAngle_rad;
    c.lift = s.postStallLiftRatio * clStall * std::sin(2.0 * alphaEff) /
             std::sin(2.0 * s.stallAngle_rad);
    const double sa = std::sin(alphaEff);
    c.drag = cd0 + c.lift * c.lift / (kPi * a) + 1.2 * sa * sa;
    return c;
}

SurfaceLoad surfaceLoad(const LiftingSurface& s, const MassProperties& mass,
                        const RigidBodyState& state, const FlowAtSurface& flow, double rho,
                        double nu) {
    SurfaceLoad out;
    const Vec3 cp = s.centreOfPressure();
    const Vec3 va = -state.pointVelocity(cp, mass);  // Eqs. 17-18, calm water (u = 0)
    out.inflow = va;
    const double speed = va.norm() * flow.speedFactor;
    if (va.norm() < 1e-9) return out;
    const Vec3 xr = va.normalized();                                  // Eq. 19
    const Vec3 n = state.orientation * s.normal(flow.deflection_rad);
    const double xn = std::clamp(xr.dot(n), -1.0, 1.0);
    const double alpha = kPi / 2.0 - std::acos(xn);                   // Eq. 20
    const Vec3 zrRaw = n - xn * xr;
    const Vec3 zr = zrRaw.norm() > 1e-12 ? Vec3(zrRaw.normalized()) : Vec3::Zero();
    const double alphaEff = alpha + s.flapEffectiveness() * flow.flapDeflection_rad -
                            flow.inducedAngle_rad;
    out.coefficients = surfaceCoefficients(s, alphaEff, s.profileDragCoefficient(speed, nu));
    out.coefficients.alpha_rad = alpha;
    const double qS = 0.5 * rho * speed * speed * s.planform.area();
    const Vec3 force = qS * (out.coefficients.lift * zr + out.coefficients.drag * xr);  // Eq. 21
    out.wrench = forceAtPoint(force, state.pointPosition(cp, mass), state.position);
    return out;
}

FlowAtSurface KeelRudderInteraction::atRudder(double keelCl, double keelAspectRatio,
                                              double rudderAngle) const {
    FlowAtSurface f;
    f.deflection_rad = rudderAngle;
    f.inducedAngle_rad = c1 * keelCl / (kPi * keelAspectRatio);
    f.speedFactor = 1.0 - c2;
    return f;
}

}  // namespace sailtank
