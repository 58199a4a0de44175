// A VTK render window (vtkGenericOpenGLRenderWindow) shown in a Qt6 widget.
// Debian's VTK 9.1 ships Qt support for Qt5 only, so this bridge replaces QVTKOpenGLNativeWidget.
//
// VTK draws into a QOpenGLWindow, a native child window held by a container widget
// (QWidget::createWindowContainer), not into a QOpenGLWidget: a QOpenGLWidget makes Qt compose the
// whole top-level window through OpenGL on every repaint of any widget (two copies of the 1280 × 800
// window image per flush on Mesa's software GL), while a native child window swaps its own buffers
// and leaves the rest of the window to plain raster flushes.
#pragma once

#include <QImage>
#include <QWidget>

#include <cstdint>

class vtkGenericOpenGLRenderWindow;
class vtkRenderer;
class QWindow;

namespace bath {

class VtkGLWindow;

class VtkGLWidget : public QWidget {
  Q_OBJECT
 public:
  explicit VtkGLWidget(QWidget* parent = nullptr);
  ~VtkGLWidget() override;

  vtkRenderer* renderer() const;
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  // True once OpenGL was initialised with a version VTK can draw with (3.2 core or newer).
  bool glUsable() const;
  // Pictures VTK has drawn so far (each paint with a usable context).
  std::uint64_t framesDrawn() const;
  // Asks for one new picture at the window system's next frame (several requests make one).
  void requestRender();
  // Draws the view now and returns what it shows (null before OpenGL came up).
  QImage grabFramebuffer();
  // The native window VTK draws into: it, not this widget, receives the view's mouse events.
  QWindow* glWindow() const;

 signals:
  // OpenGL came up but is too old or broken for VTK; the text says so for a person.
  void glUnavailable(const QString& reason);

 private:
  VtkGLWindow* window_ = nullptr;  // owned by container_
  QWidget* container_ = nullptr;
};

}  // namespace bath
