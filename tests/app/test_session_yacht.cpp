// The session -> YachtModel mapping: every example session maps (or, for the bare Wigley hull,
// fails with the field named), and spot values from the JSON arrive where they should.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "app/SessionError.hpp"
#include "app/SessionFile.hpp"
#include "app/SessionGrid.hpp"
#include "app/SessionHull.hpp"
#include "app/SessionJson.hpp"
#include "app/SessionYacht.hpp"

using namespace sailtank;

namespace {

const std::filesystem::path kSessions =
    std::filesystem::path(SAILTANK_SOURCE_DIR) / "resources" / "sessions";

nlohmann::json rawJson(const std::filesystem::path& p) {
    std::ifstream in(p);
    return nlohmann::json::parse(in);
}

// An example session and its procedure.
struct ExampleProcedure {
    Session session;
    Procedure procedure;
};
ExampleProcedure exampleProcedure(const std::string& name) {
    const std::filesystem::path file = kSessions / name;
    Session s = loadSession(file).session;
    Procedure p = sessionProcedure(s, file);
    return {std::move(s), std::move(p)};
}
}  // namespace

TEST(SessionYacht, EveryIaccSessionMapsAndTheWigleyNamesTheKeel) {
    for (const auto& entry : std::filesystem::directory_iterator(kSessions)) {
        const std::filesystem::path file = entry.path();
        const Session s = loadSession(file).session;
        if (file.filename().string().starts_with("wigley")) {
            try {
                sessionYachtModel(s, file);
                ADD_FAILURE() << file << " mapped without appendages";
            } catch (const SessionError& e) {
                std::printf("%s: %s\n", file.filename().c_str(), e.what());
                EXPECT_EQ(e.location(), "/appendages/keel");
            }
            continue;
        }
        const YachtModel m = sessionYachtModel(s, file);
        std::vector<std::string> warnings;
        const auto hull = sessionFastHullModel(s, file, warnings);
        for (const auto& w : warnings) std::printf("%s\n", w.c_str());
        SailingYacht yacht(m, hull);
        YachtState st = initialYachtState(s);
        const HistoryRow row = yacht.advance(st, sessionTimeStep(s));
        std::printf("%-34s phases %zu, dt %.4f s, first step: speed %.4f m/s, heel %.3f deg\n",
                    file.filename().c_str(), m.procedure.phases.size(), sessionTimeStep(s),
                    row.speed_mps, radToDeg(row.euler_rad.x()));
        EXPECT_TRUE(std::isfinite(row.speed_mps));
    }
}

