#include "engine/cylinder_map.h"

#include "engine/projection.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace bath {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The circle through three 2-D points; false when they are (nearly) on a line.
bool circleThrough(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, Eigen::Vector2d* centre,
                   double* radius) {
  const double d = 2.0 * (a.x() * (b.y() - c.y()) + b.x() * (c.y() - a.y()) + c.x() * (a.y() - b.y()));
  if (!(std::abs(d) > 1e-12)) return false;
  const double a2 = a.squaredNorm(), b2 = b.squaredNorm(), c2 = c.squaredNorm();
  *centre = {(a2 * (b.y() - c.y()) + b2 * (c.y() - a.y()) + c2 * (a.y() - b.y())) / d,
             (a2 * (c.x() - b.x()) + b2 * (a.x() - c.x()) + c2 * (b.x() - a.x())) / d};
  *radius = (a - *centre).norm();
  return std::isfinite(*radius);
}

// Distance of p from the axis (a, unit d) and the unit radial direction from it.
double radialOf(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& d, Eigen::Vector3d* n) {
  const Eigen::Vector3d v = p - a;
  const Eigen::Vector3d q = v - v.dot(d) * d;
  const double rho = q.norm();
  if (n) *n = rho > 1e-12 ? Eigen::Vector3d(q / rho) : Eigen::Vector3d::Zero();
  return rho;
}

}  // namespace

CylinderMap::CylinderMap(CylinderMapConfig config) : config_(config) {}

bool CylinderMap::orient() {
  phi_max_ = std::clamp(config_.half_angle_deg, 1.0, 89.0) * kDeg;
  if (!(axis_point_.z() > 1e-3) || !axis_dir_.allFinite() || !(axis_dir_.norm() > 0.5)) return false;
  axis_dir_.normalize();
  // A limb seen end-on has no extent along its axis in the image and no visible half to wrap round.
  if (std::abs(axis_dir_.dot(axis_point_.normalized())) > 0.9) return false;
  Eigen::Vector3d w = -(axis_point_ - axis_point_.dot(axis_dir_) * axis_dir_);
  if (!(w.norm() > 1e-6)) return false;
  w_ = w.normalized();
  const Eigen::Matrix<double, 2, 3> j = projectionJacobian(k_, axis_point_);
  const Eigen::Vector2d img_d = j * axis_dir_;
  // Along the axis: down the image on a limb more upright than level, to the right otherwise.
  if ((std::abs(img_d.y()) > std::abs(img_d.x()) ? img_d.y() : img_d.x()) < 0.0) axis_dir_ = -axis_dir_;
  b_ = axis_dir_.cross(w_);
  // Canonical x (round the axis) and y (along it) keep the image's handedness (u right, v down).
  const Eigen::Matrix<double, 2, 3> jf = projectionJacobian(k_, axis_point_ + radius_m_ * w_);
  Eigen::Matrix2d m;
  m.col(0) = jf * b_;
  m.col(1) = jf * axis_dir_;
  if (m.determinant() < 0.0) b_ = -b_;
  return true;
}

