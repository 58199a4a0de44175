#include "devices/robot_raster.h"

#include "engine/simd_lanes.h"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace bath {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

// One row span of a triangle into the z-buffer, the nearer depth winning (a NaN there loses). The
// inverse depth is affine in u along the row: iz(u) = iz_a * u + iz_b, so a pixel costs one
// multiply-add and one division.
void spanScalar(float* row, int ua, int ub, float iz_a, float iz_b) {
  for (int u = ua; u <= ub; ++u) {
    const float z = 1.0f / (iz_a * static_cast<float>(u) + iz_b);
    if (!(z >= row[u])) row[u] = z;
  }
}

#if defined(__x86_64__)
// The same, eight pixels per step (the same products and sums, so the same depths).
__attribute__((target("avx2,fma"))) void spanAvx2(float* row, int ua, int ub, float iz_a, float iz_b) {
  const __m256 lane = _mm256_setr_ps(0.f, 1.f, 2.f, 3.f, 4.f, 5.f, 6.f, 7.f);
  const __m256 a = _mm256_set1_ps(iz_a), b = _mm256_set1_ps(iz_b), one = _mm256_set1_ps(1.0f);
  int u = ua;
  for (; u + 8 <= ub + 1; u += 8) {
    const __m256 fu = _mm256_add_ps(_mm256_set1_ps(static_cast<float>(u)), lane);
    const __m256 z = _mm256_div_ps(one, _mm256_add_ps(_mm256_mul_ps(a, fu), b));
    const __m256 d = _mm256_loadu_ps(row + u);
    const __m256 nearer = _mm256_cmp_ps(z, d, _CMP_NGE_UQ);  // !(z >= d): true where d is NaN
    _mm256_storeu_ps(row + u, _mm256_blendv_ps(d, z, nearer));
  }
  spanScalar(row, u, ub, iz_a, iz_b);
}
#else
void spanAvx2(float* row, int ua, int ub, float iz_a, float iz_b) { spanScalar(row, ua, ub, iz_a, iz_b); }
#endif
constexpr int kSegments = 16;  // around a cylinder or a sphere
constexpr int kRings = 8;      // pole to pole on a sphere
constexpr float kNear_m = 0.05f;

// The unit circle and sphere the shapes are tessellated from, computed once.
struct UnitTables {
  std::array<double, kSegments + 1> cos_az{}, sin_az{};
  std::array<std::array<Eigen::Vector3d, kSegments + 1>, kRings + 1> sphere;
};

const UnitTables& unitTables() {
  static const UnitTables tables = [] {
    UnitTables u;
    for (int seg = 0; seg <= kSegments; ++seg) {
      const double az = 2.0 * std::numbers::pi * seg / kSegments;
      u.cos_az[static_cast<std::size_t>(seg)] = std::cos(az);
      u.sin_az[static_cast<std::size_t>(seg)] = std::sin(az);
    }
    for (int ring = 0; ring <= kRings; ++ring) {
      const double polar = std::numbers::pi * ring / kRings;
      for (int seg = 0; seg <= kSegments; ++seg)
        u.sphere[static_cast<std::size_t>(ring)][static_cast<std::size_t>(seg)] =
            Eigen::Vector3d(std::sin(polar) * u.cos_az[static_cast<std::size_t>(seg)],
                            std::sin(polar) * u.sin_az[static_cast<std::size_t>(seg)], std::cos(polar));
    }
    return u;
  }();
  return tables;
}

}  // namespace

RobotRaster::RobotRaster(const Intrinsics& intrinsics)
    : intrinsics_(intrinsics),
      depth_m_(static_cast<std::size_t>(std::max(0, intrinsics.width)) * static_cast<std::size_t>(std::max(0, intrinsics.height)), kNan),
      row_u0_(static_cast<std::size_t>(std::max(0, intrinsics.height)), std::max(0, intrinsics.width)),
      row_u1_(static_cast<std::size_t>(std::max(0, intrinsics.height)), -1) {}

