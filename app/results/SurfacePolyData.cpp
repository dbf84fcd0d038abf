#include "app/results/SurfacePolyData.hpp"

#include <stdexcept>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

namespace sailtank {

vtkSmartPointer<vtkPolyData> toPolyData(const SurfaceMesh& mesh) {
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.points.size()));
    for (std::size_t i = 0; i < mesh.points.size(); ++i) {
        const Vec3& x = mesh.points[i];
        points->SetPoint(static_cast<vtkIdType>(i), x.x(), x.y(), x.z());
    }
    auto polys = vtkSmartPointer<vtkCellArray>::New();
    for (const auto& t : mesh.triangles) {
        const vtkIdType ids[3] = {t[0], t[1], t[2]};
        polys->InsertNextCell(3, ids);
    }
    for (const auto& q : mesh.quads) {
        const vtkIdType ids[4] = {q[0], q[1], q[2], q[3]};
        polys->InsertNextCell(4, ids);
    }
    auto polyData = vtkSmartPointer<vtkPolyData>::New();
    polyData->SetPoints(points);
    polyData->SetPolys(polys);
    const auto n = static_cast<vtkIdType>(mesh.points.size());
    for (const auto& [name, values] : mesh.pointScalars) {
        if (static_cast<vtkIdType>(values.size()) != n)
            throw std::invalid_argument("scene field '" + name + "' has " +
                                        std::to_string(values.size()) + " values for " +
                                        std::to_string(n) + " points");
        auto array = vtkSmartPointer<vtkDoubleArray>::New();
        array->SetName(name.c_str());
        array->SetNumberOfValues(n);
        for (vtkIdType i = 0; i < n; ++i) array->SetValue(i, values[static_cast<std::size_t>(i)]);
        polyData->GetPointData()->AddArray(array);
    }
    for (const auto& [name, vectors] : mesh.pointVectors) {
        if (static_cast<vtkIdType>(vectors.size()) != n)
            throw std::invalid_argument("scene vector field '" + name + "' has " +
                                        std::to_string(vectors.size()) + " vectors for " +
                                        std::to_string(n) + " points");
        auto array = vtkSmartPointer<vtkDoubleArray>::New();
        array->SetName(name.c_str());
        array->SetNumberOfComponents(3);
        array->SetNumberOfTuples(n);
        for (vtkIdType i = 0; i < n; ++i) {
            const Vec3& v = vectors[static_cast<std::size_t>(i)];
            array->SetTuple3(i, v.x(), v.y(), v.z());
        }
        polyData->GetPointData()->AddArray(array);
    }
    return polyData;
}

SurfaceMesh fromPolyData(vtkPolyData& polyData, const std::string& source) {
    SurfaceMesh mesh;
    const vtkIdType n = polyData.GetNumberOfPoints();
    mesh.points.reserve(static_cast<std::size_t>(n));
    for (vtkIdType i = 0; i < n; ++i) {
        double x[3];
        polyData.GetPoint(i, x);
        mesh.points.emplace_back(x[0], x[1], x[2]);
    }
    if (polyData.GetNumberOfStrips() > 0 || polyData.GetNumberOfLines() > 0 ||
        polyData.GetNumberOfVerts() > 0)
        throw std::runtime_error(source + ": only polygons (triangles, quads) are read, found " +
                                 "vertices, lines or strips");
    vtkCellArray* polys = polyData.GetPolys();
    auto cell = vtkSmartPointer<vtkIdList>::New();
    polys->InitTraversal();
    while (polys->GetNextCell(cell)) {
        const vtkIdType k = cell->GetNumberOfIds();
        if (k == 3)
            mesh.triangles.push_back({static_cast<int>(cell->GetId(0)),
                                      static_cast<int>(cell->GetId(1)),
                                      static_cast<int>(cell->GetId(2))});
        else if (k == 4)
            mesh.quads.push_back(
                {static_cast<int>(cell->GetId(0)), static_cast<int>(cell->GetId(1)),
                 static_cast<int>(cell->GetId(2)), static_cast<int>(cell->GetId(3))});
        else
            throw std::runtime_error(source + ": polygon with " + std::to_string(k) +
                                     " points; expected triangles or quads");
    }
    vtkPointData* pd = polyData.GetPointData();
    for (int a = 0; a < pd->GetNumberOfArrays(); ++a) {
        vtkDataArray* array = pd->GetArray(a);
        if (array == nullptr || array->GetName() == nullptr) continue;
        const std::string name = array->GetName();
        if (array->GetNumberOfComponents() == 1) {
            std::vector<double>& values = mesh.pointScalars[name];
            values.resize(static_cast<std::size_t>(n));
            for (vtkIdType i = 0; i < n; ++i)
                values[static_cast<std::size_t>(i)] = array->GetComponent(i, 0);
        } else if (array->GetNumberOfComponents() == 3) {
            std::vector<Vec3>& vectors = mesh.pointVectors[name];
            vectors.resize(static_cast<std::size_t>(n));
            for (vtkIdType i = 0; i < n; ++i) {
                const double* v = array->GetTuple3(i);
                vectors[static_cast<std::size_t>(i)] = Vec3(v[0], v[1], v[2]);
            }
        } else {
            throw std::runtime_error(source + ": point array '" + name + "' has " +
                                     std::to_string(array->GetNumberOfComponents()) +
                                     " components; expected 1 (scalar) or 3 (vector)");
        }
    }
    return mesh;
}

}  // namespace sailtank