void CylinderMap::fit(const DepthFrame& frame, const Segmentation& region, double end_margin_m) {
  status_ = CanonicalMapStatus::Degenerate;
  reason_ = "no region";
  inliers_ = 0;
  rms_m_ = 0.0;
  k_ = frame.intrinsics;
  if (!region.valid() || region.bbox.empty() || !k_.plausible() || region.width != frame.width() ||
      region.height != frame.height())
    return;
  // The region's points, every stride-th pixel so a large region stays cheap.
  const int stride = std::max(1, region.pixel_count / std::max(1, config_.max_points));
  points_.clear();
  int seen = 0;
  const PixelBox& box = region.bbox;
  for (int v = box.v_min; v <= box.v_max; ++v)
    for (int u = box.u_min; u <= box.u_max; ++u) {
      if (!region.inside(u, v) || (seen++ % stride) != 0) continue;
      const float z = frame.at(u, v);
      if (z > 0.0f && std::isfinite(z)) points_.push_back(k_.backProject(u, v, z));
    }
  const int n = static_cast<int>(points_.size());
  if (n < std::max(10, config_.min_points)) return refuse("too few points with depth in the region for a cylinder");

  // 1. The limb's direction: the points' largest principal axis.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points_) mean += p;
  mean /= n;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points_) cov += (p - mean) * (p - mean).transpose();
  // A depth camera's noise grows with the square of the distance: the inlier band and the RMS limit
  // are the configured ones at 1 m, scaled by (distance / 1 m)^2 beyond it (at most 4x). On sim:arms
  // (the upper arms 1.45 m away) the RMS about a good fit is 4.2-5.1 mm against 5 mm at 1 m.
  const double noise_scale = std::clamp(mean.squaredNorm(), 1.0, 4.0);
  const double inlier_m = config_.inlier_m * noise_scale, max_rms_m = config_.max_rms_m * noise_scale;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov / n);
  if (eig.info() != Eigen::Success) return refuse("cylinder fit failed (principal axes)");
  Eigen::Vector3d d = eig.eigenvectors().col(2);
  const Eigen::Vector3d e1 = eig.eigenvectors().col(1), e2 = eig.eigenvectors().col(0);

  // 2. RANSAC of circles in the plane normal to d: one point from each third of the limb's width
  // (along e1), so the three are spread over the arc.
  std::vector<Eigen::Vector2d> q(static_cast<std::size_t>(n));
  double lo = 1e9, hi = -1e9;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d r = points_[static_cast<std::size_t>(i)] - mean;
    q[static_cast<std::size_t>(i)] = {r.dot(e1), r.dot(e2)};
    lo = std::min(lo, q[static_cast<std::size_t>(i)].x());
    hi = std::max(hi, q[static_cast<std::size_t>(i)].x());
  }
  std::vector<int> third[3];
  for (int i = 0; i < n; ++i) {
    const int t = std::clamp(static_cast<int>(3.0 * (q[static_cast<std::size_t>(i)].x() - lo) / std::max(1e-9, hi - lo)), 0, 2);
    third[t].push_back(i);
  }
  if (third[0].empty() || third[1].empty() || third[2].empty()) return refuse("region too thin for a cylinder");
  std::minstd_rand rng(12345u);
  const int sub = std::max(1, n / 1000);
  int best = -1;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.0;
  for (int h = 0; h < config_.ransac_hypotheses; ++h) {
    Eigen::Vector2d pick[3];
    for (int t = 0; t < 3; ++t) {
      std::uniform_int_distribution<std::size_t> any(0, third[t].size() - 1);
      pick[t] = q[static_cast<std::size_t>(third[t][any(rng)])];
    }
    Eigen::Vector2d c;
    double r = 0.0;
    if (!circleThrough(pick[0], pick[1], pick[2], &c, &r)) continue;
    if (r < config_.min_radius_m || r > config_.max_radius_m) continue;
    // The centre lies behind the surface, away from the camera.
    const Eigen::Vector3d c3 = mean + c.x() * e1 + c.y() * e2;
    if (c3.norm() < mean.norm()) continue;
    int count = 0;
    for (int i = 0; i < n; i += sub)
      if (std::abs((q[static_cast<std::size_t>(i)] - c).norm() - r) <= inlier_m) ++count;
    if (count > best) {
      best = count;
      centre = c;
      radius = r;
    }
  }
  if (best <= 0) return refuse("not cylinder-like: no arc of a plausible limb radius fits the region");

  // 3. Gauss-Newton on the whole cylinder with Huber weights; points far off it are left out.
  // The radius r + k t at t along the axis from a (k = 0: a cylinder; a limb tapers).
  Eigen::Vector3d a = mean + centre.x() * e1 + centre.y() * e2;
  double r = radius, k = 0.0;
  double threshold = inlier_m;
  for (int it = 0; it < 8; ++it) {
    const Eigen::Vector3d u1 = d.unitOrthogonal(), u2 = d.cross(u1);
    Eigen::Matrix<double, 6, 6> jtj = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> jte = Eigen::Matrix<double, 6, 1>::Zero();
    double sq = 0.0;
    int used = 0;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d& p = points_[static_cast<std::size_t>(i)];
      Eigen::Vector3d nr;
      const Eigen::Vector3d v = p - a;
      const double t = v.dot(d);
      const double e = radialOf(p, a, d, &nr) - (r + k * t);
      if (std::abs(e) > threshold) continue;
      const double huber = std::max(0.0015, 0.5 * threshold);
      const double w = std::abs(e) <= huber ? 1.0 : huber / std::abs(e);
      Eigen::Matrix<double, 6, 1> g;
      g << -nr.dot(u1), -nr.dot(u2), -t * nr.dot(u1) - k * v.dot(u1), -t * nr.dot(u2) - k * v.dot(u2), -1.0, -t;
      jtj += w * g * g.transpose();
      jte += w * g * e;
      sq += e * e;
      ++used;
    }
    if (used < std::max(10, config_.min_points / 2)) return refuse("not cylinder-like: too few points on the fitted cylinder");
    if (!config_.fit_taper) {
      jtj.row(5).setZero();
      jtj.col(5).setZero();
      jtj(5, 5) = 1.0;
      jte[5] = 0.0;
    }
    const Eigen::Matrix<double, 6, 1> step = jtj.ldlt().solve(-jte);
    if (!step.allFinite()) return refuse("cylinder fit did not converge");
    a += step[0] * u1 + step[1] * u2;
    d = (d + step[2] * u1 + step[3] * u2).normalized();
    r += step[4];
    k += step[5];
    const double rms = std::sqrt(sq / used);
    threshold = std::max(inlier_m, 3.0 * rms);
    if (it >= 2 && step.head<2>().norm() < 1e-6 && step.segment<2>(2).norm() < 1e-6 && std::abs(step[4]) < 1e-6) break;
  }
  // The inliers of the final cylinder and their RMS.
  along_.clear();
  double sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = points_[static_cast<std::size_t>(i)];
    const double t = (p - a).dot(d);
    const double e = radialOf(p, a, d, nullptr) - (r + k * t);
    if (std::abs(e) > threshold) continue;
    sq += e * e;
    along_.push_back(t);
  }
  inliers_ = static_cast<int>(along_.size());
  rms_m_ = inliers_ > 0 ? std::sqrt(sq / inliers_) : 0.0;
  if (!std::isfinite(k) || std::abs(k) > config_.max_taper) return refuse("not cylinder-like: the region tapers more than a limb");
  slope_ = k;
  if (inliers_ < config_.min_inlier_fraction * n) return refuse("not cylinder-like: too few of the region's points lie on the fitted cylinder");
  if (rms_m_ > max_rms_m) return refuse("not cylinder-like: the region's surface is too far from the fitted cylinder");

  // 4. The extent along the axis, a window inside each end.
  const auto pct = [&](double f) {
    auto at = along_.begin() + static_cast<std::ptrdiff_t>(f * static_cast<double>(along_.size() - 1));
    std::nth_element(along_.begin(), at, along_.end());
    return *at;
  };
  const double t_lo = pct(0.02) + end_margin_m, t_hi = pct(0.98) - end_margin_m;
  radius_m_ = r + k * 0.5 * (t_lo + t_hi);  // at the middle of the mapped stretch
  if (!std::isfinite(radius_m_) || radius_m_ < config_.min_radius_m || radius_m_ > config_.max_radius_m)
    return refuse("not cylinder-like: the fitted radius is not a limb's");
  if (!(t_hi - t_lo > 0.5 * radius_m_)) return refuse("not cylinder-like: the region is too short along its axis");
  axis_point_ = a + 0.5 * (t_lo + t_hi) * d;
  axis_dir_ = d;
  half_length_m_ = 0.5 * (t_hi - t_lo);
  if (!orient()) return refuse("the limb is seen end-on: no visible half to wrap the path round");
  status_ = CanonicalMapStatus::Valid;
  reason_ = "";
}

