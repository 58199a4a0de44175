#include "widgets/live_preview.h"

#include "engine/fitter_mapper.h"
#include "engine/routine.h"
#include "engine/segmentation.h"
#include "widgets/routine_panel.h"

#include <QCoreApplication>
#include <QLocale>

#include <algorithm>
#include <cmath>

namespace bath {
namespace {

QString tr(const char* text) { return QCoreApplication::translate("bath", text); }

constexpr int kPreviewPoses = 128;

QString presetName(const QString& preset) {
  // Inside a sentence the name is lower case, except in German, where nouns keep their capital.
  const bool keep_case = QLocale().language() == QLocale::German;
  for (const auto& p : RoutinePanel::regionPresets())
    if (p.first == preset) return keep_case ? p.second : p.second.toLower();
  return preset;
}

// The segmenter's reasons are short engineering phrases; say them in the carer's words.
QString regionProblem(const Segmentation& s) {
  switch (s.status) {
    case RegionStatus::TooSmall: return tr("The area found is too small to wash. Drag a larger box around it.");
    case RegionStatus::BadInput: return tr("The camera picture cannot be used right now.");
    case RegionStatus::NotABack:
      return tr("No back found: what the camera sees nearest is not shaped like a person's back (too wide, too "
                "small or flat). Seat the person with their back to the camera, or drag a box around the back.");
    case RegionStatus::Empty:
    case RegionStatus::Valid: break;
  }
  return tr("Nobody is in view of the camera in that area. Check the camera, or drag a box around the area.");
}

// What the carer still has to do when the region is not a preset the program finds by itself.
QString dragBoxHint(const QString& preset) {
  return preset == QLatin1String("custom") ? tr("Drag a box around the area to wash on the depth image.")
                                           : tr("Drag a box around the %1 on the depth image.").arg(presetName(preset));
}

}  // namespace

std::string regionSpecFor(const RoutineDocument& routine, QString* why) {
  if (!routine.region_rect.isEmpty()) {
    const QRect& r = routine.region_rect;
    return "rect:" + std::to_string(r.left()) + "," + std::to_string(r.top()) + "," + std::to_string(r.right()) +
           "," + std::to_string(r.bottom());
  }
  if (routine.region_preset == QLatin1String("back")) return "preset:back";
  if (why) *why = dragBoxHint(routine.region_preset);
  return {};
}

LivePreview::LivePreview() = default;
LivePreview::~LivePreview() = default;

void LivePreview::configure(const RoutineDocument& routine, const std::optional<Routine>& engine_routine) {
  mapper_.reset();
  not_ready_.clear();
  region_name_ = presetName(routine.region_preset);
  const std::string spec_text = regionSpecFor(routine, &not_ready_);
  if (spec_text.empty()) return;
  if (!engine_routine) {
    not_ready_ = tr("Choose a washing path.");
    return;
  }
  Routine r = *engine_routine;
  r.region_spec = spec_text;
  auto mapper = std::make_unique<FitterMapper>();
  std::string error;
  if (!mapper->configure(r, &error)) {
    not_ready_ = QString::fromStdString(error);
    return;
  }
  path_ = r.path;
  mapper_ = std::move(mapper);
}

PreviewResult LivePreview::update(const DepthFramePtr& frame_ptr) {
  PreviewResult out;
  if (!mapper_ || !frame_ptr) {
    out.region_text = not_ready_;
    return out;
  }
  const DepthFrame& frame = *frame_ptr;
  mapper_->update(frame_ptr);
  const Segmentation& seg = mapper_->fitter().segmentation();
  if (!seg.valid()) {
    out.region_text = regionProblem(seg);
    return out;
  }
  out.region_ok = true;
  out.mask = seg.mask;
  out.width = seg.width;
  out.height = seg.height;
  out.bbox = QRect(QPoint(seg.bbox.u_min, seg.bbox.v_min), QPoint(seg.bbox.u_max, seg.bbox.v_max));
  float near_m = INFINITY;
  float far_m = 0.0f;
  const std::size_t n = seg.mask.size();
  for (std::size_t i = 0; i < n; i += 7) {  // a sparse pass is plenty for a depth range
    if (!seg.mask[i]) continue;
    const float z = frame.depth_m[i];
    if (!std::isfinite(z)) continue;
    near_m = std::min(near_m, z);
    far_m = std::max(far_m, z);
  }
  const Intrinsics& k = frame.intrinsics;
  const CanonicalMap& map = mapper_->fitter().map();
  Eigen::Vector3d previous = Eigen::Vector3d::Constant(NAN);
  for (int i = 0; i < kPreviewPoses; ++i) {
    const double s = static_cast<double>(i) / (kPreviewPoses - 1);
    const Eigen::Vector2d q = path_.at(s);
    // Base frame = camera frame here (no extrinsics configured), so the pose projects straight back.
    const MappedPose mp = mapper_->map(q, path_.tangentAt(s), 0.0);
    const bool ok = mp.ok() && mp.pose.position.z() > 0.0;
    const Eigen::Vector3d p = mp.pose.position;
    const Eigen::Vector2d uv = ok ? Eigen::Vector2d(k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy)
                                  : map.toImage(q);
    out.path_uv.append(QPointF(uv.x(), uv.y()));
    out.path_valid.append(ok);
    // Drawn a little in front of the skin, so the line is not hidden among the body's own points.
    out.path_xyz.push_back(ok ? Eigen::Vector3d(p - 0.012 * p.normalized()) : Eigen::Vector3d::Constant(NAN));
    out.path_xyz_valid.push_back(ok);
    out.path_poses.push_back(mp.pose);
    if (ok) {
      ++out.valid_poses;
      if (previous.allFinite()) out.path_length_m += (p - previous).norm();
      previous = p;
    }
  }
  const int invalid = kPreviewPoses - out.valid_poses;
  out.region_text = tr("Found the %1: %2 points, %3–%4 m from the camera.")
                        .arg(region_name_)
                        .arg(seg.pixel_count)
                        .arg(near_m, 0, 'f', 2)
                        .arg(far_m, 0, 'f', 2);
  if (invalid > 0)
    out.region_text += QLatin1Char(' ') + tr("%1 of %2 points of the path cannot be reached safely (shown red).")
                                               .arg(invalid)
                                               .arg(kPreviewPoses);
  return out;
}

}  // namespace bath
