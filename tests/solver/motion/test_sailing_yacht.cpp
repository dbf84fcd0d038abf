// The coupled boat with the fast hull model: the towing-tank procedure, and the paper's
// course-change manoeuvre (4 deg at TWA 45 deg, 9 kn, leeway 3 deg; pitch, roll, heave fixed)
// for the two autopilot gain sets. Histories go to the test output directory.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "IaccYacht.hpp"

using namespace sailtank;
using namespace sailtank::testing;

namespace {

const ReferenceScales kScales = [] {
    ReferenceScales s;
    s.length_m = kIaccLwl;
    s.speed_mps = knotsToMps(9.0);
    return s;
}();

std::filesystem::path outputDir() {
    const std::filesystem::path d = std::filesystem::path(SAILTANK_TEST_OUTPUT_DIR) / "motion";
    std::filesystem::create_directories(d);
    return d;
}

struct ManoeuvreResult {
    std::vector<HistoryRow> rows;
    SailingTrim trim;
    std::string source;
};

// Pitch, roll, heave fixed (heel 20 deg); surge, sway, yaw free; steady for 2 L/U, then the
// target heading steps 4 deg to starboard (bearing away: TWA 45 -> 49 deg).
ManoeuvreResult courseChange(double gp, double gd, double duration_nd) {
    const double t = kScales.timeScale_s();
    ProcedurePhase steady = freeRunningProcedure({Dof::Heave, Dof::Roll, Dof::Pitch}).phases.front();
    steady.name = "steady";
    steady.duration_s = 2.0 * t;
    steady.targetHeading_rad = 0.0;
    steady.gains = AutopilotGains::fromNonDimensionalGains(gp, gd, kScales);
    ProcedurePhase turn = steady;
    turn.name = "course change";
    turn.duration_s = 0.0;
    turn.targetHeading_rad = degToRad(-4.0);
    auto hull = iaccFastHull();
    SailingYacht yacht(iaccModel({{steady, turn}}), hull);

    YachtState s;
    const double leeway = degToRad(3.0);
    s.body.position = Vec3(0.0, 0.0, -2.7);
    s.body.orientation = quaternionFromEuler(degToRad(20.0), 0.0, 0.0);
    s.body.velocity = kScales.speed_mps * Vec3(std::cos(-leeway), std::sin(-leeway), 0.0);
    s.wind = Wind::fromTrueWindAngle(6.0, degToRad(45.0), 0.0);
    ManoeuvreResult out;
    out.trim = yacht.balance(s, degToRad(45.0));
    s.wind = Wind::fromTrueWindAngle(out.trim.trueWindSpeed_mps, degToRad(45.0), 0.0);
    s.rudder_rad = out.trim.rudder_rad;
    s.trimTab_rad = out.trim.trimTab_rad;
    out.source = yacht.hullForces().name();
    const double dt = 0.01 * t;
    out.rows.push_back(yacht.record(s));
    const int steps = static_cast<int>(std::lround((2.0 + duration_nd) * t / dt));
    for (int n = 0; n < steps; ++n) out.rows.push_back(yacht.advance(s, dt));
    return out;
}

void writeHistory(const ManoeuvreResult& r, const std::string& file) {
    std::ofstream f(outputDir() / file);
    HistoryCsvWriter w(f, r.source);
    for (const HistoryRow& row : r.rows) w.write(row);
}

}  // namespace

