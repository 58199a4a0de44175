#include "engine/fitter_mapper.h"

#include "engine/routine.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace bath {
namespace {

MapStatus mapStatusOf(PoseStatus status) {
  switch (status) {
    case PoseStatus::Valid: return MapStatus::Ok;
    case PoseStatus::NoRegion: return MapStatus::RegionLost;
    case PoseStatus::NoDepth:
    case PoseStatus::TooFewPoints: return MapStatus::TooFewPixels;
    case PoseStatus::Invalid:
    case PoseStatus::OutsideImage:
    case PoseStatus::NotPlanar: return MapStatus::Invalid;
  }
  return MapStatus::Invalid;
}

// A window fitted on a frame not yet segmented must lie this close (depth) to the region's mean
// depth in the last segmented frame: a back spans less, a wall behind the person lies farther.
constexpr double kMaxDepthFromRegion_m = 0.25;

// Before a routine is loaded the fitter still needs a path; the map does not depend on it.
CanonicalPath placeholderPath() { return CanonicalPath("none", {{0.0, 0.5}, {1.0, 0.5}}); }

// Pushes `raw` into the ring `history` (at most n, next slot *next) and returns the per-parameter
// median over it.
template <typename P>
P pushMedian(std::vector<P>* history, std::size_t* next, std::size_t n, const P& raw, std::vector<double>* scratch) {
  if (history->size() < n) history->push_back(raw);
  else (*history)[*next] = raw;
  *next = (*next + 1) % n;
  P median;
  for (int k = 0; k < raw.size(); ++k) {
    scratch->clear();
    for (const P& h : *history) scratch->push_back(h[k]);
    auto mid = scratch->begin() + static_cast<std::ptrdiff_t>(scratch->size() / 2);
    std::nth_element(scratch->begin(), mid, scratch->end());
    median[k] = *mid;
  }
  return median;
}

}  // namespace

FitterMapper::FitterMapper(FitterMapperConfig config) : config_(std::move(config)) {
  config_.fitter.segmenter.camera_to_base = config_.camera_to_base;
  config_.fitter.pose.camera_to_base = config_.camera_to_base;
  config_.fitter.pose.standoff_m = 0.0;  // the engine's stand-off is applied in map()
  if (config_.fitter.region.kind == RegionKind::None) config_.fitter.region.kind = RegionKind::BackPreset;
  rebuild(config_.fitter.region, placeholderPath(), config_.fitter.shape);
}

void FitterMapper::rebuild(const RegionSpec& region, const CanonicalPath& path, MapShape shape) {
  PathFitterConfig c = config_.fitter;
  c.region = region;
  c.shape = shape;
  estimator_.emplace(c.pose);
  fitter_.emplace(std::move(c), path.empty() ? placeholderPath() : path);
  frame_.reset();
  segmented_ = false;
  status_ = MapStatus::NoFrame;
  reason_ = "no frame yet";
  metres_per_unit_ = 0.0;
  history_.clear();
  history_.reserve(static_cast<std::size_t>(std::max(1, config_.map_median_frames)));
  history_next_ = 0;
  have_map_ = false;
  stable_ = CanonicalMap();
  cylinder_history_.clear();
  stable_cylinder_ = CylinderMap(c.cylinder);
  cylinder_misses_ = 0;
}

void FitterMapper::stabiliseMap(const CanonicalMap& fitted) {
  const auto n = static_cast<std::size_t>(std::max(1, config_.map_median_frames));
  const MapParams median = pushMedian(&history_, &history_next_, n, fitted.params(), &scratch_);
  if (!have_map_) {
    map_ = median;
    have_map_ = true;
  } else {
    const double step = std::max(0.0, config_.map_max_step_px);
    for (int k = 0; k < 6; ++k) map_[k] += std::clamp(median[k] - map_[k], -step, step);
    // A row's ends are fractions of the box's width: the same step in pixels.
    const double width_px = std::max(1.0, std::hypot(map_[2], map_[3]));
    for (int k = 6; k < CanonicalMap::kParamCount; ++k)
      map_[k] += std::clamp(median[k] - map_[k], -step / width_px, step / width_px);
  }
  stable_ = CanonicalMap::fromParams(map_);
}

