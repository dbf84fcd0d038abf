#include "ui/scene/ImageFiles.hpp"

#include <stdexcept>

#include <vtkImageData.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>

namespace sailtank {

void writePng(vtkImageData& image, const std::filesystem::path& file) {
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(file.c_str());
    writer->SetInputData(&image);
    writer->Write();
    if (writer->GetErrorCode() != 0 || !std::filesystem::exists(file))
        throw std::runtime_error(file.string() + ": could not write the PNG image");
}

vtkSmartPointer<vtkImageData> readPng(const std::filesystem::path& file) {
    vtkNew<vtkPNGReader> reader;
    if (!std::filesystem::exists(file) || !reader->CanReadFile(file.c_str()))
        throw std::runtime_error(file.string() + ": not a readable PNG image");
    reader->SetFileName(file.c_str());
    reader->Update();
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->DeepCopy(reader->GetOutput());
    return image;
}

}  // namespace sailtank
