// sailtank-cli on hulls: hydrostatics and equilibrium of the Wigley session against the closed-form
// Wigley values, export-hull files read back (closed, outward, the right volume at any attitude),
// every example session validates, and upgrade rewrites a version-1 file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include "CliRunner.hpp"
#include "app/SessionFile.hpp"
#include "solver/core/Attitude.hpp"

namespace fs = std::filesystem;
using namespace sailtank;
using sailtank::test::runCli;

namespace {

const fs::path kSessions = fs::path(SAILTANK_SOURCE_DIR) / "resources" / "sessions";
const std::string kWigley = (kSessions / "wigley-fn0316.json").string();
// The Wigley session's hull: L/B = 10, B/T = 1.6, freeboard 0.15 m, CG 0.1 m below the waterline.
constexpr double L = 4.0, B = 0.4, T = 0.25, F = 0.15, zG = -0.1, rho = 1025.0;

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(SAILTANK_TEST_OUTPUT_DIR) / "app" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// Wetted area of the Wigley hull below z = 0 by a fine midpoint rule on the exact surface
// y(x, z); independent of the hull model the CLI uses.
double wigleyWettedArea() {
    const int n = 1500;
    double area = 0.0;
    for (int i = 0; i < n; ++i) {
        const double x = -L / 2 + L * (i + 0.5) / n;
        for (int k = 0; k < n; ++k) {
            const double z = -T + T * (k + 0.5) / n;
            const double ex = 1.0 - std::pow(2.0 * x / L, 2), ez = 1.0 - std::pow(z / T, 2);
            const double yx = 0.5 * B * (-8.0 * x / (L * L)) * ez;
            const double yz = 0.5 * B * ex * (-2.0 * z / (T * T));
            area += std::sqrt(1.0 + yx * yx + yz * yz);
        }
    }
    return 2.0 * area * (L / n) * (T / n);
}

void expectRelative(const char* what, double value, double exact, double tolerance) {
    const double error = std::abs(value - exact) / std::abs(exact);
    std::printf("  %-20s %14.8g  exact %14.8g  rel. error %.2e  (tolerance %.1e)\n", what, value, exact,
                error, tolerance);
    EXPECT_LE(error, tolerance) << what;
}

struct Mesh {
    std::vector<Vec3> points;
    std::vector<std::array<long, 3>> triangles;
};

Mesh readVtp(const fs::path& file) {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    Mesh m;
    for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i) {
        double p[3];
        poly->GetPoint(i, p);
        m.points.emplace_back(p[0], p[1], p[2]);
    }
    vtkCellArray* polys = poly->GetPolys();
    polys->InitTraversal();
    vtkIdType n;
    const vtkIdType* ids;
    while (polys->GetNextCell(n, ids)) {
        EXPECT_EQ(n, 3);
        m.triangles.push_back({static_cast<long>(ids[0]), static_cast<long>(ids[1]), static_cast<long>(ids[2])});
    }
    return m;
}

// ASCII STL: every facet's vertices, unshared.
Mesh readStl(const fs::path& file) {
    std::istringstream in(sailtank::test::slurp(file));
    Mesh m;
    std::string word;
    while (in >> word) {
        if (word != "vertex") continue;
        Vec3 p;
        in >> p.x() >> p.y() >> p.z();
        m.points.push_back(p);
        if (m.points.size() % 3 == 0) {
            const long k = static_cast<long>(m.points.size());
            m.triangles.push_back({k - 3, k - 2, k - 1});
        }
    }
    return m;
}

// Volume and centroid of the closed surface by the divergence theorem.
std::pair<double, Vec3> enclosed(const Mesh& m) {
    double volume = 0.0;
    Vec3 moment = Vec3::Zero();
    for (const auto& t : m.triangles) {
        const Vec3 &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]];
        const double v = a.dot(b.cross(c)) / 6.0;
        volume += v;
        moment += v * (a + b + c) / 4.0;
    }
    return {volume, moment / volume};
}

}  // namespace

