// An obstacle in canonical space (an injury, a hand, a catheter): a disk or an ellipse inflated by a safety
// margin, with the obstacle function beta_i of the navigation-function controller and its analytic gradient.
#pragma once

#include <Eigen/Core>

#include <string>

namespace bath {

enum class ObstacleShape : int { Disk = 0, Ellipse };

struct Obstacle {
  ObstacleShape shape = ObstacleShape::Disk;
  Eigen::Vector2d centre = Eigen::Vector2d::Constant(0.5);
  // Disk: both semi-axes equal the radius. Ellipse: semi-axes along its own x and y before rotation.
  Eigen::Vector2d semi_axes = Eigen::Vector2d::Constant(0.1);
  double angle_rad = 0.0;  // rotation of the ellipse's own x axis from canonical x
  double margin = 0.0;     // safety margin added to every semi-axis

  static Obstacle disk(const Eigen::Vector2d& centre, double radius, double margin = 0.0);
  static Obstacle ellipse(const Eigen::Vector2d& centre, double semi_axis_x, double semi_axis_y, double angle_rad,
                          double margin = 0.0);

  // beta_i(q): positive outside the inflated shape, zero on its border, negative inside. For a disk it is
  // exactly |q - c|^2 - rho^2; an ellipse uses A*B*((x'/A)^2 + (y'/B)^2 - 1), which equals the disk formula
  // when A = B, so disks and ellipses weigh alike in the product.
  double value(const Eigen::Vector2d& q, Eigen::Vector2d* gradient = nullptr) const;
  bool contains(const Eigen::Vector2d& q) const { return value(q) <= 0.0; }
  // The point on the ray from the centre through q that lies `clearance` (relative) outside the inflated
  // border; q itself when it is already outside.
  Eigen::Vector2d pushedOutside(const Eigen::Vector2d& q, double clearance = 1e-3) const;
  // Empty when the obstacle is well-formed; otherwise one line naming the bad field.
  std::string validate() const;
  // Inflated semi-axes (semi_axes + margin).
  Eigen::Vector2d inflatedSemiAxes() const { return semi_axes + Eigen::Vector2d::Constant(margin); }
};

}  // namespace bath
