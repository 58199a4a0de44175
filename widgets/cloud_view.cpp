#include "widgets/cloud_view.h"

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
#include <vtkCellData.h>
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
#include <vtkTextProperty.h>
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

namespace {

using Rgb = std::array<unsigned char, 3>;

// Arrow colours: tangent x red, tangent y green, normal blue (the paper's figures 3 and 4).
constexpr Rgb kRed{229, 57, 53};
constexpr Rgb kGreen{67, 160, 71};
constexpr Rgb kBlue{30, 136, 229};
// The arm's own frame: the same hues, lighter, so it reads apart from the target it follows.
constexpr Rgb kLightRed{255, 171, 171};
constexpr Rgb kLightGreen{178, 235, 180};
constexpr Rgb kLightBlue{150, 210, 255};
constexpr Rgb kCyan{0, 229, 255};
constexpr Rgb kPathRed{255, 23, 68};
constexpr Rgb kViolet{206, 70, 255};  // apart from the warm colours of a near body
constexpr Rgb kBoxWhite{240, 240, 240};
constexpr Rgb kFrustumGrey{150, 164, 172};
constexpr Rgb kBackground{36, 39, 45};
constexpr Rgb kContactYellow{255, 213, 79};  // where the sponge touches (the depth image's region box colour)  // between the two background gradient colours

constexpr std::size_t kTrailCapacity = 512;  // about 17 s at the 30 Hz display rate
constexpr double kMaxTrail_s = 15.0;
constexpr double kFrustumNear_m = 0.5;
constexpr int kLegendRow_px = 17;
constexpr int kLegendPad_px = 6;

// Empties a line set without giving its memory back, so refilling it each frame does not allocate.
void resetLines(vtkPolyData* data) {
  data->GetPoints()->Reset();
  data->GetLines()->Reset();
  vtkUnsignedCharArray::SafeDownCast(data->GetCellData()->GetScalars())->Reset();
}

void addSegment(vtkPolyData* data, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Rgb& rgb) {
  vtkPoints* pts = data->GetPoints();
  const vtkIdType ids[2] = {pts->InsertNextPoint(a.data()), pts->InsertNextPoint(b.data())};
  data->GetLines()->InsertNextCell(2, ids);
  vtkUnsignedCharArray::SafeDownCast(data->GetCellData()->GetScalars())->InsertNextTypedTuple(rgb.data());
}

void finishLines(vtkPolyData* data) {
  data->GetPoints()->Modified();
  data->GetLines()->Modified();
  data->GetCellData()->GetScalars()->Modified();
  data->Modified();
}

// Three arrows at a pose: x (red), y (green) and the normal -z (blue), `length_m` long.
Eigen::Vector3d lifted(const Pose& pose) {
  return pose.position - CloudView::kArrowLift_m * pose.orientation.toRotationMatrix().col(2);
}

void addFrame(vtkPolyData* data, const Pose& pose, double length_m, const std::array<Rgb, 3>& colours) {
  const Eigen::Matrix3d r = pose.rotation();
  const Eigen::Vector3d o = lifted(pose);
  addSegment(data, o, o + length_m * r.col(0), colours[0]);
  addSegment(data, o, o + length_m * r.col(1), colours[1]);
  addSegment(data, o, o - length_m * r.col(2), colours[2]);
}

QColor toQColor(const Rgb& c) { return QColor(c[0], c[1], c[2]); }

bool samePose(const std::optional<Pose>& a, const std::optional<Pose>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (a->position == b->position && a->orientation.coeffs() == b->orientation.coeffs());
}

}  // namespace

bool CloudView::layerOnByDefault(Layer layer) {
  return layer == Layer::Cloud || layer == Layer::PathLine || layer == Layer::Target;
}

QString CloudView::layerKey(Layer layer) {
  switch (layer) {
    case Layer::Cloud: return QStringLiteral("cloud");
    case Layer::RegionBox: return QStringLiteral("regionBox");
    case Layer::PathLine: return QStringLiteral("pathLine");
    case Layer::PreviewArrows: return QStringLiteral("previewArrows");
    case Layer::Target: return QStringLiteral("target");
    case Layer::Executed: return QStringLiteral("executed");
    case Layer::Trail: return QStringLiteral("trail");
    case Layer::Frustum: return QStringLiteral("frustum");
    case Layer::Legend: return QStringLiteral("legend");
  }
  return {};
}

