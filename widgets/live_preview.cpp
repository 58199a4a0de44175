#include "widgets/live_preview.h"

#include "widgets/wash_summary.h"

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

// The free functions' sentences, in the context lupdate gives them.
QString tr(const char* text) { return QCoreApplication::translate("bath", text); }

constexpr int kPreviewPoses = 128;

QString presetName(const QString& preset) {
  const QString name = presetNameInSentence(preset);
  return name.isEmpty() ? preset : name;
}

// The segmenter's reasons are short engineering phrases; say them in the carer's words.
QString regionProblem(const Segmentation& s) {
  switch (s.status) {
    case RegionStatus::TooSmall: return tr("The area found is too small to wash. Drag a larger box around it.");
    case RegionStatus::BadInput: return tr("The camera picture cannot be used right now.");
    case RegionStatus::NotABack:
      return tr("No back found: what the camera sees nearest is not shaped like a person's back (too wide, too "
                "small or flat). Seat the person with their back to the camera, or drag a box around the back.");
    case RegionStatus::NotALimb:
      return tr("That limb was not found: the camera sees no arm or leg apart from the body there (against the "
                "body, hidden or out of view). Hold the limb out from the body, or drag a box around it.");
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

// The 3-D place of the path points that have no pose (camera frame, *xyz NaN there), so the 3-D view
// draws them red on the body as the depth image does: the depth at their pixel, or where that pixel has
// none (a hole, beside the body), the depth of the nearest point along the path that has one.
void placeUnmapped(const DepthFrame& frame, const std::vector<Eigen::Vector2d>& pixels,
                   std::vector<Eigen::Vector3d>* xyz) {
  const Intrinsics& k = frame.intrinsics;
  const std::size_t n = pixels.size();
  std::vector<double> depth(n, NAN);
  for (std::size_t i = 0; i < n; ++i) {
    if ((*xyz)[i].allFinite()) {
      depth[i] = (*xyz)[i].z();
      continue;
    }
    const Eigen::Vector2d& px = pixels[i];
    if (!px.allFinite()) continue;
    const int u = static_cast<int>(std::lround(px.x()));
    const int v = static_cast<int>(std::lround(px.y()));
    if (u < 0 || v < 0 || u >= frame.width() || v >= frame.height()) continue;
    const float z = frame.at(u, v);
    if (std::isfinite(z) && z > 0.0f) depth[i] = z;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if ((*xyz)[i].allFinite() || !pixels[i].allFinite()) continue;
    double z = depth[i];
    for (std::size_t d = 1; !std::isfinite(z) && d < n; ++d) {
      if (i >= d && std::isfinite(depth[i - d])) z = depth[i - d];
      else if (i + d < n && std::isfinite(depth[i + d])) z = depth[i + d];
    }
    if (!std::isfinite(z)) continue;
    const Eigen::Vector3d p((pixels[i].x() - k.cx) / k.fx * z, (pixels[i].y() - k.cy) / k.fy * z, z);
    (*xyz)[i] = p - 0.012 * p.normalized();  // in front of the skin, as the reachable points
  }
}

}  // namespace

std::string regionSpecFor(const RoutineDocument& routine, QString* why) {
  const QRect& r = routine.region_rect;
  const std::string corners = std::to_string(r.left()) + "," + std::to_string(r.top()) + "," +
                              std::to_string(r.right()) + "," + std::to_string(r.bottom());
  // The limbs are found by themselves; a dragged box narrows the search to it (and a box holding no
  // limb is refused with the reason, not taken for one).
  const std::string limb = "preset:" + routine.region_preset.toStdString();
  if (routine.region_preset != QLatin1String("back") && parseRegionSpec(limb, nullptr))
    return r.isEmpty() ? limb : limb + "@" + corners;
  if (!r.isEmpty()) return "rect:" + corners;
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
  // The engine's mapper, but its map is not rate-limited: the engine's limit keeps the arm from jumping
  // while it washes, and the engine starts each routine from a fresh map, so the preview shows where it
  // will start now (after a camera change the limited map would lag behind the new region for seconds).
  FitterMapperConfig config;
  config.map_max_step_px = 1e6;
  auto mapper = std::make_unique<FitterMapper>(config);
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
  Eigen::Vector3d previous = Eigen::Vector3d::Constant(NAN);
  std::vector<Eigen::Vector2d> unmapped_px(kPreviewPoses, Eigen::Vector2d::Constant(NAN));
  for (int i = 0; i < kPreviewPoses; ++i) {
    const double s = static_cast<double>(i) / (kPreviewPoses - 1);
    const Eigen::Vector2d q = path_.at(s);
    // Base frame = camera frame here (no extrinsics configured), so the pose projects straight back.
    // Stand-off 0: the pose is where the sponge touches the skin.
    const MappedPose mp = mapper_->map(q, path_.tangentAt(s), 0.0);
    const bool ok = mp.ok() && mp.pose.position.z() > 0.0;
    const Eigen::Vector3d p = mp.pose.position;
    // A point without a pose is drawn at the pixel the mapper looked at, on the same map.
    const Eigen::Vector2d uv = ok ? Eigen::Vector2d(k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy)
                                  : mapper_->pixelOf(q);
    if (!ok) unmapped_px[static_cast<std::size_t>(i)] = uv;
    out.path_uv.append(QPointF(uv.x(), uv.y()));
    out.path_valid.append(ok && uv.allFinite());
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
  placeUnmapped(frame, unmapped_px, &out.path_xyz);
  const int invalid = kPreviewPoses - out.valid_poses;
  const QLocale locale;  // digits and separators of the chosen language
  out.region_text = tr("Found the %1: %2 points, %3–%4 m from the camera.")
                        .arg(region_name_, locale.toString(seg.pixel_count), locale.toString(near_m, 'f', 2),
                             locale.toString(far_m, 'f', 2));
  if (invalid > 0)
    out.region_text += QLatin1Char(' ') + tr("%1 of %2 points of the path cannot be reached safely (shown red).")
                                               .arg(locale.toString(invalid), locale.toString(kPreviewPoses));
  return out;
}

}  // namespace bath
