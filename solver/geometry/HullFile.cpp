// Hull file readers and writers (.hull sections, .stl meshes); the format is in HullFile.hpp.
#include "solver/geometry/HullFile.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "solver/geometry/SectionRay.hpp"

namespace sailtank {

namespace {

std::string readWhole(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot open the hull file");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
    std::ostringstream m;
    m << path << ":" << line << ": " << what;
    throw std::runtime_error(m.str());
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

std::string stem(const std::string& path) {
    const size_t slash = path.find_last_of("/\\");
    std::string s = slash == std::string::npos ? path : path.substr(slash + 1);
    const size_t dot = s.find_last_of('.');
    return dot == std::string::npos ? s : s.substr(0, dot);
}

bool parseNumber(const std::string& token, double& v) {
    char* end = nullptr;
    v = std::strtod(token.c_str(), &end);
    return end && *end == '\0' && !token.empty() && std::isfinite(v);
}

std::vector<std::string> tokens(const std::string& line) {
    std::istringstream s(line.substr(0, line.find('#')));
    std::vector<std::string> t;
    for (std::string w; s >> w;) t.push_back(w);
    return t;
}

// Cosine spacing over [a, b]: stations crowd at the ends where hull shapes change fastest.
double cosineStation(double a, double b, int i, int n) {
    return a + (b - a) * 0.5 * (1.0 - std::cos(kPi * i / (n - 1)));
}

// n angles from t0 to t1 spaced evenly in girth along the section at xs (a fine polyline first).
std::vector<double> girthAngles(const HullSurface& hull, double xs, double t0, double t1, int n) {
    constexpr int kFine = 4000;
    std::vector<double> s(kFine + 1, 0.0);
    Vec3 prev = hull.point(xs, t0);
    for (int k = 1; k <= kFine; ++k) {
        const Vec3 p = hull.point(xs, t0 + (t1 - t0) * k / kFine);
        s[k] = s[k - 1] + (p - prev).norm();
        prev = p;
    }
    std::vector<double> out(n);
    for (int j = 0; j < n; ++j) {
        const double u = double(j) / (n - 1);
        if (!(s.back() > 0.0)) {
            out[j] = t0 + (t1 - t0) * u;
            continue;
        }
        const double target = u * s.back();
        const int k = std::clamp(
            static_cast<int>(std::lower_bound(s.begin(), s.end(), target) - s.begin()), 1, kFine);
        const double f = s[k] > s[k - 1] ? (target - s[k - 1]) / (s[k] - s[k - 1]) : 0.0;
        out[j] = t0 + (t1 - t0) * (k - 1 + f) / kFine;
    }
    out.front() = t0, out.back() = t1;
    return out;
}

}  // namespace

HullSurface loadHullFile(const std::string& path) {
    const size_t dot = path.find_last_of('.');
    const std::string ext = dot == std::string::npos ? "" : lower(path.substr(dot + 1));
    if (ext == "hull") return readHullSectionsFile(path);
    if (ext == "stl") return readStlHull(path);
    throw std::runtime_error(path + ": unknown hull file type '" + ext +
                             "'; expected a .hull (sections) or .stl (mesh) file");
}

HullSurface readHullSectionsFile(const std::string& path) {
    std::istringstream in(readWhole(path));
    std::string name = stem(path);
    double scale = 0.0;  // file units to metres; 0 until 'units' is read
    std::optional<double> axis;
    bool haveFormat = false, inSection = false;
    std::vector<SectionPoints> sections;
    int lineNo = 0, sectionLine = 0;
    for (std::string line; std::getline(in, line);) {
        ++lineNo;
        const std::vector<std::string> t = tokens(line);
        if (t.empty()) continue;
        if (!haveFormat) {
            if (t.size() != 2 || t[0] != "sailtank-hull" || t[1] != "1")
                fail(path, lineNo, "expected the format line 'sailtank-hull 1'");
            haveFormat = true;
            continue;
        }
        if (inSection) {
            if (t[0] == "end") {
                if (t.size() != 1) fail(path, lineNo, "expected 'end' alone on its line");
                if (sections.back().points.empty())
                    fail(path, lineNo, "expected points X Y Z before 'end' of the section");
                inSection = false;
                continue;
            }
            if (t.size() % 3 != 0)
                fail(path, lineNo, "expected points as X Y Z triples (" + std::to_string(t.size()) +
                                       " numbers on the line)");
            for (size_t k = 0; k < t.size(); k += 3) {
                double v[3];
                for (int c = 0; c < 3; ++c)
                    if (!parseNumber(t[k + c], v[c]))
                        fail(path, lineNo, "expected a number, found '" + t[k + c] + "'");
                sections.back().points.emplace_back(v[0] * scale, v[1] * scale, v[2] * scale);
            }
            continue;
        }
        if (t[0] == "name") {
            const size_t at = line.find("name") + 4;
            std::string rest = line.substr(at, line.find('#') == std::string::npos
                                                   ? std::string::npos
                                                   : line.find('#') - at);
            rest.erase(0, rest.find_first_not_of(" \t"));
            rest.erase(rest.find_last_not_of(" \t\r") + 1);
            name = rest;
        } else if (t[0] == "units") {
            if (t.size() != 2) fail(path, lineNo, "expected 'units m', 'units mm' or 'units ft'");
            if (t[1] == "m") scale = 1.0;
            else if (t[1] == "mm") scale = 1e-3;
            else if (t[1] == "ft") scale = 0.3048;
            else fail(path, lineNo, "expected units m, mm or ft, found '" + t[1] + "'");
        } else if (t[0] == "axis") {
            double v = 0.0;
            if (t.size() == 2 && t[1] == "auto") axis.reset();
            else if (t.size() == 2 && parseNumber(t[1], v)) axis = v;  // scaled once units are known
            else fail(path, lineNo, "expected 'axis auto' or 'axis <height>'");
        } else if (t[0] == "section") {
            if (t.size() != 1) fail(path, lineNo, "expected 'section' alone on its line");
            if (scale == 0.0) fail(path, lineNo, "expected a 'units' line before the first section");
            sections.emplace_back();
            inSection = true;
            sectionLine = lineNo;
        } else {
            fail(path, lineNo, "expected name, units, axis or section, found '" + t[0] + "'");
        }
    }
    if (!haveFormat) fail(path, lineNo, "expected the format line 'sailtank-hull 1' (empty file)");
    if (inSection) fail(path, sectionLine, "section has no 'end'");
    if (sections.size() < 3)
        fail(path, lineNo, "expected at least 3 sections, found " + std::to_string(sections.size()));
    if (axis) *axis *= scale;
    try {
        return HullSurface::fromSections(sections, name, axis);
    } catch (const std::runtime_error& e) {
        throw std::runtime_error(path + ": " + e.what());
    }
}

std::vector<Triangle> readStl(const std::string& path) {
    const std::string data = readWhole(path);
    std::vector<Triangle> mesh;
    if (data.size() >= 84) {
        uint32_t count = 0;
        std::memcpy(&count, data.data() + 80, 4);
        if (84 + 50ull * count == data.size()) {
            mesh.resize(count);
            for (uint32_t i = 0; i < count; ++i) {
                const char* f = data.data() + 84 + 50ull * i + 12;  // skip the facet normal
                for (int v = 0; v < 3; ++v)
                    for (int c = 0; c < 3; ++c) {
                        float x;
                        std::memcpy(&x, f + 12 * v + 4 * c, 4);
                        mesh[i][v][c] = x;
                    }
                if (!mesh[i][0].allFinite() || !mesh[i][1].allFinite() || !mesh[i][2].allFinite())
                    throw std::runtime_error(path + ": binary STL triangle " + std::to_string(i) +
                                             " has a non-finite vertex");
            }
            if (mesh.empty()) throw std::runtime_error(path + ": binary STL with no triangles");
            return mesh;
        }
    }
    std::istringstream in(data);
    int lineNo = 0, inLoop = -1;
    bool solid = false;
    Triangle tri;
    for (std::string line; std::getline(in, line);) {
        ++lineNo;
        std::istringstream s(line);
        std::string key;
        if (!(s >> key)) continue;
        key = lower(key);
        if (!solid) {
            if (key != "solid")
                fail(path, lineNo,
                     "expected 'solid' (ASCII STL) or a binary STL of 84 + 50 n bytes (file has " +
                         std::to_string(data.size()) + ")");
            solid = true;
        } else if (key == "vertex") {
            if (inLoop < 0) fail(path, lineNo, "expected 'outer loop' before 'vertex'");
            if (inLoop >= 3) fail(path, lineNo, "expected 'endloop' after 3 vertices");
            std::string w[3];
            s >> w[0] >> w[1] >> w[2];
            for (int c = 0; c < 3; ++c)
                if (!parseNumber(w[c], tri[inLoop][c]))
                    fail(path, lineNo, "expected 'vertex x y z' with 3 numbers");
            ++inLoop;
        } else if (key == "outer") {
            inLoop = 0;
        } else if (key == "endloop") {
            if (inLoop != 3) fail(path, lineNo, "expected 3 vertices in the loop, found " + std::to_string(std::max(inLoop, 0)));
            mesh.push_back(tri);
            inLoop = -1;
        } else if (key != "facet" && key != "endfacet" && key != "endsolid" && key != "solid") {
            fail(path, lineNo, "expected facet, outer loop, vertex, endloop, endfacet or endsolid, "
                               "found '" + key + "'");
        }
    }
    if (mesh.empty()) fail(path, lineNo, "expected triangles; the STL has none");
    return mesh;
}

HullSurface readStlHull(const std::string& path, const StlConversion& conversion) {
    std::vector<Triangle> mesh = readStl(path);
    for (auto& t : mesh)
        for (auto& v : t) v *= conversion.unitToMetres;
    try {
        return hullFromMesh(mesh, stem(path), conversion);
    } catch (const std::runtime_error& e) {
        throw std::runtime_error(path + ": " + e.what());
    }
}

HullSurface hullFromMesh(const std::vector<Triangle>& mesh, std::string name,
                         const StlConversion& conversion) {
    if (mesh.empty()) throw std::runtime_error("mesh has no triangles");
    if (conversion.stations < 3 || conversion.rayAngles < 16)
        throw std::runtime_error("mesh conversion: at least 3 stations and 16 ray angles expected");
    double xMin = 1e300, xMax = -1e300;
    for (const auto& t : mesh)
        for (const auto& v : t) xMin = std::min(xMin, v.x()), xMax = std::max(xMax, v.x());
    const double span = xMax - xMin;
    if (!(span > 0.0)) throw std::runtime_error("mesh has no length along X");
    // Cuts just inside the ends: a cut exactly through an end face would be degenerate.
    const double inset = 1e-6 * span;
    std::vector<SectionPoints> sections;
    std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segs;
    for (int i = 0; i < conversion.stations; ++i) {
        const double xs = cosineStation(xMin + inset, xMax - inset, i, conversion.stations);
        // The cut: one segment per triangle that straddles X = xs.
        segs.clear();
        double zLo = 1e300, zHi = -1e300;
        for (const auto& t : mesh) {
            Eigen::Vector2d ends[2];
            int n = 0;
            for (int a = 0; a < 3; ++a) {
                const Vec3 &p = t[a], &q = t[(a + 1) % 3];
                const double dp = p.x() - xs, dq = q.x() - xs;
                if ((dp < 0.0) != (dq < 0.0) && n < 2) {
                    const Vec3 c = p + (q - p) * (dp / (dp - dq));
                    ends[n++] = Eigen::Vector2d(c.y(), c.z());
                }
            }
            if (n != 2) continue;
            segs.emplace_back(ends[0], ends[1]);
            zLo = std::min({zLo, ends[0].y(), ends[1].y()});
            zHi = std::max({zHi, ends[0].y(), ends[1].y()});
        }
        if (segs.empty()) {
            std::ostringstream m;
            m << "mesh has no cut at X = " << xs << " m (is it one closed hull?)";
            throw std::runtime_error(m.str());
        }
        // Rays from the axis, midway between keel and deck, at uniform angles and towards every
        // vertex of the cut, so that its corners (sheer, chines, keel) are kept.
        const Eigen::Vector2d a(0.0, 0.5 * (zLo + zHi));
        std::vector<double> angles;
        for (int k = 0; k < conversion.rayAngles; ++k)
            angles.push_back(kThetaDeckStart + 2.0 * kPi * k / conversion.rayAngles);
        auto thetaOf = [&](const Eigen::Vector2d& p) {
            return wrapTheta(std::atan2(a.y() - p.y(), p.x() - a.x()));
        };
        for (const auto& s : segs) angles.push_back(thetaOf(s.first)), angles.push_back(thetaOf(s.second));
        std::sort(angles.begin(), angles.end());
        angles.erase(std::unique(angles.begin(), angles.end(),
                                 [](double u, double v) { return v - u < 1e-12; }),
                     angles.end());
        std::vector<Eigen::Vector2d> loop;
        int misses = 0;
        for (double th : angles) {
            const Eigen::Vector2d d = rayDirection(th);
            double r = -1.0;
            for (const auto& s : segs) r = std::max(r, rayHitsSegment(a, d, s.first, s.second - s.first));
            if (r < 0.0) {
                ++misses;
                r = 0.0;
            }
            loop.push_back(a + r * d);
        }
        if (misses > static_cast<int>(angles.size()) / 20) {
            std::ostringstream m;
            m << "mesh cut at X = " << xs << " m is open: " << misses << " of " << angles.size()
                << " rays from the axis meet no triangle (expected a closed hull)";
            throw std::runtime_error(m.str());
        }
        // Sheers: from the deck centre outwards, the first edge steeper than 45 degrees.
        const int m = static_cast<int>(loop.size());
        auto steep = [](const Eigen::Vector2d& e) { return std::abs(e.y()) > std::abs(e.x()); };
        int port = 0, stbd = m - 1;
        while (port + 1 < m && !steep(loop[port + 1] - loop[port])) ++port;
        while (stbd > 0 && !steep(loop[stbd] - loop[stbd - 1])) --stbd;
        if (port >= stbd) port = 0, stbd = m - 1;  // no topsides found: a sliver; keep all of it
        SectionPoints sec;
        for (int k = port; k <= stbd; ++k) sec.points.emplace_back(xs, loop[k].x(), loop[k].y());
        sections.push_back(std::move(sec));
    }
    return HullSurface::fromSections(sections, std::move(name));
}

std::vector<SectionPoints> sampleSections(const HullSurface& hull, int sections,
                                          int pointsPerSection) {
    std::vector<SectionPoints> out;
    for (int i = 0; i < sections; ++i) {
        const double xs = cosineStation(hull.xsMin(), hull.xsMax(), i, sections);
        SectionPoints s;
        for (double th : girthAngles(hull, xs, hull.portSheerTheta(xs), hull.starboardSheerTheta(xs),
                                     pointsPerSection))
            s.points.push_back(hull.point(xs, th));
        out.push_back(std::move(s));
    }
    return out;
}

void writeHullSections(const HullSurface& hull, const std::string& path, int sections,
                       int pointsPerSection, const std::vector<std::string>& description) {
    std::ofstream out(path);
    if (!out) throw std::runtime_error(path + ": cannot write the hull file");
    out << "# sailtank hull sections: X forward, Y to port, Z up; each section from the port\n"
        << "# sheer round the keel to the starboard sheer (the deck closes it).\n";
    for (const auto& d : description) out << "# " << d << "\n";
    out << "sailtank-hull 1\nname " << hull.name() << "\nunits m\naxis auto\n";
    char buf[96];
    for (const auto& s : sampleSections(hull, sections, pointsPerSection)) {
        out << "section\n";
        for (const Vec3& p : s.points) {
            std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g\n", p.x(), p.y(), p.z());
            out << buf;
        }
        out << "end\n";
    }
    if (!out) throw std::runtime_error(path + ": write failed");
}

void writeStl(const HullSurface& hull, const std::string& path, int stations, int girthPoints,
              bool binary) {
    // Per station: the port deck, the shell and the starboard deck, each evenly spaced in girth,
    // so that the sheers are mesh vertices.
    // An odd shell count puts the keel of a symmetric hull on a vertex.
    const int nd = std::max(2, girthPoints / 8), nsh = std::max(3, girthPoints - 2 * nd) | 1;
    std::vector<std::vector<Vec3>> rings;
    for (int i = 0; i < stations; ++i) {
        const double xs = cosineStation(hull.xsMin(), hull.xsMax(), i, stations);
        const double ps = hull.portSheerTheta(xs), ss = hull.starboardSheerTheta(xs);
        std::vector<double> th = girthAngles(hull, xs, kThetaDeckStart, ps, nd);
        const std::vector<double> shell = girthAngles(hull, xs, ps, ss, nsh);
        const std::vector<double> deck = girthAngles(hull, xs, ss, kThetaDeckEnd, nd);
        th.insert(th.end(), shell.begin() + 1, shell.end());
        th.insert(th.end(), deck.begin() + 1, deck.end() - 1);  // the ring closes itself
        std::vector<Vec3> ring;
        for (double t : th) ring.push_back(hull.point(xs, t));
        rings.push_back(std::move(ring));
    }
    std::vector<Triangle> tris;
    auto add = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
        if ((b - a).cross(c - a).norm() > 0.0) tris.push_back({a, b, c});
    };
    const int m = static_cast<int>(rings[0].size());
    for (int i = 0; i + 1 < stations; ++i)
        for (int j = 0; j < m; ++j) {
            const int k = (j + 1) % m;
            add(rings[i][j], rings[i + 1][j], rings[i + 1][k]);
            add(rings[i][j], rings[i + 1][k], rings[i][k]);
        }
    // End faces: fans from the axis (sections are star-shaped about it).
    for (int end = 0; end < 2; ++end) {
        const int i = end ? stations - 1 : 0;
        const double xs = rings[i][0].x();
        const Vec3 c(xs, 0.0, hull.axisHeight(xs));
        for (int j = 0; j < m; ++j) {
            const int k = (j + 1) % m;
            if (end) add(c, rings[i][k], rings[i][j]);
            else add(c, rings[i][j], rings[i][k]);
        }
    }
    std::ofstream out(path, std::ios::binary);
    if (!out) throw std::runtime_error(path + ": cannot write the STL file");
    if (binary) {
        char header[80] = {};
        std::snprintf(header, sizeof header, "sailtank hull %s", hull.name().c_str());
        out.write(header, 80);
        const uint32_t n = static_cast<uint32_t>(tris.size());
        out.write(reinterpret_cast<const char*>(&n), 4);
        for (const auto& t : tris) {
            const Vec3 nn = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
            float f[12];
            for (int c = 0; c < 3; ++c) f[c] = static_cast<float>(nn[c]);
            for (int v = 0; v < 3; ++v)
                for (int c = 0; c < 3; ++c) f[3 + 3 * v + c] = static_cast<float>(t[v][c]);
            out.write(reinterpret_cast<const char*>(f), sizeof f);
            const uint16_t attr = 0;
            out.write(reinterpret_cast<const char*>(&attr), 2);
        }
    } else {
        out << "solid sailtank\n";
        char buf[160];
        for (const auto& t : tris) {
            const Vec3 nn = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
            std::snprintf(buf, sizeof buf, "facet normal %.9g %.9g %.9g\n  outer loop\n", nn.x(),
                          nn.y(), nn.z());
            out << buf;
            for (const auto& v : t) {
                std::snprintf(buf, sizeof buf, "    vertex %.12g %.12g %.12g\n", v.x(), v.y(), v.z());
                out << buf;
            }
            out << "  endloop\nendfacet\n";
        }
        out << "endsolid sailtank\n";
    }
    if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace sailtank