QString CloudView::layerName(Layer layer) {
  switch (layer) {
    case Layer::Cloud: return tr("Camera points");
    case Layer::RegionBox: return tr("Box around the body region");
    case Layer::PathLine: return tr("Washing path");
    case Layer::PreviewArrows: return tr("Pose arrows along the path");
    case Layer::Target: return tr("Current target");
    case Layer::Executed: return tr("Arm's pose now");
    case Layer::Trail: return tr("Arm's trail");
    case Layer::Frustum: return tr("Camera's field of view");
    case Layer::Legend: return tr("Legend in the view");
  }
  return {};
}

QColor CloudView::layerColour(Layer layer) {
  switch (layer) {
    case Layer::Cloud: return QColor(255, 152, 0);
    case Layer::RegionBox: return toQColor(kBoxWhite);
    case Layer::PathLine: return toQColor(kCyan);
    case Layer::PreviewArrows:
    case Layer::Target: return toQColor(kBlue);
    case Layer::Executed: return toQColor(kLightBlue);
    case Layer::Trail: return toQColor(kViolet);
    case Layer::Frustum: return toQColor(kFrustumGrey);
    case Layer::Legend: return QColor(232, 232, 232);
  }
  return {};
}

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
  emit layersChanged();
}

void CloudView::setArrowSize_cm(double size_cm) {
  const double clamped = std::clamp(size_cm, 0.5, 30.0);
  if (!std::isfinite(size_cm) || clamped == arrow_size_cm_) return;
  arrow_size_cm_ = clamped;
  rebuildPreviewArrows();
  rebuildTarget();
  rebuildExecuted();
  emit layersChanged();
}

void CloudView::setArrowStride(int every_kth) {
  const int clamped = std::clamp(every_kth, 1, 64);
  if (clamped == arrow_stride_) return;
  arrow_stride_ = clamped;
  rebuildPreviewArrows();
  emit layersChanged();
}

