// An indexed triangle mesh in metres: what the simulated camera renders.
#pragma once

#include <Eigen/Core>

#include <limits>
#include <vector>

namespace bath {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;  // indices into vertices, any winding

  bool empty() const { return triangles.empty(); }
  Eigen::Vector3f minCorner() const {
    Eigen::Vector3f m = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
    for (const auto& v : vertices) m = m.cwiseMin(v);
    return m;
  }
  Eigen::Vector3f maxCorner() const {
    Eigen::Vector3f m = Eigen::Vector3f::Constant(-std::numeric_limits<float>::infinity());
    for (const auto& v : vertices) m = m.cwiseMax(v);
    return m;
  }
  // Appends another mesh (indices shifted).
  void append(const TriangleMesh& other) {
    const int base = static_cast<int>(vertices.size());
    vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
    for (const auto& t : other.triangles) triangles.push_back(t + Eigen::Vector3i::Constant(base));
  }
};

// The closed mesh of an axis-aligned box centred on the origin.
TriangleMesh makeBoxMesh(const Eigen::Vector3f& half_extents_m);
// A rectangle in the plane z = 0 centred on the origin (two triangles).
TriangleMesh makeQuadMesh(float half_width_m, float half_height_m);

}  // namespace bath
