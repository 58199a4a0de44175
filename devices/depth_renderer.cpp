#include "devices/depth_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bath {
namespace {
// std::ceil / std::floor to int without a library call on x86-64 before SSE4.1; the same values for
// every |x| < 1e9 (a pixel position; the clamp only keeps the conversion defined).
inline int ceilToInt(float x) {
  x = std::clamp(x, -1e9f, 1e9f);
  const int i = static_cast<int>(x);
  return i + (x > static_cast<float>(i) ? 1 : 0);
}
inline int floorToInt(float x) {
  x = std::clamp(x, -1e9f, 1e9f);
  const int i = static_cast<int>(x);
  return i - (x < static_cast<float>(i) ? 1 : 0);
}
}  // namespace

DepthRenderer::DepthRenderer(const Intrinsics& intrinsics) : intrinsics_(intrinsics) { clear(); }

void DepthRenderer::clear() {
  const std::size_t n = static_cast<std::size_t>(intrinsics_.width) * intrinsics_.height;
  depth_m_.assign(n, std::numeric_limits<float>::quiet_NaN());
  normals_.assign(n, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  labels_.clear();  // a scene without labels pays nothing for them
}

void DepthRenderer::draw(const TriangleMesh& mesh, const Eigen::Isometry3f& mesh_to_camera,
                         const std::vector<std::uint8_t>* triangle_labels) {
  const int width = intrinsics_.width;
  if (triangle_labels && triangle_labels->size() != mesh.triangles.size()) triangle_labels = nullptr;
  if (triangle_labels && labels_.empty()) labels_.assign(depth_m_.size(), 0);
  // Pixels an unlabelled mesh wins lose the label of what they hid, once any mesh was labelled.
  std::uint8_t* labels = labels_.empty() ? nullptr : labels_.data();
  const int height = intrinsics_.height;
  const float fx = static_cast<float>(intrinsics_.fx);
  const float fy = static_cast<float>(intrinsics_.fy);
  const float cx = static_cast<float>(intrinsics_.cx);
  const float cy = static_cast<float>(intrinsics_.cy);

  // Per vertex, once: the camera-frame point, its screen position and 1/z (the same expressions the
  // triangles used to evaluate three times each, so the same bits).
  const std::size_t nv = mesh.vertices.size();
  camera_vertices_.resize(nv);
  screen_.resize(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    const Eigen::Vector3f p = mesh_to_camera * mesh.vertices[i];
    camera_vertices_[i] = p;
    if (p.z() < kNear_m) {
      screen_[i] = {0.0f, 0.0f, 0.0f, false};
      continue;
    }
    screen_[i] = {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy, 1.0f / p.z(), true};
  }

  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    const ScreenVertex& s0 = screen_[static_cast<std::size_t>(tri[0])];
    const ScreenVertex& s1 = screen_[static_cast<std::size_t>(tri[1])];
    const ScreenVertex& s2 = screen_[static_cast<std::size_t>(tri[2])];
    if (!s0.in_front || !s1.in_front || !s2.in_front) continue;
    // Screen positions; pixel (u, v) has its centre at integer coordinates (as backProject assumes).
    const float u0 = s0.u, v0 = s0.v, u1 = s1.u, v1 = s1.v, u2 = s2.u, v2 = s2.v;
    const float signed_area = (u1 - u0) * (v2 - v0) - (u2 - u0) * (v1 - v0);
    if (std::abs(signed_area) < 1e-12f) continue;
    const int umin = std::max(0, ceilToInt(std::min({u0, u1, u2})));
    const int umax = std::min(width - 1, floorToInt(std::max({u0, u1, u2})));
    const int vmin = std::max(0, ceilToInt(std::min({v0, v1, v2})));
    const int vmax = std::min(height - 1, floorToInt(std::max({v0, v1, v2})));
    if (umin > umax || vmin > vmax) continue;  // covers no pixel centre
    const Eigen::Vector3f& p0 = camera_vertices_[static_cast<std::size_t>(tri[0])];
    const Eigen::Vector3f& p1 = camera_vertices_[static_cast<std::size_t>(tri[1])];
    const Eigen::Vector3f& p2 = camera_vertices_[static_cast<std::size_t>(tri[2])];
    Eigen::Vector3f normal = (p1 - p0).cross(p2 - p0);
    const float area = normal.norm();
    if (!(area > 0.0f)) continue;
    normal /= area;
    if (normal.dot(p0) > 0.0f) normal = -normal;  // face the camera

    const float inv_area = 1.0f / signed_area;
    // Barycentrics and 1/z are affine in (u, v) for a pinhole camera: step them along each row
    // instead of re-evaluating the edge functions per pixel.
    const float iz0 = s0.iz, iz1 = s1.iz, iz2 = s2.iz;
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
      std::uint8_t* label_row = labels ? labels + static_cast<std::size_t>(v) * width : nullptr;
      const std::uint8_t label = triangle_labels ? (*triangle_labels)[t] : std::uint8_t{0};
      // A tiny negative tolerance keeps shared edges watertight despite the stepping's rounding.
      constexpr float kEdgeTolerance = -1e-6f;
      for (int u = umin; u <= umax; ++u, w0 += dw0_du, w1 += dw1_du, iz += diz_du) {
        if (w0 < kEdgeTolerance || w1 < kEdgeTolerance || 1.0f - w0 - w1 < kEdgeTolerance) continue;
        const float z = 1.0f / iz;
        float& d = depth_row[u];
        if (!(z >= d)) {  // also true when d is NaN (empty)
          d = z;
          normal_row[u] = normal;
          if (label_row) label_row[u] = label;
        }
      }
    }
  }
}

}  // namespace bath
