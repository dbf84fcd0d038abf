#include "ui/widgets/TankView.hpp"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <vtkCallbackCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkRenderer.h>

namespace sailtank {

TankView::TankView(QWidget* parent) : QOpenGLWidget(parent) {
    // VTK 9.1's OpenGL2 backend needs a 3.2 core context with depth and stencil.
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(3, 2);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    setFormat(format);
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(false);
    setMinimumSize(320, 240);

    window_->AddRenderer(scene_.renderer());
    window_->SetMultiSamples(0);  // QOpenGLWidget's own framebuffer is single-sampled
    interactor_->SetRenderWindow(window_);
    interactor_->SetInteractorStyle(style_);
    // The interactor must not render by itself: it asks for a repaint, and paintGL renders
    // while Qt's context is current.
    interactor_->EnableRenderOff();
    renderRequest_->SetClientData(this);
    renderRequest_->SetCallback(&TankView::onInteractorRender);
    interactor_->AddObserver(vtkCommand::RenderEvent, renderRequest_);
    scene_.setView(view_);
}

TankView::~TankView() {
    makeCurrent();
    window_->Finalize();
    doneCurrent();
}

void TankView::onInteractorRender(vtkObject*, unsigned long, void* self, void*) {
    static_cast<TankView*>(self)->update();
}

void TankView::setView(CameraView view) {
    view_ = view;
    scene_.setView(view);
    update();
}

void TankView::initializeGL() {
    const qreal ratio = devicePixelRatioF();
    window_->SetOwnContext(false);
    window_->SetSize(static_cast<int>(width() * ratio), static_cast<int>(height() * ratio));
    // OpenGLInit, not only OpenGLInitContext: the latter leaves VTK's GL state uninitialised.
    window_->OpenGLInit();
    interactor_->Initialize();
}

void TankView::resizeGL(int w, int h) {
    const qreal ratio = devicePixelRatioF();
    window_->SetSize(static_cast<int>(w * ratio), static_cast<int>(h * ratio));
    interactor_->SetSize(static_cast<int>(w * ratio), static_cast<int>(h * ratio));
}

void TankView::paintGL() {
    const qreal ratio = devicePixelRatioF();
    window_->SetSize(static_cast<int>(width() * ratio), static_cast<int>(height() * ratio));
    window_->SetReadyForRendering(true);
    window_->SetIsCurrent(true);
    // VTK draws into its own framebuffer and blits into the one Qt has bound for this paint.
    window_->SetFrameBlitModeToBlitToCurrent();
    window_->Render();
    window_->SetReadyForRendering(false);
}

void TankView::passPointer(const QPointF& position, Qt::KeyboardModifiers modifiers) {
    const qreal ratio = devicePixelRatioF();
    interactor_->SetEventInformationFlipY(static_cast<int>(position.x() * ratio),
                                          static_cast<int>(position.y() * ratio),
                                          (modifiers & Qt::ControlModifier) ? 1 : 0,
                                          (modifiers & Qt::ShiftModifier) ? 1 : 0);
}

void TankView::mousePressEvent(QMouseEvent* event) {
    passPointer(event->position(), event->modifiers());
    switch (event->button()) {
        case Qt::LeftButton: interactor_->LeftButtonPressEvent(); break;
        case Qt::MiddleButton: interactor_->MiddleButtonPressEvent(); break;
        case Qt::RightButton: interactor_->RightButtonPressEvent(); break;
        default: break;
    }
}

void TankView::mouseReleaseEvent(QMouseEvent* event) {
    passPointer(event->position(), event->modifiers());
    switch (event->button()) {
        case Qt::LeftButton: interactor_->LeftButtonReleaseEvent(); break;
        case Qt::MiddleButton: interactor_->MiddleButtonReleaseEvent(); break;
        case Qt::RightButton: interactor_->RightButtonReleaseEvent(); break;
        default: break;
    }
}

void TankView::mouseMoveEvent(QMouseEvent* event) {
    passPointer(event->position(), event->modifiers());
    interactor_->MouseMoveEvent();
}

void TankView::wheelEvent(QWheelEvent* event) {
    passPointer(event->position(), event->modifiers());
    if (event->angleDelta().y() > 0)
        interactor_->MouseWheelForwardEvent();
    else if (event->angleDelta().y() < 0)
        interactor_->MouseWheelBackwardEvent();
    event->accept();
}

void TankView::keyPressEvent(QKeyEvent* event) {
    // Only our own keys: VTK's default ones (e, q exit; w wireframe...) do not belong in an app.
    static constexpr CameraView kPresets[] = {CameraView::Bow, CameraView::Stern, CameraView::Side,
                                              CameraView::Plan, CameraView::Underwater};
    const int key = event->key();
    if (key >= Qt::Key_1 && key <= Qt::Key_5) {
        setView(kPresets[key - Qt::Key_1]);
    } else if (key == Qt::Key_R) {
        setView(view_);
    } else {
        QOpenGLWidget::keyPressEvent(event);
    }
}

}  // namespace sailtank