void CloudView::setTrailSeconds(double seconds) {
  if (!std::isfinite(seconds)) return;
  trail_s_ = std::clamp(seconds, 0.5, kMaxTrail_s);
  rebuildTrail();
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
  gl_->update();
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

void CloudView::buildLegend() {
  struct Entry {
    QString text;
    Rgb colour;
  };
  const Entry entries[] = {
      {tr("Blue arrow: surface normal"), kBlue},
      {tr("Red arrow: tangent along the path"), kRed},
      {tr("Green arrow: second tangent"), kGreen},
      {tr("Thick arrows: the tool now, at its distance from the skin"), {232, 232, 232}},
      {tr("Yellow cross: where the sponge touches"), kContactYellow},
      {tr("Thin arrows: poses along the path"), {232, 232, 232}},
      {tr("Light arrows: the arm's pose now"), kLightBlue},
      {tr("Violet line: where the arm has been"), kViolet},
      {tr("Cyan line: the path (red: cannot be reached)"), kCyan},
      {tr("White box: the body region"), kBoxWhite},
      {tr("Grey lines: what the camera sees"), kFrustumGrey},
  };
  // A renderer of its own under the scene's (see layoutLegend()); it takes no mouse input.
  legend_renderer_ = vtkSmartPointer<vtkRenderer>::New();
  legend_renderer_->SetBackground(0.08, 0.08, 0.1);
  legend_renderer_->InteractiveOff();
  legend_renderer_->SetDraw(false);
  gl_->renderWindow()->AddRenderer(legend_renderer_);
  vtkRenderer* renderer = legend_renderer_;
  for (const Entry& e : entries) {
    auto text = vtkSmartPointer<vtkTextActor>::New();
    text->SetInput(e.text.toUtf8().constData());
    vtkTextProperty* p = text->GetTextProperty();
    p->SetFontSize(13);
    p->SetColor(e.colour[0] / 255.0, e.colour[1] / 255.0, e.colour[2] / 255.0);
    // An opaque background of the strip's colour: without it the glyphs blend wrongly in a second renderer.
    p->SetBackgroundColor(0.08, 0.08, 0.1);
    p->SetBackgroundOpacity(1.0);
    text->SetVisibility(false);
    renderer->AddActor2D(text);
    legend_.push_back(text);
  }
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
  if (!view_initialised_ && n > 0) {
    resetView();
    view_initialised_ = true;
  }
}

void CloudView::updateRegionBox(bool have_box) {
  has_content_[static_cast<std::size_t>(Layer::RegionBox)] = have_box;
  if (!have_box) {
    region_box_valid_ = false;
    return;
  }
  region_box_valid_ = true;
  resetLines(box_);
  const std::array<double, 6>& b = region_box_;
  auto corner = [&b](int i) { return Eigen::Vector3d(b[(i & 1) ? 1 : 0], b[(i & 2) ? 3 : 2], b[(i & 4) ? 5 : 4]); };
  // The 12 edges join corners that differ in one coordinate.
  for (int i = 0; i < 8; ++i)
    for (int bit = 1; bit < 8; bit <<= 1)
      if (!(i & bit)) addSegment(box_, corner(i), corner(i | bit), kBoxWhite);
  finishLines(box_);
}

void CloudView::rebuildFrustum(const Intrinsics& k, double far_m) {
  frustum_k_ = k;
  frustum_far_m_ = far_m;
  resetLines(frustum_);
  const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  const double us[4] = {0.0, static_cast<double>(k.width), static_cast<double>(k.width), 0.0};
  const double vs[4] = {0.0, 0.0, static_cast<double>(k.height), static_cast<double>(k.height)};
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    const Eigen::Vector3d far_i = k.backProject(us[i], vs[i], far_m);
    addSegment(frustum_, origin, far_i, kFrustumGrey);
    addSegment(frustum_, far_i, k.backProject(us[j], vs[j], far_m), kFrustumGrey);
    addSegment(frustum_, k.backProject(us[i], vs[i], kFrustumNear_m), k.backProject(us[j], vs[j], kFrustumNear_m),
               kFrustumGrey);
  }
  finishLines(frustum_);
  has_content_[static_cast<std::size_t>(Layer::Frustum)] = true;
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

void CloudView::setPreviewPath(const std::vector<Eigen::Vector3d>& points, const std::vector<bool>& valid) {
  if (!gl_) return;
  // Only finite points go into VTK (a NaN would poison the bounds); a gap breaks the line.
  resetLines(preview_);
  vtkPoints* pts = preview_->GetPoints();
  vtkCellArray* lines = preview_->GetLines();
  auto* colours = vtkUnsignedCharArray::SafeDownCast(preview_->GetCellData()->GetScalars());
  vtkIdType previous = -1;
  bool previous_valid = false;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      previous = -1;
      continue;
    }
    const vtkIdType id = pts->InsertNextPoint(points[i].data());
    const bool ok = i < valid.size() && valid[i];
    if (previous >= 0) {
      const vtkIdType ids[2] = {previous, id};
      lines->InsertNextCell(2, ids);
      colours->InsertNextTypedTuple(ok && previous_valid ? kCyan.data() : kPathRed.data());
    }
    previous = id;
    previous_valid = ok;
  }
  finishLines(preview_);
  const vtkIdType shown = lines->GetNumberOfCells();
  has_content_[static_cast<std::size_t>(Layer::PathLine)] = shown > 0;
  preview_points_shown_ = shown > 0 ? static_cast<std::size_t>(pts->GetNumberOfPoints()) : 0;
  applyVisibility();
}

void CloudView::setPreviewPoses(const std::vector<Pose>& poses, const std::vector<bool>& valid) {
  preview_poses_ = poses;
  preview_pose_valid_ = valid;
  rebuildPreviewArrows();
}

void CloudView::rebuildPreviewArrows() {
  const double length_m = arrow_size_cm_ / 100.0;
  std::size_t count = 0;
  if (gl_) resetLines(arrows_);
  for (std::size_t i = 0; i < preview_poses_.size(); i += static_cast<std::size_t>(arrow_stride_)) {
    const Pose& pose = preview_poses_[i];
    if (i >= preview_pose_valid_.size() || !preview_pose_valid_[i] || !pose.isFinite()) continue;
    ++count;
    if (!gl_) continue;
    addFrame(arrows_, pose, length_m, {kRed, kGreen, kBlue});
  }
  preview_arrow_count_ = count;
  has_content_[static_cast<std::size_t>(Layer::PreviewArrows)] = count > 0;
  if (!gl_) return;
  finishLines(arrows_);
  applyVisibility();
}