void FitterMapper::stabiliseCylinder(const CylinderMap& fitted, const Intrinsics& k) {
  const auto n = static_cast<std::size_t>(std::max(1, config_.map_median_frames));
  const CylinderMap::Params median = pushMedian(&cylinder_history_, &history_next_, n, fitted.params(), &scratch_);
  if (!have_map_) {
    cylinder_params_ = median;
    have_map_ = true;
  } else {
    // The pixel step at the limb's depth, in metres: the axis point, radius and half-length move by
    // at most that; the direction by as much as moves the map's ends by it.
    const double z = std::max(0.1, cylinder_params_[2]);
    const double step_m = std::max(0.0, config_.map_max_step_px) * z / std::max(1.0, k.fx);
    for (int i : {0, 1, 2, 6, 7}) cylinder_params_[i] += std::clamp(median[i] - cylinder_params_[i], -step_m, step_m);
    const double turn = step_m / std::max(0.01, cylinder_params_[7]);
    for (int i = 3; i < 6; ++i) cylinder_params_[i] += std::clamp(median[i] - cylinder_params_[i], -turn, turn);
    cylinder_params_.segment<3>(3).normalize();
  }
  stable_cylinder_ = CylinderMap::fromParams(cylinder_params_, k, fitter_->config().cylinder);
}

bool FitterMapper::configure(const Routine& routine, std::string* error) {
  std::string why;
  auto region = parseRegionSpec(routine.region_spec, &why);
  if (!region) {
    if (error) *error = "region spec \"" + routine.region_spec + "\": " + why;
    return false;
  }
  // A limb is wrapped round its axis; every other region keeps the configured map.
  rebuild(*region, routine.path, isLimbRoutine(routine) ? config_.limb_shape : config_.fitter.shape);
  return true;
}

bool isLimbRoutine(const Routine& routine) {
  const auto endsWith = [](const std::string& text, const char* tail) {
    const std::string t(tail);
    return text.size() >= t.size() && text.compare(text.size() - t.size(), t.size(), t) == 0;
  };
  const std::string spec = routine.region_spec.substr(0, routine.region_spec.find('@'));  // a preset's box aside
  const bool limb_preset = spec.rfind("preset:", 0) == 0 && (endsWith(spec, "arm") || endsWith(spec, "leg"));
  return routine.region == "arm" || routine.region == "leg" || limb_preset;
}

MapResult FitterMapper::update(const DepthFramePtr& frame) {
  if (!frame || !frame->intrinsics.plausible() ||
      frame->depth_m.size() != static_cast<std::size_t>(frame->width()) * frame->height()) {
    fitter_->update(nullptr);
    frame_.reset();
    segmented_ = true;
    status_ = MapStatus::NoFrame;
    reason_ = "frame missing or with inconsistent size/intrinsics";
    return {status_, reason_};
  }
  const Segmentation& seg = fitter_->segmentation();
  if (!config_.defer_segmentation || status_ != MapStatus::Ok || !seg.valid() || seg.width != frame->width() ||
      seg.height != frame->height()) {
    segmented_ = true;
    return segment(frame);
  }
  // The current pose needs only the new depth: edges masked inside the last segmentation.
  frame_ = frame;
  segmented_ = false;
  estimator_->maskEdges(*frame, seg, &fresh_region_);
  return {status_, reason_};
}

std::optional<MapResult> FitterMapper::finishFrame() {
  if (segmented_) return std::nullopt;
  segmented_ = true;
  return segment(frame_);
}

