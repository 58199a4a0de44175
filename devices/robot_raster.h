// A small z-buffer for the robot's links alone: each shape (box, cylinder, sphere) tessellated in
// the camera frame, optionally grown by a padding, and rasterised into a depth image that is cleared
// only inside the rectangle the last draw touched. What both the simulated camera (drawing the arm
// into its frames) and the self-filter (the padded model the pixels are compared with) use; it is
// cheap enough for every frame (a few hundred triangles, the arm's own pixels only).
#pragma once

#include "devices/robot_model.h"
#include "engine/depth_frame.h"

#include <Eigen/Core>

#include <vector>

namespace bath {

struct PixelRect {
  int u0 = 0, v0 = 0, u1 = -1, v1 = -1;  // inclusive; empty when u1 < u0
  bool empty() const { return u1 < u0 || v1 < v0; }
};

class RobotRaster {
 public:
  explicit RobotRaster(const Intrinsics& intrinsics);

  // Draws every shape of `posture`, each grown by padding_a * z^2 + padding_c + grow_per_m * z metres
  // (z: the depth of the shape's centre; the last term makes up for a coarser image than the
  // camera's, a pixel of which spans z / fx), replacing the previous drawing. With `normals`, the
  // unit normal towards the camera is kept per pixel as well.
  void draw(const RobotModel& model, const RobotPosture& posture, double padding_a, double padding_c, bool normals,
            double grow_per_m = 0.0);

  const Intrinsics& intrinsics() const { return intrinsics_; }
  // Depth of the nearest link surface per pixel (metres, row-major), NaN where no link is.
  const std::vector<float>& depth_m() const { return depth_m_; }
  const std::vector<Eigen::Vector3f>& normals() const { return normals_; }
  // Where the last draw may have written (all of depth_m outside it is NaN): the bounding rectangle,
  // and per image row the columns [row_u0[v], row_u1[v]] (empty when row_u1 < row_u0).
  const PixelRect& rect() const { return rect_; }
  const std::vector<int>& rowU0() const { return row_u0_; }
  const std::vector<int>& rowU1() const { return row_u1_; }

 private:
  void addShape(const RobotShape& shape, const Eigen::Isometry3d& shape_in_camera, double pad);
  void rasterise(bool normals);

  Intrinsics intrinsics_;
  std::vector<float> depth_m_;
  std::vector<Eigen::Vector3f> normals_;
  PixelRect rect_;
  std::vector<int> row_u0_, row_u1_;
  std::vector<Eigen::Vector3f> vertices_;  // scratch: this draw's triangles, three vertices each
};

}  // namespace bath
