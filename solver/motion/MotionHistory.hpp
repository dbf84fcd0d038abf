#pragma once
// Time history of a run: one row per step with the state and every load by component, and a
// CSV writer (SI units, angles in degrees in the file; the hull-force source in a header line).
#include <array>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "solver/motion/RigidBody.hpp"

namespace sailtank {

struct HistoryRow {
    double time_s = 0.0;
    std::string phase;
    Vec3 position = Vec3::Zero();     // CG, ground
    Vec3 euler_rad = Vec3::Zero();    // heel, trim, heading
    Vec3 velocity = Vec3::Zero();     // ground
    Vec3 angularVelocity = Vec3::Zero();  // body
    double speed_mps = 0.0;           // horizontal speed of the CG
    double leeway_rad = 0.0;          // heading minus course of the CG
    double rudder_rad = 0.0;
    double trimTab_rad = 0.0;
    double trueWindSpeed_mps = 0.0;
    double trueWindAngle_rad = 0.0;
    double apparentWindSpeed_mps = 0.0;
    double apparentWindAngle_rad = 0.0;
    double headingError_rad = 0.0;
    // Loads, ground frame, moments about the CG, in the order of loadNames().
    std::vector<Wrench> loads;
};

// Names of the load components recorded by SailingYacht, in row order.
const std::vector<std::string>& loadNames();

// Visits every CSV column of a row as (name, value): one definition for header and values.
void forEachColumn(const HistoryRow& row, const std::function<void(const std::string&, double)>& f);

class HistoryCsvWriter {
public:
    // `source` labels the hull forces (e.g. the HullForces name()); written as a comment line.
    HistoryCsvWriter(std::ostream& out, std::string source);
    void write(const HistoryRow& row);

private:
    std::ostream& out_;
    std::string source_;
    bool headerWritten_ = false;
};

}  // namespace sailtank