CylinderMap CylinderMap::fromParams(const Params& p, const Intrinsics& intrinsics, CylinderMapConfig config) {
  CylinderMap map(config);
  map.k_ = intrinsics;
  map.axis_point_ = p.head<3>();
  map.axis_dir_ = p.segment<3>(3);
  map.radius_m_ = p[6];
  map.half_length_m_ = p[7];
  map.slope_ = p[8];
  map.status_ = CanonicalMapStatus::Degenerate;
  map.reason_ = "cylinder parameters are not a cylinder";
  if (p.allFinite() && intrinsics.plausible() && p[6] > 0.0 && p[7] > 0.0 && std::abs(p[8]) < 1.0 &&
      p[6] - std::abs(p[8]) * p[7] > 0.0 && map.orient()) {
    map.status_ = CanonicalMapStatus::Valid;
    map.reason_ = "";
  }
  return map;
}

CylinderMap::Params CylinderMap::params() const {
  Params p;
  p << axis_point_, axis_dir_, radius_m_, half_length_m_, slope_;
  return p;
}

Eigen::Vector3d CylinderMap::toSurface(const Eigen::Vector2d& c) const {
  const double phi = angleAt(c.x()), t = alongAt(c.y());
  return axis_point_ + t * axis_dir_ + (radius_m_ + slope_ * t) * (std::cos(phi) * w_ + std::sin(phi) * b_);
}

