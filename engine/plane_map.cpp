#include "engine/plane_map.h"

#include "engine/projection.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace bath {
namespace {

// Metres on the face per pixel of image motion along the face direction `axis` at `p`.
double footprint_m(const Intrinsics& k, const Eigen::Vector3d& p, const Eigen::Vector3d& axis) {
  const double px_per_m = (projectionJacobian(k, p) * axis).norm();
  return px_per_m > 0.0 ? 1.0 / px_per_m : 0.0;
}

}  // namespace

PlaneMap::PlaneMap(PlaneMapConfig config) : config_(config) {}

int PlaneMap::selectInliers(const Eigen::Vector3d& n, double d, double threshold_m) {
  inlier_.clear();
  for (std::size_t i = 0; i < points_.size(); ++i)
    if (std::abs(n.dot(points_[i].cast<double>()) - d) <= threshold_m) inlier_.push_back(static_cast<std::uint32_t>(i));
  return static_cast<int>(inlier_.size());
}

bool PlaneMap::weightedPca(const Eigen::Vector3d& normal_hint, Eigen::Vector3d* mean, Eigen::Vector3d* normal,
                           Eigen::Vector3d* major, Eigen::Vector3d* minor, double* rms_m,
                           Eigen::Vector2d* in_plane_variances) const {
  // A pixel covers z²·cos α / (fx fy |n·ray|) of a plane n·p = d; on the plane |n·ray| = |d| / |p|
  // and cos α = z / |p|, so the area is z³ / (|d| fx fy): the weight z³ (the rest is common).
  double w_sum = 0.0;
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  const Eigen::Vector3d origin = points_[inlier_.front()].cast<double>();  // for the sums' precision
  Eigen::Matrix3d ss = Eigen::Matrix3d::Zero();
  for (const std::uint32_t i : inlier_) {
    const Eigen::Vector3d p = points_[i].cast<double>() - origin;
    const double z = points_[i].z();
    const double w = z * z * z;
    w_sum += w;
    s += w * p;
    ss += w * p * p.transpose();
  }
  if (!(w_sum > 0.0)) return false;
  const Eigen::Vector3d m = s / w_sum;
  const Eigen::Matrix3d c = ss / w_sum - m * m.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(c);
  if (eig.info() != Eigen::Success) return false;
  const Eigen::Vector3d hint = normal_hint;  // may alias *normal
  *mean = m + origin;
  *normal = eig.eigenvectors().col(0);
  if (normal->dot(hint) < 0.0) *normal = -*normal;
  *minor = eig.eigenvectors().col(1);
  *major = eig.eigenvectors().col(2);
  *rms_m = std::sqrt(std::max(0.0, eig.eigenvalues()(0)));
  *in_plane_variances = Eigen::Vector2d(eig.eigenvalues()(2), eig.eigenvalues()(1));  // major, minor
  return mean->allFinite() && normal->allFinite();
}

