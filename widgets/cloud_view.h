// The 3-D view: the live point cloud in VTK, with rotate/zoom/pan and a reset-view action.
// Where OpenGL is unavailable (Qt's offscreen platform, no display) it shows a clear message instead.
#pragma once

#include "engine/depth_frame.h"
#include "engine/pose.h"

#include <QWidget>

#include <array>
#include <optional>
#include <vector>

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
  // Region pixels of the frame (non-zero = in region) are shown bright, the rest dimmed; empty clears.
  void setRegionMask(const std::vector<std::uint8_t>& mask, int width, int height);
  // The fitted path on the body (camera frame, metres); invalid stretches are drawn red.
  void setPreviewPath(const std::vector<Eigen::Vector3d>& points, const std::vector<bool>& valid);
  // The current target pose as a frame of arrows: normal blue, tangents red (x) and green (y).
  void setTargetPose(const std::optional<Pose>& pose);
  std::size_t previewPointsShown() const { return preview_points_shown_; }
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
  vtkSmartPointer<vtkPolyData> preview_;
  vtkSmartPointer<vtkActor> preview_actor_;
  vtkSmartPointer<vtkPolyData> target_;
  vtkSmartPointer<vtkActor> target_actor_;
  std::vector<std::uint8_t> region_mask_;
  int mask_width_ = 0;
  std::size_t preview_points_shown_ = 0;
  bool focused_on_region_ = false;
  std::array<double, 6> focus_bounds_{};
  std::size_t points_shown_ = 0;
  int stride_ = 2;
  bool view_initialised_ = false;
};

}  // namespace bath
