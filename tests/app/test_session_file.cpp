// Session files: example sessions load and are in canonical form, save -> load -> save is
// byte-identical, format_version 1 upgrades, saving is atomic, unknown fields warn, defaults.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "app/SessionError.hpp"
#include "app/SessionFile.hpp"
#include "app/SessionJson.hpp"
#include "solver/core/Scales.hpp"

namespace fs = std::filesystem;
using namespace sailtank;

namespace {

const fs::path kSessions = fs::path(SAILTANK_SOURCE_DIR) / "resources" / "sessions";
const fs::path kData = fs::path(SAILTANK_SOURCE_DIR) / "tests" / "app" / "data";

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// A fresh, empty folder for one test.
fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(SAILTANK_TEST_OUTPUT_DIR) / "app" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::vector<fs::path> exampleSessions() {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(kSessions))
        if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

std::string errorOf(const fs::path& file) {
    try {
        loadSession(file);
    } catch (const SessionError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(SessionFile, ExampleSessionsAreCanonicalAndRoundTrip) {
    const auto files = exampleSessions();
    ASSERT_GE(files.size(), 6u);
    const fs::path dir = scratch("round-trip");
    for (const auto& file : files) {
        SCOPED_TRACE(file.string());
        const LoadedSession loaded = loadSession(file);
        EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
        // The shipped file is exactly what saving writes, so the examples document the layout.
        EXPECT_EQ(sessionText(loaded.session, file), readFile(file));
        const fs::path first = dir / file.filename();
        const fs::path second = dir / ("again-" + file.filename().string());
        saveSession(loaded.session, first);
        const LoadedSession reloaded = loadSession(first);
        EXPECT_TRUE(reloaded.session == loaded.session);
        saveSession(reloaded.session, second);
        const std::string a = readFile(first), b = readFile(second);
        EXPECT_EQ(a, b);
        std::printf("%-32s %6zu bytes, save -> load -> save identical: %s\n",
                    file.filename().c_str(), a.size(), a == b ? "yes" : "no");
    }
}

TEST(SessionFile, ExampleSessionsMatchThePaperCases) {
    const double g = PhysicalConstants{}.gravity;
    const Session wigley = loadSession(kSessions / "wigley-fn0316.json").session;
    const Session upright = loadSession(kSessions / "iacc-upright-9kn.json").session;
    const Session heel = loadSession(kSessions / "iacc-heel21-leeway2.json").session;
    const Session roll = loadSession(kSessions / "iacc-forced-roll.json").session;
    const Session case1 = loadSession(kSessions / "iacc-course-change-case1.json").session;
    const Session case2 = loadSession(kSessions / "iacc-course-change-case2.json").session;
    const double L = upright.hull.reference_length_m;
    const double U = upright.procedure.speed.metresPerSecond(L, g);
    std::printf("IACC L = %.2f m, Fn 0.35 -> U = %.4f m/s = %.3f kn (paper: 9.0 kn)\n", L, U, mpsToKnots(U));
    EXPECT_NEAR(mpsToKnots(U), 9.0, 0.05);
    const double Uw = wigley.procedure.speed.metresPerSecond(wigley.hull.reference_length_m, g);
    EXPECT_NEAR(Uw / std::sqrt(g * wigley.hull.reference_length_m), 0.316, 1e-12);
    EXPECT_EQ(heel.hull.attitude.heel_deg, 21.3);
    EXPECT_EQ(heel.hull.attitude.leeway_deg, 2.0);
    // Forced roll: 30 deg per non-dimensional time unit L/U, heave free.
    const ForcedHistory& h = roll.procedure.dof(Dof::Roll).forced;
    const double rate = (h.at(h.time_s.back()) - h.at(0.0)) / h.time_s.back() * (L / U);
    std::printf("forced roll rate %.4f deg per L/U (paper: 30)\n", rate);
    EXPECT_NEAR(rate, 30.0, 1e-3);
    EXPECT_EQ(roll.procedure.dof(Dof::Heave).mode, DofMode::Free);
    for (const Session* s : {&case1, &case2}) {
        EXPECT_EQ(s->wind->true_wind_angle_deg, 45.0);
        EXPECT_EQ(s->hull.attitude.leeway_deg, 3.0);
        EXPECT_EQ(std::abs(s->autopilot->target_heading_deg), 4.0);
        EXPECT_EQ(s->autopilot->gd, 3.0);
        EXPECT_NEAR(mpsToKnots(s->procedure.speed.metresPerSecond(L, g)), 9.0, 1e-12);
        for (Dof d : {Dof::Pitch, Dof::Roll, Dof::Heave}) EXPECT_EQ(s->procedure.dof(d).mode, DofMode::Fixed);
    }
    EXPECT_EQ(case1.autopilot->gp, 3.75);
    EXPECT_EQ(case2.autopilot->gp, 1.88);
}

TEST(SessionFile, UpgradesFormatVersion1) {
    const LoadedSession v1 = loadSession(kData / "v1-wigley-wind.json");
    const LoadedSession v2 = loadSession(kData / "v2-wigley-wind.json");
    ASSERT_EQ(v1.warnings.size(), 1u);
    EXPECT_NE(v1.warnings[0].find("/format_version: upgraded from format_version 1"), std::string::npos)
        << v1.warnings[0];
    EXPECT_TRUE(v2.warnings.empty());
    ASSERT_TRUE(v1.session.wind.has_value());
    EXPECT_EQ(v1.session.wind->true_wind_speed.unit, SpeedValue::Unit::Knots);
    EXPECT_EQ(v1.session.wind->true_wind_speed.value, 12.5);
    EXPECT_EQ(v1.session.wind->true_wind_angle_deg, 40.0);
    EXPECT_TRUE(v1.session == v2.session);
    const std::string text = sessionText(v1.session, "v1");
    EXPECT_NE(text.find("\"format_version\": 2"), std::string::npos);
    EXPECT_NE(text.find("\"true_wind_speed_kn\": 12.5"), std::string::npos);
    EXPECT_EQ(text.find("\"speed_knots\":"), std::string::npos);
}

TEST(SessionFile, SaveIsAtomic) {
    const fs::path dir = scratch("atomic");
    const fs::path file = dir / "session.json";
    Session s = loadSession(kSessions / "wigley-fn0316.json").session;
    saveSession(s, file);
    const std::string before = readFile(file);

    // A value that cannot be written fails before the disk is touched, naming the field.
    Session nan = s;
    nan.mass.mass_kg = std::nan("");
    try {
        saveSession(nan, file);
        ADD_FAILURE() << "saving a NaN mass did not fail";
    } catch (const SessionError& e) {
        std::printf("NaN mass: %s\n", e.what());
        EXPECT_EQ(e.location(), "/mass/mass_kg");
    }
    Session utf = s;
    utf.description = "bad \xff\xfe bytes";
    EXPECT_THROW(saveSession(utf, file), SessionError);
    EXPECT_EQ(readFile(file), before);

    // A failing rename (the target is a folder) removes its temporary file.
    const fs::path folder = dir / "taken";
    fs::create_directories(folder);
    try {
        saveSession(s, folder);
        ADD_FAILURE() << "saving onto a folder did not fail";
    } catch (const SessionError& e) {
        std::printf("onto a folder: %s\n", e.what());
        EXPECT_NE(std::string(e.what()).find("cannot save"), std::string::npos);
    }
    // A folder that does not exist.
    EXPECT_THROW(saveSession(s, dir / "no-such-folder" / "s.json"), SessionError);

    int entries = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        ++entries;
        EXPECT_TRUE(e.path() == file || e.path() == folder) << "left behind: " << e.path();
    }
    EXPECT_EQ(entries, 2);
    EXPECT_EQ(readFile(file), before);

    // And a good save replaces the content completely.
    s.description = "changed";
    saveSession(s, file);
    EXPECT_EQ(loadSession(file).session.description, "changed");
}

TEST(SessionFile, UnknownFieldsWarnWithTheirPointer) {
    const LoadedSession loaded = loadSession(kData / "unknown-fields.json");
    for (const auto& w : loaded.warnings) std::printf("%s\n", w.c_str());
    ASSERT_EQ(loaded.warnings.size(), 3u);
    const auto has = [&](const std::string& fragment) {
        return std::any_of(loaded.warnings.begin(), loaded.warnings.end(),
                           [&](const std::string& w) { return w.find(fragment) != std::string::npos; });
    };
    EXPECT_TRUE(has("/hull/wigley/colour: unknown field"));
    EXPECT_TRUE(has("/skipper: unknown field"));
    EXPECT_TRUE(has("/procedure/dofs/heave/damping_n_s_per_m: ignored: used only when mode is damped"));
    EXPECT_TRUE(has("unknown-fields.json: warning:"));
    EXPECT_EQ(loaded.session.procedure.dof(Dof::Heave).mode, DofMode::Free);
    EXPECT_EQ(loaded.session.procedure.dof(Dof::Heave).damping, 0.0);
}

TEST(SessionFile, DefaultsOfAMinimalSession) {
    const Session s = loadSession(kData / "v2-wigley-wind.json").session;
    EXPECT_EQ(s.hull.reference_length_m, 4.0);  // the Wigley length
    EXPECT_EQ(std::get<WigleyHull>(s.hull.shape).freeboard(), 0.25);
    EXPECT_EQ(std::get<GridCells>(s.numerics.grid).cells, 45000);
    EXPECT_EQ(s.numerics.time_step.kind, TimeStepSpec::Kind::Cfl);
    EXPECT_EQ(s.numerics.time_step.value, 0.5);
    EXPECT_EQ(s.numerics.turbulence_model, TurbulenceModel::Hybrid);
    EXPECT_EQ(s.procedure.speed_ramp_time_s, 10.0);
    for (int i = 0; i < kDofCount; ++i) EXPECT_EQ(s.procedure.dofs[i].mode, DofMode::Fixed);
    EXPECT_EQ(s.wind->gradient_exponent, 0.0);
    EXPECT_EQ(s.view.camera, CameraPreset::Perspective);
    EXPECT_FALSE(s.restart.has_value());
    // Radii of gyration default to 0.12 L, 0.25 L, 0.25 L.
    const Mat3 I = inertiaTensor(s.mass, 4.0);
    EXPECT_NEAR(I(0, 0), 182.22 * 0.48 * 0.48, 1e-9);
    EXPECT_NEAR(I(1, 1), 182.22 * 1.0, 1e-9);
    EXPECT_EQ(I(0, 1), 0.0);
    // Procedure bindings of the paper.
    EXPECT_EQ(defaultDofModes(ProcedureType::LeewayHeel)[static_cast<int>(Dof::Pitch)], DofMode::Free);
    EXPECT_EQ(defaultDofModes(ProcedureType::Acceleration)[static_cast<int>(Dof::Heave)], DofMode::Free);
    EXPECT_EQ(defaultDofModes(ProcedureType::Acceleration)[static_cast<int>(Dof::Pitch)], DofMode::Fixed);
}

TEST(SessionModel, FoilSpeedAndHistoryFormulas) {
    FoilSpec f;
    f.span_m = 3.0;
    f.root_chord_m = 1.2;
    f.tip_chord_m = 0.8;
    EXPECT_NEAR(f.area_m2(), 3.0, 1e-15);
    EXPECT_NEAR(f.aspectRatio(), 3.0, 1e-15);
    EXPECT_NEAR(f.threeDFactor(), 0.6, 1e-15);  // lifting line lambda / (lambda + 2)
    f.three_d_factor = 0.7;
    EXPECT_EQ(f.threeDFactor(), 0.7);
    EXPECT_NEAR((SpeedValue{SpeedValue::Unit::Knots, 9.0}.metresPerSecond(1.0, 9.81)), 9.0 * 1852.0 / 3600.0, 1e-12);
    EXPECT_NEAR((SpeedValue{SpeedValue::Unit::FroudeNumber, 0.5}.metresPerSecond(4.0, 9.0)), 3.0, 1e-15);
    const ForcedHistory h{{0.0, 2.0, 4.0}, {0.0, 10.0, 0.0}};
    EXPECT_EQ(h.at(-1.0), 0.0);
    EXPECT_NEAR(h.at(1.0), 5.0, 1e-15);
    EXPECT_NEAR(h.at(3.5), 2.5, 1e-15);
    EXPECT_EQ(h.at(9.0), 0.0);
    // Leeway is the heading relative to the track (ground x).
    const Attitude a = toAttitude(HullAttitude{10.0, 1.0, 0.2, 3.0});
    EXPECT_NEAR(a.heading_rad, degToRad(3.0), 1e-15);
    EXPECT_NEAR(a.sinkage(), 0.2, 1e-15);
}

TEST(SessionFile, HullFilesAreFoundNextToTheSessionOrInTheHullsFolder) {
    const fs::path dir = scratch("hull-lookup");
    const fs::path other = scratch("hull-lookup-env");
    std::ofstream(dir / "local.hull") << "placeholder: only its presence is checked on load\n";
    std::ofstream(other / "elsewhere.stl") << "solid x\nendsolid x\n";
    const auto writeSession = [&](const std::string& hullFile) {
        const fs::path file = dir / "s.json";
        std::ofstream(file) << R"({"format_version": 2, "hull": {"file": ")" << hullFile
                            << R"(", "reference_length_m": 10.0}, "mass": {"mass_kg": 1000.0, "cg_m": [0, 0, 0]},
                               "procedure": {"type": "towing", "speed_mps": 2.0}})";
        return file;
    };
    const Session local = loadSession(writeSession("local.hull")).session;
    EXPECT_EQ(std::get<HullFileRef>(local.hull.shape).resolved, dir / "local.hull");
    const std::string missing = errorOf(writeSession("elsewhere.stl"));
    std::printf("%s\n", missing.c_str());
    EXPECT_NE(missing.find("/hull/file: expected an existing hull file"), std::string::npos);
    EXPECT_NE(missing.find(dir.string()), std::string::npos);  // it says where it looked
    ::setenv("SAILTANK_HULLS_DIR", other.c_str(), 1);
    const Session env = loadSession(writeSession("elsewhere.stl")).session;
    ::unsetenv("SAILTANK_HULLS_DIR");
    EXPECT_EQ(std::get<HullFileRef>(env.hull.shape).resolved, other / "elsewhere.stl");
    // The saved form keeps the name as written.
    EXPECT_NE(sessionText(env, "s").find("\"file\": \"elsewhere.stl\""), std::string::npos);
}

