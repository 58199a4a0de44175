// Helpers shared by the perception tests: hand-built depth frames, projection, per-axis orientation
// error of a tool frame and a small RANSAC plane fit for ground truth.
#pragma once

#include "engine/depth_frame.h"
#include "engine/pose.h"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace bath::test {

inline double deg(double rad) { return rad * 180.0 / std::numbers::pi; }

// A w x h frame at constant depth z (NaN = all holes), principal point at the centre, f = 365 px.
inline DepthFrame flatFrame(int w, int h, float z) {
  DepthFrame f;
  f.intrinsics = {w, h, 365.0, 365.0, w / 2.0, h / 2.0};
  f.depth_m.assign(static_cast<std::size_t>(w) * h, z);
  return f;
}

// Sets the inclusive pixel rectangle [u0,u1] x [v0,v1] to depth z (kNoReturn punches a hole).
inline void fillRect(DepthFrame* f, int u0, int v0, int u1, int v1, float z) {
  for (int v = v0; v <= v1; ++v)
    for (int u = u0; u <= u1; ++u) f->depth_m[static_cast<std::size_t>(v) * f->width() + u] = z;
}

// Like fillRect, but rounded across as a torso is: depth z in the middle column, bulge_m farther at
// the left and right edges (a parabola in u).
inline void fillRounded(DepthFrame* f, int u0, int v0, int u1, int v1, float z, float bulge_m) {
  const float centre = 0.5f * static_cast<float>(u0 + u1), half = 0.5f * static_cast<float>(u1 - u0);
  for (int v = v0; v <= v1; ++v)
    for (int u = u0; u <= u1; ++u) {
      const float x = (static_cast<float>(u) - centre) / half;
      f->depth_m[static_cast<std::size_t>(v) * f->width() + u] = z + bulge_m * x * x;
    }
}

// Image point of a 3-D point in the camera frame.
inline Eigen::Vector2d project(const Intrinsics& k, const Eigen::Vector3d& p) {
  return {k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy};
}

// Angle between two unit vectors, degrees.
inline double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return deg(std::atan2(a.cross(b).norm(), a.dot(b)));
}

// Roll, pitch, yaw error (absolute, degrees) of an estimated tool frame against the true one: the
// components of the rotation vector of R_true^T R_est, i.e. about the tool's x, y and z axes.
inline Eigen::Vector3d perAxisErrorDeg(const Eigen::Matrix3d& r_true, const Eigen::Matrix3d& r_est) {
  const Eigen::AngleAxisd aa(r_true.transpose() * r_est);
  return (aa.axis() * aa.angle()).cwiseAbs() * (180.0 / std::numbers::pi);
}

// The true tangent: the image direction lifted onto the true plane, as the estimator lifts it onto
// the fitted one, so the yaw error measures the fitted plane and nothing else.
inline Eigen::Vector3d liftDirection(const Intrinsics& k, const Eigen::Vector2d& pixel, const Eigen::Vector2d& dir,
                                     const Eigen::Vector3d& plane_point, const Eigen::Vector3d& plane_normal) {
  auto hit = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector3d ray((p.x() - k.cx) / k.fx, (p.y() - k.cy) / k.fy, 1.0);
    return Eigen::Vector3d(ray * (plane_normal.dot(plane_point) / plane_normal.dot(ray)));
  };
  return (hit(pixel + 4.0 * dir.normalized()) - hit(pixel)).normalized();
}

struct Plane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // towards the camera
  int inliers = 0;
};

// RANSAC on three-point samples, then a least-squares (PCA) refit on the inliers.
inline Plane ransacPlane(const std::vector<Eigen::Vector3d>& pts, double threshold_m, int iterations = 500) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, pts.size() - 1);
  Plane best;
  for (int it = 0; it < iterations; ++it) {
    const Eigen::Vector3d& a = pts[pick(rng)];
    const Eigen::Vector3d& b = pts[pick(rng)];
    const Eigen::Vector3d& c = pts[pick(rng)];
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-9) continue;
    n.normalize();
    int count = 0;
    for (const auto& p : pts) count += std::abs(n.dot(p - a)) < threshold_m ? 1 : 0;
    if (count > best.inliers) best = {a, n, count};
  }
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto& p : pts)
    if (std::abs(best.normal.dot(p - best.point)) < threshold_m) {
      mean += p;
      ++n;
    }
  mean /= n;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : pts)
    if (std::abs(best.normal.dot(p - best.point)) < threshold_m) cov += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov / n);
  Plane out{mean, solver.eigenvectors().col(0).normalized(), n};
  if (out.normal.dot(out.point) > 0.0) out.normal = -out.normal;
  return out;
}

}  // namespace bath::test