TEST(CliHull, HydrostaticsJsonOfTheWigleySession) {
    const auto r = runCli("hydrostatics '" + kWigley + "' --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    const auto j = nlohmann::ordered_json::parse(r.out);
    std::vector<std::string> keys;
    for (const auto& item : j.items()) keys.push_back(item.key());
    const std::vector<std::string> expected = {"volume_m3", "displacement_kg", "lcb_m", "vcb_m",
                                               "waterplane_area_m2", "wetted_area_m2", "lwl_m",
                                               "bwl_m", "gm_t_m", "gm_l_m"};
    EXPECT_EQ(keys, expected);
    // Closed forms: V = 4LBT/9, VCB = -3T/8, A_wp = 2LB/3, BM_T = 3B^2/(35T), BM_L = 3L^2/(40T).
    const double V = 4.0 * L * B * T / 9.0;
    std::printf("Wigley L %.1f B %.1f T %.2f upright, CLI hydrostatics --json:\n", L, B, T);
    expectRelative("volume_m3", j["volume_m3"], V, 2e-3);
    expectRelative("displacement_kg", j["displacement_kg"], rho * V, 2e-3);
    std::printf("  %-20s %14.8g  exact %14.8g\n", "lcb_m", j["lcb_m"].get<double>(), 0.0);
    EXPECT_NEAR(j["lcb_m"].get<double>(), 0.0, 1e-4 * L);
    expectRelative("vcb_m", j["vcb_m"], -3.0 * T / 8.0, 2e-3);
    expectRelative("waterplane_area_m2", j["waterplane_area_m2"], 2.0 * L * B / 3.0, 2e-3);
    expectRelative("wetted_area_m2", j["wetted_area_m2"], wigleyWettedArea(), 5e-3);
    expectRelative("lwl_m", j["lwl_m"], L, 2e-3);
    expectRelative("bwl_m", j["bwl_m"], B, 2e-3);
    expectRelative("gm_t_m", j["gm_t_m"], -3.0 * T / 8.0 + 3.0 * B * B / (35.0 * T) - zG, 1e-2);
    expectRelative("gm_l_m", j["gm_l_m"], -3.0 * T / 8.0 + 3.0 * L * L / (40.0 * T) - zG, 2e-3);

    // The table form and an attitude override (the volume of a wall-sided Wigley sunk by s grows
    // by A_wp s exactly while s < freeboard).
    const auto table = runCli("hydrostatics '" + kWigley + "'");
    EXPECT_EQ(table.exitCode, 0);
    EXPECT_NE(table.out.find("displaced volume"), std::string::npos) << table.out;
    const auto sunk = runCli("hydrostatics '" + kWigley + "' --sinkage 0.05 --json");
    ASSERT_EQ(sunk.exitCode, 0) << sunk.err;
    expectRelative("volume, sinkage 0.05", nlohmann::json::parse(sunk.out)["volume_m3"].get<double>(),
                   V + 2.0 * L * B / 3.0 * 0.05, 2e-3);
    // Lifted clear of the water: nothing to compute, exit code 1.
    const auto clear = runCli("hydrostatics '" + kWigley + "' --sinkage -1 --json");
    std::printf("lifted 1 m: exit %d, %s", clear.exitCode, clear.err.c_str());
    EXPECT_EQ(clear.exitCode, 1);
    EXPECT_TRUE(clear.out.empty());
    EXPECT_NE(clear.err.find("clear of the water"), std::string::npos);
}

TEST(CliHull, WigleyFloatsAtItsDesignWaterline) {
    // The session's mass is rho 4LBT/9 with the CG above the LCB: sinkage and trim vanish.
    for (const char* heel : {"", " --free-heel"}) {
        const auto r = runCli("equilibrium '" + kWigley + "' --json" + heel);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const auto j = nlohmann::ordered_json::parse(r.out);
        std::printf("equilibrium%s: sinkage %.3e m, trim %.3e deg, heel %.3e deg, converged %d\n", heel,
                    j["sinkage_m"].get<double>(), j["trim_deg"].get<double>(), j["heel_deg"].get<double>(),
                    j["converged"].get<bool>() ? 1 : 0);
        EXPECT_EQ(j.size(), 4u);
        EXPECT_TRUE(j["converged"].get<bool>());
        EXPECT_NEAR(j["sinkage_m"].get<double>(), 0.0, 2e-3 * T);
        EXPECT_NEAR(j["trim_deg"].get<double>(), 0.0, 1e-2);
        EXPECT_NEAR(j["heel_deg"].get<double>(), 0.0, 1e-2);
    }
    // Ten times the displacement cannot float: a failed computation, exit code 1.
    const fs::path dir = scratch("cli-sinks");
    LoadedSession heavy = loadSession(kWigley);
    heavy.session.mass.mass_kg *= 10.0;
    saveSession(heavy.session, dir / "heavy.json");
    const auto sinks = runCli("equilibrium '" + (dir / "heavy.json").string() + "' --json");
    std::printf("ten times heavier: exit %d, %s", sinks.exitCode, sinks.err.c_str());
    EXPECT_EQ(sinks.exitCode, 1);
    EXPECT_NE(sinks.err.find("equilibrium"), std::string::npos);
}

TEST(CliHull, ExportedHullIsClosedAndPlacedAtTheAttitude) {
    const fs::path dir = scratch("cli-export");
    const double heel = 30.0, trim = 2.0, sinkage = 0.05;
    std::ostringstream attitude;
    attitude << " --heel " << heel << " --trim " << trim << " --sinkage " << sinkage;
    const Mesh upright = [&] {
        const auto r = runCli("export-hull '" + kWigley + "' --out '" + (dir / "upright.vtp").string() + "'");
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return readVtp(dir / "upright.vtp");
    }();
    for (const char* ext : {".vtp", ".stl"}) {
        const fs::path out = dir / (std::string("heeled") + ext);
        const auto r = runCli("export-hull '" + kWigley + "' --out '" + out.string() + "'" + attitude.str());
        ASSERT_EQ(r.exitCode, 0) << r.err;
        std::printf("%s", r.out.c_str());
        const Mesh m = ext == std::string(".vtp") ? readVtp(out) : readStl(out);
        const auto [volume, centroid] = enclosed(m);
        // The closed Wigley hull: 4LBT/9 below the waterline, 2LBF/3 in the wall-sided topsides.
        const double below = 4.0 * L * B * T / 9.0, above = 2.0 * L * B * F / 3.0;
        const Vec3 hullCentroid(0.0, 0.0, (below * (-3.0 * T / 8.0) + above * F / 2.0) / (below + above));
        const Attitude a = Attitude::fromHeelTrimSinkage(degToRad(heel), degToRad(trim), sinkage);
        const Vec3 expectedCentroid = a.toGround(hullCentroid);
        std::printf("%s: %zu triangles\n", ext, m.triangles.size());
        expectRelative("enclosed volume", volume, below + above, 2e-3);
        std::printf("  centroid (%.5f, %.5f, %.5f), expected (%.5f, %.5f, %.5f)\n", centroid.x(), centroid.y(),
                    centroid.z(), expectedCentroid.x(), expectedCentroid.y(), expectedCentroid.z());
        EXPECT_LT((centroid - expectedCentroid).norm(), 1e-3 * L);
        EXPECT_EQ(m.triangles.size(), upright.triangles.size());
    }
    // Closed and consistently oriented: every directed edge is matched by its reverse exactly once.
    std::map<std::pair<long, long>, int> edges;
    for (const auto& t : upright.triangles)
        for (int e = 0; e < 3; ++e) ++edges[{t[e], t[(e + 1) % 3]}];
    int unmatched = 0;
    for (const auto& [edge, count] : edges)
        if (count != 1 || edges.count({edge.second, edge.first}) == 0 || edges.at({edge.second, edge.first}) != 1)
            ++unmatched;
    std::printf("upright: %zu triangles, %zu directed edges, %d without a single reverse partner\n",
                upright.triangles.size(), edges.size(), unmatched);
    EXPECT_EQ(unmatched, 0);
    EXPECT_GT(enclosed(upright).first, 0.0);  // outward normals give a positive volume
}

TEST(CliHull, EveryExampleSessionValidates) {
    int count = 0;
    for (const auto& e : fs::directory_iterator(kSessions)) {
        if (e.path().extension() != ".json") continue;
        const auto r = runCli("validate '" + e.path().string() + "'");
        std::printf("%s", r.out.c_str());
        EXPECT_EQ(r.exitCode, 0) << e.path() << ": " << r.err;
        EXPECT_TRUE(r.err.empty()) << r.err;
        EXPECT_NE(r.out.find(": valid"), std::string::npos);
        ++count;
    }
    EXPECT_GE(count, 6);
}

TEST(CliHull, UpgradeRewritesVersion1Canonically) {
    const fs::path dir = scratch("cli-upgrade");
    const fs::path data = fs::path(SAILTANK_SOURCE_DIR) / "tests" / "app" / "data";
    fs::copy_file(data / "v1-wigley-wind.json", dir / "old.json");
    const auto r = runCli("upgrade '" + (dir / "old.json").string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("upgraded from format_version 1"), std::string::npos) << r.err;
    const LoadedSession v2 = loadSession(data / "v2-wigley-wind.json");
    EXPECT_EQ(sailtank::test::slurp(dir / "old.json"), sessionText(v2.session, "v2"));
    const auto again = runCli("validate '" + (dir / "old.json").string() + "'");
    EXPECT_EQ(again.exitCode, 0);
    EXPECT_TRUE(again.err.empty()) << again.err;  // no upgrade warning any more
}

TEST(CliHull, WigleyHullFileFromTheHullsFolderMatchesTheClosedForm) {
    // A relative hull name not next to the session is found in the repository's hulls/.
    const fs::path dir = scratch("cli-wigley-file");
    LoadedSession analytic = loadSession(kWigley);
    Session s = analytic.session;
    s.hull.shape = HullFileRef{"wigley.hull", {}};
    saveSession(s, dir / "wigley-file.json");
    const auto r = runCli("hydrostatics '" + (dir / "wigley-file.json").string() + "' --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::printf("hulls/wigley.hull through a session:\n");
    expectRelative("volume_m3", nlohmann::json::parse(r.out)["volume_m3"].get<double>(), 4.0 * L * B * T / 9.0, 2e-3);
}

TEST(CliHull, IaccExamplesStartAtTheirFreeFloatingEquilibrium) {
    for (const char* name : {"iacc-upright-9kn", "iacc-heel21-leeway2", "iacc-course-change-case1"}) {
        const fs::path file = kSessions / (std::string(name) + ".json");
        const Session s = loadSession(file).session;
        const auto r = runCli("equilibrium '" + file.string() + "' --json");
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const auto j = nlohmann::json::parse(r.out);
        std::printf("%-26s heel %5.1f deg: equilibrium sinkage %8.4f m trim %7.3f deg; session %8.4f m %7.3f deg\n",
                    name, s.hull.attitude.heel_deg, j["sinkage_m"].get<double>(), j["trim_deg"].get<double>(),
                    s.hull.attitude.sinkage_m, s.hull.attitude.trim_deg);
        EXPECT_NEAR(j["sinkage_m"].get<double>(), s.hull.attitude.sinkage_m, 1e-3);
        EXPECT_NEAR(j["trim_deg"].get<double>(), s.hull.attitude.trim_deg, 1e-2);
    }
}
