#include "solver/motion/HullForces.hpp"

#include <array>
#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace sailtank {

namespace {

// Keuning & Sonnenberg (1998), bare-hull residuary resistance of the DSYHS:
//   Rr/(rho g Vc) = a0 + (a1 LCB/LWL + a2 Cp + a3 Vc^(2/3)/Aw + a4 BWL/LWL) Vc^(1/3)/LWL
//                 + (a5 Vc^(2/3)/Sc + a6 LCB/LCF + a7 (LCB/LWL)^2 + a8 Cp^2) Vc^(1/3)/LWL
constexpr std::array<double, 11> kFroude = {0.10, 0.15, 0.20, 0.25, 0.30, 0.35,
                                            0.40, 0.45, 0.50, 0.55, 0.60};
constexpr std::array<std::array<double, 9>, 11> kCoefficients = {{
    {-0.0014, 0.0403, 0.0470, -0.0227, -0.0119, 0.0061, -0.0086, -0.0307, -0.0553},
    {0.0004, -0.1808, 0.1793, -0.0004, 0.0097, 0.0118, -0.0055, 0.1721, -0.1728},
    {0.0014, -0.1071, 0.0637, 0.0090, 0.0153, 0.0011, 0.0012, 0.1021, -0.0648},
    {0.0027, 0.0463, -0.1263, 0.0150, 0.0274, -0.0299, 0.0110, -0.0595, 0.1220},
    {0.0056, -0.8005, 0.4891, 0.0269, 0.0519, -0.0313, 0.0292, 0.7314, -0.3619},
    {0.0032, -0.1011, -0.0813, -0.0382, 0.0320, -0.1481, 0.0837, 0.0223, 0.1587},
    {-0.0064, 2.3095, -1.5152, 0.0751, -0.0858, -0.5349, 0.1715, -2.4550, 1.1865},
    {-0.0171, 3.4017, -1.9862, 0.3242, -0.1450, -0.8043, 0.2952, -3.5284, 1.3575},
    {-0.0201, 7.1576, -6.3304, 0.5829, 0.1630, -0.3966, 0.5023, -7.1579, 5.2534},
    {0.0495, 1.5618, -6.0661, 0.8641, 1.1702, 1.7610, 0.9176, -2.1191, 5.4281},
    {0.0808, -5.3233, -1.1513, 0.9663, 1.6084, 2.7459, 0.8491, 4.7129, 1.1089},
}};

double polynomial(const std::array<double, 9>& a, const CanoeBody& h) {
    const double v13 = std::cbrt(h.volume_m3), v23 = v13 * v13;
    const double lcb = h.lcbFraction, cp = h.prismaticCoefficient;
    return a[0] +
           (a[1] * lcb + a[2] * cp + a[3] * v23 / h.waterplaneArea_m2 + a[4] * h.bwl_m / h.lwl_m) *
               v13 / h.lwl_m +
           (a[5] * v23 / h.wettedArea_m2 + a[6] * lcb / h.lcfFraction + a[7] * lcb * lcb +
            a[8] * cp * cp) *
               v13 / h.lwl_m;
}

}  // namespace

HullHydrostaticRestoring::HullHydrostaticRestoring(HullSurface hull, HydrostaticsOptions options,
                                                   double gravity)
    : hull_(std::move(hull)), options_(options), hydrostatics_(hull_, options_), gravity_(gravity) {}

std::string HullHydrostaticRestoring::name() const {
    return "hull hydrostatics of '" + hull_.name() + "'";
}

Wrench HullHydrostaticRestoring::restoring(const RigidBodyState& s, const MassProperties& mass) const {
    const HydrostaticResult r = hydrostatics_.compute(s.attitude(mass), mass.centreOfGravity);
    const Vec3 buoyancy(0.0, 0.0, options_.waterDensity * gravity_ * r.volume_m3);
    return forceAtPoint(buoyancy, r.centreOfBuoyancy, s.position);
}

namespace {

// The applied wrench of Eqs. 12-13 with the added-mass estimate M on both sides of the free DOFs:
// the wrench W' for which the rigid body's m a = W' gives (m + M) a = W + M a_held, a_held the
// acceleration the held hull load answered. Translations:
// W'_i = m (W_i + M_i a_held,i) / (m + M_i). Rotations, in body axes with A = R^T M_rot R and the
// gyroscopic part G = omega x I omega: M' = G + I (I + A)^-1 (M_b - G + A alpha_held).
Wrench withAddedMass(Wrench w, const RigidBodyState& b, const MassProperties& mass, const MotionConstraints& c,
                     const AddedMass& added, const DofVector& held) {
    for (int i = 0; i < 3; ++i)
        if (c.isFree(i) && added(i) > 0.0)
            w.force(i) = mass.mass_kg * (w.force(i) + added(i) * held(i)) / (mass.mass_kg + added(i));
    Vec3 rotational = Vec3::Zero();
    for (int i = 0; i < 3; ++i) rotational(i) = c.isFree(3 + i) ? std::max(added(3 + i), 0.0) : 0.0;
    if (rotational.isZero()) return w;
    const Mat3 R = b.rotation(), I = mass.inertia_kgm2;
    const Mat3 A = R.transpose() * Mat3(rotational.asDiagonal()) * R;
    const Vec3 gyro = b.angularVelocity.cross(I * b.angularVelocity);
    const Vec3 alphaHeld = R.transpose() * Vec3(held.tail<3>());
    const Vec3 moment = R.transpose() * w.moment;
    w.moment = R * (gyro + I * (I + A).ldlt().solve(moment - gyro + A * alphaHeld));
    return w;
}

}  // namespace