TEST(SessionYacht, CourseChangeValuesArriveWhereTheyShould) {
    const std::filesystem::path file = kSessions / "iacc-course-change-case1.json";
    const nlohmann::json j = rawJson(file);
    const Session s = loadSession(file).session;
    const YachtModel m = sessionYachtModel(s, file);

    EXPECT_EQ(m.mass.mass_kg, j["mass"]["mass_kg"].get<double>());
    const double kxx = j["mass"]["radii_of_gyration_m"][0].get<double>();
    EXPECT_DOUBLE_EQ(m.mass.inertia_kgm2(0, 0), 24500.0 * kxx * kxx);
    EXPECT_EQ(m.mass.centreOfGravity.z(), j["mass"]["cg_m"][2].get<double>());

    const auto& keel = j["appendages"]["keel"];
    EXPECT_EQ(m.appendages.keel.planform.span_m, keel["span_m"].get<double>());
    EXPECT_EQ(m.appendages.keel.root.z(), keel["position_m"][2].get<double>());
    EXPECT_EQ(m.appendages.keel.profileDrag.value(), keel["cd0"].get<double>());
    EXPECT_DOUBLE_EQ(m.appendages.keel.sectionSlopeFactor, 1.0);  // 2 pi per rad
    const auto& rudder = j["appendages"]["rudder"];
    EXPECT_DOUBLE_EQ(m.appendages.rudder.rake_rad, degToRad(rudder["rake_deg"].get<double>()));
    EXPECT_DOUBLE_EQ(m.appendages.rudder.planform.sweepQuarterChord_rad,
                     degToRad(rudder["sweep_deg"].get<double>()));
    EXPECT_EQ(m.appendages.rudder.root.x(), rudder["position_m"][0].get<double>());
    // Trim tab mean chord 0.275 m on a keel of mean chord 1.0 m.
    EXPECT_NEAR(m.appendages.keel.flapChordFraction, 0.275, 1e-12);
    ASSERT_TRUE(m.appendages.bulb.has_value());
    EXPECT_EQ(m.appendages.bulb->planform.rootChord_m, 6.0);
    EXPECT_NEAR(m.appendages.bulb->root.z(), -3.9 + 0.4, 1e-12);
    EXPECT_EQ(m.appendages.interaction.c1, 1.5);
    EXPECT_EQ(m.appendages.interaction.c2, 0.1);

    ASSERT_EQ(m.sails.sails.size(), 2u);
    EXPECT_EQ(m.sails.sails[0].area_m2, 200.0);
    EXPECT_EQ(m.sails.sails[1].centreOfEffort.x(), 3.0);
    EXPECT_EQ(m.sails.sails[1].centreOfEffort.z(), 10.5);

    // 14 kn at TWA 45 deg from the port bow, the boat heading 3 deg (its leeway).
    const YachtState st = initialYachtState(s);
    EXPECT_NEAR(st.wind.trueSpeed_mps, 14.0 * 1852.0 / 3600.0, 1e-12);
    EXPECT_NEAR(radToDeg(st.wind.trueWindAngle(degToRad(3.0))), 45.0, 1e-12);
    EXPECT_EQ(st.wind.gradientExponent, 0.14);
    EXPECT_NEAR(st.body.velocity.x(), 9.0 * 1852.0 / 3600.0, 1e-12);
    const Vec3 e = eulerAngles(st.body.orientation);
    EXPECT_NEAR(radToDeg(e.x()), 25.0, 1e-12);
    EXPECT_NEAR(radToDeg(e.z()), 3.0, 1e-12);

    // Eq. 23 gains per L/U: Gp = Gp' U / L.
    const double u = 9.0 * 1852.0 / 3600.0;
    ASSERT_EQ(m.procedure.phases.size(), 1u);
    const ProcedurePhase& ph = m.procedure.phases[0];
    EXPECT_NEAR(ph.gains->proportional_per_s, 3.75 * u / 17.8, 1e-12);
    EXPECT_EQ(ph.gains->derivative, 3.0);
    EXPECT_NEAR(radToDeg(*ph.targetHeading_rad), 3.0 - 4.0, 1e-12);
    EXPECT_TRUE(*ph.autopilotEngaged);
    EXPECT_NEAR(radToDeg(m.rudderLimits.maxRate_radps), 10.0, 1e-12);
    EXPECT_EQ(ph.dofs[int(Dof::Heave)].mode, DofMode::Fixed);
    EXPECT_EQ(ph.dofs[int(Dof::Roll)].mode, DofMode::Fixed);
    EXPECT_EQ(ph.dofs[int(Dof::Yaw)].mode, DofMode::Free);

    // CFL 0.5 on the 45,000-cell grid (60 lengthwise): dt = 0.5 (17.8 / 60) / U.
    EXPECT_EQ(sessionGridDimensions(s.numerics).ni, 60);
    EXPECT_NEAR(sessionTimeStep(s), 0.5 * 17.8 / 60.0 / u, 1e-15);

    std::vector<std::string> warnings;
    const CanoeBody c = sessionCanoeBody(s, sessionHullSurface(s, file), file, warnings);
    std::printf(
        "canoe body of iacc.hull upright: LWL %.3f m, BWL %.3f m, Tc %.3f m, V %.3f m^3, "
        "Aw %.2f m^2, S %.2f m^2, Cp %.3f, LCB %.3f, LCF %.3f\n",
        c.lwl_m, c.bwl_m, c.draft_m, c.volume_m3, c.waterplaneArea_m2, c.wettedArea_m2,
        c.prismaticCoefficient, c.lcbFraction, c.lcfFraction);
    // The session's sinkage is the free-floating equilibrium: buoyancy = weight.
    EXPECT_NEAR(c.volume_m3 * 1025.0 / 24500.0, 1.0, 0.01);
    EXPECT_NEAR(c.lwl_m, 17.8, 0.5);
}

