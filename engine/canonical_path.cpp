#include "engine/canonical_path.h"

#include <algorithm>
#include <cmath>

namespace bath {

CanonicalPath::CanonicalPath(std::string name, const std::vector<Eigen::Vector2d>& polyline, int samples)
    : name_(std::move(name)) {
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(polyline.size());
  for (const auto& p : polyline) {
    if (!p.allFinite()) continue;
    const Eigen::Vector2d c = p.cwiseMax(0.0).cwiseMin(1.0);
    if (pts.empty() || (c - pts.back()).norm() > 1e-12) pts.push_back(c);
  }
  if (pts.size() < 2 || samples < 2) return;
  std::vector<double> cumulative(pts.size(), 0.0);
  for (std::size_t i = 1; i < pts.size(); ++i) cumulative[i] = cumulative[i - 1] + (pts[i] - pts[i - 1]).norm();
  length_ = cumulative.back();
  points_.reserve(static_cast<std::size_t>(samples));
  std::size_t seg = 1;
  for (int k = 0; k < samples; ++k) {
    const double target = length_ * k / (samples - 1);
    while (seg + 1 < pts.size() && cumulative[seg] < target) ++seg;
    const double span = cumulative[seg] - cumulative[seg - 1];
    const double w = span > 0.0 ? std::clamp((target - cumulative[seg - 1]) / span, 0.0, 1.0) : 0.0;
    points_.push_back(pts[seg - 1] + w * (pts[seg] - pts[seg - 1]));
  }
}

Eigen::Vector2d CanonicalPath::at(double s) const {
  if (points_.empty()) return Eigen::Vector2d::Constant(0.5);
  const double x = std::clamp(s, 0.0, 1.0) * static_cast<double>(points_.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(x), points_.size() - 2);
  const double w = x - static_cast<double>(i);
  return points_[i] + w * (points_[i + 1] - points_[i]);
}

Eigen::Vector2d CanonicalPath::tangentAt(double s) const {
  if (points_.size() < 2) return Eigen::Vector2d::UnitX();
  const double x = std::clamp(s, 0.0, 1.0) * static_cast<double>(points_.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(x), points_.size() - 2);
  const Eigen::Vector2d d = points_[i + 1] - points_[i];
  return d.norm() > 0.0 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d::UnitX();
}

bool CanonicalPath::isClosed(double tolerance) const {
  return points_.size() >= 2 && (points_.front() - points_.back()).norm() <= tolerance;
}

std::vector<Eigen::Vector2d> CanonicalPath::thumbnail(int max_points) const {
  std::vector<Eigen::Vector2d> out;
  if (points_.size() < 2) return out;
  const int n = std::clamp(max_points, 2, static_cast<int>(points_.size()));
  out.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) out.push_back(at(static_cast<double>(k) / (n - 1)));
  return out;
}

}  // namespace bath
