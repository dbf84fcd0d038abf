#include "ui/scene/ColourMaps.hpp"

#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>
#include <vtkColorTransferFunction.h>

#include "ColourMapSources.hpp"

namespace sailtank {

namespace {

const char* sourceOf(ColourMap map) {
    switch (map) {
        case ColourMap::CoolToWarm: return colourmapsource::kCoolToWarm;
        case ColourMap::Viridis: return colourmapsource::kViridis;
    }
    throw std::logic_error("unknown colour map");
}

}  // namespace

vtkSmartPointer<vtkColorTransferFunction> makeColourMap(ColourMap map, double min, double max) {
    // ParaView's preset format: a list with one object, RGBPoints = x0 r g b x1 r g b ...
    const nlohmann::json preset = nlohmann::json::parse(sourceOf(map)).at(0);
    const auto& rgb = preset.at("RGBPoints");
    const std::string space = preset.value("ColorSpace", "RGB");
    auto ctf = vtkSmartPointer<vtkColorTransferFunction>::New();
    if (space == "Diverging")
        ctf->SetColorSpaceToDiverging();
    else if (space == "Lab")
        ctf->SetColorSpaceToLab();
    else
        ctf->SetColorSpaceToRGB();
    const double x0 = rgb.at(0).get<double>();
    const double x1 = rgb.at(rgb.size() - 4).get<double>();
    for (std::size_t i = 0; i + 3 < rgb.size(); i += 4) {
        const double s = (rgb[i].get<double>() - x0) / (x1 - x0);
        ctf->AddRGBPoint(min + s * (max - min), rgb[i + 1].get<double>(),
                         rgb[i + 2].get<double>(), rgb[i + 3].get<double>());
    }
    ctf->Build();
    return ctf;
}

}  // namespace sailtank
