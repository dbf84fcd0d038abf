#pragma once
// Colour maps of the scene. Their definitions are the ParaView-format JSON files in
// resources/colormaps/ (so a ParaView user gets the same colours); the build embeds them.
#include <vtkSmartPointer.h>

class vtkColorTransferFunction;

namespace sailtank {

enum class ColourMap { CoolToWarm, Viridis };

// The map stretched over [min, max].
vtkSmartPointer<vtkColorTransferFunction> makeColourMap(ColourMap map, double min, double max);

}  // namespace sailtank
