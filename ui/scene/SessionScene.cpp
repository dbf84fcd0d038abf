#include "ui/scene/SessionScene.hpp"

#include <stdexcept>

#include "app/SessionHull.hpp"

namespace sailtank {

SurfaceMesh hullSurfaceMesh(const PlacedHull& placed, int stations, int girth) {
    if (stations < 2 || girth < 3)
        throw std::invalid_argument("hull mesh: expected >= 2 stations and >= 3 girth points");
    const HullSurface& hull = *placed.hull;
    SurfaceMesh mesh;
    mesh.points.reserve(static_cast<std::size_t>(stations * girth));
    for (int i = 0; i < stations; ++i) {
        const double xs = hull.xsMin() + (hull.xsMax() - hull.xsMin()) * i / (stations - 1);
        for (int j = 0; j < girth; ++j) {
            const double theta =
                kThetaDeckStart + (kThetaDeckEnd - kThetaDeckStart) * j / girth;  // periodic
            mesh.points.push_back(placed.point(xs, theta));
        }
    }
    for (int i = 0; i + 1 < stations; ++i)
        for (int j = 0; j < girth; ++j) {
            const int j1 = (j + 1) % girth;
            mesh.quads.push_back(
                {i * girth + j, (i + 1) * girth + j, (i + 1) * girth + j1, i * girth + j1});
        }
    return mesh;
}

SurfaceMesh flatFreeSurfaceMesh(double xMin, double xMax, double yMin, double yMax, int nx, int ny) {
    if (nx < 1 || ny < 1 || !(xMax > xMin) || !(yMax > yMin))
        throw std::invalid_argument("free-surface mesh: expected a non-empty rectangle");
    SurfaceMesh mesh;
    std::vector<double>& h = mesh.pointScalars[kFieldWaveHeight];
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) {
            mesh.points.emplace_back(xMin + (xMax - xMin) * i / nx, yMin + (yMax - yMin) * j / ny,
                                     0.0);
            h.push_back(0.0);
        }
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const int k = j * (nx + 1) + i;
            mesh.quads.push_back({k, k + 1, k + nx + 2, k + nx + 1});
        }
    return mesh;
}

CameraView sceneView(CameraPreset preset) {
    switch (preset) {
        case CameraPreset::Perspective:
        case CameraPreset::Bow: return CameraView::Bow;
        case CameraPreset::Side: return CameraView::Side;
        case CameraPreset::Top: return CameraView::Plan;
        case CameraPreset::Stern: return CameraView::Stern;
        case CameraPreset::Below: return CameraView::Underwater;
    }
    return CameraView::Bow;
}

std::optional<SceneField> sceneField(ViewField field) {
    switch (field) {
        case ViewField::WaveHeight: return SceneField::WaveHeight;
        case ViewField::PressureCoefficient: return SceneField::PressureCoefficient;
        case ViewField::VelocityMagnitude: return SceneField::Speed;
        case ViewField::EddyViscosity: return std::nullopt;
    }
    return std::nullopt;
}

std::optional<ColourRange> sceneColourRange(const ViewSpec& view) {
    if (!view.colour_range || !((*view.colour_range)[1] > (*view.colour_range)[0]))
        return std::nullopt;
    return ColourRange{(*view.colour_range)[0], (*view.colour_range)[1]};
}

TankSceneData sessionSceneData(const Session& session, const std::filesystem::path& sessionFile) {
    const HullSurface hull = sessionHullSurface(session, sessionFile);
    const PlacedHull placed{&hull, toAttitude(session.hull.attitude)};
    TankSceneData data;
    data.hull = hullSurfaceMesh(placed);
    const double length = hull.xsMax() - hull.xsMin();
    const double xMid = 0.5 * (hull.xsMax() + hull.xsMin());
    data.freeSurface = flatFreeSurfaceMesh(xMid - 1.5 * length, xMid + 1.5 * length,
                                           -0.75 * length, 0.75 * length, 60, 30);
    return data;
}

}  // namespace sailtank