TEST(SailingYacht, TowingTankProcedure) {
    TowingTankTest tow;
    tow.speed_mps = kScales.speed_mps;
    tow.accelerationTime_s = 20.0;
    tow.heel_rad = degToRad(20.0);
    tow.leeway_rad = degToRad(3.0);
    tow.attitudeRampTime_s = 20.0;
    tow.heaveDamping = 2.0e5;
    tow.pitchDamping = 5.0e6;
    SailingYacht yacht(iaccModel(towingTankProcedure(tow)), iaccFastHull());
    YachtState s;
    s.body.position = Vec3(0.0, 0.0, -2.7);
    HistoryRow row;
    const double dt = 0.02;
    std::string phases;
    for (int n = 0; n < 3000; ++n) {
        row = yacht.advance(s, dt);
        if (phases.find(row.phase) == std::string::npos) phases += "[" + row.phase + "]";
    }
    double applied = 0.0;
    for (std::size_t i = 0; i + 2 < row.loads.size(); ++i) applied += row.loads[i].force.x();
    const double towing = row.loads.back().force.x();
    std::printf("phases %s; t = %.1f s: speed %.5f m/s, heel %.6f deg, leeway %.6f deg, heading %.6f, "
                "trim %.4f deg, heave %.5f m\n", phases.c_str(), row.time_s, row.speed_mps,
                radToDeg(row.euler_rad.x()), radToDeg(row.leeway_rad), radToDeg(row.euler_rad.z()),
                radToDeg(row.euler_rad.y()), row.position.z());
    std::printf("towing force %.3f N balances the applied x loads %.3f N (hull %.3f, keel %.3f, "
                "bulb %.3f, rudder %.3f, sails %.3f)\n", towing, applied, row.loads[1].force.x(),
                row.loads[3].force.x(), row.loads[4].force.x(), row.loads[5].force.x(), row.loads[2].force.x());
    EXPECT_EQ(phases, "[accelerate][set heel and leeway][measure]");
    EXPECT_NEAR(row.speed_mps, kScales.speed_mps, 1e-9);
    EXPECT_NEAR(row.euler_rad.x(), degToRad(20.0), 1e-12);
    EXPECT_NEAR(row.leeway_rad, degToRad(3.0), 1e-12);
    EXPECT_NEAR(towing + applied, 0.0, 1e-6 * std::abs(towing));
    EXPECT_GT(towing, 1000.0);
    EXPECT_LT(std::abs(row.velocity.z()), 1e-4);  // heave settled under its damping
}

TEST(SailingYacht, ForcedRollAtThirtyDegreesPerTimeUnit) {
    // Paper: upright at Fn 0.35, rolled at 30 deg per L/U about the CG, heave free.
    const double rate = degToRad(30.0) / kScales.timeScale_s();
    SailingYacht yacht(iaccModel(forcedRollProcedure(kScales.speed_mps, 20.0, rate, 1.0, 2.0e5)),
                       iaccFastHull());
    YachtState s;
    s.body.position = Vec3(0.0, 0.0, -2.7);
    const double dt = 0.01;
    HistoryRow row;
    for (int n = 0; n < 2000 + 200; ++n) row = yacht.advance(s, dt);
    // 2 s of rolling: 1 s ramp (mean rate half) + 1 s at the full rate.
    std::printf("%s: t = %.2f s, heel %.6f deg (exact %.6f), roll rate %.6f deg/s (%.6f), heave %.5f m\n",
                row.phase.c_str(), row.time_s, radToDeg(row.euler_rad.x()), radToDeg(1.5 * rate),
                row.angularVelocity.x() * 180.0 / kPi, radToDeg(rate), row.position.z());
    EXPECT_EQ(row.phase, "forced roll");
    EXPECT_NEAR(row.euler_rad.x(), 1.5 * rate, 1e-9);
    EXPECT_NEAR(row.angularVelocity.x(), rate, 1e-9);
    EXPECT_NEAR(row.speed_mps, kScales.speed_mps, 1e-9);
}

TEST(SailingYacht, AForcedHistoryHoldsItsKnotsBetweenSteps) {
    // A roll history whose knots fall between the rigid-body steps (dt 0.05 s), through a
    // reversal: at every step heel and roll rate are the history's, whatever the phases do.
    const std::vector<double> knots_s = {0.0, 0.13, 1.01, 1.17, 2.29, 2.47};
    const std::vector<double> heel_deg = {0.0, 2.0, 25.0, 24.0, -25.0, -25.0};
    ForcedMotion roll{ForcedMotion::Kind::Piecewise};
    roll.knotTime_s = knots_s;
    for (double v : heel_deg) roll.knotValue.push_back(degToRad(v));
    ProcedurePhase first;
    first.name = "first";
    first.duration_s = 0.33;
    for (auto& d : first.dofs) d = DofSetting::fixed();
    first.dofs[0] = DofSetting::forcedBy({ForcedMotion::Kind::Rate, 0.0, kScales.speed_mps, 0.0});
    first.dofs[2] = DofSetting::free(2.0e5);
    first.dofs[3] = DofSetting::forcedBy(roll);
    ProcedurePhase second = first;
    second.name = "second";
    SailingYacht yacht(iaccModel({{first, second}}), iaccFastHull());
    YachtState s;
    s.body.position = Vec3(0.0, 0.0, -2.7);
    s.body.velocity = Vec3(kScales.speed_mps, 0.0, 0.0);
    auto history = [&](double t) {
        std::size_t i = 1;
        while (i + 1 < knots_s.size() && t > knots_s[i]) ++i;
        const double w = std::clamp((t - knots_s[i - 1]) / (knots_s[i] - knots_s[i - 1]), 0.0, 1.0);
        return degToRad((1.0 - w) * heel_deg[i - 1] + w * heel_deg[i]);
    };
    double worst = 0.0, lowest = 0.0;
    for (int n = 0; n < 60; ++n) {
        const HistoryRow row = yacht.advance(s, 0.05);
        worst = std::max(worst, std::abs(row.euler_rad.x() - history(row.time_s)));
        lowest = std::min(lowest, row.euler_rad.x());
    }
    std::printf("60 steps of 0.05 s: largest heel error %.3e deg, lowest heel %.9f deg (history "
                "-25), end %.9f deg\n", radToDeg(worst), radToDeg(lowest),
                radToDeg(eulerAngles(s.body.orientation).x()));
    EXPECT_LT(worst, 1e-12);
    EXPECT_NEAR(radToDeg(lowest), -25.0, 1e-10);
    EXPECT_NEAR(radToDeg(generalisedRates(s.body)(3)), 0.0, 1e-10);  // held after the last knot
}

