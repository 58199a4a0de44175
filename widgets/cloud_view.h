// The 3-D view: the live point cloud in VTK, with rotate/zoom/pan and a reset-view action, and layers
// a researcher can switch on: pose arrows along the path, the arm's pose and trail, the camera frustum,
// the region's box and a legend. Where OpenGL is unavailable (Qt's offscreen platform, no display) it
// shows a clear message instead; the layer settings and what would be drawn are still kept.
#pragma once

#include "engine/depth_frame.h"
#include "engine/pose.h"
#include "widgets/frame_paced_repaint.h"

#include <QColor>
#include <QImage>
#include <QWidget>

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include <vtkSmartPointer.h>

class QLabel;
class QStackedLayout;
class vtkActor;
class vtkPolyData;
class vtkRenderer;
class vtkTextActor;

namespace bath {

class VtkGLWidget;

class CloudView : public QWidget {
  Q_OBJECT
 public:
  // What the view can draw; each layer has its own switch.
  enum class Layer {
    Cloud,          // the camera's points, the region bright and the rest dimmed
    RegionBox,      // the 3-D box around the region's points
    PathLine,       // the fitted path (cyan, invalid stretches red)
    PreviewArrows,  // a frame at every k-th pose of the fitted path
    Target,         // the engine's current target as a frame
    Executed,       // the pose the arm reports, lighter shades
    Trail,          // where the arm has been in the last seconds, fading with age
    Frustum,        // the camera's field of view
    Legend,         // what each colour means, in the corner of the view
  };
  static constexpr int kLayerCount = 9;
  static constexpr std::array<Layer, kLayerCount> allLayers() {
    return {Layer::Cloud,  Layer::RegionBox, Layer::PathLine, Layer::PreviewArrows, Layer::Target,
            Layer::Executed, Layer::Trail,   Layer::Frustum,  Layer::Legend};
  }
  // On for the carer's view: the cloud, the path and the target; the rest is for researchers.
  static bool layerOnByDefault(Layer layer);
  // A short stable key (settings, object names) and the layer's name for people.
  static QString layerKey(Layer layer);
  static QString layerName(Layer layer);
  // The colour the layer is drawn in, for the legend and the layer panel (arrows: the normal's blue).
  static QColor layerColour(Layer layer);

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
  // 0 (the default): chosen by the view's size, about one point per 6 screen pixels of the view and
  // every 2nd to 4th pixel, so a small view costs less and a large one no more than every 2nd.
  void setDisplayStride(int stride) { stride_ = std::max(0, stride); }
  // The stride the newest frame was drawn with.
  int displayStride() const { return used_stride_; }
  // Region pixels of the frame (non-zero = in region) are shown bright, the rest dimmed; empty clears.
  void setRegionMask(const std::vector<std::uint8_t>& mask, int width, int height);
  // The fitted path on the body (camera frame, metres); invalid stretches are drawn red.
  void setPreviewPath(const std::vector<Eigen::Vector3d>& points, const std::vector<bool>& valid);
  // Every pose frame and the trail are drawn this far off the skin along the pose's normal, in front of
  // the body's points and of the path line (1.2 cm).
  static constexpr double kArrowLift_m = 0.015;
  // The poses along the fitted path (on the skin, camera frame); a frame is drawn at every k-th valid one.
  void setPreviewPoses(const std::vector<Pose>& poses, const std::vector<bool>& valid);
  // The current target pose as a frame of arrows: normal blue, tangents red (x) and green (y). The pose
  // is the tool's, `standoff_m` off the skin: then a line joins it to a cross where the sponge touches.
  void setTargetPose(const std::optional<Pose>& pose, double standoff_m = 0.0);
  // The pose the arm reports at time_s (any steady clock, seconds); nullopt: none now. Each pose also
  // goes into the trail, which keeps the last trailSeconds().
  void setExecutedPose(const std::optional<Pose>& pose, double time_s);
  void clearTrail();

  void setLayerVisible(Layer layer, bool visible);
  bool layerVisible(Layer layer) const { return layers_[static_cast<std::size_t>(layer)]; }
  // Arrow length of the pose frames (preview, target and arm), centimetres.
  void setArrowSize_cm(double size_cm);
  double arrowSize_cm() const { return arrow_size_cm_; }
  // A frame at every k-th preview pose (1 = all).
  void setArrowStride(int every_kth);
  int arrowStride() const { return arrow_stride_; }
  void setTrailSeconds(double seconds);
  double trailSeconds() const { return trail_s_; }

