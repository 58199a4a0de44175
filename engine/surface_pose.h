// Image -> task space: the 6-D pose of the body surface at one image point (method.md, Section V).
// The valid pixels within a ball of a few centimetres around the point are back-projected, their
// mean and covariance give the plane, the smallest eigenvector the normal. Outliers (the other side
// of a depth edge, a side face) are trimmed, and a window without enough support is invalid with a
// reason: no pose is ever made up. On sensors with coarse depth steps the window grows with the step
// at its depth (SurfacePoseConfig::min_radius_in_depth_steps).
#pragma once

#include "engine/depth_frame.h"
#include "engine/pose.h"
#include "engine/segmentation.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace bath {

// Whether the region's mask already leaves out the pixels on depth edges (see maskEdges()), or the
// estimator has to test each window pixel's neighbours itself.
enum class EdgePixels { TestInWindow = 0, AlreadyMasked };

// Zero value = invalid: a default pose must never be sent to an arm.
enum class PoseStatus { Invalid = 0, Valid, NoRegion, OutsideImage, NoDepth, TooFewPoints, NotPlanar };

struct SurfacePose {
  PoseStatus status = PoseStatus::Invalid;
  const char* reason = "not computed";  // static text; empty when valid
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();         // the image point asked for
  Eigen::Vector3d point_cam = Eigen::Vector3d::Zero();     // surface point under the pixel, camera frame (m)
  Eigen::Vector3d normal_cam = Eigen::Vector3d::UnitZ();   // unit normal, towards the camera
  Eigen::Vector3d tangent_cam = Eigen::Vector3d::UnitX();  // unit tangent along the path direction
  Pose tool_cam;   // tool frame at point + standoff along the normal: z = -n, x = t (camera frame)
  Pose tool_base;  // the same pose in the robot base frame
  int points_used = 0;
  int points_rejected = 0;        // trimmed as outliers of the plane
  double residual_rms_m = 0.0;    // RMS distance of the used points to the plane

  bool valid() const { return status == PoseStatus::Valid; }
};

struct SurfacePoseConfig {
  // Radius of the window on the surface: the same patch of skin at any distance (paper: a few cm).
  double window_radius_m = 0.03;
  // On a sensor with coarse depth steps (frame.depth_step_per_m2 > 0: structured light, Kinect v1
  // class) the window grows to at least this many depth steps at its depth, capped at
  // `max_resolution_radius_m`. A depth step across a disk of radius R tilts its plane by up to
  // (8/3π)·step/R, about 1.5° at 32 steps. On the PCL grabber boxes (face at 0.82 m, 1.9 mm steps)
  // a 3 cm window is up to 5.3° off the face's RANSAC plane: a quarter of that is the terraces, the
  // rest a static relief of the measured face (the same in all frames; averaging frames does not
  // remove it) that falls off with the window size. 32 steps (6.1 cm there) keeps every window
  // within 2°. Time-of-flight and simulated frames (step 0) keep `window_radius_m`.
  double min_radius_in_depth_steps = 32.0;
  double max_resolution_radius_m = 0.08;
  // Fewer points than this, or less than `min_fill_fraction` of the pixels the window should hold,
  // is not enough support for a trustworthy plane.
  int min_points = 24;
  double min_fill_fraction = 0.2;
  // A pixel whose 4-neighbour differs in depth by more than this fraction of its depth (or is a
  // hole) sits on an edge and is left out of the fit.
  double edge_step_per_m = 0.015;
  // Cap on the window's pixel radius, so a point very close to the camera stays cheap.
  int max_window_px = 40;
  // 0: the window is the ball of `window_radius_m` (the method). k > 0: a fixed square of
  // (2k+1) x (2k+1) pixels with no ball test, whatever the depth: the window organized-cloud PCL code
  // usually takes, so `bathassist-cli bench` can compare like with like (capped at max_window_px).
  int fixed_window_half_px = 0;
  // Points farther than max(trim_sigmas * plane RMS, trim_floor_m) from the plane are outliers.
  double trim_sigmas = 2.5;
  double trim_floor_m = 0.0015;
  int trim_iterations = 3;
  // A first fit with an RMS residual above this may mix two surfaces (a crease, a corner): then the
  // plane of one image quadrant or half, whichever explains the most points, replaces it.
  double clean_residual_m = 0.002;
  // After trimming the RMS residual must be below this for the patch to count as a surface.
  double max_residual_m = 0.01;
  // Windows over an edge-masked region are summed eight pixels at a time with AVX2/FMA when the CPU
  // has them (same sums up to float rounding); false forces the portable four-lane loop.
  bool use_avx2 = true;
  // Distance the tool keeps from the surface along the normal (paper's experiments: about 0.20 m).
  double standoff_m = 0.0;
  Eigen::Isometry3d camera_to_base = Eigen::Isometry3d::Identity();
};

