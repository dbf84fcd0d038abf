#pragma once
// PNG in and out for rendered scenes (VTK's PNG reader and writer, errors as exceptions).
#include <filesystem>

#include <vtkSmartPointer.h>

class vtkImageData;

namespace sailtank {

void writePng(vtkImageData& image, const std::filesystem::path& file);
vtkSmartPointer<vtkImageData> readPng(const std::filesystem::path& file);

}  // namespace sailtank
