#include "engine/window_pca_mapper.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace bath {
namespace {

constexpr double kBinWidth_m = 0.01;
// The nearest surface is where this fraction of the valid pixels has been passed: robust to a few
// flying pixels in front of the body.
constexpr double kNearQuantile = 0.005;

}  // namespace

WindowPcaMapper::WindowPcaMapper(WindowPcaMapperConfig config) : config_(config) {}

MapResult WindowPcaMapper::update(const DepthFramePtr& frame) {
  frame_.reset();
  status_ = MapStatus::RegionLost;
  if (!frame || !frame->intrinsics.plausible() ||
      frame->depth_m.size() != static_cast<std::size_t>(frame->width()) * frame->height()) {
    status_ = MapStatus::NoFrame;
    reason_ = "frame missing or with inconsistent size/intrinsics";
    return {status_, reason_};
  }
  const int w = frame->width();
  const int h = frame->height();
  const auto bins = static_cast<std::size_t>(std::ceil(config_.far_m / kBinWidth_m)) + 1;
  histogram_.assign(bins, 0);
  std::size_t valid = 0;
  for (const float z : frame->depth_m) {
    if (!(z >= config_.near_m && z <= config_.far_m)) continue;  // NaN fails both
    ++histogram_[static_cast<std::size_t>(z / kBinWidth_m)];
    ++valid;
  }
  if (valid < static_cast<std::size_t>(config_.min_region_px)) {
    reason_ = "region lost: only " + std::to_string(valid) + " valid pixels in the frame";
    return {status_, reason_};
  }
  const auto needed = static_cast<std::size_t>(std::max(1.0, kNearQuantile * static_cast<double>(valid)));
  std::size_t cumulative = 0;
  std::size_t bin = 0;
  for (; bin < bins; ++bin) {
    cumulative += histogram_[bin];
    if (cumulative >= needed) break;
  }
  const double z_near = bin * kBinWidth_m;
  const double z_cut = z_near + kBinWidth_m + config_.band_m;
  mask_.assign(frame->depth_m.size(), 0);
  int u0 = w, v0 = h, u1 = -1, v1 = -1;
  std::size_t region = 0;
  double z_sum = 0.0;
  for (int v = 0; v < h; ++v) {
    const float* row = frame->depth_m.data() + static_cast<std::size_t>(v) * w;
    std::uint8_t* mrow = mask_.data() + static_cast<std::size_t>(v) * w;
    for (int u = 0; u < w; ++u) {
      const float z = row[u];
      if (!(z >= config_.near_m && z <= z_cut)) continue;
      mrow[u] = 1;
      ++region;
      z_sum += z;
      u0 = std::min(u0, u);
      u1 = std::max(u1, u);
      v0 = std::min(v0, v);
      v1 = std::max(v1, v);
    }
  }
  if (region < static_cast<std::size_t>(config_.min_region_px) || u1 <= u0 || v1 <= v0) {
    reason_ = "region lost: segmented region has " + std::to_string(region) + " pixels";
    return {status_, reason_};
  }
  u_min_ = u0;
  v_min_ = v0;
  u_max_ = u1;
  v_max_ = v1;
  const double z_mean = z_sum / static_cast<double>(region);
  const double width_m = (u1 - u0) * z_mean / frame->intrinsics.fx;
  const double height_m = (v1 - v0) * z_mean / frame->intrinsics.fy;
  metres_per_unit_ = 0.5 * (width_m + height_m);
  frame_ = frame;
  status_ = MapStatus::Ok;
  reason_.clear();
  return {status_, reason_};
}

MappedPose WindowPcaMapper::map(const Eigen::Vector2d& point, const Eigen::Vector2d& tangent,
                                double standoff_m) const {
  MappedPose out;
  if (status_ != MapStatus::Ok || !frame_) {
    out.status = status_ == MapStatus::Ok ? MapStatus::NoFrame : status_;
    out.reason = reason_;
    return out;
  }
  if (!point.allFinite() || !tangent.allFinite()) {
    out.status = MapStatus::Invalid;
    out.reason = "canonical point or tangent is not finite";
    return out;
  }
  const Intrinsics& k = frame_->intrinsics;
  const Eigen::Vector2d q = point.cwiseMax(0.0).cwiseMin(1.0);
  const double u = u_min_ + q.x() * (u_max_ - u_min_);
  const double v = v_min_ + q.y() * (v_max_ - v_min_);
  const int uc = static_cast<int>(std::lround(u));
  const int vc = static_cast<int>(std::lround(v));
  const int r = config_.window_half_px;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  int n = 0;
  for (int y = std::max(0, vc - r); y <= std::min(k.height - 1, vc + r); ++y) {
    for (int x = std::max(0, uc - r); x <= std::min(k.width - 1, uc + r); ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * k.width + x;
      if (!mask_[i]) continue;
      const Eigen::Vector3d p = k.backProject(x, y, frame_->depth_m[i]);
      sum += p;
      outer += p * p.transpose();
      ++n;
    }
  }
  const int needed = static_cast<int>(std::ceil(config_.min_window_fraction * (2 * r + 1) * (2 * r + 1)));
  if (n < std::max(needed, 3)) {
    out.status = MapStatus::TooFewPixels;
    out.reason = "window at pixel (" + std::to_string(uc) + ", " + std::to_string(vc) + ") has " +
                 std::to_string(n) + " valid pixels, needs " + std::to_string(needed);
    return out;
  }
  const Eigen::Vector3d mean = sum / n;
  // C_ij = (1/n) sum (p_i - m_i)(p_j - m_j) = E[p p^T] - m m^T
  const Eigen::Matrix3d cov = outer / n - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(cov);
  Eigen::Vector3d normal = eig.eigenvectors().col(0);  // smallest eigenvalue first
  if (normal.dot(-mean) < 0.0) normal = -normal;       // towards the camera
  // The canonical tangent, scaled like the bounding box, is the image direction of travel;
  // back-projecting a short step along it at the window's depth gives the 3-D direction.
  Eigen::Vector2d dir_px(tangent.x() * (u_max_ - u_min_), tangent.y() * (v_max_ - v_min_));
  if (dir_px.norm() < 1e-9) dir_px = Eigen::Vector2d::UnitX();
  dir_px.normalize();
  const Eigen::Vector3d a = k.backProject(u, v, mean.z());
  const Eigen::Vector3d b = k.backProject(u + 4.0 * dir_px.x(), v + 4.0 * dir_px.y(), mean.z());
  Eigen::Vector3d t3 = b - a;
  t3 -= t3.dot(normal) * normal;
  if (t3.norm() < 1e-9) t3 = normal.unitOrthogonal();
  const Eigen::Matrix3d rot_camera = toolFrame(normal, t3);
  const Eigen::Vector3d pos_camera = mean + standoff_m * normal;
  out.pose.position = config_.camera_to_base * pos_camera;
  out.pose.orientation = Eigen::Quaterniond(config_.camera_to_base.linear() * rot_camera).normalized();
  out.status = MapStatus::Ok;
  return out;
}

}  // namespace bath