class SurfacePoseEstimator {
 public:
  explicit SurfacePoseEstimator(SurfacePoseConfig config = {});
  const SurfacePoseConfig& config() const { return config_; }
  void setConfig(const SurfacePoseConfig& config);

  // Pose at image point `pixel`. `image_direction` is the path's direction in the image (pixels,
  // any length) and sets the tangent; zero means "along +u". `region` restricts the window to its
  // mask; null uses every valid depth pixel. `row_step` > 1 samples every n-th row of the window
  // (a cheaper, slightly noisier fit: for previews). Not thread-safe: it reuses scratch buffers.
  SurfacePose estimate(const DepthFrame& frame, const Segmentation* region, const Eigen::Vector2d& pixel,
                       const Eigen::Vector2d& image_direction, EdgePixels edges = EdgePixels::TestInWindow,
                       int row_step = 1);

  // Copies `region` into `out` without the pixels on depth edges or beside holes (the test the
  // windows would otherwise repeat for every overlapping window), within the region's bounding box.
  // `out` keeps its buffer between calls: no allocation once warm.
  void maskEdges(const DepthFrame& frame, const Segmentation& region, Segmentation* out) const;

  // Radius of the window at depth z_m in this frame: window_radius_m, grown on sensors with coarse
  // depth steps (see SurfacePoseConfig::min_radius_in_depth_steps).
  double windowRadius(const DepthFrame& frame, double z_m) const;

 private:
  struct Moments;
  struct WindowGeometry;
  // Sums over the window's valid points in one vectorised pass, without storing them.
  template <bool kTestEdges>
  Moments windowMoments(const DepthFrame& frame, const Segmentation* region, const WindowGeometry& g) const;
  // The same points, stored in the scratch arrays for the robust slow path; returns their count.
  int gatherPoints(const DepthFrame& frame, const Segmentation* region, const WindowGeometry& g);
  // Mean, covariance and eigen-decomposition of the first `n` scratch points; returns the normal
  // (not yet oriented), the mean and the smallest eigenvalue.
  void fitPlane(int n, Eigen::Vector3d* mean, Eigen::Vector3d* normal, double* lambda_min) const;
  // Replaces a fit that mixes surfaces by the best of the quadrant/half-window planes.
  void robustRestart(int n, Eigen::Vector3d* mean, Eigen::Vector3d* normal, double* lambda_min) const;

  SurfacePoseConfig config_;
  Eigen::Quaterniond base_rotation_ = Eigen::Quaterniond::Identity();  // config_.camera_to_base's rotation
  // Points of the current window relative to its reference point, structure of arrays.
  std::vector<float> xs_, ys_, zs_;
  std::vector<std::uint8_t> quadrant_;
  std::vector<float> ray_u_;  // (u - cx) / fx per column, for the current intrinsics
  int last_window_px_ = 10;  // pixel radius of the last window: what estimate() prefetches
  int ray_width_ = 0;
  double ray_cx_ = 0.0, ray_fx_ = 0.0;  // image quadrant of each point around the window centre
};

}  // namespace bath