void PlaneMap::fit(const DepthFrame& frame, const Segmentation& region) {
  status_ = CanonicalMapStatus::Degenerate;
  inliers_ = 0;
  rms_m_ = 0.0;
  k_ = frame.intrinsics;
  if (!region.valid() || region.bbox.empty() || !k_.plausible() || region.width != frame.width() ||
      region.height != frame.height())
    return;
  points_.clear();
  const PixelBox& b = region.bbox;
  for (int v = b.v_min; v <= b.v_max; ++v)
    for (int u = b.u_min; u <= b.u_max; ++u) {
      if (!region.inside(u, v)) continue;
      const float z = frame.at(u, v);
      if (z > 0.0f && std::isfinite(z)) points_.push_back(k_.backProject(u, v, z).cast<float>());
    }
  const int n = static_cast<int>(points_.size());
  if (n < std::max(3, config_.min_points)) return;

  // 2. RANSAC on a subsample of at most ~3000 points, with a fixed seed: the same frame always
  // gives the same map.
  const int stride = std::max(1, n / 3000);
  std::minstd_rand rng(12345u);
  std::uniform_int_distribution<int> pick(0, n - 1);
  int best_count = -1;
  Eigen::Vector3d best_n = -Eigen::Vector3d::UnitZ();
  double best_d = 0.0;
  for (int h = 0; h < config_.ransac_hypotheses; ++h) {
    const Eigen::Vector3d a = points_[static_cast<std::size_t>(pick(rng))].cast<double>();
    const Eigen::Vector3d b2 = points_[static_cast<std::size_t>(pick(rng))].cast<double>();
    const Eigen::Vector3d c = points_[static_cast<std::size_t>(pick(rng))].cast<double>();
    Eigen::Vector3d nn = (b2 - a).cross(c - a);
    if (!(nn.norm() > 1e-9)) continue;
    nn.normalize();
    const double d = nn.dot(a);
    int count = 0;
    for (int i = 0; i < n; i += stride)
      if (std::abs(nn.dot(points_[static_cast<std::size_t>(i)].cast<double>()) - d) <= config_.inlier_floor_m) ++count;
    if (count > best_count) {
      best_count = count;
      best_n = nn;
      best_d = d;
    }
  }
  if (best_count <= 0) return;

  // 3. Area-weighted PCA of the inliers, re-selected around the refined plane.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero(), normal = best_n, major = Eigen::Vector3d::UnitX(),
                  minor = Eigen::Vector3d::UnitY();
  double rms = 0.0, d = best_d;
  Eigen::Vector2d variances = Eigen::Vector2d::Zero();
  for (int it = 0; it <= config_.refine_iterations; ++it) {
    const double threshold = it == 0 ? config_.inlier_floor_m : std::max(config_.inlier_floor_m, config_.inlier_sigmas * rms);
    if (selectInliers(normal, d, threshold) < std::max(3, config_.min_points)) return;
    if (!weightedPca(normal, &mean, &normal, &major, &minor, &rms, &variances)) return;
    d = normal.dot(mean);
  }
  if (normal.dot(mean) > 0.0) normal = -normal;  // towards the camera at the origin
  if (std::abs(normal.dot(mean.normalized())) < config_.min_facing_cos) return;

  // 4. Canonical x: the in-plane axis nearest the image's u axis, pointing to +u; y: the other, to +v.
  const Eigen::Matrix<double, 2, 3> j = projectionJacobian(k_, mean);
  Eigen::Vector2d image_major = j * major, image_minor = j * minor;
  const bool major_is_x = std::abs(image_major.x()) * image_minor.norm() >= std::abs(image_minor.x()) * image_major.norm();
  Eigen::Vector3d ax = major_is_x ? major : minor, ay = major_is_x ? minor : major;
  if ((j * ax).x() < 0.0) ax = -ax;
  if ((j * ay).y() < 0.0) ay = -ay;

  // 5. The rectangle from the moments: a uniform spread over a width W has the variance W²/12 (the
  // area weights make the face's points uniform). The extreme points would not do: the sensor's
  // lateral noise (1.6 px on the Kinect v2) spreads them a centimetre beyond the face's edges.
  const double var_x = major_is_x ? variances.x() : variances.y(), var_y = major_is_x ? variances.y() : variances.x();
  const double width = std::sqrt(12.0 * std::max(0.0, var_x)), height = std::sqrt(12.0 * std::max(0.0, var_y));
  corner_ = mean - 0.5 * width * ax - 0.5 * height * ay;
  edge_x_ = width * ax;
  edge_y_ = height * ay;
  normal_ = normal;
  inliers_ = static_cast<int>(inlier_.size());
  rms_m_ = rms;
  const double min_x = 2.0 * footprint_m(k_, mean, ax), min_y = 2.0 * footprint_m(k_, mean, ay);
  if (!corner_.allFinite() || !edge_x_.allFinite() || !edge_y_.allFinite() || edge_x_.norm() < min_x ||
      edge_y_.norm() < min_y)
    return;
  status_ = CanonicalMapStatus::Valid;
}

void PlaneMap::inset(double fraction) {
  if (!valid() || !(fraction > 0.0 && fraction < 0.5)) return;
  corner_ += fraction * (edge_x_ + edge_y_);
  edge_x_ *= 1.0 - 2.0 * fraction;
  edge_y_ *= 1.0 - 2.0 * fraction;
}

Eigen::Vector2d PlaneMap::toImage(const Eigen::Vector2d& canonical) const {
  const Eigen::Vector3d p = toSurface(canonical);
  if (!valid() || !(p.z() > 1e-6)) return Eigen::Vector2d::Constant(std::nan(""));
  return projectPoint(k_, p);
}

Eigen::Vector2d PlaneMap::directionToImage(const Eigen::Vector2d& canonical, const Eigen::Vector2d& d) const {
  const Eigen::Vector3d p = toSurface(canonical);
  if (!valid() || !(p.z() > 1e-6)) return Eigen::Vector2d::Constant(std::nan(""));
  return projectionJacobian(k_, p) * (edge_x_ * d.x() + edge_y_ * d.y());
}

Eigen::Vector2d PlaneMap::toCanonical(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d nan = Eigen::Vector2d::Constant(std::nan(""));
  if (!valid()) return nan;
  const Eigen::Vector3d ray((pixel.x() - k_.cx) / k_.fx, (pixel.y() - k_.cy) / k_.fy, 1.0);
  const double denom = normal_.dot(ray);
  if (std::abs(denom) < 1e-12) return nan;
  const double t = normal_.dot(corner_) / denom;
  if (!(t > 0.0)) return nan;
  const Eigen::Vector3d rel = t * ray - corner_;
  return {rel.dot(edge_x_) / edge_x_.squaredNorm(), rel.dot(edge_y_) / edge_y_.squaredNorm()};
}

}  // namespace bath
