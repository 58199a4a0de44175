// A z-buffer rasteriser of triangle meshes into a pinhole depth image, with the true surface
// normal of every pixel: the clean geometry the simulated camera adds sensor noise to.
#pragma once

#include "devices/triangle_mesh.h"
#include "engine/depth_frame.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace bath {

class DepthRenderer {
 public:
  explicit DepthRenderer(const Intrinsics& intrinsics);

  // Empties the z-buffer (every pixel sees nothing).
  void clear();
  // Draws a mesh placed in the camera frame by mesh_to_camera. Triangles reaching closer than
  // kNear_m are dropped; both sides of a triangle are drawn. With `triangle_labels` (one byte per
  // triangle) each pixel a triangle wins also takes its label; without, the pixels it wins get 0.
  void draw(const TriangleMesh& mesh, const Eigen::Isometry3f& mesh_to_camera,
            const std::vector<std::uint8_t>* triangle_labels = nullptr);

  const Intrinsics& intrinsics() const { return intrinsics_; }
  // Row-major depth along the optical axis in metres, NaN where nothing was hit.
  const std::vector<float>& depth_m() const { return depth_m_; }
  // Unit normal of the surface seen at each pixel, towards the camera; NaN where nothing was hit.
  const std::vector<Eigen::Vector3f>& normals() const { return normals_; }
  // Label of the triangle seen at each pixel (0 where nothing or an unlabelled mesh was hit); only
  // kept since the last clear() when a labelled mesh was drawn, else empty.
  const std::vector<std::uint8_t>& labels() const { return labels_; }

  static constexpr float kNear_m = 0.05f;

 private:
  Intrinsics intrinsics_;
  std::vector<float> depth_m_;
  std::vector<Eigen::Vector3f> normals_;
  std::vector<std::uint8_t> labels_;  // empty until a labelled mesh is drawn after clear()
  std::vector<Eigen::Vector3f> camera_vertices_;  // scratch, reused between draws
  struct ScreenVertex {
    float u, v, iz;  // pixel position and 1/z
    bool in_front;   // z >= kNear_m
  };
  std::vector<ScreenVertex> screen_;  // scratch: per vertex of the mesh being drawn
};

}  // namespace bath
