#include "solver/motion/RigidBody.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sailtank {

namespace {

// Body angular velocity from Euler rates, omega = T(heel, trim) edot, for R = Rz Ry Rx.
Mat3 eulerRateMatrix(double heel, double trim) {
    const double sp = std::sin(heel), cp = std::cos(heel);
    const double st = std::sin(trim), ct = std::cos(trim);
    Mat3 t;
    t << 1.0, 0.0, -st,
         0.0, cp, sp * ct,
         0.0, -sp, cp * ct;
    return t;
}

// dT/dt edot: the convective part of the body angular acceleration.
Vec3 eulerRateMatrixDerivativeTimesRate(double heel, double trim, const Vec3& edot) {
    const double sp = std::sin(heel), cp = std::cos(heel);
    const double st = std::sin(trim), ct = std::cos(trim);
    const double pd = edot.x(), td = edot.y(), hd = edot.z();
    const Vec3 c2dot(0.0, -sp * pd, -cp * pd);
    const Vec3 c3dot(-ct * td, cp * ct * pd - sp * st * td, -sp * ct * pd - cp * st * td);
    return td * c2dot + hd * c3dot;
}

double smoothStep(double tau) { return tau - std::sin(2.0 * kPi * tau) / (2.0 * kPi); }

struct Derivative {
    Vec3 dp, dv, domega;
    Eigen::Vector4d dq;  // (w, x, y, z)
};

Eigen::Vector4d quatCoeffs(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }
Eigen::Quaterniond quatFrom(const Eigen::Vector4d& c) { return {c(0), c(1), c(2), c(3)}; }

Derivative derivative(const MassProperties& mass, const RigidBodyState& s,
                      const MotionConstraints& constraints, const LoadFunction& loads) {
    const RigidBodyAcceleration acc = accelerations(mass, s, constraints, loads(s));
    const Eigen::Quaterniond omegaQ(0.0, s.angularVelocity.x(), s.angularVelocity.y(),
                                    s.angularVelocity.z());
    const Eigen::Quaterniond qdot = s.orientation * omegaQ;  // times 1/2 below
    return {s.velocity, acc.linear, acc.angular, 0.5 * quatCoeffs(qdot)};
}

RigidBodyState advanced(const RigidBodyState& s, const Derivative& d, double h) {
    RigidBodyState r = s;
    r.time_s = s.time_s + h;
    r.position += h * d.dp;
    r.velocity += h * d.dv;
    r.angularVelocity += h * d.domega;
    r.orientation = quatFrom(quatCoeffs(s.orientation) + h * d.dq).normalized();
    return r;
}

// Sets every constrained DOF exactly to its prescribed value and rate.
void projectConstraints(RigidBodyState& s, const MotionConstraints& c) {
    for (int i = 0; i < 3; ++i) {
        if (c.isFree(i)) continue;
        const DofKinematics k = prescribedKinematics(c.settings[i], i, c.anchor, s.time_s);
        s.position(i) = k.q;
        s.velocity(i) = k.rate;
    }
    const bool rotationFree = c.isFree(3) && c.isFree(4) && c.isFree(5);
    if (rotationFree) return;
    Vec3 e = eulerAngles(s.orientation);
    Vec3 edot = eulerRateMatrix(e.x(), e.y()).inverse() * s.angularVelocity;
    for (int i = 0; i < 3; ++i) {
        if (c.isFree(3 + i)) continue;
        const DofKinematics k = prescribedKinematics(c.settings[3 + i], 3 + i, c.anchor, s.time_s);
        e(i) = k.q;
        edot(i) = k.rate;
    }
    s.orientation = quaternionFromEuler(e.x(), e.y(), e.z());
    s.angularVelocity = eulerRateMatrix(e.x(), e.y()) * edot;
}

}  // namespace

const char* dofName(Dof dof) {
    static const char* names[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
    return names[static_cast<int>(dof)];
}

Vec3 RigidBodyState::pointPosition(const Vec3& hullPoint, const MassProperties& mass) const {
    return position + orientation * (hullPoint - mass.centreOfGravity);
}

Vec3 RigidBodyState::pointVelocity(const Vec3& hullPoint, const MassProperties& mass) const {
    return velocity + angularVelocityGround().cross(orientation * (hullPoint - mass.centreOfGravity));
}

Attitude RigidBodyState::attitude(const MassProperties& mass) const {
    const Vec3 e = eulerAngles(orientation);
    Attitude a;
    a.heel_rad = e.x();
    a.trim_rad = e.y();
    a.heading_rad = e.z();
    a.origin = position - orientation * mass.centreOfGravity;
    return a;
}

Wrench forceAtPoint(const Vec3& force, const Vec3& point, const Vec3& centreOfGravity) {
    return {force, (point - centreOfGravity).cross(force)};
}

Vec3 eulerAngles(const Eigen::Quaterniond& q) {
    const Mat3 r = q.toRotationMatrix();
    const double trim = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
    return {std::atan2(r(2, 1), r(2, 2)), trim, std::atan2(r(1, 0), r(0, 0))};
}

Eigen::Quaterniond quaternionFromEuler(double heel, double trim, double heading) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(heading, Vec3::UnitZ()) *
                              Eigen::AngleAxisd(trim, Vec3::UnitY()) *
                              Eigen::AngleAxisd(heel, Vec3::UnitX()));
}

