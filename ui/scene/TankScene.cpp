#include "ui/scene/TankScene.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkArrowSource.h>
#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkContourFilter.h>
#include <vtkDoubleArray.h>
#include <vtkGlyph3D.h>
#include <vtkMapper.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "ui/scene/ColourMaps.hpp"
#include "app/results/SurfacePolyData.hpp"

namespace sailtank {

namespace {

constexpr const char* kFieldSpeed = "speed";  // |velocity|, derived for colouring sections

struct FieldInfo {
    SceneField field;
    const char* name;
    const char* title;
    const char* array;     // point array coloured by
    bool symmetric;        // range symmetric about zero
    double fallbackHalf;   // range half-width when the data is uniform
    ColourMap map;
};

constexpr FieldInfo kFields[] = {
    {SceneField::PressureCoefficient, "cp", "Cp [-]", kFieldPressureCoefficient, true, 1.0,
     ColourMap::CoolToWarm},
    {SceneField::WaveHeight, "h", "h [m]", kFieldWaveHeight, true, 0.01, ColourMap::CoolToWarm},
    {SceneField::Speed, "speed", "|u| [m/s]", kFieldSpeed, false, 1.0, ColourMap::Viridis},
};

const FieldInfo& info(SceneField field) {
    for (const auto& f : kFields)
        if (f.field == field) return f;
    throw std::logic_error("unknown scene field");
}

struct ViewInfo {
    CameraView view;
    const char* name;
    double direction[3];  // from the focal point towards the camera, ground frame
    double up[3];
};

constexpr ViewInfo kViews[] = {
    {CameraView::Bow, "bow", {1.0, -0.55, 0.5}, {0.0, 0.0, 1.0}},
    {CameraView::Stern, "stern", {-1.0, -0.55, 0.5}, {0.0, 0.0, 1.0}},
    {CameraView::Side, "side", {0.0, -1.0, 0.0}, {0.0, 0.0, 1.0}},  // water edge-on
    {CameraView::Plan, "plan", {0.0, 0.0, 1.0}, {0.0, 1.0, 0.0}},
    {CameraView::Underwater, "underwater", {0.35, -1.0, -0.6}, {0.0, 0.0, 1.0}},
};

const ViewInfo& info(CameraView view) {
    for (const auto& v : kViews)
        if (v.view == view) return v;
    throw std::logic_error("unknown camera view");
}

// A surface drawn either coloured by one point array or in a neutral colour.
struct SurfaceLayer {
    vtkNew<vtkPolyDataNormals> normals;
    vtkNew<vtkPolyDataMapper> mapper;
    vtkNew<vtkActor> actor;
    vtkSmartPointer<vtkPolyData> data;

    SurfaceLayer(double r, double g, double b) {
        normals->SetFeatureAngle(60.0);
        normals->SplittingOff();  // keep point fields continuous across creases
        mapper->SetInputConnection(normals->GetOutputPort());
        // Contour lines lie on the surface: push the polygons back so the lines stay visible.
        mapper->SetResolveCoincidentTopologyToPolygonOffset();
        mapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(2.0, 4.0);
        actor->SetMapper(mapper);
        actor->GetProperty()->SetColor(r, g, b);
        // Some ambient light: a low camera sees the free surface at a grazing angle, where the
        // headlight alone leaves it nearly black.
        actor->GetProperty()->SetAmbient(0.45);
        actor->GetProperty()->SetDiffuse(0.7);
        actor->GetProperty()->SetSpecular(0.1);
        actor->VisibilityOff();
    }
};

// Contour lines of one point array on a surface, with their own line width.
struct ContourLayer {
    vtkNew<vtkContourFilter> filter;
    vtkNew<vtkPolyDataMapper> mapper;
    vtkNew<vtkActor> actor;