TEST(SessionFile, RestartStateIsKeptVerbatim) {
    const fs::path dir = scratch("restart");
    Session s = loadSession(kSessions / "wigley-fn0316.json").session;
    s.restart = nlohmann::ordered_json::parse(
        R"({"time_s": 12.5, "step": 250, "zeta": {"b": [1, 2.5e-3], "a": "second"}, "origin_m": [0.0, 0.0, 0.01]})");
    saveSession(s, dir / "r.json");
    const Session back = loadSession(dir / "r.json").session;
    ASSERT_TRUE(back.restart.has_value());
    EXPECT_EQ(back.restart->dump(), s.restart->dump());  // key order kept too
    EXPECT_TRUE(back == s);
}

TEST(SessionFile, MalformedJsonNamesLineAndColumn) {
    const std::string e = errorOf(kData / "bad" / "malformed-missing-comma.json");
    std::printf("%s\n", e.c_str());
    EXPECT_NE(e.find("line 19, column 13: malformed JSON"), std::string::npos);
    const std::string missing = errorOf(kData / "no-such-session.json");
    EXPECT_NE(missing.find("no-such-session.json: cannot open"), std::string::npos);
}

// Never a crash: every field of an example replaced by a value of each wrong kind, and every
// truncation of the file, either loads or throws a SessionError naming the file.
TEST(SessionFile, EveryMutationLoadsOrGivesASessionError) {
    using Json = nlohmann::ordered_json;
    const fs::path source = kSessions / "iacc-course-change-case1.json";
    const std::string text = readFile(source);
    const Json original = Json::parse(text);
    const Json replacements[] = {Json(nullptr), Json("text"), Json(-1.0), Json(1e300), Json(0),
                                 Json::array({1, 2}), Json::object({{"x", 1}}), Json(true)};
    std::vector<Json::json_pointer> leaves;
    const std::function<void(const Json&, const Json::json_pointer&)> walk = [&](const Json& v,
                                                                                const Json::json_pointer& p) {
        leaves.push_back(p);
        if (v.is_object())
            for (const auto& item : v.items()) walk(item.value(), p / item.key());
        if (v.is_array())
            for (std::size_t i = 0; i < v.size(); ++i) walk(v[i], p / i);
    };
    walk(original, Json::json_pointer());
    int loaded = 0, rejected = 0, other = 0;
    std::vector<std::string> warnings;
    for (const auto& leaf : leaves) {
        for (const Json& r : replacements) {
            Json doc = original;
            doc[leaf] = r;
            try {
                sessionFromJson(doc, source, warnings);
                ++loaded;
            } catch (const SessionError& e) {
                ++rejected;
                EXPECT_EQ(e.file(), source.string());
            } catch (const std::exception& e) {
                ++other;
                ADD_FAILURE() << leaf.to_string() << " = " << r.dump() << ": " << e.what();
            }
        }
    }
    for (std::size_t n = 0; n < text.size(); n += 7) {
        const fs::path cut = scratch("truncated") / "cut.json";
        std::ofstream(cut, std::ios::binary) << text.substr(0, n);
        try {
            loadSession(cut);
            ADD_FAILURE() << "a file cut at byte " << n << " loaded";
        } catch (const SessionError& e) {
            ++rejected;
        } catch (const std::exception& e) {
            ++other;
            ADD_FAILURE() << "cut at " << n << ": " << e.what();
        }
    }
    std::printf("%zu fields x %zu wrong values and %zu truncations: %d loaded, %d SessionError, %d other\n",
                leaves.size(), std::size(replacements), text.size() / 7 + 1, loaded, rejected, other);
    EXPECT_EQ(other, 0);
    EXPECT_GT(rejected, loaded);
}
