#include "ui/scene/SessionScene.hpp"

namespace sailtank {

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

void drawBoat(TankScene& scene, const SessionBoat& boat, const BoatPose& pose) {
    scene.setData(boat.place(pose));
    scene.setRig(boat.rig(pose));
}

}  // namespace sailtank
