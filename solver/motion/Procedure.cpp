#include "solver/motion/Procedure.hpp"

#include <algorithm>
#include <functional>
#include <stdexcept>

namespace sailtank {

void validate(const Procedure& p) {
    if (p.phases.empty()) throw std::invalid_argument("procedure: 'phases' must not be empty");
    for (std::size_t i = 0; i < p.phases.size(); ++i) {
        const ProcedurePhase& ph = p.phases[i];
        const std::string where = "procedure phase " + std::to_string(i) + " ('" + ph.name + "')";
        if (i + 1 < p.phases.size() && !(ph.duration_s > 0.0))
            throw std::invalid_argument(where + ": 'duration_s' must be > 0");
        for (int d = 0; d < kDofCount; ++d) {
            const DofSetting& s = ph.dofs[d];
            if (s.damping < 0.0)
                throw std::invalid_argument(where + ": " + dofName(static_cast<Dof>(d)) +
                                            " 'damping' must be >= 0");
            if (s.mode == DofMode::Forced && s.forced.kind == ForcedMotion::Kind::Harmonic &&
                !(s.forced.period > 0.0))
                throw std::invalid_argument(where + ": " + dofName(static_cast<Dof>(d)) +
                                            " forced 'period' must be > 0");
            if (s.mode == DofMode::Forced && s.forced.kind == ForcedMotion::Kind::Piecewise) {
                const std::vector<double>& tk = s.forced.knotTime_s;
                if (tk.empty() || tk.size() != s.forced.knotValue.size() ||
                    std::adjacent_find(tk.begin(), tk.end(), std::greater_equal<>()) != tk.end())
                    throw std::invalid_argument(
                        where + ": " + dofName(static_cast<Dof>(d)) +
                        " forced knots must be one value for each of increasing times");
            }
        }
    }
}

int phaseAt(const Procedure& p, const ProcedureState& s, double t) {
    if (s.phase < 0) return 0;
    const bool last = s.phase + 1 >= static_cast<int>(p.phases.size());
    // The phase ends at its scheduled time, not its duration after its (late) start: otherwise
    // the lateness of every start, up to one rigid-body step, would add up along the schedule.
    double end = 0.0;
    for (int k = 0; k <= s.phase; ++k) end += p.phases[k].duration_s;
    if (!last && t >= end - 1e-9) return s.phase + 1;
    return s.phase;
}

Procedure towingTankProcedure(const TowingTankTest& t) {
    Procedure p;
    ProcedurePhase accel{"accelerate"};
    accel.duration_s = t.accelerationTime_s;
    for (auto& d : accel.dofs) d = DofSetting::fixed();
    accel.dofs[0] = DofSetting::forcedBy({ForcedMotion::Kind::Rate, 0.0, t.speed_mps, t.accelerationTime_s});
    accel.dofs[2] = DofSetting::free(t.heaveDamping);
    p.phases.push_back(accel);

    ProcedurePhase attitude{"set heel and leeway"};
    attitude.duration_s = t.attitudeRampTime_s;
    attitude.dofs = accel.dofs;
    attitude.dofs[0] = DofSetting::forcedBy({ForcedMotion::Kind::Rate, 0.0, t.speed_mps, 0.0});
    attitude.dofs[3] = DofSetting::forcedBy({ForcedMotion::Kind::RampTo, t.heel_rad, 0.0, t.attitudeRampTime_s});
    attitude.dofs[4] = DofSetting::free(t.pitchDamping);
    attitude.dofs[5] = DofSetting::forcedBy({ForcedMotion::Kind::RampTo, t.leeway_rad, 0.0, t.attitudeRampTime_s});
    p.phases.push_back(attitude);

    ProcedurePhase measure{"measure"};
    measure.dofs = attitude.dofs;
    measure.dofs[3] = DofSetting::fixed();
    measure.dofs[5] = DofSetting::fixed();
    for (Dof d : t.released) measure.dofs[static_cast<int>(d)] = DofSetting::free(t.releasedDamping);
    p.phases.push_back(measure);
    return p;
}

Procedure forcedRollProcedure(double speed, double accelTime, double rollRate, double rollRamp,
                              double heaveDamping) {
    TowingTankTest tow;
    tow.speed_mps = speed;
    tow.accelerationTime_s = accelTime;
    tow.heaveDamping = heaveDamping;
    Procedure p;
    p.phases.push_back(towingTankProcedure(tow).phases.front());
    ProcedurePhase roll{"forced roll"};
    roll.dofs = p.phases.front().dofs;
    roll.dofs[0] = DofSetting::forcedBy({ForcedMotion::Kind::Rate, 0.0, speed, 0.0});
    roll.dofs[3] = DofSetting::forcedBy({ForcedMotion::Kind::Rate, 0.0, rollRate, rollRamp});
    p.phases.push_back(roll);
    return p;
}

Procedure freeRunningProcedure(const std::vector<Dof>& fixed) {
    ProcedurePhase run{"free running"};
    for (Dof d : fixed) run.dofs[static_cast<int>(d)] = DofSetting::fixed();
    run.autopilotEngaged = true;
    return {{run}};
}

}  // namespace sailtank
