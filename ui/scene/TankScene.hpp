#pragma once
// The VTK scene of the virtual towing tank, built from plain TankSceneData: the hull coloured by
// Cp with contour lines, the free surface coloured by wave height with contours (positive bold,
// negative thin, as the paper's Fig. 12), an optional transverse section with cross-flow vectors,
// a colour bar with quantity and units, and camera presets. It owns a vtkRenderer and no window,
// so the Qt view and the headless renderer draw the very same scene.
#include <memory>
#include <optional>
#include <string>

#include "app/results/SceneData.hpp"

class vtkActor;
class vtkRenderer;

namespace sailtank {

// The quantity that carries colour and the colour bar; the other surfaces are drawn in a neutral
// colour with their contour lines.
enum class SceneField { PressureCoefficient, WaveHeight, Speed };
// Camera presets round the hull: from ahead (bow), astern, the starboard side with the bow to the
// right, above (plan, bow to the right) and from below the free surface.
enum class CameraView { Bow, Stern, Side, Plan, Underwater };

// Command-line and file names: "cp", "h", "speed"; "bow", "stern", "side", "plan", "underwater".
std::optional<SceneField> sceneFieldFromName(const std::string& name);
std::optional<CameraView> cameraViewFromName(const std::string& name);
const char* sceneFieldName(SceneField field);
const char* cameraViewName(CameraView view);
// The colour-bar title: quantity and units, e.g. "Cp [-]", "h [m]".
std::string sceneFieldTitle(SceneField field);

// The surfaces of the scene, each one actor.
enum class SceneLayer { Hull, FreeSurface, Section, Appendages, Sails };

struct ColourRange {
    double min = 0.0;
    double max = 1.0;
};

class TankScene {
public:
    TankScene();
    ~TankScene();
    TankScene(const TankScene&) = delete;
    TankScene& operator=(const TankScene&) = delete;

    // Replaces what is drawn; the camera stays where it is (call setView to frame the hull).
    void setData(const TankSceneData& data);
    // Replaces the appendages and sails (setData leaves them); empty parts are not drawn.
    void setRig(const RigMeshes& rig);
    void setColouredField(SceneField field);
    SceneField colouredField() const;
    // A fixed range keeps colours comparable between frames and runs; nullopt: from the data
    // (symmetric about zero for Cp and h, so that white means zero).
    void setColourRange(SceneField field, std::optional<ColourRange> range);
    ColourRange colourRange(SceneField field) const;  // the range in use
    // Contour lines per sign between zero and the colour-range limit.
    void setContourLevels(int levelsPerSign);
    void setCaption(const std::string& text);  // top-left text, e.g. the run time
    // Frames the hull with its appendages and sails when shown (or everything when there is no
    // hull) from the preset direction.
    void setView(CameraView view);
    // Keel, bulb, rudder, trim tab and sails, when the data has them (shown by default).
    void setAppendagesAndSailsShown(bool shown);
    bool appendagesAndSailsShown() const;
    // The actor of a layer (hidden when the data has no such surface), e.g. for its bounds.
    vtkActor* actor(SceneLayer layer) const;

    vtkRenderer* renderer() const;

private:
    struct Pipeline;
    void updateColouring();
    std::unique_ptr<Pipeline> p_;
};

}  // namespace sailtank
