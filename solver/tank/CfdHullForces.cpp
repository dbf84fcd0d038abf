#include "solver/tank/CfdHullForces.hpp"

#include "solver/flow/FlowSolver.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

namespace sailtank {

namespace {

// The tank with the hull placed by the body: no carriage, no prescribed attitude, the moments
// about the body's CG.
TankModel bodyDrivenModel(TankModel m, const MassProperties& mass, const RigidBodyState& initial) {
    if (!(mass.mass_kg > 0.0)) throw std::invalid_argument("CfdHullForces: mass.mass_kg must be > 0");
    m.towSpeed = 0.0;
    m.prescribedAttitude = nullptr;
    m.attitude = initial.attitude(mass);
    m.centreOfGravity = mass.centreOfGravity;
    return m;
}

HydrostaticsOptions waterOf(const TankModel& m) {
    HydrostaticsOptions o;
    o.waterDensity = m.scales.constants.water_density;
    return o;
}

}  // namespace

double motionTimeStep(const StructuredGrid& g, const std::vector<Vec3>& velocity, const RigidBodyMotion& body,
                      double courant, const FlowSolver& flow) {
    double worst = 0.0;
    for (int k = 0; k < g.nk(); ++k)
        for (int j = 0; j < g.nj(); ++j)
            for (int i = 0; i < g.ni(); ++i) {
                if (flow.implicitEndCell(i)) continue;
                const Vec3& u = velocity[g.cellIndex(i, j, k)];
                double sum = 0.0;
                const int lo[3][3] = {{i, j, k}, {i, j, k}, {i, j, k}};
                const int hi[3][3] = {{i + 1, j, k}, {i, j + 1, k}, {i, j, k + 1}};
                for (int d = 0; d < 3; ++d)
                    for (const int* f : {lo[d], hi[d]})
                        if (flow.explicitConvection(d, f[d]))
                            sum += std::abs((u - body.velocityAt(g.faceCentre(d, f[0], f[1], f[2])))
                                                .dot(g.faceArea(d, f[0], f[1], f[2])));
                worst = std::max(worst, sum / (2.0 * g.volume(i, j, k)));
            }
    return worst > 0.0 ? courant / worst : std::numeric_limits<double>::infinity();
}

RigidBodyMotion flowHullMotion(const RigidBodyState& from, const RigidBodyState& to, double dt_s,
                               const ReferenceScales& scales) {
    const double L = scales.length_m, U = scales.speed_mps;
    RigidBodyMotion m;
    m.centreOfGravity = to.position / L;
    m.velocity = to.velocity / U;
    m.angularVelocity = to.angularVelocityGround() * (L / U);
    if (dt_s > 0.0) {
        m.acceleration = (to.velocity - from.velocity) / dt_s * (L / (U * U));
        m.angularAcceleration =
            (to.angularVelocityGround() - from.angularVelocityGround()) / dt_s * (L * L / (U * U));
    }
    return m;
}

RigidBodyState interpolateBodyState(const RigidBodyState& from, const RigidBodyState& to, double s) {
    RigidBodyState r;
    r.time_s = from.time_s + s * (to.time_s - from.time_s);
    r.position = from.position + s * (to.position - from.position);
    r.orientation = from.orientation.slerp(s, to.orientation);
    r.velocity = from.velocity + s * (to.velocity - from.velocity);
    r.angularVelocity = from.angularVelocity + s * (to.angularVelocity - from.angularVelocity);
    return r;
}

CfdHullForces::CfdHullForces(TankModel model, MassProperties mass, const RigidBodyState& initial,
                             CfdStartOptions start)
    : mass_(mass),
      tank_(bodyDrivenModel(std::move(model), mass, initial)),
      restoring_(tank_.model().hull, waterOf(tank_.model()), tank_.model().scales.constants.gravity) {
    accepted_.flow = startedFlow(initial, start);
    accepted_.time_s = initial.time_s;
    accepted_.load = hullLoad(tank_.computeForces(accepted_.flow), accepted_.flow, initial);
    addedMass_ = probeAddedMass(initial);
}

TankState CfdHullForces::startedFlow(const RigidBodyState& initial, const CfdStartOptions& start) {
    const ReferenceScales& scales = tank_.model().scales;
    if (initial.velocity.isZero())
        return tank_.initialState(initial.attitude(mass_), flowHullMotion(initial, initial, 0.0, scales));
    // The towing tank's start (TankModel::startupTime): the speed 0.5 (1 - cos(pi t / T_r)) of
    // the initial velocity, then held, the hull arriving at the initial position at t = 0; the
    // attitude held (an initial rotation rate is taken up at t = 0).
    const double T = scales.timeScale_s();
    const double ramp = T * (start.rampTime > 0.0             ? start.rampTime
                             : tank_.model().startupTime > 0.0 ? tank_.model().startupTime
                                                               : TankModel{}.startupTime);
    const double total = ramp + T * std::max(start.holdTime, 0.0), t0 = initial.time_s - total;
    RigidBodyState arrived = initial;
    arrived.angularVelocity = Vec3::Zero();
    const auto towed = [&](double t) {
        const double tau = std::min(t - t0, ramp);  // time into the ramp
        const double covered = 0.5 * (tau - ramp / kPi * std::sin(kPi * tau / ramp)) + (t - t0 - tau);
        RigidBodyState s = arrived;
        s.time_s = t;
        s.position = initial.position - (total - 0.5 * ramp - covered) * initial.velocity;
        s.velocity = 0.5 * (1.0 - std::cos(kPi * tau / ramp)) * initial.velocity;
        return s;
    };
    const RigidBodyState first = towed(t0);
    TankState flow = tank_.initialState(first.attitude(mass_), flowHullMotion(first, first, 0.0, scales));
    stepFlow(flow, [&](double s) { return s < 1.0 ? towed(t0 + s * total) : arrived; }, total);
    return flow;
}

AddedMass CfdHullForces::probeAddedMass(const RigidBodyState& body) {
    const ReferenceScales& scales = tank_.model().scales;
    const double L = scales.length_m, U = scales.speed_mps;
    const TankState& base = accepted_.flow;
    const RigidBodyMotion moving = flowHullMotion(body, body, 0.0, scales);
    // One flow step of a tenth of the flow's stable step (whose bound knows nothing of the probe's
    // own velocity change): the answer is linear in the acceleration, whatever the step.
    const double step = 0.1 * std::min(tank_.stableTimeStep(base),
                                       motionTimeStep(base.flow.grid, base.flow.velocity, moving,
                                                      tank_.model().scheme.courantNumber, tank_.flowSolver()));
    const double dt = step * scales.timeScale_s();
    RigidBodyState next = body;
    next.time_s += dt;
    next.position += dt * body.velocity;
    const auto response = [&](const RigidBodyState& to) {
        TankState s = base;
        return tank_.stepTo(s, step, to.attitude(mass_), flowHullMotion(body, to, dt, scales)).forces;
    };
    const TankForces without = response(next);
    // The flow answers the hull's acceleration over a step through the wall's velocity and
    // the grid's motion (Eqs. 3, 4 and 8, the swept volumes): the body state at the end of the
    // step moved by a unit acceleration (U^2 / L, U^2 / L^2) of one DOF against none, from the
    // same flow, gives the added mass as the coupling meets it, free of the flow's own change.
    AddedMass added;
    for (int d = 0; d < kDofCount; ++d) {
        const double a = d < 3 ? U * U / L : U * U / (L * L);
        RigidBodyState to = next;
        if (d < 3) {
            to.position(d) += 0.5 * a * dt * dt;
            to.velocity(d) += a * dt;
        } else {
            const Vec3 axis = Vec3::Unit(d - 3);
            to.orientation = (Eigen::AngleAxisd(0.5 * a * dt * dt, axis) * to.orientation).normalized();
            to.angularVelocity += to.orientation.inverse() * (a * dt * axis);
        }
        const TankForces with = response(to);
        const double reaction = d < 3 ? (with.force_n - without.force_n)(d) : (with.moment_nm - without.moment_nm)(d - 3);
        added(d) = std::max(0.0, -reaction / a);
    }
    return added;
}

std::string CfdHullForces::name() const { return "CFD (finite-volume free-surface RANS/LES, paper Eqs. 1-16)"; }

HullLoad CfdHullForces::hullLoad(const TankForces& f, const TankState& flow, const RigidBodyState& state) const {
    HullLoad h;
    h.total = Wrench{f.force_n, f.moment_nm};
    const ReferenceScales& scales = tank_.model().scales;
    const double L = scales.length_m, U = scales.speed_mps;
    if (!flow.flow.bodies.empty())
        h.bodyAcceleration << flow.flow.bodies.front().acceleration * (U * U / L),
            flow.flow.bodies.front().angularAcceleration * (U * U / (L * L));
    // The split the history reports: buoyancy in the flat surface at this attitude, the rest
    // (waves, dynamic pressure with the added mass, friction) hydrodynamic.
    h.hydrostatic = restoring_.restoring(state, mass_);
    h.hydrodynamic = Wrench{h.total.force - h.hydrostatic.force, h.total.moment - h.hydrostatic.moment};
    const Vec3 vh(state.velocity.x(), state.velocity.y(), 0.0);
    const double u = vh.norm();
    if (u > 1e-9) {
        const Vec3 track = vh / u, side = Vec3::UnitZ().cross(track);
        const Vec3 viscous = f.loads.viscousForce * tank_.model().scales.forceScale_n();
        h.frictionalResistance_n = -viscous.dot(track);
        h.residuaryResistance_n = -(h.hydrodynamic.force - viscous).dot(track);
        h.sideForce_n = h.hydrodynamic.force.dot(side);
        h.leeway_rad = std::remainder(eulerAngles(state.orientation).z() - std::atan2(vh.y(), vh.x()), 2.0 * kPi);
    }
    return h;
}

HullLoad CfdHullForces::forces(const RigidBodyState& state) {
    auto at = [&](const Evaluated& e) {
        return std::abs(e.time_s - state.time_s) <= 1e-9 * std::max(1.0, std::abs(state.time_s));
    };
    if (trial_ && at(*trial_)) return trial_->load;
    if (at(accepted_)) return accepted_.load;
    throw std::logic_error("CfdHullForces::forces: the flow is at t = " + std::to_string(accepted_.time_s) +
                           " s (accepted)" + (trial_ ? " and " + std::to_string(trial_->time_s) + " s (trial)" : "") +
                           ", not at the state's t = " + std::to_string(state.time_s) + " s");
}

int CfdHullForces::stepFlow(TankState& flow, const std::function<RigidBodyState(double)>& path, double dt_s) {
    const ReferenceScales& scales = tank_.model().scales;
    // The rigid body's step may exceed the flow's stable step: the flow sub-steps along the
    // body's path, each sub-step at the stable step of the flow it starts from.
    const double T = scales.timeScale_s(), step = dt_s / T;
    double done = 0.0;
    int n = 0;
    RigidBodyState previous = path(0.0);
    // The grid's Courant limit with the body moving as at `at`.
    const auto motionLimit = [&](const RigidBodyState& at) {
        return motionTimeStep(flow.flow.grid, flow.flow.velocity, flowHullMotion(at, at, 0.0, scales),
                              tank_.model().scheme.courantNumber, tank_.flowSolver());
    };
    while (done < step) {
        // The rest of the step in equal sub-steps, none longer than the stable step: a short
        // sub-step after a long one meets the divergence that the long one's cell-centred
        // velocity correction left in the face interpolation, divided by its own length (the
        // pressure, and the force, grow as the ratio of the two).
        const double rest = step - done;
        double stable = std::min(tank_.stableTimeStep(flow), motionLimit(previous));
        const auto subStep = [&] { return rest / std::max(1.0, std::ceil(rest / stable - 1e-9)); };
        double h = subStep();
        // The body's velocity at the sub-step's end counts as well: a body accelerating from rest
        // would otherwise get a sub-step sized by its velocity at the start.
        for (int pass = 0; pass < 4; ++pass) {
            const double atEnd = motionLimit(path(std::min(1.0, (done + h) / step)));
            if (h <= atEnd) break;
            stable = std::min(stable, atEnd);
            h = subStep();
        }
        done = rest - h < 1e-9 * step ? step : done + h;
        const RigidBodyState s = path(done / step);
        lastReport_ = tank_.stepTo(flow, h, s.attitude(mass_), flowHullMotion(previous, s, h * T, scales));
        previous = s;
        ++n;
    }
    return n;
}

void CfdHullForces::advance(const RigidBodyState& from, const RigidBodyState& trial, double dt) {
    if (!(dt > 0.0)) throw std::invalid_argument("CfdHullForces::advance: dt must be > 0, got " + std::to_string(dt));
    Evaluated next{accepted_.flow, trial.time_s, {}};
    // The loads hold over the whole rigid-body step anyway: the body moves along the
    // interpolated state between the flow's sub-steps.
    lastFlowSteps_ = stepFlow(
        next.flow, [&](double s) { return s < 1.0 ? interpolateBodyState(from, trial, s) : trial; }, dt);
    next.load = hullLoad(lastReport_.forces, next.flow, trial);
    trial_ = std::move(next);
}

void CfdHullForces::accept() {
    if (!trial_) throw std::logic_error("CfdHullForces::accept: no trial flow (advance() first)");
    accepted_ = std::move(*trial_);
    trial_.reset();
}

void CfdHullForces::resume(TankState flow, const RigidBodyState& body) {
    accepted_.load = hullLoad(tank_.computeForces(flow), flow, body);
    accepted_.flow = std::move(flow);
    accepted_.time_s = body.time_s;
    trial_.reset();
}

}  // namespace sailtank
