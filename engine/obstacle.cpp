#include "engine/obstacle.h"

#include <Eigen/Geometry>

#include <cmath>

namespace bath {

Obstacle Obstacle::disk(const Eigen::Vector2d& centre, double radius, double margin) {
  Obstacle o;
  o.shape = ObstacleShape::Disk;
  o.centre = centre;
  o.semi_axes = Eigen::Vector2d::Constant(radius);
  o.margin = margin;
  return o;
}

Obstacle Obstacle::ellipse(const Eigen::Vector2d& centre, double semi_axis_x, double semi_axis_y, double angle_rad,
                           double margin) {
  Obstacle o;
  o.shape = ObstacleShape::Ellipse;
  o.centre = centre;
  o.semi_axes = {semi_axis_x, semi_axis_y};
  o.angle_rad = angle_rad;
  o.margin = margin;
  return o;
}

double Obstacle::value(const Eigen::Vector2d& q, Eigen::Vector2d* gradient) const {
  const Eigen::Vector2d d = q - centre;
  if (shape == ObstacleShape::Disk) {
    const double rho = semi_axes.x() + margin;
    if (gradient) *gradient = 2.0 * d;
    return d.squaredNorm() - rho * rho;
  }
  const Eigen::Vector2d ab = inflatedSemiAxes();
  const Eigen::Rotation2Dd rot(angle_rad);
  const Eigen::Vector2d local = rot.inverse() * d;
  const double scale = ab.x() * ab.y();
  const double sx = local.x() / ab.x();
  const double sy = local.y() / ab.y();
  if (gradient) {
    const Eigen::Vector2d local_grad(2.0 * local.x() / (ab.x() * ab.x()), 2.0 * local.y() / (ab.y() * ab.y()));
    *gradient = scale * (rot * local_grad);
  }
  return scale * (sx * sx + sy * sy - 1.0);
}

Eigen::Vector2d Obstacle::pushedOutside(const Eigen::Vector2d& q, double clearance) const {
  if (!contains(q)) return q;
  Eigen::Vector2d d = q - centre;
  if (d.norm() < 1e-12) d = Eigen::Vector2d::UnitX() * 1e-6;
  // Along a ray from the centre, the normalised form (x'/A)^2 + (y'/B)^2 grows with the square of the distance.
  const Eigen::Vector2d ab = inflatedSemiAxes();
  const Eigen::Vector2d local = Eigen::Rotation2Dd(angle_rad).inverse() * d;
  const double level = std::pow(local.x() / ab.x(), 2) + std::pow(local.y() / ab.y(), 2);
  return centre + d * ((1.0 + clearance) / std::sqrt(level));
}

std::string Obstacle::validate() const {
  if (!centre.allFinite()) return "obstacle centre is not finite";
  if (!(semi_axes.minCoeff() > 0.0) || !semi_axes.allFinite()) return "obstacle radius must be positive";
  if (!(margin >= 0.0) || !std::isfinite(margin)) return "obstacle margin must be non-negative";
  if (!std::isfinite(angle_rad)) return "obstacle angle is not finite";
  return {};
}

}  // namespace bath