DofVector generalisedCoordinates(const RigidBodyState& s) {
    DofVector q;
    q << s.position, eulerAngles(s.orientation);
    return q;
}

DofVector generalisedRates(const RigidBodyState& s) {
    const Vec3 e = eulerAngles(s.orientation);
    DofVector r;
    r << s.velocity, eulerRateMatrix(e.x(), e.y()).inverse() * s.angularVelocity;
    return r;
}

DofSettings allFree() {
    DofSettings s;
    s.fill(DofSetting::free());
    return s;
}

DofKinematics prescribedKinematics(const DofSetting& setting, int dof, const DofAnchor& anchor,
                                   double t) {
    const double q0 = anchor.q0(dof), r0 = anchor.qdot0(dof), dt = t - anchor.t0;
    if (setting.mode == DofMode::Fixed) return {q0, 0.0, 0.0};
    if (setting.mode == DofMode::Free)
        throw std::logic_error("prescribedKinematics: DOF is free");
    const ForcedMotion& m = setting.forced;
    const double w = 2.0 * kPi;
    switch (m.kind) {
    case ForcedMotion::Kind::RampTo: {
        if (m.duration <= 0.0 || dt >= m.duration) return {m.target, 0.0, 0.0};
        const double tau = std::max(dt, 0.0) / m.duration, d = m.target - q0;
        return {q0 + d * smoothStep(tau), d * (1.0 - std::cos(w * tau)) / m.duration,
                d * w * std::sin(w * tau) / (m.duration * m.duration)};
    }
    case ForcedMotion::Kind::Rate: {
        const double dr = m.rate - r0, T = m.duration;
        if (T <= 0.0 || dt >= T) {
            const double rampPart = T > 0.0 ? r0 * T + 0.5 * dr * T : 0.0;
            return {q0 + rampPart + m.rate * (dt - std::max(T, 0.0)), m.rate, 0.0};
        }
        const double tau = std::max(dt, 0.0) / T;
        // Integral of the smooth step: tau^2/2 + (cos(2 pi tau) - 1) / (2 pi)^2.
        const double integral = 0.5 * tau * tau + (std::cos(w * tau) - 1.0) / (w * w);
        return {q0 + r0 * dt + dr * T * integral, r0 + dr * smoothStep(tau),
                dr * (1.0 - std::cos(w * tau)) / T};
    }
    case ForcedMotion::Kind::Harmonic: {
        const double om = w / m.period;
        return {q0 + m.amplitude * std::sin(om * dt), m.amplitude * om * std::cos(om * dt),
                -m.amplitude * om * om * std::sin(om * dt)};
    }
    case ForcedMotion::Kind::Piecewise: {
        const std::vector<double>& tk = m.knotTime_s;
        const std::vector<double>& qk = m.knotValue;
        if (t <= tk.front()) return {qk.front(), 0.0, 0.0};
        if (t >= tk.back()) return {qk.back(), 0.0, 0.0};
        const std::size_t i = std::upper_bound(tk.begin(), tk.end(), t) - tk.begin();
        const double slope = (qk[i] - qk[i - 1]) / (tk[i] - tk[i - 1]);
        return {qk[i - 1] + slope * (t - tk[i - 1]), slope, 0.0};
    }
    }
    return {q0, 0.0, 0.0};
}

