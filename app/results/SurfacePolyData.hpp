#pragma once
// SurfaceMesh <-> vtkPolyData: the one conversion between the plain scene data and VTK, used by
// the scene and by the result-directory files.
#include <string>

#include <vtkSmartPointer.h>

#include "app/results/SceneData.hpp"

class vtkPolyData;

namespace sailtank {

vtkSmartPointer<vtkPolyData> toPolyData(const SurfaceMesh& mesh);
// Accepts triangles and quads; one-component point arrays become scalars, three-component ones
// vectors. Throws std::runtime_error naming `source` for any other cell or array.
SurfaceMesh fromPolyData(vtkPolyData& polyData, const std::string& source);

}  // namespace sailtank
