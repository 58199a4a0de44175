// The 3-D view: the OpenGL check, the widget and its layer switches, the cloud uploaded once per
// camera frame (decimated by the view's size) and the camera reset. The other layers are in
// cloud_view_layers.cpp.
#include "widgets/cloud_view.h"

#include "widgets/cloud_view_lines.h"
#include "widgets/depth_colormap.h"
#include "widgets/vtk_gl_widget.h"

#include <QGuiApplication>
#include <QLabel>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QResizeEvent>
#include <QStackedLayout>
#include <QCoreApplication>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace bath {

bool CloudView::openGLAvailable(QString* why) {
  const QString platform = QGuiApplication::platformName();
  if (platform == QLatin1String("offscreen") || platform == QLatin1String("minimal")) {
    if (why) *why = tr("The 3-D view is not available here: this session has no display with OpenGL.");
    return false;
  }
  QSurfaceFormat fmt;
  fmt.setVersion(3, 2);
  fmt.setProfile(QSurfaceFormat::CoreProfile);
  QOpenGLContext ctx;
  ctx.setFormat(fmt);
  QOffscreenSurface surface;
  surface.setFormat(fmt);
  surface.create();
  if (!ctx.create() || !surface.isValid() || !ctx.makeCurrent(&surface)) {
    if (why) *why = tr("The 3-D view is not available: OpenGL could not be started on this display.");
    return false;
  }
  const QSurfaceFormat got = ctx.format();
  ctx.doneCurrent();
  if (got.majorVersion() < 3 || (got.majorVersion() == 3 && got.minorVersion() < 2)) {
    if (why)
      *why = tr("The 3-D view needs OpenGL 3.2; this display offers %1.%2.")
                 .arg(got.majorVersion())
                 .arg(got.minorVersion());
    return false;
  }
  return true;
}

using namespace cloud_view_internal;

CloudView::CloudView(QWidget* parent) : QWidget(parent) {
  for (Layer layer : allLayers()) layers_[static_cast<std::size_t>(layer)] = layerOnByDefault(layer);
  trail_ring_.resize(kTrailCapacity);
  stack_ = new QStackedLayout(this);
  stack_->setContentsMargins(0, 0, 0, 0);
  message_ = new QLabel(this);
  message_->setObjectName(QStringLiteral("cloudViewMessage"));
  message_->setAlignment(Qt::AlignCenter);
  message_->setWordWrap(true);
  message_->setMargin(24);
  message_->setStyleSheet(QStringLiteral("QLabel { background: #1f2227; color: #e8e8e8; font-size: 16pt; }"));
  stack_->addWidget(message_);

  QString why;
  if (!openGLAvailable(&why)) {
    showMessage(why);
    return;
  }
  gl_ = new VtkGLWidget(this);
  gl_->setObjectName(QStringLiteral("cloudViewGL"));
  stack_->addWidget(gl_);
  stack_->setCurrentWidget(gl_);
  connect(gl_, &VtkGLWidget::glUnavailable, this, &CloudView::showMessage);
  repaint_ = std::make_unique<FramePacedRepaint>(this, [this] { gl_->requestRender(); });

  cloud_ = vtkSmartPointer<vtkPolyData>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  cloud_->SetPoints(points);
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetName("colours");
  colours->SetNumberOfComponents(3);
  cloud_->GetPointData()->SetScalars(colours);
  cloud_->SetVerts(vtkSmartPointer<vtkCellArray>::New());

  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(cloud_);
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarModeToUsePointData();
  cloud_actor_ = vtkSmartPointer<vtkActor>::New();
  cloud_actor_->SetMapper(mapper);
  cloud_actor_->GetProperty()->SetPointSize(2.0f);
  cloud_actor_->GetProperty()->SetLighting(false);
  cloud_actor_->SetVisibility(false);
  vtkRenderer* renderer = gl_->renderer();
  renderer->AddActor(cloud_actor_);

  auto makeLines = [renderer](vtkSmartPointer<vtkPolyData>& data, vtkSmartPointer<vtkActor>& actor, float width) {
    data = vtkSmartPointer<vtkPolyData>::New();
    data->SetPoints(vtkSmartPointer<vtkPoints>::New());
    data->SetLines(vtkSmartPointer<vtkCellArray>::New());
    auto cell_colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
    cell_colours->SetNumberOfComponents(3);
    data->GetCellData()->SetScalars(cell_colours);
    auto line_mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    line_mapper->SetInputData(data);
    line_mapper->SetColorModeToDirectScalars();
    line_mapper->SetScalarModeToUseCellData();
    actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(line_mapper);
    actor->GetProperty()->SetLineWidth(width);
    actor->GetProperty()->SetLighting(false);
    actor->GetProperty()->SetRenderLinesAsTubes(true);
    actor->SetVisibility(false);
    renderer->AddActor(actor);
  };
  makeLines(frustum_, frustum_actor_, 1.5f);
  makeLines(box_, box_actor_, 2.0f);
  makeLines(preview_, preview_actor_, 5.0f);
  makeLines(arrows_, arrows_actor_, 2.5f);
  makeLines(trail_, trail_actor_, 3.0f);
  makeLines(target_, target_actor_, 6.0f);
  // Drawn after the target, thinner: where the arm is on target its light core sits inside the target.
  makeLines(executed_lines_, executed_actor_, 3.0f);
  renderer->SetBackground(0.12, 0.13, 0.15);
  renderer->SetBackground2(0.22, 0.24, 0.28);
  renderer->GradientBackgroundOn();
  buildLegend();
}

