// A washing path in canonical space [0,1]^2, stored as a polyline resampled by arc length.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace bath {

class CanonicalPath {
 public:
  CanonicalPath() = default;
  // Resamples the polyline to `samples` points equally spaced in arc length.
  // Points are clamped to [0,1]^2. Fewer than two distinct points give an empty path.
  CanonicalPath(std::string name, const std::vector<Eigen::Vector2d>& polyline, int samples = 512);

  const std::string& name() const { return name_; }
  bool empty() const { return points_.size() < 2; }
  const std::vector<Eigen::Vector2d>& points() const { return points_; }
  double length() const { return length_; }
  // Point at arc-length fraction s in [0,1] (clamped), linearly interpolated.
  Eigen::Vector2d at(double s) const;
  // Unit tangent at arc-length fraction s (direction of travel).
  Eigen::Vector2d tangentAt(double s) const;
  // True when the path ends where it starts (within `tolerance`), so a repetition can continue forward.
  bool isClosed(double tolerance = 1e-3) const;
  // At most `max_points` points of the path, evenly spaced in arc length, first and last kept:
  // enough for a thumbnail or a plot without handing the GUI every resampled point.
  std::vector<Eigen::Vector2d> thumbnail(int max_points = 64) const;

 private:
  std::string name_;
  std::vector<Eigen::Vector2d> points_;
  double length_ = 0.0;
};

}  // namespace bath
