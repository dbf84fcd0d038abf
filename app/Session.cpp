#include "app/Session.hpp"

#include <algorithm>
#include <cmath>

#include "solver/core/Scales.hpp"

namespace sailtank {

Attitude toAttitude(const HullAttitude& a) {
    return Attitude::fromHeelTrimSinkage(degToRad(a.heel_deg), degToRad(a.trim_deg), a.sinkage_m,
                                         degToRad(a.leeway_deg));
}

Mat3 inertiaTensor(const MassSpec& mass, double reference_length_m) {
    if (mass.inertia_kgm2) return *mass.inertia_kgm2;
    const Vec3 k = mass.radii_of_gyration_m.value_or(
        Vec3(0.12 * reference_length_m, 0.25 * reference_length_m, 0.25 * reference_length_m));
    return (mass.mass_kg * k.cwiseProduct(k)).asDiagonal();
}

double SpeedValue::metresPerSecond(double reference_length_m, double gravity) const {
    switch (unit) {
        case Unit::FroudeNumber: return value * std::sqrt(gravity * reference_length_m);
        case Unit::Knots: return knotsToMps(value);
        case Unit::MetresPerSecond: return value;
    }
    return value;
}

double ForcedHistory::at(double t_s) const {
    if (time_s.empty()) return 0.0;
    if (t_s <= time_s.front()) return value.front();
    if (t_s >= time_s.back()) return value.back();
    const auto upper = std::upper_bound(time_s.begin(), time_s.end(), t_s);
    const auto i = static_cast<std::size_t>(upper - time_s.begin());
    const double w = (t_s - time_s[i - 1]) / (time_s[i] - time_s[i - 1]);
    return (1.0 - w) * value[i - 1] + w * value[i];
}

std::array<DofMode, kDofCount> defaultDofModes(ProcedureType type) {
    using M = DofMode;
    switch (type) {
        case ProcedureType::Towing: return {M::Fixed, M::Fixed, M::Fixed, M::Fixed, M::Fixed, M::Fixed};
        case ProcedureType::Acceleration:
        case ProcedureType::ForcedMotion:
            return {M::Fixed, M::Fixed, M::Free, M::Fixed, M::Fixed, M::Fixed};
        case ProcedureType::LeewayHeel:
            return {M::Fixed, M::Fixed, M::Free, M::Fixed, M::Free, M::Fixed};
        case ProcedureType::FreeRunning: return {M::Free, M::Free, M::Free, M::Free, M::Free, M::Free};
    }
    return {};
}

}  // namespace sailtank
