#include "solver/motion/SailPlan.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sailtank {

namespace {

double wrapAngle(double a) { return std::remainder(a, 2.0 * kPi); }

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double v) {
    if (v <= x.front()) return y.front();
    if (v >= x.back()) return y.back();
    const auto it = std::upper_bound(x.begin(), x.end(), v);
    const std::size_t i = static_cast<std::size_t>(it - x.begin());
    const double t = (v - x[i - 1]) / (x[i] - x[i - 1]);
    return y[i - 1] + t * (y[i] - y[i - 1]);
}

}  // namespace

double Wind::trueWindAngle(double heading) const { return wrapAngle(fromDirection_rad - heading); }

Wind Wind::fromTrueWindAngle(double speed, double twa, double heading) {
    Wind w;
    w.trueSpeed_mps = speed;
    w.fromDirection_rad = wrapAngle(heading + twa);
    return w;
}

Vec3 Wind::velocityAt(double height) const {
    const double z = std::max(height, 0.1);
    const double v = gradientExponent == 0.0
                         ? trueSpeed_mps
                         : trueSpeed_mps * std::pow(z / referenceHeight_m, gradientExponent);
    return -v * Vec3(std::cos(fromDirection_rad), std::sin(fromDirection_rad), 0.0);
}

ApparentWind apparentWind(const Wind& wind, const RigidBodyState& state, const MassProperties& mass,
                          const Vec3& hullPoint) {
    const Vec3 x = state.pointPosition(hullPoint, mass);
    const Vec3 rel = wind.velocityAt(x.z()) - state.pointVelocity(hullPoint, mass);
    ApparentWind a;
    a.velocityBody = state.orientation.conjugate() * rel;
    a.speed_mps = std::hypot(a.velocityBody.x(), a.velocityBody.y());
    a.angle_rad = std::atan2(-a.velocityBody.y(), -a.velocityBody.x());
    return a;
}

double SailCoefficientTable::liftAt(double beta) const { return interpolate(angle_deg, lift, beta); }
double SailCoefficientTable::dragAt(double beta) const { return interpolate(angle_deg, drag, beta); }

SailCoefficientTable SailCoefficientTable::imsMainsail() {
    // Larsson & Eliasson, Principles of Yacht Design, mainsail coefficients of the IMS VPP
    // aerodynamic model (Hazen 1980, as revised for the IMS).
    return {{0.0, 7.0, 9.0, 12.0, 28.0, 60.0, 90.0, 120.0, 150.0, 180.0},
            {0.000, 0.862, 1.052, 1.164, 1.347, 1.239, 1.125, 0.838, 0.296, -0.112},
            {0.043, 0.026, 0.023, 0.023, 0.033, 0.113, 0.383, 0.969, 1.316, 1.345}};
}

SailCoefficientTable SailCoefficientTable::imsJib() {
    // Same source, jib / genoa coefficients.
    return {{7.0, 15.0, 20.0, 27.0, 50.0, 60.0, 100.0, 150.0, 180.0},
            {0.000, 1.000, 1.375, 1.450, 1.450, 1.250, 0.400, 0.000, -0.100},
            {0.050, 0.032, 0.031, 0.037, 0.250, 0.350, 0.730, 0.950, 0.900}};
}

double SailPlan::nominalArea() const {
    double a = 0.0;
    for (const Sail& s : sails) a += s.area_m2;
    return a * reef * reef;
}

Vec3 SailPlan::centreOfEffort(const Sail& s) const {
    Vec3 c = s.centreOfEffort;
    c.z() = deckHeight_m + (c.z() - deckHeight_m) * reef;
    return c;
}

void validate(const SailPlan& plan) {
    auto fail = [](const std::string& field, const std::string& expected) {
        throw std::invalid_argument("sail plan: field '" + field + "' must be " + expected);
    };
    if (plan.sails.empty()) fail("sails", "a list of at least one sail");
    for (const Sail& s : plan.sails) {
        if (!(s.area_m2 > 0.0)) fail(s.name + ".area_m2", "> 0");
        if (s.table.angle_deg.size() < 2 || s.table.lift.size() != s.table.angle_deg.size() ||
            s.table.drag.size() != s.table.angle_deg.size())
            fail(s.name + ".table", "angle, lift and drag columns of equal length >= 2");
    }
    if (!(plan.flat > 0.0 && plan.flat <= 1.0)) fail("flat", "in (0, 1]");
    if (!(plan.reef > 0.0 && plan.reef <= 1.0)) fail("reef", "in (0, 1]");
    if (!(plan.effectiveRigHeight_m > 0.0)) fail("effectiveRigHeight_m", "> 0");
}

SailLoad sailLoad(const SailPlan& plan, const Wind& wind, const RigidBodyState& state,
                  const MassProperties& mass) {
    SailLoad out;
    const double an = plan.nominalArea();
    const double heff = plan.effectiveRigHeight_m * plan.reef;
    struct PerSail {
        ApparentWind aw;
        double cl, cd, area;
        Vec3 ce;
    };
    std::vector<PerSail> per;
    double clComb = 0.0, cdComb = 0.0;
    for (const Sail& s : plan.sails) {
        PerSail p;
        p.ce = plan.centreOfEffort(s);
        p.aw = apparentWind(wind, state, mass, p.ce);
        const double beta = radToDeg(std::abs(p.aw.angle_rad));
        p.cl = s.table.liftAt(beta);
        p.cd = s.table.dragAt(beta);
        p.area = s.area_m2 * plan.reef * plan.reef;
        clComb += p.cl * p.area / an;
        cdComb += p.cd * p.area / an;
        per.push_back(p);
    }
    const double induced = plan.flat * plan.flat * an / (kPi * heff * heff);
    for (const PerSail& p : per) {
        if (p.aw.speed_mps < 1e-9) continue;
        const double q = 0.5 * plan.airDensity * p.aw.speed_mps * p.aw.speed_mps;
        const Vec3 ed(p.aw.velocityBody.x() / p.aw.speed_mps, p.aw.velocityBody.y() / p.aw.speed_mps,
                      0.0);
        const double side = p.aw.angle_rad >= 0.0 ? 1.0 : -1.0;
        const Vec3 el = side * Vec3(-ed.y(), ed.x(), 0.0);
        const double cd = p.cd + induced * p.cl * clComb;
        const Vec3 fBody = q * p.area * (plan.flat * p.cl * el + cd * ed);
        out.wrench += forceAtPoint(state.orientation * fBody, state.pointPosition(p.ce, mass),
                                   state.position);
    }
    out.apparent = per.front().aw;
    out.liftCoefficient = plan.flat * clComb;
    out.dragCoefficient = cdComb + induced * clComb * clComb;
    const Vec3 fb = state.orientation.conjugate() * out.wrench.force;
    const Vec3 mb = state.orientation.conjugate() * out.wrench.moment;
    out.drive_n = fb.x();
    out.sideForce_n = fb.y();
    out.heelingMoment_nm = mb.x();
    out.yawingMoment_nm = out.wrench.moment.z();
    return out;
}

}  // namespace sailtank