void RobotRaster::addShape(const RobotShape& shape, const Eigen::Isometry3d& t, double pad) {
  // Every shape is convex, closed and centred on its origin, so the nearest surface along a ray is
  // always a face turned towards the camera: the others are dropped here (half the raster's work).
  const Eigen::Vector3d centre = t.translation();
  // A triangle of points already in the camera frame.
  auto triPlaced = [&](const Eigen::Vector3d& pa, const Eigen::Vector3d& pb, const Eigen::Vector3d& pc) {
    Eigen::Vector3d outward = (pb - pa).cross(pc - pa);
    if (outward.dot(pa - centre) < 0.0) outward = -outward;
    if (outward.dot(pa) >= 0.0) return;  // faces away from the camera at the origin
    vertices_.push_back(pa.cast<float>());
    vertices_.push_back(pb.cast<float>());
    vertices_.push_back(pc.cast<float>());
  };
  auto tri = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) { triPlaced(t * a, t * b, t * c); };
  switch (shape.kind) {
    case RobotShape::Kind::Box: {
      const Eigen::Vector3d h = 0.5 * shape.size + Eigen::Vector3d::Constant(pad);
      auto corner = [&](int i) {
        return Eigen::Vector3d((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
      };
      // Each face as two triangles, corners by bit (x = 1, y = 2, z = 4).
      constexpr int kFaces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
      for (const auto& f : kFaces) {
        tri(corner(f[0]), corner(f[1]), corner(f[2]));
        tri(corner(f[0]), corner(f[2]), corner(f[3]));
      }
      break;
    }
    case RobotShape::Kind::Cylinder: {
      const double r = shape.size.x() + pad, hz = 0.5 * shape.size.y() + pad;
      const UnitTables& u = unitTables();
      // The rims' points placed once (each is shared by four triangles).
      std::array<Eigen::Vector3d, kSegments + 1> lo, hi;
      for (int i = 0; i <= kSegments; ++i) {
        lo[static_cast<std::size_t>(i)] = t * Eigen::Vector3d(r * u.cos_az[static_cast<std::size_t>(i)], r * u.sin_az[static_cast<std::size_t>(i)], -hz);
        hi[static_cast<std::size_t>(i)] = t * Eigen::Vector3d(r * u.cos_az[static_cast<std::size_t>(i)], r * u.sin_az[static_cast<std::size_t>(i)], hz);
      }
      const Eigen::Vector3d bottom = t * Eigen::Vector3d(0.0, 0.0, -hz), top = t * Eigen::Vector3d(0.0, 0.0, hz);
      for (std::size_t i = 0; i < kSegments; ++i) {
        triPlaced(lo[i], lo[i + 1], hi[i + 1]);
        triPlaced(lo[i], hi[i + 1], hi[i]);
        triPlaced(bottom, lo[i], lo[i + 1]);
        triPlaced(top, hi[i], hi[i + 1]);
      }
      break;
    }
    case RobotShape::Kind::Sphere: {
      const double r = shape.size.x() + pad;
      const UnitTables& u = unitTables();
      std::array<std::array<Eigen::Vector3d, kSegments + 1>, kRings + 1> at;
      for (std::size_t ring = 0; ring <= kRings; ++ring)
        for (std::size_t seg = 0; seg <= kSegments; ++seg) at[ring][seg] = t * (r * u.sphere[ring][seg]);
      for (std::size_t ring = 0; ring < kRings; ++ring)
        for (std::size_t seg = 0; seg < kSegments; ++seg) {
          if (ring > 0) triPlaced(at[ring][seg], at[ring][seg + 1], at[ring + 1][seg + 1]);
          if (ring < kRings - 1) triPlaced(at[ring][seg], at[ring + 1][seg + 1], at[ring + 1][seg]);
        }
      break;
    }
  }
}

void RobotRaster::draw(const RobotModel& model, const RobotPosture& posture, double padding_a, double padding_c,
                       bool normals, double grow_per_m) {
  vertices_.clear();
  for (int l = 0; l < kRobotLinkCount; ++l) {
    const Eigen::Isometry3d& link = posture.link_in_camera[static_cast<std::size_t>(l)];
    for (const RobotShape& shape : model.links()[static_cast<std::size_t>(l)].shapes) {
      const Eigen::Isometry3d placed = link * shape.origin;
      const double z = std::max(0.0, placed.translation().z());
      addShape(shape, placed, std::max(0.0, padding_a * z * z + padding_c + grow_per_m * z));
    }
  }
  rasterise(normals);
}

void RobotRaster::rasterise(bool with_normals) {
  const int width = intrinsics_.width, height = intrinsics_.height;
  if (with_normals && normals_.size() != depth_m_.size())
    normals_.assign(depth_m_.size(), Eigen::Vector3f::Constant(kNan));
  // Clear what the previous draw touched, row by row.
  if (!rect_.empty())
    for (int v = rect_.v0; v <= rect_.v1; ++v) {
      const int a = row_u0_[static_cast<std::size_t>(v)], b = row_u1_[static_cast<std::size_t>(v)];
      if (b < a) continue;
      std::fill_n(depth_m_.begin() + static_cast<std::ptrdiff_t>(v) * width + a, b - a + 1, kNan);
      if (!normals_.empty())
        std::fill_n(normals_.begin() + static_cast<std::ptrdiff_t>(v) * width + a, b - a + 1, Eigen::Vector3f::Constant(kNan));
      row_u0_[static_cast<std::size_t>(v)] = width;
      row_u1_[static_cast<std::size_t>(v)] = -1;
    }
  rect_ = PixelRect{width, height, -1, -1};
  const float fx = static_cast<float>(intrinsics_.fx), fy = static_cast<float>(intrinsics_.fy);
  const float cx = static_cast<float>(intrinsics_.cx), cy = static_cast<float>(intrinsics_.cy);
  constexpr float kEps = 1e-6f;  // keeps shared edges watertight
#if defined(__x86_64__)
  const bool wide = simd::cpuHasAvx2Fma();
#else
  const bool wide = false;
#endif
  for (std::size_t t = 0; t + 2 < vertices_.size(); t += 3) {
    const Eigen::Vector3f& p0 = vertices_[t];
    const Eigen::Vector3f& p1 = vertices_[t + 1];
    const Eigen::Vector3f& p2 = vertices_[t + 2];
    if (!(p0.z() >= kNear_m && p1.z() >= kNear_m && p2.z() >= kNear_m)) continue;
    const float u0 = fx * p0.x() / p0.z() + cx, v0 = fy * p0.y() / p0.z() + cy;
    const float u1 = fx * p1.x() / p1.z() + cx, v1 = fy * p1.y() / p1.z() + cy;
    const float u2 = fx * p2.x() / p2.z() + cx, v2 = fy * p2.y() / p2.z() + cy;
    const float area = (u1 - u0) * (v2 - v0) - (u2 - u0) * (v1 - v0);
    if (!(std::abs(area) > 1e-9f)) continue;
    const int umin = std::max(0, static_cast<int>(std::ceil(std::min({u0, u1, u2}))));
    const int umax = std::min(width - 1, static_cast<int>(std::floor(std::max({u0, u1, u2}))));
    const int vmin = std::max(0, static_cast<int>(std::ceil(std::min({v0, v1, v2}))));
    const int vmax = std::min(height - 1, static_cast<int>(std::floor(std::max({v0, v1, v2}))));
    if (umin > umax || vmin > vmax) continue;
    Eigen::Vector3f normal = (p1 - p0).cross(p2 - p0);
    normal.normalize();
    if (normal.dot(p0) > 0.0f) normal = -normal;
    const float inv = 1.0f / area;
    const float iz0 = 1.0f / p0.z(), iz1 = 1.0f / p1.z(), iz2 = 1.0f / p2.z();
    // The barycentrics are affine in u along a row: w_i = a_i u + b_i. Each row is walked only over
    // the span where all three are non-negative (long thin triangles of a cylinder's side would
    // otherwise test their whole bounding box).
    const float a0 = (v1 - v2) * inv, a1 = (v2 - v0) * inv, a2 = -a0 - a1;
    for (int v = vmin; v <= vmax; ++v) {
      const float fv = static_cast<float>(v);
      const float b0 = (u1 * (v2 - fv) - u2 * (v1 - fv)) * inv;
      const float b1 = (u2 * (v0 - fv) - u0 * (v2 - fv)) * inv;
      const float b2 = 1.0f - b0 - b1;
      float lo = static_cast<float>(umin), hi = static_cast<float>(umax);
      bool empty = false;
      for (const auto& [a, b] : {std::pair{a0, b0}, std::pair{a1, b1}, std::pair{a2, b2}}) {
        if (a > 1e-12f) lo = std::max(lo, (-kEps - b) / a);
        else if (a < -1e-12f) hi = std::min(hi, (-kEps - b) / a);
        else if (b < -kEps) empty = true;
      }
      if (empty || !(lo <= hi)) continue;
      const int ua = std::max(umin, static_cast<int>(std::ceil(lo))), ub = std::min(umax, static_cast<int>(std::floor(hi)));
      if (ua > ub) continue;
      int& r0 = row_u0_[static_cast<std::size_t>(v)];
      int& r1 = row_u1_[static_cast<std::size_t>(v)];
      r0 = std::min(r0, ua);
      r1 = std::max(r1, ub);
      rect_.u0 = std::min(rect_.u0, ua);
      rect_.u1 = std::max(rect_.u1, ub);
      rect_.v0 = std::min(rect_.v0, v);
      rect_.v1 = std::max(rect_.v1, v);
      float* row = depth_m_.data() + static_cast<std::size_t>(v) * width;
      // iz = w0 iz0 + w1 iz1 + (1 - w0 - w1) iz2 with w_i = a_i u + b_i.
      const float iz_a = a0 * (iz0 - iz2) + a1 * (iz1 - iz2);
      const float iz_b = b0 * (iz0 - iz2) + b1 * (iz1 - iz2) + iz2;
      if (with_normals) {
        for (int u = ua; u <= ub; ++u) {
          const float z = 1.0f / (iz_a * static_cast<float>(u) + iz_b);
          if (!(z >= row[u])) {
            row[u] = z;
            normals_[static_cast<std::size_t>(v) * width + u] = normal;
          }
        }
      } else if (wide) {
        spanAvx2(row, ua, ub, iz_a, iz_b);
      } else {
        spanScalar(row, ua, ub, iz_a, iz_b);
      }
    }
  }
  if (rect_.u1 < rect_.u0) rect_ = PixelRect{};
}

}  // namespace bath
