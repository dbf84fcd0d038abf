#include "app/results/ResultDirectory.hpp"

#include <algorithm>
#include <cstdio>
#include <regex>
#include <stdexcept>
#include <string>

#include <vtkGeometryFilter.h>
#include <vtkPolyData.h>
#include <vtkStructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLStructuredGridReader.h>

#include "app/results/SurfacePolyData.hpp"

namespace sailtank {

namespace fs = std::filesystem;

namespace {

std::string stepFolderName(int step) {
    char name[32];
    std::snprintf(name, sizeof name, "step_%06d", step);
    return name;
}

SurfaceMesh readPolyDataFile(const fs::path& file) {
    vtkNew<vtkXMLPolyDataReader> reader;
    if (!reader->CanReadFile(file.c_str()))
        throw std::runtime_error(file.string() + ": not a VTK XML PolyData (.vtp) file");
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkPolyData* data = reader->GetOutput();
    if (reader->GetErrorCode() != 0 || data == nullptr || data->GetNumberOfPoints() == 0)
        throw std::runtime_error(file.string() + ": could not read any points");
    return fromPolyData(*data, file.string());
}

SurfaceMesh readStructuredGridFile(const fs::path& file) {
    vtkNew<vtkXMLStructuredGridReader> reader;
    if (!reader->CanReadFile(file.c_str()))
        throw std::runtime_error(file.string() + ": not a VTK XML StructuredGrid (.vts) file");
    reader->SetFileName(file.c_str());
    vtkNew<vtkGeometryFilter> surface;  // a 2-D grid becomes its quads
    surface->SetInputConnection(reader->GetOutputPort());
    surface->Update();
    vtkPolyData* data = surface->GetOutput();
    if (reader->GetErrorCode() != 0 || data == nullptr || data->GetNumberOfPoints() == 0)
        throw std::runtime_error(file.string() + ": could not read any points");
    return fromPolyData(*data, file.string());
}

void requireField(const SurfaceMesh& mesh, const char* field, const fs::path& file) {
    if (mesh.pointScalars.count(field) == 0)
        throw std::runtime_error(file.string() + ": point data '" + field + "' is missing");
}

void writePolyDataFile(const fs::path& file, const SurfaceMesh& mesh) {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(file.c_str());
    writer->SetInputData(toPolyData(mesh));
    writer->SetDataModeToAppended();
    if (writer->Write() != 1) throw std::runtime_error(file.string() + ": could not be written");
}

}  // namespace

std::vector<int> resultSteps(const fs::path& dir) {
    std::vector<int> steps;
    if (!fs::is_directory(dir)) return steps;
    static const std::regex pattern("step_([0-9]{6})");
    for (const auto& entry : fs::directory_iterator(dir)) {
        std::smatch m;
        const std::string name = entry.path().filename().string();
        if (entry.is_directory() && std::regex_match(name, m, pattern))
            steps.push_back(std::stoi(m[1].str()));
    }
    std::sort(steps.begin(), steps.end());
    return steps;
}

TankSceneData readResultDirectory(const fs::path& dir, std::optional<int> step) {
    if (!fs::is_directory(dir)) throw std::runtime_error(dir.string() + ": not a directory");
    fs::path folder = dir;
    const std::vector<int> steps = resultSteps(dir);
    if (step && steps.empty())
        throw std::runtime_error(dir.string() + ": step " + std::to_string(*step) +
                                 " asked for, but the directory has no step_NNNNNN folders");
    if (!steps.empty()) {
        const int chosen = step.value_or(steps.back());
        if (std::find(steps.begin(), steps.end(), chosen) == steps.end())
            throw std::runtime_error(dir.string() + ": no step " + std::to_string(chosen) +
                                     " (steps " + std::to_string(steps.front()) + " to " +
                                     std::to_string(steps.back()) + ")");
        folder = dir / stepFolderName(chosen);
    }

    TankSceneData data;
    const fs::path hull = folder / kHullFile;
    if (!fs::exists(hull)) throw std::runtime_error(hull.string() + ": missing");
    data.hull = readPolyDataFile(hull);

    const fs::path waves = folder / kFreeSurfaceFile;
    const fs::path wavesGrid = folder / kFreeSurfaceGridFile;
    if (fs::exists(waves)) {
        data.freeSurface = readPolyDataFile(waves);
        requireField(*data.freeSurface, kFieldWaveHeight, waves);
    } else if (fs::exists(wavesGrid)) {
        data.freeSurface = readStructuredGridFile(wavesGrid);
        requireField(*data.freeSurface, kFieldWaveHeight, wavesGrid);
    }
    const fs::path section = folder / kSectionFile;
    if (fs::exists(section)) data.section = readPolyDataFile(section);
    return data;
}

void writeResultDirectory(const fs::path& dir, const TankSceneData& data) {
    fs::create_directories(dir);
    if (data.hull) writePolyDataFile(dir / kHullFile, *data.hull);
    if (data.freeSurface) writePolyDataFile(dir / kFreeSurfaceFile, *data.freeSurface);
    if (data.section) writePolyDataFile(dir / kSectionFile, *data.section);
}

}  // namespace sailtank
