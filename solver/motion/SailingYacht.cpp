#include "solver/motion/SailingYacht.hpp"

#include <cmath>
#include <stdexcept>

namespace sailtank {

void validate(const YachtModel& m) {
    auto fail = [](const std::string& field, const std::string& expected) {
        throw std::invalid_argument("yacht model: field '" + field + "' must be " + expected);
    };
    if (!(m.mass.mass_kg > 0.0)) fail("mass.mass_kg", "> 0");
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(m.mass.inertia_kgm2);
    if (!m.mass.inertia_kgm2.isApprox(m.mass.inertia_kgm2.transpose()) || !(eig.eigenvalues().minCoeff() > 0.0))
        fail("mass.inertia_kgm2", "symmetric positive definite");
    if (!(m.rudderLimits.maxAngle_rad > 0.0)) fail("rudderLimits.maxAngle_rad", "> 0");
    if (!(m.rudderLimits.maxRate_radps > 0.0)) fail("rudderLimits.maxRate_radps", "> 0");
    if (m.coupling.subIterations < 1) fail("coupling.subIterations", ">= 1");
    if (!(m.coupling.tolerance >= 0.0)) fail("coupling.tolerance", ">= 0");
    if (m.coupling.stabilisedSubIterations < 1) fail("coupling.stabilisedSubIterations", ">= 1");
    for (const LiftingSurface* s : {&m.appendages.keel, &m.appendages.rudder}) {
        if (!(s->planform.span_m > 0.0 && s->planform.rootChord_m > 0.0 && s->planform.tipChord_m > 0.0))
            fail(s->name + ".planform", "span and chords > 0");
    }
    validate(m.sails);
    validate(m.procedure);
}

SailingYacht::SailingYacht(YachtModel model, std::shared_ptr<HullForces> hull)
    : model_(std::move(model)), hull_(std::move(hull)) {
    validate(model_);
    if (!hull_) throw std::invalid_argument("SailingYacht: hull forces are required");
}

MotionConstraints SailingYacht::constraints(const YachtState& s) const {
    const int phase = std::max(s.procedure.phase, 0);
    return {model_.procedure.phases[phase].dofs, s.procedure.anchor};
}

void SailingYacht::beginPhase(YachtState& s) const {
    const int next = phaseAt(model_.procedure, s.procedure, s.body.time_s);
    if (next == s.procedure.phase) return;
    s.procedure.phase = next;
    s.procedure.anchor = {generalisedCoordinates(s.body), generalisedRates(s.body), s.body.time_s};
    const ProcedurePhase& ph = model_.procedure.phases[next];
    const bool wasEngaged = s.autopilot.engaged;
    if (ph.autopilotEngaged) s.autopilot.engaged = *ph.autopilotEngaged;
    if (ph.targetHeading_rad) s.autopilot.targetHeading_rad = *ph.targetHeading_rad;
    if (ph.gains) s.autopilot.gains = *ph.gains;
    if (ph.wind) s.wind = *ph.wind;
    if (ph.rudder_rad) s.rudder_rad = *ph.rudder_rad;
    if (ph.trimTab_rad) s.trimTab_rad = *ph.trimTab_rad;
    // The autopilot takes over from the rudder where it is.
    if ((s.autopilot.engaged && !wasEngaged) || ph.rudder_rad) s.autopilot.commandedRudder_rad = s.rudder_rad;
}

YachtLoads SailingYacht::loads(const YachtState& s, const RigidBodyState& body,
                               const HullLoad& hull) const {
    const Appendages& app = model_.appendages;
    const double rho = model_.constants.water_density, nu = model_.constants.kinematic_viscosity;
    YachtLoads l;
    l.hull = hull;
    FlowAtSurface keelFlow;
    keelFlow.flapDeflection_rad = s.trimTab_rad;
    l.keel = surfaceLoad(app.keel, model_.mass, body, keelFlow, rho, nu);
    if (app.bulb) l.bulb = surfaceLoad(*app.bulb, model_.mass, body, FlowAtSurface{}, rho, nu);
    const FlowAtSurface rudderFlow = app.interaction.atRudder(
        l.keel.coefficients.lift, app.keel.effectiveAspectRatio(), s.rudder_rad);
    l.rudder = surfaceLoad(app.rudder, model_.mass, body, rudderFlow, rho, nu);
    l.sails = sailLoad(model_.sails, s.wind, body, model_.mass);
    l.gravity.force = Vec3(0.0, 0.0, -model_.mass.mass_kg * model_.constants.gravity);
    l.total = hull.total;
    for (const Wrench* w : {&l.keel.wrench, &l.bulb.wrench, &l.rudder.wrench, &l.sails.wrench, &l.gravity})
        l.total += *w;
    return l;
}

RigidBodyState SailingYacht::moveBody(const YachtState& s, double dt) {
    const CoupledLoads f = [&](const RigidBodyState& b, const HullLoad& h) { return loads(s, b, h).total; };
    return coupledStep(*hull_, model_.mass, s.body, constraints(s), f, dt, model_.coupling);
}

void SailingYacht::steer(YachtState& s, const RigidBodyState& before, double targetBefore,
                         double dt) const {
    const double e0 = headingError(targetBefore, eulerAngles(before.orientation).z());
    const double e1 = headingError(s.autopilot.targetHeading_rad, eulerAngles(s.body.orientation).z());
    s.rudder_rad = updateRudder(s.autopilot, model_.rudderLimits, s.rudder_rad, e0, e1, dt);
}

HistoryRow SailingYacht::advance(YachtState& s, double dt) {
    const double targetBefore = s.autopilot.targetHeading_rad;
    beginPhase(s);
    const RigidBodyState before = s.body;
    s.body = moveBody(s, dt);
    steer(s, before, targetBefore, dt);
    ++s.stepCount;
    return record(s);
}

HistoryRow SailingYacht::record(const YachtState& s) {
    const HullLoad hull = hull_->forces(s.body);
    const YachtLoads l = loads(s, s.body, hull);
    const RigidBodyAcceleration acc = accelerations(model_.mass, s.body, constraints(s), l.total);
    HistoryRow r;
    r.time_s = s.body.time_s;
    r.phase = model_.procedure.phases[std::max(s.procedure.phase, 0)].name;
    r.position = s.body.position;
    r.euler_rad = eulerAngles(s.body.orientation);
    r.velocity = s.body.velocity;
    r.angularVelocity = s.body.angularVelocity;
    r.speed_mps = std::hypot(s.body.velocity.x(), s.body.velocity.y());
    if (r.speed_mps > 1e-9)
        r.leeway_rad = std::remainder(r.euler_rad.z() - std::atan2(s.body.velocity.y(), s.body.velocity.x()),
                                      2.0 * kPi);
    r.rudder_rad = s.rudder_rad;
    r.trimTab_rad = s.trimTab_rad;
    r.trueWindSpeed_mps = s.wind.trueSpeed_mps;
    r.trueWindAngle_rad = s.wind.trueWindAngle(r.euler_rad.z());
    r.apparentWindSpeed_mps = l.sails.apparent.speed_mps;
    r.apparentWindAngle_rad = l.sails.apparent.angle_rad;
    r.headingError_rad = s.autopilot.engaged ? headingError(s.autopilot.targetHeading_rad, r.euler_rad.z()) : 0.0;
    r.loads = {hull.hydrostatic, hull.hydrodynamic, l.sails.wrench, l.keel.wrench, l.bulb.wrench,
               l.rudder.wrench, l.gravity, Wrench{acc.dampingForce, acc.dampingMoment},
               Wrench{acc.constraintForce, acc.constraintMoment}};
    return r;
}

SailingTrim SailingYacht::balance(const YachtState& state, double twa, double tol, int maxIt) {
    if (!hull_->evaluatesTrialStates())
        throw std::logic_error("SailingYacht::balance needs hull forces that evaluate trial states");
    const double heading = eulerAngles(state.body.orientation).z();
    auto residual = [&](const Vec3& x) {
        YachtState s = state;
        s.wind = state.wind;
        const Wind w = Wind::fromTrueWindAngle(x(0), twa, heading);
        s.wind.trueSpeed_mps = w.trueSpeed_mps;
        s.wind.fromDirection_rad = w.fromDirection_rad;
        s.rudder_rad = x(1);
        s.trimTab_rad = x(2);
        const YachtLoads l = loads(s, s.body, hull_->forces(s.body));
        return Vec3(l.total.force.x(), l.total.force.y(), l.total.moment.z());
    };
    const double weight = model_.mass.mass_kg * model_.constants.gravity;
    const Vec3 scale(weight, weight, weight);  // Mz per metre of arm
    Vec3 x(state.wind.trueSpeed_mps > 0.0 ? state.wind.trueSpeed_mps : 5.0, state.rudder_rad,
           state.trimTab_rad);
    SailingTrim t;
    Vec3 r = residual(x);
    for (t.iterations = 0; t.iterations < maxIt; ++t.iterations) {
        if ((r.array() / scale.array()).abs().maxCoeff() < tol) {
            t.converged = true;
            break;
        }
        Mat3 j;
        const Vec3 h(1e-4, 1e-6, 1e-6);
        for (int k = 0; k < 3; ++k) {
            Vec3 xp = x;
            xp(k) += h(k);
            j.col(k) = (residual(xp) - r) / h(k);
        }
        Vec3 dx = j.fullPivLu().solve(-r);
        const Vec3 maxStep(2.0, degToRad(3.0), degToRad(3.0));
        const double shrink = (dx.array().abs() / maxStep.array()).maxCoeff();
        if (shrink > 1.0) dx /= shrink;
        x += dx;
        r = residual(x);
    }
    t.trueWindSpeed_mps = x(0);
    t.rudder_rad = x(1);
    t.trimTab_rad = x(2);
    t.residual = r;
    return t;
}

}  // namespace sailtank
