#include "app/results/TankResults.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkStructuredGrid.h>
#include <vtkXMLStructuredGridWriter.h>

#include "app/results/ResultDirectory.hpp"

namespace sailtank {

namespace {

std::size_t nodeIndex(const StructuredGrid& g, int i, int j, int k) {
    return std::size_t(i) + std::size_t(g.ni() + 1) * (std::size_t(j) + std::size_t(g.nj() + 1) * k);
}

// Point values as the mean of the values of the faces (a, b) that meet at the node, on an
// na x nb array of faces with (na + 1) x (nb + 1) nodes.
std::vector<double> faceToNodes(const std::vector<double>& face, int na, int nb) {
    std::vector<double> sum(std::size_t(na + 1) * (nb + 1), 0.0), count(sum.size(), 0.0);
    for (int b = 0; b < nb; ++b)
        for (int a = 0; a < na; ++a)
            for (int db = 0; db < 2; ++db)
                for (int da = 0; da < 2; ++da) {
                    const std::size_t n = std::size_t(a + da) + std::size_t(na + 1) * (b + db);
                    sum[n] += face[std::size_t(a) + std::size_t(na) * b];
                    count[n] += 1.0;
                }
    for (std::size_t n = 0; n < sum.size(); ++n) sum[n] /= count[n];
    return sum;
}

}  // namespace

std::string snapshotFolder(long step) {
    char name[32];
    std::snprintf(name, sizeof name, "step_%06ld", step);
    return name;
}

TankSceneData tankSceneData(const TankState& state, const ReferenceScales& scales) {
    const StructuredGrid& g = state.flow.grid;
    const double L = scales.length_m;
    const int ni = g.ni(), nj = g.nj();
    TankSceneData data;
    data.time_s = state.time * scales.timeScale_s();

    // Hull: the k = 0 nodes; each quad's cell pressure (the wall value of the dummy-cell rule
    // differs from it by the pressure gradient times half a wall cell, 1e-5 L at y+ 1).
    SurfaceMesh hull;
    std::vector<double> faceCp(std::size_t(ni) * nj);
    for (int j = 0; j <= nj; ++j)
        for (int i = 0; i <= ni; ++i) hull.points.push_back(L * g.node(i, j, 0));
    for (int j = 0; j < nj; ++j)
        for (int i = 0; i < ni; ++i) {
            const int n00 = i + (ni + 1) * j;
            // (i, j, k) is right-handed and the k = 0 faces point into the water: seen from the
            // water, (i, j) -> (i + 1, j) -> (i + 1, j + 1) runs counter-clockwise.
            hull.quads.push_back({n00, n00 + 1, n00 + ni + 2, n00 + ni + 1});
            faceCp[std::size_t(i) + std::size_t(ni) * j] = 2.0 * state.flow.pressure[g.cellIndex(i, j, 0)];
        }
    hull.pointScalars[kFieldPressureCoefficient] = faceToNodes(faceCp, ni, nj);
    data.hull = std::move(hull);

    // Free surface: both sheets, nodes (a = k, b = i).
    SurfaceMesh surface;
    std::vector<double> h;
    for (const FreeSurfaceSheet* sheet : {&state.starboard, &state.port}) {
        const int base = int(surface.points.size());
        const int j = sheet == &state.starboard ? 0 : nj;
        for (int b = 0; b <= sheet->nb; ++b)
            for (int a = 0; a <= sheet->na; ++a) {
                const std::size_t m = sheet->index(a, b);
                surface.points.push_back(L * g.node(b, j, a));
                h.push_back(L * sheet->h[m]);
            }
        for (int b = 0; b < sheet->nb; ++b)
            for (int a = 0; a < sheet->na; ++a) {
                const int n00 = base + a + (sheet->na + 1) * b;
                std::array<int, 4> q{n00, n00 + 1, n00 + sheet->na + 2, n00 + sheet->na + 1};
                // Counter-clockwise seen from above.
                const Vec3 e1 = surface.points[q[1]] - surface.points[q[0]], e2 = surface.points[q[3]] - surface.points[q[0]];
                if (e1.cross(e2).z() < 0.0) std::swap(q[1], q[3]);
                surface.quads.push_back(q);
            }
    }
    surface.pointScalars[kFieldWaveHeight] = std::move(h);
    data.freeSurface = std::move(surface);
    return data;
}

void writeFlowVolume(const std::filesystem::path& file, const TankState& state, const ReferenceScales& scales) {
    const StructuredGrid& g = state.flow.grid;
    const double L = scales.length_m, U = scales.speed_mps;
    vtkNew<vtkStructuredGrid> grid;
    grid->SetDimensions(g.ni() + 1, g.nj() + 1, g.nk() + 1);
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(vtkIdType(g.nodeCount()));
    for (int k = 0; k <= g.nk(); ++k)
        for (int j = 0; j <= g.nj(); ++j)
            for (int i = 0; i <= g.ni(); ++i) {
                const Vec3 x = L * g.node(i, j, k);
                points->SetPoint(vtkIdType(nodeIndex(g, i, j, k)), x.x(), x.y(), x.z());
            }
    grid->SetPoints(points);
    vtkNew<vtkDoubleArray> velocity, cp, nuT;
    velocity->SetName(kFieldVelocity);
    velocity->SetNumberOfComponents(3);
    cp->SetName(kFieldPressureCoefficient);
    nuT->SetName("nu_t");
    const std::size_t n = g.cellCount();
    velocity->SetNumberOfTuples(vtkIdType(n));
    cp->SetNumberOfTuples(vtkIdType(n));
    nuT->SetNumberOfTuples(vtkIdType(n));
    for (std::size_t c = 0; c < n; ++c) {  // VTK's cell order is cellIndex's: i fastest
        const Vec3 u = U * state.flow.velocity[c];
        velocity->SetTuple3(vtkIdType(c), u.x(), u.y(), u.z());
        cp->SetValue(vtkIdType(c), 2.0 * state.flow.pressure[c]);
        nuT->SetValue(vtkIdType(c), state.flow.eddyViscosity[c] * U * L);
    }
    grid->GetCellData()->AddArray(velocity);
    grid->GetCellData()->AddArray(cp);
    grid->GetCellData()->AddArray(nuT);
    vtkNew<vtkXMLStructuredGridWriter> writer;
    writer->SetFileName(file.c_str());
    writer->SetInputData(grid);
    writer->SetDataModeToAppended();
    if (writer->Write() != 1) throw std::runtime_error("cannot write " + file.string());
}

void writeTankSnapshot(const std::filesystem::path& dir, const TankState& state, const ReferenceScales& scales) {
    writeResultDirectory(dir, tankSceneData(state, scales));
    writeFlowVolume(dir / "volume.vts", state, scales);
}

void writeSnapshotCollections(const std::filesystem::path& dir, const std::vector<SnapshotEntry>& snapshots) {
    for (const char* part : {"hull.vtp", "free_surface.vtp", "volume.vts"}) {
        const std::string name = std::string(part);
        const std::filesystem::path file = dir / (name.substr(0, name.find('.')) + ".pvd");
        const std::filesystem::path tmp = file.string() + ".tmp";
        {
            std::ofstream out(tmp, std::ios::trunc);
            out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
            char line[256];
            for (const SnapshotEntry& s : snapshots) {
                std::snprintf(line, sizeof line, "    <DataSet timestep=\"%.9g\" file=\"%s/%s\"/>\n", s.time_s,
                              snapshotFolder(s.step).c_str(), part);
                out << line;
            }
            out << "  </Collection>\n</VTKFile>\n";
            if (!out) throw std::runtime_error("cannot write " + tmp.string());
        }
        std::filesystem::rename(tmp, file);
    }
}

}  // namespace sailtank