MapResult FitterMapper::segment(const DepthFramePtr& frame) {
  frame_ = frame;
  fitter_->update(frame, 0.0);
  const Segmentation& seg = fitter_->segmentation();
  if (!seg.valid()) {
    // A region found again starts the map afresh rather than sliding from where it was lost.
    history_.clear();
    cylinder_history_.clear();
    have_map_ = false;
    status_ = MapStatus::RegionLost;
    reason_ = std::string("region lost: ") + seg.reason;
    return {status_, reason_};
  }
  if (cylinder()) return segmentCylinder(*frame);
  const CanonicalMap& cmap = fitter_->map();
  if (!cmap.valid()) {
    status_ = MapStatus::RegionLost;
    reason_ = "region lost: too thin for the canonical map";
    return {status_, reason_};
  }
  stabiliseMap(cmap);
  if (!stable_.valid()) {
    status_ = MapStatus::RegionLost;
    reason_ = "region lost: too thin for the canonical map";
    return {status_, reason_};
  }
  // Metres per canonical unit: the map's pixel extents at the region's mean depth.
  double z_sum = 0.0;
  long n = 0;
  const int w = seg.width;
  for (int v = seg.bbox.v_min; v <= seg.bbox.v_max; ++v) {
    const std::uint8_t* mrow = seg.mask.data() + static_cast<std::size_t>(v) * w;
    const float* drow = frame->depth_m.data() + static_cast<std::size_t>(v) * w;
    for (int u = seg.bbox.u_min; u <= seg.bbox.u_max; ++u)
      if (mrow[u] && drow[u] > 0.0f && std::isfinite(drow[u])) {
        z_sum += drow[u];
        ++n;
      }
  }
  if (n == 0) {
    status_ = MapStatus::RegionLost;
    reason_ = "region lost: no depth in the segmented region";
    return {status_, reason_};
  }
  const double z = z_sum / static_cast<double>(n);
  mean_depth_m_ = z;
  focal_px_ = frame->intrinsics.fx;
  const Intrinsics& k = frame->intrinsics;
  const Eigen::Matrix2d& j = stable_.jacobian();
  // A canonical unit across spans a row's width, on average the profile's mean share of the box.
  const double width_m = std::hypot(j(0, 0) / k.fx, j(1, 0) / k.fy) * z * stable_.meanRowWidth();
  const double height_m = std::hypot(j(0, 1) / k.fx, j(1, 1) / k.fy) * z;
  metres_per_unit_ = 0.5 * (width_m + height_m);
  status_ = MapStatus::Ok;
  reason_.clear();
  return {status_, reason_};
}

MapResult FitterMapper::segmentCylinder(const DepthFrame& frame) {
  const CylinderMap& fitted = fitter_->cylinderMap();
  if (!fitted.valid()) {
    // A fit refused now and then (the taper of a short, noisy limb is barely determined: on sim:arms
    // it ranges -0.14..0.17 from frame to frame) keeps the stabilised map of the frames before for a
    // few frames; the pose under the tool is still measured in this frame's depth.
    if (have_map_ && stable_cylinder_.valid() && ++cylinder_misses_ <= config_.cylinder_hold_frames) return {status_, reason_};
    status_ = MapStatus::RegionLost;
    reason_ = std::string("no limb for the cylinder map: ") + fitted.reason();
    return {status_, reason_};
  }
  cylinder_misses_ = 0;
  stabiliseCylinder(fitted, frame.intrinsics);
  if (!stable_cylinder_.valid()) {
    status_ = MapStatus::RegionLost;
    reason_ = std::string("no limb for the cylinder map: ") + stable_cylinder_.reason();
    return {status_, reason_};
  }
  mean_depth_m_ = stable_cylinder_.axisPoint().z() - stable_cylinder_.radius_m();
  focal_px_ = frame.intrinsics.fx;
  // A canonical unit across is the arc over the visible half, along it the mapped length.
  metres_per_unit_ = 0.5 * (2.0 * stable_cylinder_.halfAngle_rad() * stable_cylinder_.radius_m() +
                            2.0 * stable_cylinder_.halfLength_m());
  status_ = MapStatus::Ok;
  reason_.clear();
  return {status_, reason_};
}