    explicit ContourLayer(double lineWidth) {
        filter->ComputeScalarsOff();
        filter->ComputeNormalsOff();
        mapper->SetInputConnection(filter->GetOutputPort());
        mapper->ScalarVisibilityOff();
        mapper->SetRelativeCoincidentTopologyLineOffsetParameters(-1.0, -8.0);
        actor->SetMapper(mapper);
        actor->GetProperty()->SetColor(0.05, 0.05, 0.05);
        actor->GetProperty()->SetLineWidth(static_cast<float>(lineWidth));
        actor->GetProperty()->LightingOff();
        actor->VisibilityOff();
    }
};

bool hasArray(vtkPolyData* data, const char* name) {
    return data != nullptr && data->GetPointData()->GetArray(name) != nullptr;
}

// Adds the derived "speed" array to a mesh that has velocity vectors.
void addSpeed(vtkPolyData& data) {
    vtkDataArray* velocity = data.GetPointData()->GetArray(kFieldVelocity);
    if (velocity == nullptr || velocity->GetNumberOfComponents() != 3) return;
    vtkNew<vtkDoubleArray> speed;
    speed->SetName(kFieldSpeed);
    speed->SetNumberOfValues(velocity->GetNumberOfTuples());
    for (vtkIdType i = 0; i < velocity->GetNumberOfTuples(); ++i) {
        const double* v = velocity->GetTuple3(i);
        speed->SetValue(i, std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
    }
    data.GetPointData()->AddArray(speed);
}

}  // namespace

std::optional<SceneField> sceneFieldFromName(const std::string& name) {
    for (const auto& f : kFields)
        if (name == f.name) return f.field;
    return std::nullopt;
}

std::optional<CameraView> cameraViewFromName(const std::string& name) {
    for (const auto& v : kViews)
        if (name == v.name) return v.view;
    return std::nullopt;
}

const char* sceneFieldName(SceneField field) { return info(field).name; }
const char* cameraViewName(CameraView view) { return info(view).name; }
std::string sceneFieldTitle(SceneField field) { return info(field).title; }

struct TankScene::Pipeline {
    vtkNew<vtkRenderer> renderer;
    SurfaceLayer hull{0.86, 0.84, 0.78};
    SurfaceLayer freeSurface{0.74, 0.84, 0.94};
    SurfaceLayer section{0.8, 0.8, 0.8};
    // Appendages and sails carry no field: drawn in their own colours, shown or hidden together.
    SurfaceLayer appendages{0.30, 0.34, 0.42};
    SurfaceLayer sails{0.98, 0.97, 0.93};
    bool rigShown = true;
    ContourLayer hullContours{1.0};
    ContourLayer wavesPositive{2.5};  // crests bold, troughs thin (Fig. 12)
    ContourLayer wavesNegative{1.0};
    // Cross-flow vectors in the section: the axial component would hide the vortices.
    vtkNew<vtkArrowSource> arrow;
    vtkNew<vtkGlyph3D> glyphs;
    vtkNew<vtkPolyDataMapper> glyphMapper;
    vtkNew<vtkActor> glyphActor;
    vtkSmartPointer<vtkPolyData> crossFlow;
    vtkNew<vtkScalarBarActor> colourBar;
    vtkNew<vtkTextActor> caption;

    SceneField coloured = SceneField::PressureCoefficient;
    std::optional<ColourRange> fixedRange[3];
    int contourLevels = 8;