TEST(SessionYacht, ForcedRollAndLeewayHeelProcedures) {
    {
        const std::filesystem::path file = kSessions / "iacc-forced-roll.json";
        const Session s = loadSession(file).session;
        const Procedure p = sessionProcedure(s, file);
        // 0 -> 60 deg over 0 .. 7.6986 s, then held: one phase, the history in absolute time.
        ASSERT_EQ(p.phases.size(), 1u);
        const DofSetting& roll = p.phases[0].dofs[int(Dof::Roll)];
        EXPECT_EQ(roll.mode, DofMode::Forced);
        EXPECT_EQ(roll.forced.kind, ForcedMotion::Kind::Piecewise);
        EXPECT_EQ(roll.forced.knotTime_s, (std::vector<double>{0.0, 7.6986}));
        ASSERT_EQ(roll.forced.knotValue.size(), 2u);
        EXPECT_EQ(roll.forced.knotValue[0], 0.0);  // upright at the start
        EXPECT_NEAR(radToDeg(roll.forced.knotValue[1]), 60.0, 1e-12);
        const DofKinematics mid = prescribedKinematics(roll, int(Dof::Roll), {}, 0.5 * 7.6986);
        EXPECT_NEAR(radToDeg(mid.q), 30.0, 1e-12);
        EXPECT_NEAR(radToDeg(mid.rate), 60.0 / 7.6986, 1e-12);
        // Towed at Fn 0.35 with no ramp: surge at U = 0.35 sqrt(g 17.8) from the start.
        const double u = 0.35 * std::sqrt(9.80665 * 17.8);
        EXPECT_NEAR(p.phases[0].dofs[int(Dof::Surge)].forced.rate, u, 1e-12);
        EXPECT_EQ(p.phases[0].dofs[int(Dof::Heave)].mode, DofMode::Free);
        EXPECT_NEAR(initialYachtState(s).body.velocity.x(), u, 1e-12);
    }
    {
        const auto [s, p] = exampleProcedure("iacc-heel21-leeway2.json");
        ASSERT_EQ(p.phases.size(), 3u);
        EXPECT_EQ(p.phases[0].name, "accelerate");
        EXPECT_EQ(p.phases[0].duration_s, 20.0);
        EXPECT_EQ(p.phases[0].dofs[int(Dof::Surge)].forced.duration, 20.0);
        EXPECT_EQ(p.phases[1].name, "set heel and leeway");
        const DofSetting& heel = p.phases[1].dofs[int(Dof::Roll)];
        EXPECT_EQ(heel.forced.kind, ForcedMotion::Kind::RampTo);
        EXPECT_NEAR(radToDeg(heel.forced.target), 21.3, 1e-12);
        EXPECT_NEAR(radToDeg(p.phases[1].dofs[int(Dof::Yaw)].forced.target), 2.0, 1e-12);
        EXPECT_EQ(p.phases[1].duration_s, 10.0);
        EXPECT_EQ(p.phases[2].dofs[int(Dof::Heave)].damping, 1.0e5);
        EXPECT_EQ(p.phases[2].dofs[int(Dof::Pitch)].damping, 2.0e6);
        EXPECT_EQ(p.phases[2].dofs[int(Dof::Roll)].mode, DofMode::Fixed);
        // Starts at rest, upright and straight ahead.
        const YachtState st = initialYachtState(s);
        EXPECT_EQ(st.body.velocity.norm(), 0.0);
        EXPECT_EQ(eulerAngles(st.body.orientation).x(), 0.0);
    }
}

TEST(SessionYacht, ADofReleasedLaterIsHeldUntilThen) {
    // The towing tank's release: pitch held through the speed ramp and 2 L/U beyond (27.7 s),
    // then free with its damping; heave free throughout.
    const auto [s, p] = exampleProcedure("iacc-released-9kn.json");
    ASSERT_EQ(p.phases.size(), 3u);
    EXPECT_EQ(p.phases[0].name, "accelerate");
    EXPECT_EQ(p.phases[0].duration_s, 20.0);
    EXPECT_NEAR(p.phases[1].duration_s, 7.7, 1e-12);
    for (int k : {0, 1}) {
        EXPECT_EQ(p.phases[k].dofs[int(Dof::Pitch)].mode, DofMode::Fixed) << "phase " << k;
        EXPECT_EQ(p.phases[k].dofs[int(Dof::Heave)].mode, DofMode::Free) << "phase " << k;
    }
    EXPECT_EQ(p.phases[2].dofs[int(Dof::Pitch)].mode, DofMode::Free);
    EXPECT_EQ(p.phases[2].dofs[int(Dof::Pitch)].damping, 2.0e6);
    EXPECT_EQ(p.phases[2].dofs[int(Dof::Surge)].mode, DofMode::Forced);
    // Saved and read back, the release time survives.
    std::vector<std::string> warnings;
    EXPECT_EQ(sessionFromJson(sessionToJson(s), kSessions / "iacc-released-9kn.json", warnings)
                  .procedure.dof(Dof::Pitch).released_at_s,
              27.7);
}

TEST(SessionYacht, MappingErrorsNameTheField) {
    const std::filesystem::path file = kSessions / "iacc-forced-roll.json";
    Session s = loadSession(file).session;
    s.procedure.dof(Dof::Roll).forced.value.front() = 5.0;
    try {
        sessionProcedure(s, file);
        ADD_FAILURE() << "a forced history not starting at 0 was accepted";
    } catch (const SessionError& e) {
        std::printf("%s\n", e.what());
        EXPECT_EQ(e.location(), "/procedure/dofs/roll/forced/value_deg/0");
    }
    s = loadSession(file).session;
    s.appendages.keel->three_d_factor = 0.7;
    EXPECT_THROW(sessionAppendages(s, file), SessionError);
    s = loadSession(file).session;
    s.appendages.trim_tab->root_chord_m = 3.0;
    try {
        sessionAppendages(s, file);
        ADD_FAILURE() << "a trim tab wider than the keel was accepted";
    } catch (const SessionError& e) {
        EXPECT_EQ(e.location(), "/appendages/trim_tab");
    }
}