void CloudView::setTargetPose(const std::optional<Pose>& pose, double standoff_m) {
  const std::optional<Pose> next = pose && pose->isFinite() ? pose : std::nullopt;
  const double standoff = std::isfinite(standoff_m) ? std::max(0.0, standoff_m) : 0.0;
  // Held targets arrive every tick: nothing to redraw.
  if (samePose(next, target_pose_) && standoff == target_standoff_m_) return;
  target_pose_ = next;
  target_standoff_m_ = standoff;
  rebuildTarget();
}

void CloudView::rebuildTarget() {
  has_content_[static_cast<std::size_t>(Layer::Target)] = target_pose_.has_value();
  if (!gl_) return;
  resetLines(target_);
  if (target_pose_) addFrame(target_, *target_pose_, arrow_size_cm_ / 100.0, {kRed, kGreen, kBlue});
  if (target_pose_ && target_standoff_m_ > 0.0) {
    // The tool looks along its z at the skin: the sponge touches stand-off further on, drawn in front
    // of the skin as the other marks.
    const Eigen::Matrix3d r = target_pose_->rotation();
    const Eigen::Vector3d contact = target_pose_->position + (target_standoff_m_ - kArrowLift_m) * r.col(2);
    const double arm_m = 0.02;
    addSegment(target_, lifted(*target_pose_), contact, kContactYellow);
    addSegment(target_, contact - arm_m * r.col(0), contact + arm_m * r.col(0), kContactYellow);
    addSegment(target_, contact - arm_m * r.col(1), contact + arm_m * r.col(1), kContactYellow);
  }
  finishLines(target_);
  applyVisibility();
}

void CloudView::setExecutedPose(const std::optional<Pose>& pose, double time_s) {
  const std::optional<Pose> next = pose && pose->isFinite() ? pose : std::nullopt;
  const bool moved = !samePose(next, executed_);
  executed_ = next;
  bool sampled = false;
  if (executed_ && std::isfinite(time_s)) {
    // A sample per new time; a clock that jumps back (a new run) starts a new trail.
    if (trail_count_ > 0 && time_s < trail_newest_s_) clearTrail();
    if (trail_count_ == 0 || time_s > trail_newest_s_) {
      trail_ring_[trail_next_] = {lifted(*executed_), time_s};
      trail_next_ = (trail_next_ + 1) % trail_ring_.size();
      trail_count_ = std::min(trail_count_ + 1, trail_ring_.size());
      trail_newest_s_ = time_s;
      sampled = true;
    }
  }
  if (moved) rebuildExecuted();
  if (sampled) rebuildTrail();
}

void CloudView::clearTrail() {
  trail_count_ = 0;
  trail_next_ = 0;
  rebuildTrail();
}

void CloudView::rebuildExecuted() {
  has_content_[static_cast<std::size_t>(Layer::Executed)] = executed_.has_value();
  if (!gl_) return;
  resetLines(executed_lines_);
  if (executed_)
    addFrame(executed_lines_, *executed_, arrow_size_cm_ / 100.0, {kLightRed, kLightGreen, kLightBlue});
  finishLines(executed_lines_);
  applyVisibility();
}

void CloudView::rebuildTrail() {
  // Samples older than the trail's length drop out; the rest fade from violet to the background.
  const std::size_t cap = trail_ring_.size();
  std::size_t kept = 0;
  while (kept < trail_count_) {
    const TrailSample& s = trail_ring_[(trail_next_ + cap - 1 - kept) % cap];
    if (trail_newest_s_ - s.time_s > trail_s_) break;
    ++kept;
  }
  trail_count_ = kept;
  has_content_[static_cast<std::size_t>(Layer::Trail)] = kept >= 2;
  if (!gl_) return;
  resetLines(trail_);
  for (std::size_t i = 0; i + 1 < kept; ++i) {
    const TrailSample& newer = trail_ring_[(trail_next_ + cap - 1 - i) % cap];
    const TrailSample& older = trail_ring_[(trail_next_ + cap - 2 - i) % cap];
    const double age = std::clamp((trail_newest_s_ - older.time_s) / trail_s_, 0.0, 1.0);
    Rgb c;
    for (int ch = 0; ch < 3; ++ch)
      c[ch] = static_cast<unsigned char>(std::lround((1.0 - age) * kViolet[ch] + age * kBackground[ch]));
    addSegment(trail_, older.position, newer.position, c);
  }
  finishLines(trail_);
  applyVisibility();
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
  gl_->update();
}

}  // namespace bath