Eigen::Vector2d FitterMapper::toolMetresPerUnit(double standoff_m) const {
  if (!cylinder() || status_ != MapStatus::Ok || !stable_cylinder_.valid()) return SurfaceMapper::toolMetresPerUnit(standoff_m);
  // Across: the arc over the visible half at the tool's radius from the axis; along: the mapped length.
  const double s = std::isfinite(standoff_m) ? std::max(0.0, standoff_m) : 0.0;
  return {2.0 * stable_cylinder_.halfAngle_rad() * (stable_cylinder_.radius_m() + s), 2.0 * stable_cylinder_.halfLength_m()};
}

SurfacePose FitterMapper::poseAtPixel(const Eigen::Vector2d& pixel, const Eigen::Vector2d& image_direction) const {
  if (segmented_) return fitter_->poseAtPixel(pixel, image_direction);
  SurfacePose p = estimator_->estimate(*frame_, &fresh_region_, pixel, image_direction, EdgePixels::AlreadyMasked, 1);
  p.pixel = pixel;
  // The region may have moved since it was segmented: a window far off its depth is not trusted.
  if (p.valid() && std::abs(p.point_cam.z() - mean_depth_m_) > kMaxDepthFromRegion_m) {
    p.status = PoseStatus::NoRegion;
    p.reason = "region moved: the window's depth is far from the last segmented region";
  }
  return p;
}

bool FitterMapper::clampToRow(Eigen::Vector2d* pixel) const {
  const Segmentation& seg = fitter_->segmentation();
  if (!seg.valid() || seg.bbox.empty() || !(mean_depth_m_ > 0.0)) return false;
  const int v = std::clamp(static_cast<int>(std::lround(pixel->y())), seg.bbox.v_min, seg.bbox.v_max);
  const std::uint8_t* row = seg.mask.data() + static_cast<std::size_t>(v) * seg.width;
  int first = seg.bbox.u_min, last = seg.bbox.u_max;
  while (first <= last && !row[first]) ++first;
  while (last >= first && !row[last]) --last;
  if (first > last) return false;
  // Half a window inside the row's edge: the window then lies at least half on the region.
  const double margin_px = 0.5 * config_.fitter.pose.window_radius_m * focal_px_ / mean_depth_m_;
  const double lo = first + margin_px, hi = last - margin_px;
  // Well within the row's extent the failure is a hole or an occlusion: that stays a failure.
  if (lo > hi || (pixel->x() >= lo && pixel->x() <= hi)) return false;
  pixel->x() = std::clamp(pixel->x(), lo, hi);
  pixel->y() = v;
  return true;
}

Eigen::Vector2d FitterMapper::pixelOf(const Eigen::Vector2d& canonical) const {
  if (!have_map_) return Eigen::Vector2d::Constant(std::nan(""));
  const Eigen::Vector2d q = canonical.cwiseMax(0.0).cwiseMin(1.0);
  return cylinder() ? stable_cylinder_.toImage(q) : stable_.toImage(q);
}

