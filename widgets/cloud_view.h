// The 3-D view: the live point cloud in VTK, with rotate/zoom/pan and a reset-view action.
// Where OpenGL is unavailable (Qt's offscreen platform, no display) it shows a clear message instead.
#pragma once

#include "engine/depth_frame.h"

#include <QWidget>

#include <vtkSmartPointer.h>

class QLabel;
class QStackedLayout;
class vtkActor;
class vtkPolyData;

namespace bath {

class VtkGLWidget;

class CloudView : public QWidget {
  Q_OBJECT
 public:
  explicit CloudView(QWidget* parent = nullptr);
  ~CloudView() override;

  // Whether this platform can create an OpenGL 3.2 context at all; *why says why not.
  static bool openGLAvailable(QString* why);

  bool showsCloud() const;           // false when the message is shown instead
  QString messageText() const;       // the message shown when there is no 3-D view
  std::size_t pointsShown() const { return points_shown_; }
  VtkGLWidget* glWidget() const { return gl_; }

  // Displays a frame, decimated for display only (every `display_stride` pixel in u and v).
  void setFrame(const DepthFramePtr& frame);
  void setDisplayStride(int stride) { stride_ = std::max(1, stride); }
  QSize sizeHint() const override { return {760, 600}; }
  QSize minimumSizeHint() const override { return {320, 240}; }

 public slots:
  // Looks from the camera's position along its axis, the whole cloud in view.
  void resetView();

 private:
  void showMessage(const QString& text);

  QStackedLayout* stack_ = nullptr;
  QLabel* message_ = nullptr;
  VtkGLWidget* gl_ = nullptr;
  vtkSmartPointer<vtkPolyData> cloud_;
  vtkSmartPointer<vtkActor> cloud_actor_;
  std::size_t points_shown_ = 0;
  int stride_ = 2;
  bool view_initialised_ = false;
};

}  // namespace bath