  std::size_t previewPointsShown() const { return preview_points_shown_; }
  // What would be drawn with the layer on (counted also where there is no OpenGL).
  std::size_t previewArrowCount() const { return preview_arrow_count_; }
  std::size_t trailPointCount() const { return trail_count_; }
  bool hasExecutedPose() const { return executed_.has_value(); }
  // The picture of the 3-D view as drawn now; null when there is no OpenGL view.
  QImage picture();
  // Saves picture() as PNG; false with *error in plain words.
  bool savePicture(const QString& path, QString* error);

  QSize sizeHint() const override { return {760, 600}; }
  QSize minimumSizeHint() const override { return {220, 200}; }

 public slots:
  // The depth camera's own view: from its position along its axis, with its field of view (backed off
  // along the axis when the field-of-view lines are shown, which are edge-on from there).
  void resetView();

 signals:
  void layersChanged();

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  void showMessage(const QString& text);
  // The legend has its own strip under the scene, as tall as its shown rows, so it never covers points.
  void layoutLegend();
  void rebuildPreviewArrows();
  void rebuildTarget();
  void rebuildExecuted();
  void rebuildTrail();
  void rebuildFrustum(const Intrinsics& k, double far_m);
  void updateRegionBox(bool have_box);
  void applyVisibility();
  void buildLegend();

  QStackedLayout* stack_ = nullptr;
  QLabel* message_ = nullptr;
  VtkGLWidget* gl_ = nullptr;
  vtkSmartPointer<vtkPolyData> cloud_;
  vtkSmartPointer<vtkActor> cloud_actor_;
  vtkSmartPointer<vtkPolyData> preview_;
  vtkSmartPointer<vtkActor> preview_actor_;
  vtkSmartPointer<vtkPolyData> target_;
  vtkSmartPointer<vtkActor> target_actor_;
  vtkSmartPointer<vtkPolyData> arrows_;
  vtkSmartPointer<vtkActor> arrows_actor_;
  vtkSmartPointer<vtkPolyData> executed_lines_;
  vtkSmartPointer<vtkActor> executed_actor_;
  vtkSmartPointer<vtkPolyData> trail_;
  vtkSmartPointer<vtkActor> trail_actor_;
  vtkSmartPointer<vtkPolyData> frustum_;
  vtkSmartPointer<vtkActor> frustum_actor_;
  vtkSmartPointer<vtkPolyData> box_;
  vtkSmartPointer<vtkActor> box_actor_;
  std::vector<vtkSmartPointer<vtkTextActor>> legend_;
  vtkSmartPointer<vtkRenderer> legend_renderer_;
  int legend_rows_ = 0;

  std::array<bool, kLayerCount> layers_{};
  std::array<bool, kLayerCount> has_content_{};  // the layer has something to draw
  double arrow_size_cm_ = 8.0;  // the carer's target frame as it always was
  int arrow_stride_ = 8;
  double trail_s_ = 5.0;

  std::vector<Pose> preview_poses_;
  std::vector<bool> preview_pose_valid_;
  std::size_t preview_arrow_count_ = 0;
  std::optional<Pose> target_pose_;
  double target_standoff_m_ = 0.0;
  std::optional<Pose> executed_;
  // The trail: a fixed ring of (position, time), oldest overwritten first.
  struct TrailSample {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    double time_s = 0.0;
  };
  std::vector<TrailSample> trail_ring_;
  std::size_t trail_next_ = 0;
  std::size_t trail_count_ = 0;
  double trail_newest_s_ = 0.0;

  Intrinsics frustum_k_{};
  double frustum_far_m_ = 0.0;
  std::array<double, 6> region_box_{};
  bool region_box_valid_ = false;

  std::vector<std::uint8_t> region_mask_;
  int mask_width_ = 0;
  std::size_t preview_points_shown_ = 0;
  std::size_t points_shown_ = 0;
  int stride_ = 0;
  int used_stride_ = 2;
  bool view_initialised_ = false;
  std::unique_ptr<FramePacedRepaint> repaint_;  // overlay changes drawn with the next frame (null without GL)
};

}  // namespace bath
