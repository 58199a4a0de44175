// A QOpenGLWidget that hosts a VTK render window (vtkGenericOpenGLRenderWindow) in Qt6.
// Debian's VTK 9.1 ships Qt support for Qt5 only, so this bridge replaces QVTKOpenGLNativeWidget.
#pragma once

#include <QOpenGLWidget>

#include <vtkNew.h>

#include <cstdint>
#include <vtkSmartPointer.h>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkRenderer;
class QSurface;

namespace bath {

class VtkGLWidget : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit VtkGLWidget(QWidget* parent = nullptr);
  ~VtkGLWidget() override;

  vtkRenderer* renderer() const;
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  // True once OpenGL was initialised with a version VTK can draw with (3.2 core or newer).
  bool glUsable() const { return gl_usable_; }
  // Pictures VTK has drawn into the widget so far (each paintGL with a usable context).
  std::uint64_t framesDrawn() const { return frames_drawn_; }

 signals:
  // OpenGL came up but is too old or broken for VTK; the text says so for a person.
  void glUnavailable(const QString& reason);

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  void forwardMouse(QMouseEvent* event, unsigned long vtk_event);

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
  vtkSmartPointer<vtkRenderer> renderer_;
  QSurface* surface_ = nullptr;
  bool gl_usable_ = false;
  std::uint64_t frames_drawn_ = 0;
};

}  // namespace bath
