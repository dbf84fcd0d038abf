#pragma once
// The 3-D view of the tank: a QOpenGLWidget that drives a vtkGenericOpenGLRenderWindow in Qt's
// own GLX context (Debian's VTK Qt module is Qt5-only, so this replaces QVTKOpenGLNativeWidget).
// Mouse: left drag rotates, middle or shift+left pans, right drag or wheel zooms. Keys 1-5 pick
// the bow, stern, side, plan and underwater presets; r frames the hull again.
#include <QOpenGLWidget>

#include <vtkNew.h>

#include "ui/scene/TankScene.hpp"

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkInteractorStyleTrackballCamera;
class vtkCallbackCommand;
class vtkObject;

namespace sailtank {

class TankView : public QOpenGLWidget {
    Q_OBJECT
public:
    explicit TankView(QWidget* parent = nullptr);
    ~TankView() override;

    TankScene& scene() { return scene_; }
    void setView(CameraView view);
    CameraView view() const { return view_; }
    // Call after changing the scene: schedules a repaint.
    void refresh() { update(); }

protected:
    void initializeGL() override;
    void paintGL() override;
    void resizeGL(int w, int h) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    void passPointer(const QPointF& position, Qt::KeyboardModifiers modifiers);
    static void onInteractorRender(vtkObject*, unsigned long, void* self, void*);

    TankScene scene_;
    CameraView view_ = CameraView::Bow;
    vtkNew<vtkGenericOpenGLRenderWindow> window_;
    vtkNew<vtkGenericRenderWindowInteractor> interactor_;
    vtkNew<vtkInteractorStyleTrackballCamera> style_;
    vtkNew<vtkCallbackCommand> renderRequest_;
};

}  // namespace sailtank