RigidBodyState coupledStep(HullForces& hull, const MassProperties& mass, const RigidBodyState& body,
                           const MotionConstraints& c, const CoupledLoads& loads, double dt,
                           const CouplingOptions& options, CouplingReport* report) {
    CouplingReport done;
    if (hull.evaluatesTrialStates()) {
        const LoadFunction f = [&](const RigidBodyState& b) { return loads(b, hull.forces(b)); };
        done.iterations = 1;
        if (report) *report = done;
        return step(mass, body, c, f, dt);
    }
    // The first solve holds the loads of n, which answered the acceleration a^n of the step
    // before: (m + M) a = F + M a^n. A sub-iteration holds the mean of the loads at n and at the
    // trial, whose reaction to the unknown acceleration is half the trial's:
    // (m + M / 2) a = F + M / 2 a_trial, which leaves the trapezoidal fixed point m a = F as it is.
    // Only in a free DOF whose estimate exceeds the body's own mass (inertia) is the explicit
    // coupling unstable (the lagged reaction amplifies by M_true / m a step); below it the lag
    // damps and the DOF is left explicit.
    AddedMass estimate = options.addedMassStabilisation ? hull.addedMass() : AddedMass::Zero();
    for (int i = 0; i < kDofCount; ++i)
        if (!c.isFree(i) || estimate(i) <= (i < 3 ? mass.mass_kg : mass.inertia_kgm2(i - 3, i - 3))) estimate(i) = 0.0;
    const int solves = estimate.isZero() ? options.subIterations
                                         : std::max(options.subIterations, options.stabilisedSubIterations);
    const HullLoad h0 = hull.forces(body);
    HullLoad held = h0;
    AddedMass added = estimate;
    DofVector answered = h0.bodyAcceleration;
    const LoadFunction f = [&](const RigidBodyState& b) {
        return withAddedMass(loads(b, held), b, mass, c, added, answered);
    };
    RigidBodyState trial = step(mass, body, c, f, dt);
    done.iterations = 1;
    // Scales of the convergence test: the weight, and the weight at the radius of gyration.
    const double weight = mass.mass_kg * PhysicalConstants{}.gravity;
    const double arm = std::sqrt(mass.inertia_kgm2.trace() / (3.0 * mass.mass_kg));
    std::optional<HullLoad> previous;
    for (int k = 1; k < solves; ++k) {
        hull.advance(body, trial, dt);
        const HullLoad h1 = hull.forces(trial);
        held.total.force = 0.5 * (h0.total.force + h1.total.force);
        held.total.moment = 0.5 * (h0.total.moment + h1.total.moment);
        if (previous) {
            // The flow's own added mass in this step, -dF/da between the last two trials (a
            // secant: the response is linear in the acceleration), where the trials differ:
            // the grid's motion over the step adds to the wall's acceleration, so the flow may
            // answer more than the estimate, and the iteration then converges at the secant's
            // (Newton's) rate instead of diverging.
            const DofVector da = h1.bodyAcceleration - previous->bodyAcceleration;
            for (int i = 0; i < kDofCount; ++i) {
                const double dF = i < 3 ? h1.total.force(i) - previous->total.force(i)
                                        : h1.total.moment(i - 3) - previous->total.moment(i - 3);
                if (std::abs(da(i)) > 1e-9 * (1.0 + std::abs(h1.bodyAcceleration(i))) && -dF / da(i) > 0.0)
                    added(i) = -0.5 * dF / da(i);
            }
        } else {
            added = 0.5 * estimate;
        }
        answered = h1.bodyAcceleration;
        trial = step(mass, body, c, f, dt);
        ++done.iterations;
        if (previous) {
            done.change = std::max((h1.total.force - previous->total.force).norm() / weight,
                                   (h1.total.moment - previous->total.moment).norm() / (weight * arm));
            if (done.change < options.tolerance) break;
        }
        previous = h1;
    }
    hull.advance(body, trial, dt);
    hull.accept();
    if (report) *report = done;
    return trial;
}

RigidBodyState coupledStep(HullForces& hull, const MassProperties& mass, const RigidBodyState& body,
                           const MotionConstraints& c, const CoupledLoads& loads, double dt, int subIterations) {
    CouplingOptions options;
    options.subIterations = subIterations;
    return coupledStep(hull, mass, body, c, loads, dt, options);
}