CloudView::~CloudView() = default;

bool CloudView::showsCloud() const { return gl_ != nullptr && stack_->currentWidget() == gl_; }

QString CloudView::messageText() const { return message_->text(); }

void CloudView::showMessage(const QString& text) {
  message_->setText(text);
  stack_->setCurrentWidget(message_);
}

void CloudView::setLayerVisible(Layer layer, bool visible) {
  bool& on = layers_[static_cast<std::size_t>(layer)];
  if (on == visible) return;
  on = visible;
  applyVisibility();
  if (repaint_) repaint_->now();
  emit layersChanged();
}

void CloudView::applyVisibility() {
  if (!gl_) return;
  const std::pair<Layer, vtkActor*> actors[] = {
      {Layer::Cloud, cloud_actor_},          {Layer::RegionBox, box_actor_}, {Layer::PathLine, preview_actor_},
      {Layer::PreviewArrows, arrows_actor_}, {Layer::Target, target_actor_}, {Layer::Executed, executed_actor_},
      {Layer::Trail, trail_actor_},          {Layer::Frustum, frustum_actor_}};
  for (const auto& [layer, actor] : actors) {
    const auto i = static_cast<std::size_t>(layer);
    actor->SetVisibility(layers_[i] && has_content_[i]);
  }
  // The legend lists only what is on.
  const bool any_frame = layerVisible(Layer::PreviewArrows) || layerVisible(Layer::Target);
  const bool legend = layerVisible(Layer::Legend);
  const bool shown[] = {any_frame || layerVisible(Layer::Executed),
                        any_frame || layerVisible(Layer::Executed),
                        any_frame || layerVisible(Layer::Executed),
                        layerVisible(Layer::Target),
                        layerVisible(Layer::Target),
                        layerVisible(Layer::PreviewArrows),
                        layerVisible(Layer::Executed),
                        layerVisible(Layer::Trail),
                        layerVisible(Layer::PathLine),
                        layerVisible(Layer::RegionBox),
                        layerVisible(Layer::Frustum)};
  // Stacked from the bottom-left corner upwards, in the order above read top to bottom.
  int row = 0;
  for (std::size_t i = legend_.size(); i-- > 0;) {
    const bool on = legend && i < std::size(shown) && shown[i];
    legend_[i]->SetVisibility(on);
    if (on) legend_[i]->SetDisplayPosition(8, kLegendPad_px + kLegendRow_px * row++);
  }
  legend_rows_ = row;
  layoutLegend();
  repaint_->overlayChanged();  // drawn with the next camera frame while frames arrive
}

void CloudView::layoutLegend() {
  if (!gl_ || !legend_renderer_) return;
  const double height_px = std::max(1, gl_->height());
  const double strip = legend_rows_ == 0 ? 0.0
                                          : std::min(0.6, (2 * kLegendPad_px + kLegendRow_px * legend_rows_) / height_px);
  legend_renderer_->SetDraw(strip > 0.0);
  if (strip > 0.0) legend_renderer_->SetViewport(0.0, 0.0, 1.0, strip);
  gl_->renderer()->SetViewport(0.0, strip, 1.0, 1.0);
}

void CloudView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  layoutLegend();
}

