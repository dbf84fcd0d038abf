#include "app/HullExport.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

namespace sailtank {

SurfaceTriangulation triangulateHull(const PlacedHull& placed, int stations, int girthPoints) {
    const HullSurface& hull = *placed.hull;
    const double xs0 = hull.xsMin(), xs1 = hull.xsMax();
    const double poleTolerance = 1e-9 * (xs1 - xs0);
    SurfaceTriangulation t;
    // index[i][j]: the vertex of station i, girth point j (theta periodic, so j wraps).
    std::vector<std::vector<int>> index(stations, std::vector<int>(girthPoints));
    std::vector<bool> pole(stations, false);
    for (int i = 0; i < stations; ++i) {
        const double xs = xs0 + (xs1 - xs0) * i / (stations - 1);
        double rMax = 0.0;
        for (int j = 0; j < girthPoints; ++j)
            rMax = std::max(rMax, hull.radius(xs, kThetaDeckStart + 2.0 * kPi * j / girthPoints));
        pole[i] = rMax <= poleTolerance;
        if (pole[i]) {
            t.points.push_back(placed.attitude.toGround(Vec3(xs, 0.0, hull.axisHeight(xs))));
            std::fill(index[i].begin(), index[i].end(), static_cast<int>(t.points.size()) - 1);
            continue;
        }
        for (int j = 0; j < girthPoints; ++j) {
            index[i][j] = static_cast<int>(t.points.size());
            t.points.push_back(placed.point(xs, kThetaDeckStart + 2.0 * kPi * j / girthPoints));
        }
    }
    // d/dXs x d/dtheta points outward for the parametrisation of Eq. 22.
    const auto add = [&](int a, int b, int c) {
        if (a != b && b != c && a != c) t.triangles.push_back({a, b, c});
    };
    for (int i = 0; i + 1 < stations; ++i) {
        for (int j = 0; j < girthPoints; ++j) {
            const int jn = (j + 1) % girthPoints;
            add(index[i][j], index[i + 1][j], index[i][jn]);
            add(index[i + 1][j], index[i + 1][jn], index[i][jn]);
        }
    }
    // Transom-like ends: a fan from the axis point, facing aft at the stern and forward at the bow.
    for (int end : {0, stations - 1}) {
        if (pole[end]) continue;
        const double xs = end == 0 ? xs0 : xs1;
        t.points.push_back(placed.attitude.toGround(Vec3(xs, 0.0, hull.axisHeight(xs))));
        const int centre = static_cast<int>(t.points.size()) - 1;
        for (int j = 0; j < girthPoints; ++j) {
            const int jn = (j + 1) % girthPoints;
            if (end == 0) add(centre, index[end][j], index[end][jn]);
            else add(centre, index[end][jn], index[end][j]);
        }
    }
    return t;
}

std::optional<SurfaceFileFormat> surfaceFileFormat(const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == ".vtp") return SurfaceFileFormat::VtkPolyData;
    if (ext == ".stl") return SurfaceFileFormat::Stl;
    return std::nullopt;
}

namespace {

void writeVtp(const SurfaceTriangulation& s, const std::filesystem::path& file) {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(static_cast<vtkIdType>(s.points.size()));
    for (std::size_t i = 0; i < s.points.size(); ++i)
        points->SetPoint(static_cast<vtkIdType>(i), s.points[i].data());
    vtkNew<vtkCellArray> cells;
    for (const auto& tri : s.triangles) {
        const vtkIdType ids[3] = {tri[0], tri[1], tri[2]};
        cells->InsertNextCell(3, ids);
    }
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    poly->SetPolys(cells);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(file.c_str());
    writer->SetInputData(poly);
    writer->SetDataModeToBinary();
    if (writer->Write() != 1) throw std::runtime_error("cannot write " + file.string() + " (VTK XML writer failed)");
}

void writeStl(const SurfaceTriangulation& s, const std::filesystem::path& file, const std::string& name,
              std::ofstream& out) {
    out.precision(9);
    out << "solid " << name << "\n";
    for (const auto& tri : s.triangles) {
        const Vec3& a = s.points[tri[0]];
        const Vec3& b = s.points[tri[1]];
        const Vec3& c = s.points[tri[2]];
        const Vec3 n = (b - a).cross(c - a).normalized();
        out << "  facet normal " << n.x() << " " << n.y() << " " << n.z() << "\n    outer loop\n";
        for (const Vec3* p : {&a, &b, &c}) out << "      vertex " << p->x() << " " << p->y() << " " << p->z() << "\n";
        out << "    endloop\n  endfacet\n";
    }
    out << "endsolid " << name << "\n";
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + file.string() + ": " + std::strerror(errno));
}

}  // namespace

void writeSurface(const SurfaceTriangulation& surface, const std::filesystem::path& file,
                  SurfaceFileFormat format, const std::string& name) {
    // Opening it first gives the system's reason for a path that cannot be written.
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + file.string() + ": " + std::strerror(errno));
    if (format == SurfaceFileFormat::Stl) {
        writeStl(surface, file, name, out);
        return;
    }
    out.close();
    writeVtp(surface, file);
}

}  // namespace sailtank