RigidBodyAcceleration accelerations(const MassProperties& mass, const RigidBodyState& s,
                                    const MotionConstraints& c, const Wrench& applied) {
    RigidBodyAcceleration out;
    // Translation, Eq. 12: free DOFs from the force, constrained ones prescribed.
    for (int i = 0; i < 3; ++i) {
        if (c.isFree(i)) {
            out.dampingForce(i) = -c.settings[i].damping * s.velocity(i);
            out.linear(i) = (applied.force(i) + out.dampingForce(i)) / mass.mass_kg;
        } else {
            out.linear(i) = prescribedKinematics(c.settings[i], i, c.anchor, s.time_s).accel;
            out.constraintForce(i) = mass.mass_kg * out.linear(i) - applied.force(i);
        }
    }
    // Rotation, Eq. 13 in body axes: I domega/dt + omega x I omega = M_body.
    const Mat3& I = mass.inertia_kgm2;
    const Vec3& om = s.angularVelocity;
    const Mat3 R = s.rotation();
    const Vec3 gyro = om.cross(I * om);
    const Vec3 mBody = R.transpose() * applied.moment;
    bool unconstrained = true;
    for (int i = 3; i < 6; ++i)
        unconstrained = unconstrained && c.isFree(i) && c.settings[i].damping == 0.0;
    if (unconstrained) {
        out.angular = I.ldlt().solve(mBody - gyro);
        return out;
    }
    // Lagrange's equations in the Euler angles e: with omega = T edot,
    //   T^T I T eddot = T^T (M - omega x I omega - I Tdot edot) + Q_damp + Q_constraint,
    // Q_constraint acting only on the constrained angles, whose eddot is prescribed.
    const Vec3 e = eulerAngles(s.orientation);
    const Mat3 T = eulerRateMatrix(e.x(), e.y());
    const Vec3 edot = T.inverse() * om;
    const Vec3 tdotEdot = eulerRateMatrixDerivativeTimesRate(e.x(), e.y(), edot);
    const Mat3 A = T.transpose() * I * T;
    Vec3 b = T.transpose() * (mBody - gyro - I * tdotEdot);
    Vec3 qDamp = Vec3::Zero();
    Vec3 eddot = Vec3::Zero();
    int freeIdx[3], nFree = 0;
    for (int i = 0; i < 3; ++i) {
        const int dof = 3 + i;
        if (c.isFree(dof)) {
            qDamp(i) = -c.settings[dof].damping * edot(i);
            freeIdx[nFree++] = i;
        } else {
            eddot(i) = prescribedKinematics(c.settings[dof], dof, c.anchor, s.time_s).accel;
        }
    }
    b += qDamp;
    if (nFree > 0) {
        Eigen::MatrixXd aff(nFree, nFree);
        Eigen::VectorXd rhs(nFree);
        for (int a = 0; a < nFree; ++a) {
            rhs(a) = b(freeIdx[a]);
            for (int j = 0; j < 3; ++j) {
                if (!c.isFree(3 + j)) rhs(a) -= A(freeIdx[a], j) * eddot(j);
            }
            for (int k = 0; k < nFree; ++k) aff(a, k) = A(freeIdx[a], freeIdx[k]);
        }
        const Eigen::VectorXd sol = aff.ldlt().solve(rhs);
        for (int a = 0; a < nFree; ++a) eddot(freeIdx[a]) = sol(a);
    }
    Vec3 qc = A * eddot - b;
    for (int i = 0; i < 3; ++i) qc(i) = c.isFree(3 + i) ? 0.0 : qc(i);
    out.angular = T * eddot + tdotEdot;
    // Generalised moments Q reported as the ground moment M with T^T (R^T M) = Q.
    const Mat3 toGround = R * T.transpose().inverse();
    out.constraintMoment = toGround * qc;
    out.dampingMoment = toGround * qDamp;
    return out;
}

RigidBodyState step(const MassProperties& mass, const RigidBodyState& s0,
                    const MotionConstraints& constraints, const LoadFunction& loads, double dt) {
    const Derivative k1 = derivative(mass, s0, constraints, loads);
    const Derivative k2 = derivative(mass, advanced(s0, k1, 0.5 * dt), constraints, loads);
    const Derivative k3 = derivative(mass, advanced(s0, k2, 0.5 * dt), constraints, loads);
    const Derivative k4 = derivative(mass, advanced(s0, k3, dt), constraints, loads);
    Derivative sum;
    sum.dp = (k1.dp + 2.0 * k2.dp + 2.0 * k3.dp + k4.dp) / 6.0;
    sum.dv = (k1.dv + 2.0 * k2.dv + 2.0 * k3.dv + k4.dv) / 6.0;
    sum.domega = (k1.domega + 2.0 * k2.domega + 2.0 * k3.domega + k4.domega) / 6.0;
    sum.dq = (k1.dq + 2.0 * k2.dq + 2.0 * k3.dq + k4.dq) / 6.0;
    RigidBodyState s1 = advanced(s0, sum, dt);
    projectConstraints(s1, constraints);
    return s1;
}

double kineticEnergy(const MassProperties& mass, const RigidBodyState& s) {
    return 0.5 * mass.mass_kg * s.velocity.squaredNorm() +
           0.5 * s.angularVelocity.dot(mass.inertia_kgm2 * s.angularVelocity);
}

Vec3 angularMomentum(const MassProperties& mass, const RigidBodyState& s) {
    return s.orientation * (mass.inertia_kgm2 * s.angularVelocity);
}

}  // namespace sailtank