MappedPose FitterMapper::map(const Eigen::Vector2d& point, const Eigen::Vector2d& tangent, double standoff_m) const {
  MappedPose out;
  if (status_ != MapStatus::Ok) {
    out.status = status_;
    out.reason = reason_;
    return out;
  }
  if (!point.allFinite() || !tangent.allFinite() || !std::isfinite(standoff_m)) {
    out.status = MapStatus::Invalid;
    out.reason = "canonical point, tangent or stand-off is not finite";
    return out;
  }
  const Eigen::Vector2d q = point.cwiseMax(0.0).cwiseMin(1.0);
  const Eigen::Vector2d dir = tangent.norm() > 1e-9 ? tangent : Eigen::Vector2d::UnitX();
  // The stabilised map gives the pixel and the image direction; with face_plane_map the face's plane
  // map of the newest segmented frame does, not stabilised: a rigid face's plane fitted to thousands
  // of points moves by well under a millimetre from frame to frame.
  const bool limb = cylinder();
  const bool plane = config_.fitter.face_plane_map && !limb;
  const Eigen::Vector2d pixel = limb    ? stable_cylinder_.toImage(q)
                                : plane ? fitter_->planeMap().toImage(q)
                                        : stable_.toImage(q);
  const Eigen::Vector2d image_dir = limb    ? stable_cylinder_.directionToImage(q, dir)
                                    : plane ? fitter_->planeMap().directionToImage(q, dir)
                                            : stable_.directionToImage(q, dir);
  if (limb && !(pixel.allFinite() && image_dir.allFinite())) {
    out.status = MapStatus::RegionLost;
    out.reason = "region lost: the cylinder map puts the point behind the camera";
    return out;
  }
  if (plane && !(pixel.allFinite() && image_dir.allFinite())) {
    out.status = MapStatus::RegionLost;
    out.reason = "region lost: no flat face for the plane map";
    return out;
  }
  SurfacePose p = poseAtPixel(pixel, image_dir);
  if (limb && !p.valid() && p.status != PoseStatus::NoRegion) {
    // Towards a limb's side the window holds ever fewer points (beyond ~70° the sensor loses its
    // returns): as clampToRow() does on the other maps, the point moves round the axis towards the
    // camera, 5° a try, at most 10°, until its window has the support.
    const double phi = stable_cylinder_.angleAt(q.x()), step = 5.0 * std::numbers::pi / 180.0;
    for (int k = 1; k <= 2 && !p.valid() && std::abs(phi) > 2.0 * step; ++k) {
      const double x = 0.5 * ((phi - std::copysign(k * step, phi)) / stable_cylinder_.halfAngle_rad() + 1.0);
      const SurfacePose retry = poseAtPixel(stable_cylinder_.toImage({x, q.y()}), stable_cylinder_.directionToImage({x, q.y()}, dir));
      if (retry.valid()) p = retry;
    }
  }
  // The cylinder's normal where the window sees the limb edge-on (CylinderMapConfig).
  // The newest fit gives it, not the stabilised map: the median lags a moving limb by a few frames,
  // which tilts the normal at the sides (4 mm of lag is 5° on a 4.5 cm limb), while a fit to
  // thousands of points moves by a fraction of a degree from frame to frame.
  if (limb && p.valid()) {
    const CylinderMap& newest = fitter_->cylinderMap().valid() ? fitter_->cylinderMap() : stable_cylinder_;
    setPoseNormal(&p, newest.poseNormal(p.point_cam, p.normal_cam), 0.0, Eigen::Isometry3d::Identity());
  }
  if (!limb && !p.valid() && p.status != PoseStatus::NoRegion) {
    Eigen::Vector2d clamped = pixel;
    if (clampToRow(&clamped)) {
      const SurfacePose retry = poseAtPixel(clamped, image_dir);
      if (retry.valid()) p = retry;
    }
  }
  if (!p.valid()) {
    out.status = mapStatusOf(p.status);
    if (out.status == MapStatus::Ok) out.status = MapStatus::Invalid;  // a non-valid pose is never Ok
    char where[96];
    std::snprintf(where, sizeof where, " at canonical (%.3f, %.3f), pixel (%.0f, %.0f)", q.x(), q.y(), p.pixel.x(),
                  p.pixel.y());
    out.reason = std::string(p.reason) + where;
    return out;
  }
  const Eigen::Matrix3d r_cam = toolFrame(p.normal_cam, p.tangent_cam);
  const Eigen::Vector3d pos_cam = p.point_cam + standoff_m * p.normal_cam;
  out.pose.position = config_.camera_to_base * pos_cam;
  out.pose.orientation = Eigen::Quaterniond(config_.camera_to_base.linear() * r_cam).normalized();
  out.status = MapStatus::Ok;
  return out;
}

}  // namespace bath
