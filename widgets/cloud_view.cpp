#include "widgets/cloud_view.h"

#include "widgets/depth_colormap.h"
#include "widgets/vtk_gl_widget.h"

#include <QGuiApplication>
#include <QLabel>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QStackedLayout>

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
#include <vtkUnsignedCharArray.h>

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

CloudView::CloudView(QWidget* parent) : QWidget(parent) {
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
    actor->SetVisibility(false);
    renderer->AddActor(actor);
  };
  makeLines(preview_, preview_actor_, 5.0f);
  makeLines(target_, target_actor_, 6.0f);
  renderer->SetBackground(0.12, 0.13, 0.15);
  renderer->SetBackground2(0.22, 0.24, 0.28);
  renderer->GradientBackgroundOn();
}

CloudView::~CloudView() = default;

bool CloudView::showsCloud() const { return gl_ != nullptr && stack_->currentWidget() == gl_; }

QString CloudView::messageText() const { return message_->text(); }

void CloudView::showMessage(const QString& text) {
  message_->setText(text);
  stack_->setCurrentWidget(message_);
}

void CloudView::setFrame(const DepthFramePtr& frame) {
  if (!gl_ || !frame || !frame->intrinsics.plausible()) return;
  const Intrinsics& k = frame->intrinsics;
  const DepthRange range = displayRange(*frame);
  vtkPoints* points = cloud_->GetPoints();
  auto* xyz = vtkFloatArray::SafeDownCast(points->GetData());
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(cloud_->GetPointData()->GetScalars());
  const vtkIdType capacity = static_cast<vtkIdType>((k.width / stride_ + 1) * (k.height / stride_ + 1));
  xyz->SetNumberOfTuples(capacity);
  rgb->SetNumberOfTuples(capacity);
  float* p = xyz->GetPointer(0);
  unsigned char* c = rgb->GetPointer(0);
  vtkIdType n = 0;
  for (int v = 0; v < k.height; v += stride_) {
    for (int u = 0; u < k.width; u += stride_) {
      const float z = frame->at(u, v);
      if (!std::isfinite(z) || z <= 0.0f) continue;
      p[3 * n + 0] = static_cast<float>((u - k.cx) * z / k.fx);
      p[3 * n + 1] = static_cast<float>((v - k.cy) * z / k.fy);
      p[3 * n + 2] = z;
      auto colour = depthColour(z, range);
      if (!region_mask_.empty() && mask_width_ == k.width) {
        // Outside the region: dimmed towards grey, so the region stands out.
        if (!region_mask_[static_cast<std::size_t>(v) * k.width + u])
          for (auto& ch : colour) ch = static_cast<std::uint8_t>(50 + ch / 4);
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
  if (!view_initialised_ && n > 0) {
    resetView();
    view_initialised_ = true;
  }
  gl_->update();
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
  vtkPoints* pts = preview_->GetPoints();
  pts->SetNumberOfPoints(0);
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto* colours = vtkUnsignedCharArray::SafeDownCast(preview_->GetCellData()->GetScalars());
  colours->SetNumberOfTuples(0);
  const unsigned char white[3] = {0, 229, 255};  // cyan: stands out on the warm colours of a near body
  const unsigned char red[3] = {255, 23, 68};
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
      colours->InsertNextTypedTuple(ok && previous_valid ? white : red);
    }
    previous = id;
    previous_valid = ok;
  }
  preview_->SetLines(lines);
  pts->Modified();
  preview_->Modified();
  const vtkIdType shown = lines->GetNumberOfCells();
  preview_actor_->SetVisibility(shown > 0);
  preview_points_shown_ = shown > 0 ? static_cast<std::size_t>(pts->GetNumberOfPoints()) : 0;
  if (shown > 0 && !focused_on_region_) {
    // Once the region is known, look at it rather than at the whole room.
    double bounds[6];
    preview_->GetBounds(bounds);
    const double pad = 0.25;
    for (int a = 0; a < 3; ++a) {
      bounds[2 * a] -= pad;
      bounds[2 * a + 1] += pad;
    }
    focus_bounds_ = {bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5]};
    focused_on_region_ = true;
    resetView();
  }
  gl_->update();
}

void CloudView::setTargetPose(const std::optional<Pose>& pose) {
  if (!gl_) return;
  if (!pose || !pose->isFinite()) {
    target_actor_->SetVisibility(false);
    gl_->update();
    return;
  }
  constexpr double kArrow_m = 0.08;
  const Eigen::Matrix3d r = pose->rotation();
  const Eigen::Vector3d o = pose->position;
  // Tool frame: x = tangent (red), y (green), z = -normal; the normal (towards the camera) is blue.
  const Eigen::Vector3d ends[3] = {o + kArrow_m * r.col(0), o + kArrow_m * r.col(1), o - kArrow_m * r.col(2)};
  vtkPoints* pts = target_->GetPoints();
  pts->SetNumberOfPoints(4);
  pts->SetPoint(0, o.data());
  for (int i = 0; i < 3; ++i) pts->SetPoint(i + 1, ends[i].data());
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto* colours = vtkUnsignedCharArray::SafeDownCast(target_->GetCellData()->GetScalars());
  colours->SetNumberOfTuples(0);
  const unsigned char rgb[3][3] = {{229, 57, 53}, {67, 160, 71}, {30, 136, 229}};
  for (int i = 0; i < 3; ++i) {
    const vtkIdType ids[2] = {0, i + 1};
    lines->InsertNextCell(2, ids);
    colours->InsertNextTypedTuple(rgb[i]);
  }
  target_->SetLines(lines);
  pts->Modified();
  target_->Modified();
  target_actor_->SetVisibility(true);
  gl_->update();
}

void CloudView::resetView() {
  if (!gl_) return;
  vtkRenderer* renderer = gl_->renderer();
  vtkCamera* camera = renderer->GetActiveCamera();
  // Camera frame: x right, y down, z forward; look from the sensor with the image upright.
  camera->SetPosition(0.0, 0.0, 0.0);
  camera->SetFocalPoint(0.0, 0.0, 1.0);
  camera->SetViewUp(0.0, -1.0, 0.0);
  // A little from the side and above, so depth reads as depth and not as a flat picture.
  camera->Azimuth(25.0);
  camera->Elevation(-15.0);
  camera->OrthogonalizeViewUp();
  if (focused_on_region_) {
    renderer->ResetCamera(focus_bounds_.data());
  } else {
    renderer->ResetCamera();
  }
  renderer->ResetCameraClippingRange();
  gl_->update();
}

}  // namespace bath