    Pipeline() {
        renderer->SetBackground(0.97, 0.97, 0.97);
        renderer->SetBackground2(0.72, 0.80, 0.90);
        renderer->GradientBackgroundOn();
        for (SurfaceLayer* s : {&hull, &freeSurface, &section, &appendages, &sails})
            renderer->AddActor(s->actor);
        // Sails mostly ambient-lit: one seen at a grazing angle to the headlight is not drawn
        // dark. Opaque: a translucent surface leaves alpha < 1 in the Qt widget's framebuffer,
        // which Qt then composes as dark.
        sails.actor->GetProperty()->SetAmbient(0.8);
        sails.actor->GetProperty()->SetDiffuse(0.3);
        for (ContourLayer* c : {&hullContours, &wavesPositive, &wavesNegative})
            renderer->AddActor(c->actor);

        arrow->SetTipResolution(8);
        arrow->SetShaftResolution(8);
        glyphs->SetSourceConnection(arrow->GetOutputPort());
        glyphs->SetVectorModeToUseVector();
        glyphs->SetScaleModeToScaleByVector();
        glyphs->OrientOn();
        glyphMapper->SetInputConnection(glyphs->GetOutputPort());
        glyphMapper->ScalarVisibilityOff();
        glyphActor->SetMapper(glyphMapper);
        glyphActor->GetProperty()->SetColor(0.1, 0.1, 0.1);
        glyphActor->VisibilityOff();
        renderer->AddActor(glyphActor);

        colourBar->SetNumberOfLabels(5);
        colourBar->SetLabelFormat("%.4g");
        colourBar->SetTextPositionToPrecedeScalarBar();  // labels left of the bar, inside the frame
        colourBar->SetMaximumWidthInPixels(110);
        colourBar->SetBarRatio(0.25);
        colourBar->SetPosition(0.84, 0.08);
        colourBar->SetWidth(0.15);
        // No DrawBackground: in VTK 9.1 its translucent frame hides the bar and the labels
        // unless some other prop (the section's arrows) was drawn before it.
        colourBar->SetHeight(0.80);
        colourBar->UnconstrainedFontSizeOn();
        for (vtkTextProperty* t : {colourBar->GetTitleTextProperty(),
                                   colourBar->GetLabelTextProperty()}) {
            t->SetColor(0.1, 0.1, 0.1);
            t->SetFontFamilyToArial();
            t->ShadowOff();
            t->ItalicOff();
            t->SetFontSize(14);
        }
        colourBar->GetTitleTextProperty()->BoldOn();
        renderer->AddActor2D(colourBar);

        caption->SetDisplayPosition(12, 12);
        caption->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
        caption->GetTextProperty()->SetFontFamilyToArial();
        caption->GetTextProperty()->SetFontSize(16);
        renderer->AddActor2D(caption);
    }

    // Meshes that carry the array a field is coloured by.
    std::vector<vtkPolyData*> carriers(SceneField field) const {
        std::vector<vtkPolyData*> out;
        for (const SurfaceLayer* s : {&hull, &freeSurface, &section})
            if (s->actor->GetVisibility() && hasArray(s->data, info(field).array))
                out.push_back(s->data);
        return out;
    }