TEST(SailingYacht, PhasesBeginAtTheirScheduledTimes) {
    // Phases of 0.33 s with steps of 0.1 s: each begins at the first step at or after the sum of
    // the durations before it (0.33, 0.66, 0.99 -> 0.4, 0.7, 1.0), the lateness not carried on.
    ProcedurePhase phase;
    phase.duration_s = 0.33;
    for (auto& d : phase.dofs) d = DofSetting::fixed();
    Procedure p;
    for (const char* name : {"a", "b", "c", "d"}) {
        phase.name = name;
        p.phases.push_back(phase);
    }
    SailingYacht yacht(iaccModel(p), iaccFastHull());
    YachtState s;
    s.body.position = Vec3(0.0, 0.0, -2.7);
    std::string begins;
    std::string last;
    for (int n = 0; n < 12; ++n) {
        const double t = s.body.time_s;
        const HistoryRow row = yacht.advance(s, 0.1);
        if (row.phase != last) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%s@%.1f ", row.phase.c_str(), t);
            begins += buf;
            last = row.phase;
        }
    }
    std::printf("phases begin: %s\n", begins.c_str());
    EXPECT_EQ(begins, "a@0.0 b@0.4 c@0.7 d@1.0 ");
}

TEST(SailingYacht, ResumedRunMatchesUninterruptedBitForBit) {
    // Everything needed to resume is in YachtState: a copy taken mid-manoeuvre, continued by a
    // new SailingYacht, reproduces the uninterrupted run exactly.
    const double t = kScales.timeScale_s();
    ProcedurePhase steady = freeRunningProcedure({Dof::Heave, Dof::Roll, Dof::Pitch}).phases.front();
    steady.duration_s = 0.5 * t;
    steady.gains = AutopilotGains::fromNonDimensionalGains(3.75, 3.0, kScales);
    ProcedurePhase turn = steady;
    turn.name = "turn";
    turn.targetHeading_rad = degToRad(-4.0);
    const YachtModel model = iaccModel({{steady, turn}});
    YachtState s;
    s.body.position = Vec3(0.0, 0.0, -2.7);
    s.body.orientation = quaternionFromEuler(degToRad(20.0), 0.0, 0.0);
    s.body.velocity = Vec3(kScales.speed_mps, 0.0, 0.0);
    s.wind = Wind::fromTrueWindAngle(4.0, degToRad(45.0), 0.0);
    SailingYacht first(model, iaccFastHull());
    YachtState saved;
    HistoryRow uninterrupted;
    for (int n = 0; n < 400; ++n) {
        if (n == 150) saved = s;
        uninterrupted = first.advance(s, 0.01 * t);
    }
    SailingYacht second(model, iaccFastHull());
    HistoryRow resumed;
    for (int n = 150; n < 400; ++n) resumed = second.advance(saved, 0.01 * t);
    std::printf("after 400 steps: heading %.15f / %.15f deg, rudder %.15f / %.15f deg\n",
                radToDeg(uninterrupted.euler_rad.z()), radToDeg(resumed.euler_rad.z()),
                radToDeg(uninterrupted.rudder_rad), radToDeg(resumed.rudder_rad));
    EXPECT_EQ(saved.body.position, s.body.position);
    EXPECT_EQ(saved.body.orientation.coeffs(), s.body.orientation.coeffs());
    EXPECT_EQ(saved.rudder_rad, s.rudder_rad);
    EXPECT_EQ(saved.autopilot.commandedRudder_rad, s.autopilot.commandedRudder_rad);
    EXPECT_EQ(saved.stepCount, s.stepCount);
}

