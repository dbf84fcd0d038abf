// Hull files: the Wigley written as .hull sections and as STL meshes (binary and ASCII), read
// back, agrees with the analytic hull in volume, wetted area and waterplane; malformed files are
// rejected with the file, the line and what was expected.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "WigleyReference.hpp"
#include "solver/geometry/HullFile.hpp"
#include "solver/geometry/Hydrostatics.hpp"

using namespace sailtank;
using sailtank::testing::WigleyReference;

namespace {

std::string outputPath(const std::string& file) {
    const std::filesystem::path dir = std::filesystem::path(SAILTANK_TEST_OUTPUT_DIR) / "geometry";
    std::filesystem::create_directories(dir);
    return (dir / file).string();
}

struct Compared {
    double volume, wetted, waterplane;
};

Compared compareWithAnalytic(const HullSurface& h, const char* label) {
    const WigleyReference r;
    const HydrostaticResult a = Hydrostatics(h).compute(Attitude{}, Vec3::Zero());
    const double v = 4.0 / 9.0 * r.L * r.B * r.T, aw = 2.0 / 3.0 * r.L * r.B;
    const double s = 0.1487906310;  // Gauss-Legendre value of test_hydrostatics
    Compared c{std::abs(a.volume_m3 / v - 1.0), std::abs(a.wettedArea_m2 / s - 1.0),
               std::abs(a.waterplaneArea_m2 / aw - 1.0)};
    std::printf("%-22s V %.8f (err %.2e)  S %.6f (err %.2e)  Awp %.6f (err %.2e)\n", label,
                a.volume_m3, c.volume, a.wettedArea_m2, c.wetted, a.waterplaneArea_m2, c.waterplane);
    return c;
}

void expectWithin(const Compared& c, double tol) {
    EXPECT_LT(c.volume, tol);
    EXPECT_LT(c.wetted, tol);
    EXPECT_LT(c.waterplane, tol);
}

std::string errorOf(const std::string& path, const std::string& contents) {
    {
        std::ofstream f(path, std::ios::binary);
        f << contents;
    }
    try {
        loadHullFile(path);
    } catch (const std::runtime_error& e) {
        std::printf("  %s\n", e.what());
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST(HullFile, WigleySectionsRoundTrip) {
    const WigleyReference r;
    const HullSurface exact = HullSurface::wigley(r.L, r.B, r.T, r.F);
    const std::string path = outputPath("wigley.hull");
    writeHullSections(exact, path, 81, 61, {"analytic Wigley for the round-trip test"});
    const HullSurface h = loadHullFile(path);
    EXPECT_EQ(h.name(), exact.name());
    expectWithin(compareWithAnalytic(h, "wigley.hull 81x61"), 0.005);
}

TEST(HullFile, WigleyStlRoundTrip) {
    const WigleyReference r;
    const HullSurface exact = HullSurface::wigley(r.L, r.B, r.T, r.F);
    for (bool binary : {true, false}) {
        const std::string path = outputPath(binary ? "wigley-binary.stl" : "wigley-ascii.stl");
        writeStl(exact, path, 121, 120, binary);
        const std::vector<Triangle> mesh = readStl(path);
        const HullSurface h = loadHullFile(path);
        std::printf("%s STL: %zu triangles\n", binary ? "binary" : "ASCII", mesh.size());
        expectWithin(compareWithAnalytic(h, binary ? "binary STL 121x120" : "ASCII STL 121x120"),
                     0.005);
    }
}

TEST(HullFile, UnitsAndAxisAreHonoured) {
    const std::string body =
        "section\n1000 500 200  1000 500 -300  1000 -500 -300  1000 -500 200\nend\n"
        "section\n2000 500 200\n2000 500 -300\n2000 -500 -300\n2000 -500 200\nend\n"
        "section\n3000 500 200 3000 500 -300 3000 -500 -300 3000 -500 200\nend\n";
    const std::string path = outputPath("box-mm.hull");
    {
        std::ofstream f(path);
        f << "# a box in millimetres\nsailtank-hull 1\nname box in mm\nunits mm\naxis -50\n" << body;
    }
    const HullSurface h = loadHullFile(path);
    EXPECT_EQ(h.name(), "box in mm");
    EXPECT_NEAR(h.axisHeight(2.0), -0.05, 1e-12);
    const HydrostaticResult a = Hydrostatics(h).compute(Attitude{}, Vec3::Zero());
    std::printf("box in mm: volume %.9f m^3 (exact %.9f), waterplane %.9f m^2 (exact 2)\n",
                a.volume_m3, 2.0 * 1.0 * 0.3, a.waterplaneArea_m2);
    EXPECT_NEAR(a.volume_m3, 0.6, 1e-3 * 0.6);
    EXPECT_NEAR(a.waterplaneArea_m2, 2.0, 1e-7);
}

TEST(HullFile, MalformedFilesNameFileLineAndExpectation) {
    const std::string p = outputPath("bad.hull");
    const std::string head = "sailtank-hull 1\nunits m\n";
    const std::string sec = "section\n0 0.1 0  0 0 -0.1  0 -0.1 0\nend\n";
    struct Case {
        std::string contents, expect;
    };
    const Case cases[] = {
        {"units m\n", "bad.hull:1: expected the format line"},
        {"sailtank-hull 1\nunits furlongs\n", "bad.hull:2: expected units m, mm or ft"},
        {head + "section\n0 0.1 zero\nend\n", "bad.hull:4: expected a number, found 'zero'"},
        {head + "section\n0 0.1 0 0.2\nend\n", "bad.hull:4: expected points as X Y Z triples"},
        {head + "section\n0 0.1 0\n", "bad.hull:3: section has no 'end'"},
        {head + sec + sec, "expected at least 3 sections, found 2"},
        {head + "draught 3\n", "bad.hull:3: expected name, units, axis or section"},
        {"sailtank-hull 1\nsection\n0 0 0\nend\n", "bad.hull:2: expected a 'units' line"},
        {head + sec + sec + sec, "does not lie forward of the previous one"},
        {head + "axis high\n", "bad.hull:3: expected 'axis auto' or 'axis <height>'"},
        {"", "expected the format line 'sailtank-hull 1' (empty file)"},
    };
    for (const Case& c : cases) {
        const std::string e = errorOf(p, c.contents);
        EXPECT_NE(e.find(c.expect), std::string::npos) << e;
        EXPECT_NE(e.find("bad.hull"), std::string::npos) << e;
    }
    const std::string s = outputPath("bad.stl");
    EXPECT_NE(errorOf(s, "not an stl\n").find("bad.stl:1: expected 'solid'"), std::string::npos);
    EXPECT_NE(errorOf(s, "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                         "endloop\nendfacet\nendsolid\n")
                  .find("bad.stl:6: expected 3 vertices in the loop"),
              std::string::npos);
    EXPECT_NE(errorOf(s, "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 nan\n")
                  .find("bad.stl:4: expected 'vertex x y z'"),
              std::string::npos);
    EXPECT_NE(errorOf(outputPath("hull.obj"), "o hull\n").find("unknown hull file type 'obj'"),
              std::string::npos);
    EXPECT_NE(errorOf(outputPath("missing.hull").append(".d/none.hull"), "").find("cannot open"),
              std::string::npos);
}

TEST(HullFile, OpenMeshIsRejected) {
    const WigleyReference r;
    const HullSurface exact = HullSurface::wigley(r.L, r.B, r.T, r.F);
    const std::string path = outputPath("wigley-open.stl");
    writeStl(exact, path, 41, 60, false);
    // Drop the port side's triangles: the cuts no longer close.
    std::vector<Triangle> mesh = readStl(path), half;
    for (const auto& t : mesh)
        if (t[0].y() + t[1].y() + t[2].y() < 0.0) half.push_back(t);
    try {
        hullFromMesh(half, "half Wigley");
        ADD_FAILURE() << "an open mesh was accepted";
    } catch (const std::runtime_error& e) {
        std::printf("  %s\n", e.what());
        EXPECT_NE(std::string(e.what()).find("is open"), std::string::npos);
    }
}
