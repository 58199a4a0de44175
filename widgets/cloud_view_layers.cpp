// The 3-D view's layers other than the cloud: their names and colours, the legend, and the line sets
// (region box, frustum, path, pose arrows, target, the arm's pose and trail), each rebuilt only when
// what it shows changes.
#include "widgets/cloud_view.h"
#include "widgets/cloud_view_lines.h"
#include "widgets/vtk_gl_widget.h"

#include <vtkActor.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>

namespace bath {

using namespace cloud_view_internal;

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

}  // namespace bath