void CloudView::setFrame(const DepthFramePtr& frame) {
  if (!gl_ || !frame || !frame->intrinsics.plausible()) return;
  const Intrinsics& k = frame->intrinsics;
  const DepthRange range = displayRange(*frame);
  const DepthColourTable colours(range);
  int stride = stride_;
  if (stride == 0) {
    // About 0.15 points per screen pixel: with 2-pixel points that covers the part of the view the
    // cloud fills, and more points would cost the renderer without showing more.
    const double view_px = std::max(1.0, static_cast<double>(gl_->width()) * gl_->height() *
                                             gl_->devicePixelRatioF() * gl_->devicePixelRatioF());
    const double want = std::sqrt(static_cast<double>(k.width) * k.height / (0.15 * view_px));
    stride = std::clamp(static_cast<int>(std::lround(want)), 2, 4);
  }
  used_stride_ = stride;
  vtkPoints* points = cloud_->GetPoints();
  auto* xyz = vtkFloatArray::SafeDownCast(points->GetData());
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(cloud_->GetPointData()->GetScalars());
  const vtkIdType capacity = static_cast<vtkIdType>((k.width / stride + 1) * (k.height / stride + 1));
  xyz->SetNumberOfTuples(capacity);
  rgb->SetNumberOfTuples(capacity);
  float* p = xyz->GetPointer(0);
  unsigned char* c = rgb->GetPointer(0);
  const bool masked = !region_mask_.empty() && mask_width_ == k.width &&
                      region_mask_.size() == static_cast<std::size_t>(k.width) * k.height;
  float lo[3] = {INFINITY, INFINITY, INFINITY};
  float hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  vtkIdType n = 0;
  const float inv_fx = static_cast<float>(1.0 / k.fx);
  const float cx = static_cast<float>(k.cx);
  for (int v = 0; v < k.height; v += stride) {
    const float ray_v = static_cast<float>((v - k.cy) / k.fy);
    for (int u = 0; u < k.width; u += stride) {
      const float z = frame->at(u, v);
      if (!std::isfinite(z) || z <= 0.0f) continue;
      p[3 * n + 0] = (static_cast<float>(u) - cx) * inv_fx * z;
      p[3 * n + 1] = ray_v * z;
      p[3 * n + 2] = z;
      auto colour = colours(z);
      if (masked) {
        if (region_mask_[static_cast<std::size_t>(v) * k.width + u]) {
          for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], p[3 * n + a]);
            hi[a] = std::max(hi[a], p[3 * n + a]);
          }
        } else {
          // Outside the region: dimmed towards grey, so the region stands out.
          for (auto& ch : colour) ch = static_cast<std::uint8_t>(50 + ch / 4);
        }
      }
      c[3 * n + 0] = colour[0];
      c[3 * n + 1] = colour[1];
      c[3 * n + 2] = colour[2];
      ++n;
    }
  }
  xyz->SetNumberOfTuples(n);
  rgb->SetNumberOfTuples(n);
  if (static_cast<std::size_t>(n) != points_shown_) {
    // One poly-vertex cell over all points; rebuilt only when the count changes.
    auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
    offsets->SetNumberOfValues(2);
    offsets->SetValue(0, 0);
    offsets->SetValue(1, n);
    auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
    connectivity->SetNumberOfValues(n);
    std::iota(connectivity->GetPointer(0), connectivity->GetPointer(0) + n, vtkIdType{0});
    cloud_->GetVerts()->SetData(offsets, connectivity);
  }
  points->Modified();
  rgb->Modified();
  cloud_->Modified();
  points_shown_ = static_cast<std::size_t>(n);
  has_content_[static_cast<std::size_t>(Layer::Cloud)] = n > 0;

  const bool have_box = masked && lo[0] <= hi[0];
  if (have_box) region_box_ = {lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]};
  updateRegionBox(have_box);
  const double far_m = std::max(static_cast<double>(range.far_m), kFrustumNear_m + 0.1);
  const bool same_camera = k.width == frustum_k_.width && k.height == frustum_k_.height && k.fx == frustum_k_.fx &&
                           k.fy == frustum_k_.fy && k.cx == frustum_k_.cx && k.cy == frustum_k_.cy;
  if (!same_camera || std::abs(far_m - frustum_far_m_) > 0.05) rebuildFrustum(k, far_m);

  applyVisibility();  // before the first resetView(): it frames what is visible
  repaint_->frameDrawn();  // one draw for the frame and every overlay change since the last
  if (!view_initialised_ && n > 0) {
    resetView();
    view_initialised_ = true;
  }
}

void CloudView::setRegionMask(const std::vector<std::uint8_t>& mask, int width, int height) {
  if (mask.size() != static_cast<std::size_t>(width) * std::max(height, 0)) {
    region_mask_.clear();
    mask_width_ = 0;
    return;
  }
  region_mask_ = mask;
  mask_width_ = width;
}

QImage CloudView::picture() {
  if (!showsCloud()) return {};
  QImage image = gl_->grabFramebuffer();
  if (!gl_->glUsable()) return {};
  return image;
}

bool CloudView::savePicture(const QString& path, QString* error) {
  if (!showsCloud()) {
    if (error) *error = messageText();
    return false;
  }
  const QImage image = picture();
  if (image.isNull()) {
    if (error) *error = tr("The 3-D view has not been drawn yet, so there is no picture to save.");
    return false;
  }
  if (!image.save(path, "PNG")) {
    if (error) *error = tr("The picture could not be saved to %1. Choose another folder.").arg(path);
    return false;
  }
  return true;
}

void CloudView::resetView() {
  if (!gl_) return;
  vtkRenderer* renderer = gl_->renderer();
  vtkCamera* camera = renderer->GetActiveCamera();
  // Camera frame: x right, y down, z forward; from the sensor with the image upright and the sensor's
  // vertical field of view, so the view matches the depth image beside it.
  camera->SetPosition(0.0, 0.0, 0.0);
  camera->SetFocalPoint(0.0, 0.0, 1.0);
  camera->SetViewUp(0.0, -1.0, 0.0);
  if (frustum_k_.plausible())
    camera->SetViewAngle(2.0 * std::atan(0.5 * frustum_k_.height / frustum_k_.fy) * 180.0 / std::numbers::pi);
  if (layerVisible(Layer::Frustum) && has_content_[static_cast<std::size_t>(Layer::Frustum)]) {
    double visible[6];
    renderer->ComputeVisiblePropBounds(visible);
    if (visible[0] <= visible[1]) renderer->ResetCamera(visible);  // along the same axis, backed off
  }
  renderer->ResetCameraClippingRange();
  repaint_->now();
}

}  // namespace bath
