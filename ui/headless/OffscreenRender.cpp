#include "ui/headless/OffscreenRender.hpp"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include "ui/headless/OsmesaContext.hpp"
#include "ui/scene/TankScene.hpp"

namespace sailtank {

vtkSmartPointer<vtkImageData> renderOffscreen(TankScene& scene, int width, int height) {
    OsmesaContext context(width, height);
    // A generic window renders into whatever context is current: here OSMesa's.
    vtkNew<vtkGenericOpenGLRenderWindow> window;
    window->SetOwnContext(false);
    window->SetSize(width, height);
    window->SetMultiSamples(0);  // llvmpipe without MSAA: the same pixels on every run
    window->SetIsCurrent(true);
    window->SetReadyForRendering(true);
    window->OpenGLInit();
    window->AddRenderer(scene.renderer());
    window->Render();

    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->Update();
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->DeepCopy(grab->GetOutput());
    window->RemoveRenderer(scene.renderer());
    window->Finalize();
    return image;
}

}  // namespace sailtank