TEST(SailingYacht, ControlsChangeWhenAPhaseBegins) {
    ProcedurePhase hold;
    hold.name = "hold";
    hold.duration_s = 1.0;
    for (auto& d : hold.dofs) d = DofSetting::fixed();
    ProcedurePhase change = hold;
    change.name = "new wind and gains";
    change.wind = Wind::fromTrueWindAngle(8.0, degToRad(60.0), 0.0);
    change.gains = AutopilotGains{0.4, 2.5};
    change.targetHeading_rad = degToRad(10.0);
    change.rudder_rad = degToRad(5.0);
    change.trimTab_rad = degToRad(-2.0);
    SailingYacht yacht(iaccModel({{hold, change}}), iaccFastHull());
    YachtState s;
    s.body.position = Vec3(0.0, 0.0, -2.7);
    HistoryRow row;
    for (int n = 0; n < 150; ++n) row = yacht.advance(s, 0.01);
    std::printf("%s: TWS %.3f m/s, TWA %.3f deg, rudder %.3f deg, tab %.3f deg, gains (%.2f, %.2f), "
                "autopilot %s\n", row.phase.c_str(), row.trueWindSpeed_mps, radToDeg(row.trueWindAngle_rad),
                radToDeg(row.rudder_rad), radToDeg(row.trimTab_rad), s.autopilot.gains.proportional_per_s,
                s.autopilot.gains.derivative, s.autopilot.engaged ? "engaged" : "off");
    EXPECT_EQ(row.phase, "new wind and gains");
    EXPECT_NEAR(row.trueWindSpeed_mps, 8.0, 1e-12);
    EXPECT_NEAR(row.trueWindAngle_rad, degToRad(60.0), 1e-12);
    EXPECT_NEAR(row.rudder_rad, degToRad(5.0), 1e-12);  // autopilot off: the rudder stays
    EXPECT_NEAR(row.trimTab_rad, degToRad(-2.0), 1e-12);
    EXPECT_EQ(s.autopilot.gains.derivative, 2.5);
    EXPECT_EQ(s.autopilot.targetHeading_rad, degToRad(10.0));
    EXPECT_GT(row.apparentWindSpeed_mps, 0.0);
}

TEST(SailingYacht, BadInputNamesTheField) {
    YachtModel m = iaccModel(freeRunningProcedure());
    m.mass.mass_kg = -1.0;
    try {
        SailingYacht y(m, iaccFastHull());
        ADD_FAILURE() << "negative mass accepted";
    } catch (const std::invalid_argument& e) {
        std::printf("%s\n", e.what());
        EXPECT_NE(std::string(e.what()).find("mass.mass_kg"), std::string::npos);
    }
    Procedure p = towingTankProcedure({});
    p.phases[1].duration_s = 0.0;
    try {
        validate(p);
        ADD_FAILURE() << "zero phase duration accepted";
    } catch (const std::invalid_argument& e) {
        std::printf("%s\n", e.what());
        EXPECT_NE(std::string(e.what()).find("duration_s"), std::string::npos);
    }
}