    ColourRange rangeOf(SceneField field) const {
        if (const auto& fixed = fixedRange[static_cast<int>(field)]) return *fixed;
        const FieldInfo& f = info(field);
        double lo = 0.0;
        double hi = 0.0;
        bool first = true;
        for (vtkPolyData* data : carriers(field)) {
            double r[2];
            data->GetPointData()->GetArray(f.array)->GetRange(r);
            lo = first ? r[0] : std::min(lo, r[0]);
            hi = first ? r[1] : std::max(hi, r[1]);
            first = false;
        }
        if (f.symmetric) {
            double half = std::max(std::abs(lo), std::abs(hi));
            if (!(half > 0.0)) half = f.fallbackHalf;
            return {-half, half};
        }
        if (!(hi > lo)) hi = lo + f.fallbackHalf;
        return {lo, hi};
    }
};

TankScene::TankScene() : p_(std::make_unique<Pipeline>()) { updateColouring(); }
TankScene::~TankScene() = default;

vtkRenderer* TankScene::renderer() const { return p_->renderer; }

void TankScene::setData(const TankSceneData& data) {
    auto load = [](SurfaceLayer& layer, const std::optional<SurfaceMesh>& mesh) {
        if (!mesh || mesh->empty()) {
            layer.data = nullptr;
            layer.actor->VisibilityOff();
            return;
        }
        layer.data = toPolyData(*mesh);
        addSpeed(*layer.data);
        layer.normals->SetInputData(layer.data);
        layer.actor->VisibilityOn();
    };
    load(p_->hull, data.hull);
    load(p_->freeSurface, data.freeSurface);
    load(p_->section, data.section);

    p_->hullContours.filter->SetInputData(p_->hull.data);
    p_->wavesPositive.filter->SetInputData(p_->freeSurface.data);
    p_->wavesNegative.filter->SetInputData(p_->freeSurface.data);

    p_->glyphActor->VisibilityOff();
    if (p_->section.data && hasArray(p_->section.data, kFieldVelocity)) {
        vtkDataArray* velocity = p_->section.data->GetPointData()->GetArray(kFieldVelocity);
        p_->crossFlow = vtkSmartPointer<vtkPolyData>::New();
        p_->crossFlow->SetPoints(p_->section.data->GetPoints());
        vtkNew<vtkDoubleArray> cross;
        cross->SetName("crossflow");
        cross->SetNumberOfComponents(3);
        cross->SetNumberOfTuples(velocity->GetNumberOfTuples());
        double maxCross = 0.0;
        for (vtkIdType i = 0; i < velocity->GetNumberOfTuples(); ++i) {
            const double* v = velocity->GetTuple3(i);
            cross->SetTuple3(i, 0.0, v[1], v[2]);
            maxCross = std::max(maxCross, std::hypot(v[1], v[2]));
        }
        p_->crossFlow->GetPointData()->SetVectors(cross);
        p_->glyphs->SetInputData(p_->crossFlow);
        // The longest arrow spans about two point spacings of the section.
        const double spacing = std::sqrt(p_->section.data->GetLength() *
                                         p_->section.data->GetLength() /
                                         std::max<vtkIdType>(1, velocity->GetNumberOfTuples()));
        p_->glyphs->SetScaleFactor(maxCross > 0.0 ? 2.0 * spacing / maxCross : 0.0);
        p_->glyphActor->SetVisibility(maxCross > 0.0);
    }
    updateColouring();
    p_->renderer->ResetCameraClippingRange();
}

void TankScene::setRig(const RigMeshes& rig) {
    for (auto [layer, mesh] : {std::pair{&p_->appendages, &rig.appendages},
                               std::pair{&p_->sails, &rig.sails}}) {
        layer->data = mesh->has_value() && !(*mesh)->empty() ? toPolyData(**mesh) : nullptr;
        if (layer->data) layer->normals->SetInputData(layer->data);
        layer->mapper->ScalarVisibilityOff();
        layer->actor->SetVisibility(layer->data != nullptr && p_->rigShown);
    }
    p_->renderer->ResetCameraClippingRange();
}

void TankScene::setAppendagesAndSailsShown(bool shown) {
    p_->rigShown = shown;
    for (SurfaceLayer* s : {&p_->appendages, &p_->sails})
        s->actor->SetVisibility(s->data != nullptr && shown);
    p_->renderer->ResetCameraClippingRange();
}

bool TankScene::appendagesAndSailsShown() const { return p_->rigShown; }

vtkActor* TankScene::actor(SceneLayer layer) const {
    switch (layer) {
        case SceneLayer::Hull: return p_->hull.actor;
        case SceneLayer::FreeSurface: return p_->freeSurface.actor;
        case SceneLayer::Section: return p_->section.actor;
        case SceneLayer::Appendages: return p_->appendages.actor;
        case SceneLayer::Sails: return p_->sails.actor;
    }
    throw std::logic_error("unknown scene layer");
}

void TankScene::setColouredField(SceneField field) {
    p_->coloured = field;
    updateColouring();
}

SceneField TankScene::colouredField() const { return p_->coloured; }

void TankScene::setColourRange(SceneField field, std::optional<ColourRange> range) {
    if (range && !(range->max > range->min))
        throw std::invalid_argument("colour range of " + sceneFieldTitle(field) +
                                    ": expected min < max");
    p_->fixedRange[static_cast<int>(field)] = range;
    updateColouring();
}

ColourRange TankScene::colourRange(SceneField field) const { return p_->rangeOf(field); }

void TankScene::setContourLevels(int levelsPerSign) {
    if (levelsPerSign < 0) throw std::invalid_argument("contour levels: expected >= 0");
    p_->contourLevels = levelsPerSign;
    updateColouring();
}

void TankScene::setCaption(const std::string& text) {
    // One line that fits a small view: a long session description is cut at a word.
    constexpr std::size_t kMaxCaption = 90;
    std::string line = text.substr(0, text.find('\n'));
    if (line.size() > kMaxCaption) {
        const std::size_t cut = line.rfind(' ', kMaxCaption);
        line = line.substr(0, cut == std::string::npos ? kMaxCaption : cut) + " ...";
    }
    p_->caption->SetInput(line.c_str());
}

void TankScene::updateColouring() {
    Pipeline& p = *p_;
    const FieldInfo& colouredInfo = info(p.coloured);
    const ColourRange range = p.rangeOf(p.coloured);
    auto lut = makeColourMap(colouredInfo.map, range.min, range.max);

    for (SurfaceLayer* s : {&p.hull, &p.freeSurface, &p.section}) {
        const bool colour = hasArray(s->data, colouredInfo.array);
        s->mapper->SetScalarVisibility(colour);
        if (colour) {
            s->mapper->SetLookupTable(lut);
            s->mapper->SetScalarModeToUsePointFieldData();
            s->mapper->SelectColorArray(colouredInfo.array);
            s->mapper->SetScalarRange(range.min, range.max);
            s->mapper->InterpolateScalarsBeforeMappingOn();
        }
    }
    // A section lies under water: let it show through the free surface when it carries colour.
    const bool sectionColoured = hasArray(p.section.data, colouredInfo.array) &&
                                 p.section.actor->GetVisibility();
    p.freeSurface.actor->GetProperty()->SetOpacity(
        sectionColoured && p.coloured == SceneField::Speed ? 0.35 : 1.0);
    p.colourBar->SetLookupTable(lut);
    p.colourBar->SetTitle(colouredInfo.title);
    p.colourBar->SetVisibility(!p.carriers(p.coloured).empty());

    // Levels at k * half / (n + 1), k = 1..n, of each sign: the same spacing on both sides of zero.
    auto levels = [&](SceneField field, ContourLayer& layer, vtkPolyData* data, int sign) {
        layer.filter->SetNumberOfContours(0);
        if (!hasArray(data, info(field).array) || p.contourLevels == 0) {
            layer.actor->VisibilityOff();
            return;
        }
        const ColourRange r = p.rangeOf(field);
        const double half = std::max(std::abs(r.min), std::abs(r.max));
        layer.filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
                                             info(field).array);
        int index = 0;
        for (int k = 1; k <= p.contourLevels; ++k) {
            const double v = half * k / (p.contourLevels + 1);
            if (sign >= 0) layer.filter->SetValue(index++, v);
            if (sign <= 0) layer.filter->SetValue(index++, -v);
        }
        layer.actor->VisibilityOn();
    };
    levels(SceneField::PressureCoefficient, p.hullContours, p.hull.data, 0);
    levels(SceneField::WaveHeight, p.wavesPositive, p.freeSurface.data, +1);
    levels(SceneField::WaveHeight, p.wavesNegative, p.freeSurface.data, -1);
}

void TankScene::setView(CameraView view) {
    const ViewInfo& v = info(view);
    double bounds[6];
    if (p_->hull.data) {
        p_->hull.data->GetBounds(bounds);
        // The boat's picture: keel and bulb reach well below the hull, the sails far above it;
        // framed without them, a view from above would put the camera inside the sails.
        for (const SurfaceLayer* rig : {&p_->appendages, &p_->sails}) {
            if (!rig->actor->GetVisibility()) continue;
            double a[6];
            rig->data->GetBounds(a);
            for (int i = 0; i < 6; i += 2) {
                bounds[i] = std::min(bounds[i], a[i]);
                bounds[i + 1] = std::max(bounds[i + 1], a[i + 1]);
            }
        }
    } else {
        p_->renderer->ComputeVisiblePropBounds(bounds);
    }
    const double centre[3] = {0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
                              0.5 * (bounds[4] + bounds[5])};
    vtkCamera* camera = p_->renderer->GetActiveCamera();
    camera->SetFocalPoint(centre);
    camera->SetPosition(centre[0] + v.direction[0], centre[1] + v.direction[1],
                        centre[2] + v.direction[2]);
    camera->SetViewUp(v.up);
    camera->SetViewAngle(30.0);
    p_->renderer->ResetCamera(bounds);  // keeps the direction, fits the distance
    camera->Zoom(1.25);
    p_->renderer->ResetCameraClippingRange();
}

}  // namespace sailtank
