#pragma once
// Draws a TankScene into an image in an OSMesa context: the headless path of `render`.
#include <vtkSmartPointer.h>

class vtkImageData;

namespace sailtank {

class TankScene;

// RGB image of width x height pixels (VTK's row order: bottom row first).
vtkSmartPointer<vtkImageData> renderOffscreen(TankScene& scene, int width, int height);

}  // namespace sailtank