TEST(SailingYacht, CourseChangeBothGainSetsSettle) {
    const double tStar = kScales.timeScale_s();
    const double duration = 40.0;  // L/U after the order
    std::printf("time scale L/U = %.4f s; gains per non-dimensional time: Gp_SI = Gp' U/L, Gd_SI = Gd'\n",
                tStar);
    struct Case {
        const char* name;
        double gp, gd;
    };
    const Case cases[] = {{"case 1", 3.75, 3.0}, {"case 2", 1.88, 3.0}};
    double endSpeed[2], peakAccel[2], speedAt10[2], maxRudder[2], overshoot[2];
    for (int c = 0; c < 2; ++c) {
        const ManoeuvreResult r = courseChange(cases[c].gp, cases[c].gd, duration);
        writeHistory(r, std::string("course_change_") + (c == 0 ? "case1" : "case2") + ".csv");
        if (c == 0) {
            std::printf("balanced start (9 kn, TWA 45, leeway 3, heel 20): TWS %.4f m/s (%.3f kn), rudder "
                        "%.4f deg, trim tab %.4f deg, residual (%.2e N, %.2e N, %.2e N m), %d iterations\n",
                        r.trim.trueWindSpeed_mps, mpsToKnots(r.trim.trueWindSpeed_mps),
                        radToDeg(r.trim.rudder_rad), radToDeg(r.trim.trimTab_rad), r.trim.residual.x(),
                        r.trim.residual.y(), r.trim.residual.z(), r.trim.iterations);
            EXPECT_TRUE(r.trim.converged);
        }
        const double u0 = r.rows.front().speed_mps;
        peakAccel[c] = 0.0;
        maxRudder[c] = 0.0;
        overshoot[c] = 0.0;
        std::printf("%s (Gp %.2f, Gd %.2f): %8s %10s %10s %10s %10s %10s\n", cases[c].name, cases[c].gp,
                    cases[c].gd, "t'", "speed/U0", "heading", "rudder", "leeway", "AWA");
        for (std::size_t i = 1; i < r.rows.size(); ++i) {
            const HistoryRow& row = r.rows[i];
            const double tn = row.time_s / tStar - 2.0;
            if (tn > 0.0) {
                const double a = (row.speed_mps - r.rows[i - 1].speed_mps) / (row.time_s - r.rows[i - 1].time_s);
                peakAccel[c] = std::max(peakAccel[c], std::abs(a));
                maxRudder[c] = std::max(maxRudder[c], std::abs(radToDeg(row.rudder_rad - r.rows.front().rudder_rad)));
                overshoot[c] = std::max(overshoot[c], -radToDeg(row.euler_rad.z()) - 4.0);
            }
            if (std::abs(tn - 10.0) < 1e-6) speedAt10[c] = row.speed_mps / u0;
            if (i % 400 == 0)
                std::printf("%39.2f %10.5f %10.4f %10.4f %10.4f %10.4f\n", tn, row.speed_mps / u0,
                            radToDeg(row.euler_rad.z()), radToDeg(row.rudder_rad), radToDeg(row.leeway_rad),
                            radToDeg(row.apparentWindAngle_rad));
        }
        const HistoryRow& end = r.rows.back();
        const HistoryRow& before = r.rows[r.rows.size() - 201];  // 2 L/U earlier
        endSpeed[c] = end.speed_mps / u0;
        const double speedDrift = std::abs(end.speed_mps - before.speed_mps) / u0;
        std::printf("%s end: heading %.5f deg, yaw rate %.2e deg/s, speed drift over last 2 L/U %.2e, "
                    "overshoot %.4f deg\n", cases[c].name, radToDeg(end.euler_rad.z()),
                    radToDeg(end.angularVelocity.z()), speedDrift, overshoot[c]);
        EXPECT_NEAR(radToDeg(end.euler_rad.z()), -4.0, 0.02);
        EXPECT_LT(std::abs(radToDeg(end.angularVelocity.z())), 0.01);
        EXPECT_LT(speedDrift, 2e-3);
        EXPECT_GT(endSpeed[c], 1.0);  // bearing away gives more drive
    }
    std::printf("summary        %12s %12s %16s %14s %12s\n", "speed(t'=10)", "end speed", "peak |du/dt|",
                "max rudder", "overshoot");
    for (int c = 0; c < 2; ++c)
        std::printf("%-14s %12.6f %12.6f %14.5f m/s2 %11.3f deg %9.3f deg\n", cases[c].name, speedAt10[c],
                    endSpeed[c], peakAccel[c], maxRudder[c], overshoot[c]);
    std::printf("case 2 smoother (lower peak |du/dt|): %s; case 2 faster at t' = 10: %s; end speeds differ "
                "by %.1e U0 (the same steady state at TWA 49 deg)\n",
                peakAccel[1] < peakAccel[0] ? "yes" : "no", speedAt10[1] > speedAt10[0] ? "yes" : "no",
                endSpeed[1] - endSpeed[0]);
    // The history files exist with one header, one comment and one line per row.
    std::ifstream f(outputDir() / "course_change_case2.csv");
    std::string comment, header;
    std::getline(f, comment);
    std::getline(f, header);
    EXPECT_NE(comment.find("fast model (not CFD)"), std::string::npos);
    EXPECT_NE(header.find("rudder_Fy_n"), std::string::npos);
    EXPECT_NE(header.find("sails_Mx_nm"), std::string::npos);
}