void validate(const CanoeBody& h) {
    auto check = [](const char* field, double v, double lo, double hi) {
        if (!(v >= lo && v <= hi))
            throw std::invalid_argument(std::string("canoe body: '") + field + "' = " +
                                        std::to_string(v) + " outside the DSYHS range [" +
                                        std::to_string(lo) + ", " + std::to_string(hi) + "]");
    };
    auto positive = [](const char* field, double v) {
        if (!(v > 0.0))
            throw std::invalid_argument(std::string("canoe body: '") + field + "' must be > 0");
    };
    positive("lwl_m", h.lwl_m);
    positive("bwl_m", h.bwl_m);
    positive("draft_m", h.draft_m);
    positive("volume_m3", h.volume_m3);
    positive("waterplaneArea_m2", h.waterplaneArea_m2);
    positive("wettedArea_m2", h.wettedArea_m2);
    // Parameter ranges of the series (Keuning & Sonnenberg 1998, table 1).
    check("lwl_m / bwl_m", h.lwl_m / h.bwl_m, 2.73, 5.0);
    check("bwl_m / draft_m", h.bwl_m / h.draft_m, 2.46, 19.38);
    check("lwl_m / volume_m3^(1/3)", h.lwl_m / std::cbrt(h.volume_m3), 4.34, 8.50);
    check("prismaticCoefficient", h.prismaticCoefficient, 0.52, 0.60);
    check("lcbFraction", h.lcbFraction, 0.50, 0.582);
    check("lcfFraction", h.lcfFraction, 0.518, 0.595);
}

FastHullModel::FastHullModel(CanoeBody hull, MassProperties mass,
                             std::shared_ptr<const HydrostaticRestoring> restoring,
                             PhysicalConstants constants)
    : hull_(hull), mass_(mass), restoring_(std::move(restoring)), constants_(constants) {
    validate(hull_);
    if (!restoring_) throw std::invalid_argument("FastHullModel: a hydrostatic restoring model is required");
}

std::string FastHullModel::name() const {
    return "fast model (not CFD): " + restoring_->name() +
           " + DSYHS residuary (Keuning & Sonnenberg 1998) + ITTC-1957 friction + Jones side force";
}

double FastHullModel::residuaryResistanceRatio(double fn) const {
    fn = std::abs(fn);
    if (fn <= kFroude.front()) return polynomial(kCoefficients.front(), hull_) * fn / kFroude.front();
    std::size_t i = 1;
    while (i + 1 < kFroude.size() && fn > kFroude[i]) ++i;
    const double r0 = polynomial(kCoefficients[i - 1], hull_), r1 = polynomial(kCoefficients[i], hull_);
    return r0 + (r1 - r0) * (fn - kFroude[i - 1]) / (kFroude[i] - kFroude[i - 1]);
}

HullLoad FastHullModel::forces(const RigidBodyState& s) {
    HullLoad out;
    out.hydrostatic = restoring_->restoring(s, mass_);
    const double rho = constants_.water_density, g = constants_.gravity;
    const Vec3 v = s.pointVelocity(hull_.sideForceCentre, mass_);
    const Vec3 vh(v.x(), v.y(), 0.0);
    const double u = vh.norm();
    if (u > 1e-9) {
        const Vec3 ev = vh / u;
        const Vec3 eSide = Vec3::UnitZ().cross(ev);  // port of the track
        const Vec3 euler = eulerAngles(s.orientation);
        out.leeway_rad = std::remainder(euler.z() - std::atan2(v.y(), v.x()), 2.0 * kPi);
        const double q = 0.5 * rho * u * u;
        const double re = u * 0.7 * hull_.lwl_m / constants_.kinematic_viscosity;
        const double fn = u / std::sqrt(g * hull_.lwl_m);
        out.frictionalResistance_n =
            q * hull_.wettedArea_m2 * hull_.formFactor * ittc1957Cf(std::max(re, 1e5));
        out.residuaryResistance_n = std::max(0.0, rho * g * hull_.volume_m3 * residuaryResistanceRatio(fn));
        const double te = hull_.draft_m * std::cos(euler.x());
        out.sideForce_n = kPi * q * te * te * 0.5 * std::sin(2.0 * out.leeway_rad);
        out.inducedResistance_n = 0.5 * out.sideForce_n * out.leeway_rad;
        const Vec3 resistance =
            -(out.frictionalResistance_n + out.residuaryResistance_n + out.inducedResistance_n) * ev;
        out.hydrodynamic = forceAtPoint(resistance, s.pointPosition(hull_.resistanceCentre, mass_),
                                        s.position);
        out.hydrodynamic += forceAtPoint(out.sideForce_n * eSide,
                                         s.pointPosition(hull_.sideForceCentre, mass_), s.position);
    }
    out.total = out.hydrostatic;
    out.total += out.hydrodynamic;
    return out;
}

}  // namespace sailtank
