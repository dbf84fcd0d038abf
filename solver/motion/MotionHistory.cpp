#include "solver/motion/MotionHistory.hpp"

#include <iomanip>

namespace sailtank {

const std::vector<std::string>& loadNames() {
    static const std::vector<std::string> names = {
        "hull_hydrostatic", "hull_hydrodynamic", "sails", "keel", "bulb", "rudder",
        "gravity", "damping", "constraint"};
    return names;
}

void forEachColumn(const HistoryRow& r, const std::function<void(const std::string&, double)>& f) {
    f("time_s", r.time_s);
    f("x_m", r.position.x());
    f("y_m", r.position.y());
    f("z_m", r.position.z());
    f("heel_deg", radToDeg(r.euler_rad.x()));
    f("trim_deg", radToDeg(r.euler_rad.y()));
    f("heading_deg", radToDeg(r.euler_rad.z()));
    f("u_mps", r.velocity.x());
    f("v_mps", r.velocity.y());
    f("w_mps", r.velocity.z());
    f("p_degps", radToDeg(r.angularVelocity.x()));
    f("q_degps", radToDeg(r.angularVelocity.y()));
    f("r_degps", radToDeg(r.angularVelocity.z()));
    f("speed_mps", r.speed_mps);
    f("leeway_deg", radToDeg(r.leeway_rad));
    f("rudder_deg", radToDeg(r.rudder_rad));
    f("trim_tab_deg", radToDeg(r.trimTab_rad));
    f("heading_error_deg", radToDeg(r.headingError_rad));
    f("tws_mps", r.trueWindSpeed_mps);
    f("twa_deg", radToDeg(r.trueWindAngle_rad));
    f("aws_mps", r.apparentWindSpeed_mps);
    f("awa_deg", radToDeg(r.apparentWindAngle_rad));
    const auto& names = loadNames();
    static const char* axes[] = {"Fx_n", "Fy_n", "Fz_n", "Mx_nm", "My_nm", "Mz_nm"};
    for (std::size_t i = 0; i < names.size(); ++i) {
        const Wrench w = i < r.loads.size() ? r.loads[i] : Wrench{};
        for (int k = 0; k < 3; ++k) f(names[i] + "_" + axes[k], w.force(k));
        for (int k = 0; k < 3; ++k) f(names[i] + "_" + axes[3 + k], w.moment(k));
    }
}

HistoryCsvWriter::HistoryCsvWriter(std::ostream& out, std::string source)
    : out_(out), source_(std::move(source)) {}

void HistoryCsvWriter::write(const HistoryRow& row) {
    if (!headerWritten_) {
        out_ << "# sailtank motion history; hull forces: " << source_
             << "; ground frame (x forward at zero heading, y port, z up), moments about the CG\n";
        out_ << "phase";
        forEachColumn(row, [&](const std::string& name, double) { out_ << ',' << name; });
        out_ << '\n';
        headerWritten_ = true;
    }
    out_ << '"' << row.phase << '"';
    out_ << std::setprecision(10);
    forEachColumn(row, [&](const std::string&, double v) { out_ << ',' << v; });
    out_ << '\n';
}

}  // namespace sailtank
