#include "devices/depth_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bath {

DepthRenderer::DepthRenderer(const Intrinsics& intrinsics) : intrinsics_(intrinsics) { clear(); }

void DepthRenderer::clear() {
  const std::size_t n = static_cast<std::size_t>(intrinsics_.width) * intrinsics_.height;
  depth_m_.assign(n, std::numeric_limits<float>::quiet_NaN());
  normals_.assign(n, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
}

void DepthRenderer::draw(const TriangleMesh& mesh, const Eigen::Isometry3f& mesh_to_camera) {
  const int width = intrinsics_.width;
  const int height = intrinsics_.height;
  const float fx = static_cast<float>(intrinsics_.fx);
  const float fy = static_cast<float>(intrinsics_.fy);
  const float cx = static_cast<float>(intrinsics_.cx);
  const float cy = static_cast<float>(intrinsics_.cy);

  camera_vertices_.resize(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) camera_vertices_[i] = mesh_to_camera * mesh.vertices[i];

  for (const auto& tri : mesh.triangles) {
    const Eigen::Vector3f& p0 = camera_vertices_[static_cast<std::size_t>(tri[0])];
    const Eigen::Vector3f& p1 = camera_vertices_[static_cast<std::size_t>(tri[1])];
    const Eigen::Vector3f& p2 = camera_vertices_[static_cast<std::size_t>(tri[2])];
    if (p0.z() < kNear_m || p1.z() < kNear_m || p2.z() < kNear_m) continue;
    Eigen::Vector3f normal = (p1 - p0).cross(p2 - p0);
    const float area = normal.norm();
    if (!(area > 0.0f)) continue;
    normal /= area;
    if (normal.dot(p0) > 0.0f) normal = -normal;  // face the camera

    // Screen positions; pixel (u, v) has its centre at integer coordinates (as backProject assumes).
    const float u0 = fx * p0.x() / p0.z() + cx, v0 = fy * p0.y() / p0.z() + cy;
    const float u1 = fx * p1.x() / p1.z() + cx, v1 = fy * p1.y() / p1.z() + cy;
    const float u2 = fx * p2.x() / p2.z() + cx, v2 = fy * p2.y() / p2.z() + cy;
    const float signed_area = (u1 - u0) * (v2 - v0) - (u2 - u0) * (v1 - v0);
    if (std::abs(signed_area) < 1e-12f) continue;
    const int umin = std::max(0, static_cast<int>(std::ceil(std::min({u0, u1, u2}))));
    const int umax = std::min(width - 1, static_cast<int>(std::floor(std::max({u0, u1, u2}))));
    const int vmin = std::max(0, static_cast<int>(std::ceil(std::min({v0, v1, v2}))));
    const int vmax = std::min(height - 1, static_cast<int>(std::floor(std::max({v0, v1, v2}))));
    if (umin > umax || vmin > vmax) continue;
    const float inv_area = 1.0f / signed_area;
    // Barycentrics and 1/z are affine in (u, v) for a pinhole camera: step them along each row
    // instead of re-evaluating the edge functions per pixel.
    const float iz0 = 1.0f / p0.z(), iz1 = 1.0f / p1.z(), iz2 = 1.0f / p2.z();
    const float dw0_du = (v1 - v2) * inv_area, dw1_du = (v2 - v0) * inv_area;
    const float diz_du = dw0_du * (iz0 - iz2) + dw1_du * (iz1 - iz2);
    for (int v = vmin; v <= vmax; ++v) {
      const float fv = static_cast<float>(v);
      const float fu = static_cast<float>(umin);
      float w0 = ((u1 - fu) * (v2 - fv) - (u2 - fu) * (v1 - fv)) * inv_area;
      float w1 = ((u2 - fu) * (v0 - fv) - (u0 - fu) * (v2 - fv)) * inv_area;
      float iz = iz2 + w0 * (iz0 - iz2) + w1 * (iz1 - iz2);
      float* depth_row = depth_m_.data() + static_cast<std::size_t>(v) * width;
      Eigen::Vector3f* normal_row = normals_.data() + static_cast<std::size_t>(v) * width;
      // A tiny negative tolerance keeps shared edges watertight despite the stepping's rounding.
      constexpr float kEdgeTolerance = -1e-6f;
      for (int u = umin; u <= umax; ++u, w0 += dw0_du, w1 += dw1_du, iz += diz_du) {
        if (w0 < kEdgeTolerance || w1 < kEdgeTolerance || 1.0f - w0 - w1 < kEdgeTolerance) continue;
        const float z = 1.0f / iz;
        float& d = depth_row[u];
        if (!(z >= d)) {  // also true when d is NaN (empty)
          d = z;
          normal_row[u] = normal;
        }
      }
    }
  }
}

}  // namespace bath