Eigen::Vector2d CylinderMap::toImage(const Eigen::Vector2d& canonical) const {
  const Eigen::Vector3d p = toSurface(canonical);
  if (!valid() || !(p.z() > 1e-6)) return Eigen::Vector2d::Constant(std::nan(""));
  return projectPoint(k_, p);
}

Eigen::Vector2d CylinderMap::directionToImage(const Eigen::Vector2d& c, const Eigen::Vector2d& d) const {
  const Eigen::Vector3d p = toSurface(c);
  if (!valid() || !(p.z() > 1e-6)) return Eigen::Vector2d::Constant(std::nan(""));
  const double phi = angleAt(c.x()), r = radius_m_ + slope_ * alongAt(c.y());
  const Eigen::Vector3d dp_dx = 2.0 * phi_max_ * r * (-std::sin(phi) * w_ + std::cos(phi) * b_);
  const Eigen::Vector3d dp_dy = 2.0 * half_length_m_ * (axis_dir_ + slope_ * (std::cos(phi) * w_ + std::sin(phi) * b_));
  return projectionJacobian(k_, p) * (dp_dx * d.x() + dp_dy * d.y());
}

Eigen::Vector2d CylinderMap::toCanonical(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d nan = Eigen::Vector2d::Constant(std::nan(""));
  if (!valid()) return nan;
  const Eigen::Vector3d ray((pixel.x() - k_.cx) / k_.fx, (pixel.y() - k_.cy) / k_.fy, 1.0);
  // |s rp + m| = c0 + c1 s (the radius where the ray is), with rp and m the parts of the ray and
  // of (origin - a) normal to the axis.
  const Eigen::Vector3d rp = ray - ray.dot(axis_dir_) * axis_dir_;
  const Eigen::Vector3d m = -axis_point_ + axis_point_.dot(axis_dir_) * axis_dir_;
  const double c0 = radius_m_ - slope_ * axis_point_.dot(axis_dir_), c1 = slope_ * ray.dot(axis_dir_);
  const double qa = rp.squaredNorm() - c1 * c1, qb = rp.dot(m) - c0 * c1, qc = m.squaredNorm() - c0 * c0;
  const double disc = qb * qb - qa * qc;
  if (!(qa > 1e-15) || disc < 0.0) return nan;
  const double s = (-qb - std::sqrt(disc)) / qa;  // the near side
  if (!(s > 0.0)) return nan;
  const Eigen::Vector3d rel = s * ray - axis_point_;
  const double phi = std::atan2(rel.dot(b_), rel.dot(w_));
  return {0.5 * (phi / phi_max_ + 1.0), 0.5 * (rel.dot(axis_dir_) / half_length_m_ + 1.0)};
}

Eigen::Vector3d CylinderMap::normalAt(const Eigen::Vector2d& c) const {
  const double phi = angleAt(c.x());
  return (std::cos(phi) * w_ + std::sin(phi) * b_ - slope_ * axis_dir_).normalized();
}

Eigen::Vector3d CylinderMap::normalNear(const Eigen::Vector3d& point_cam) const {
  Eigen::Vector3d n;
  radialOf(point_cam, axis_point_, axis_dir_, &n);
  return ((n.squaredNorm() > 0.5 ? n : w_) - slope_ * axis_dir_).normalized();
}

Eigen::Vector3d CylinderMap::poseNormal(const Eigen::Vector3d& point_cam, const Eigen::Vector3d& window_normal) const {
  return config_.normal == CylinderNormal::Window ? window_normal : normalNear(point_cam);
}

void setPoseNormal(SurfacePose* pose, const Eigen::Vector3d& normal, double standoff_m,
                   const Eigen::Isometry3d& camera_to_base) {
  if (!pose->valid() || !normal.allFinite() || !(normal.norm() > 0.5)) return;
  const Eigen::Vector3d n = normal.normalized();
  Eigen::Vector3d t = pose->tangent_cam - pose->tangent_cam.dot(n) * n;
  if (!(t.norm() > 1e-9)) t = n.unitOrthogonal();
  t.normalize();
  pose->normal_cam = n;
  pose->tangent_cam = t;
  pose->tool_cam.position = pose->point_cam + standoff_m * n;
  pose->tool_cam.orientation = Eigen::Quaterniond(toolFrame(n, t)).normalized();
  pose->tool_base.position = camera_to_base * pose->tool_cam.position;
  pose->tool_base.orientation = (Eigen::Quaterniond(camera_to_base.linear()) * pose->tool_cam.orientation).normalized();
}

}  // namespace bath
