#include "engine/surface_pose.h"

#include "engine/simd_lanes.h"

#include <Eigen/Eigenvalues>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

namespace bath {
namespace {

SurfacePose invalid(SurfacePose pose, PoseStatus status, const char* reason) {
  pose.status = status;
  pose.reason = reason;
  return pose;
}

#if defined(__x86_64__)
// The median's rank counts with AVX2, transposed: eight candidates at a time are compared with every
// value, so there is no horizontal sum per candidate. Returns the first candidate block's element of
// median rank; all elements of that rank are equal, so it is the value the portable loop returns.
__attribute__((target("avx2"))) float medianByRankAvx2(const float* values, int n) {
  const int half = n / 2;
  const __m256i vhalf = _mm256_set1_epi32(half);
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (int c = 0; c < n; c += 8) {
    const __m256 cand = _mm256_loadu_ps(values + c);
    __m256i less = _mm256_setzero_si256(), less_equal = _mm256_setzero_si256();
    for (int j = 0; j < n; ++j) {
      const __m256 vj = _mm256_set1_ps(values[j]);
      less = _mm256_sub_epi32(less, _mm256_castps_si256(_mm256_cmp_ps(vj, cand, _CMP_LT_OQ)));
      less_equal = _mm256_sub_epi32(less_equal, _mm256_castps_si256(_mm256_cmp_ps(vj, cand, _CMP_LE_OQ)));
    }
    // l <= half < le, on candidates that are values (not the padding past n).
    const __m256i ok = _mm256_andnot_si256(_mm256_cmpgt_epi32(less, vhalf),
                                           _mm256_and_si256(_mm256_cmpgt_epi32(less_equal, vhalf),
                                                            _mm256_cmpgt_epi32(_mm256_set1_epi32(n - c), lane)));
    const unsigned bits = static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(ok)));
    if (bits != 0) return values[c + std::countr_zero(bits)];
  }
  return values[half];  // not reached: some element has the median rank
}
#endif

// Median of the valid depths in a (2k+1)^2 patch: the window's reference depth. A median, not the
// centre pixel, so a single noisy or flying pixel cannot move the whole window.
float patchMedianDepth(const DepthFrame& frame, const Segmentation* region, int pu, int pv, int k, bool wide) {
  // k <= 4; padded with +inf to whole groups of eight so the rank counts below need no tail.
  alignas(32) std::array<float, 88> values;
  int n = 0;
  const int w = frame.width(), h = frame.height();
  for (int v = std::max(0, pv - k); v <= std::min(h - 1, pv + k); ++v) {
    const float* drow = frame.depth_m.data() + static_cast<std::size_t>(v) * w;
    const std::uint8_t* mrow = region ? region->mask.data() + static_cast<std::size_t>(v) * w : nullptr;
    for (int u = std::max(0, pu - k); u <= std::min(w - 1, pu + k); ++u) {
      const float z = drow[u];
      values[static_cast<std::size_t>(n)] = z;
      n += (!mrow || mrow[u] != 0) && z > 0.0f && z < std::numeric_limits<float>::infinity() ? 1 : 0;
    }
  }
  if (n == 0) return std::numeric_limits<float>::quiet_NaN();
  const int padded = (n + 7) / 8 * 8;
  for (int i = n; i < padded; ++i) values[static_cast<std::size_t>(i)] = std::numeric_limits<float>::infinity();
#if defined(__x86_64__)
  if (wide) return medianByRankAvx2(values.data(), n);
#else
  (void)wide;
#endif
  // Median by rank counting: branch-free comparisons instead of a selection whose branches the
  // predictor cannot learn (noisy depths); ties, common in quantised depth, are handled by counting
  // both "less" and "less or equal".
  const int half = n / 2;
  for (int i = 0; i < n; ++i) {
    const simd::FV vi = simd::splat(values[static_cast<std::size_t>(i)]);
    simd::IV less = simd::splatI(0), less_equal = simd::splatI(0);
    for (int j = 0; j < padded; j += simd::kLanes) {
      const simd::FV vj = simd::load(values.data() + j);
      less -= vj < vi;
      less_equal -= vj <= vi;
    }
    const std::int64_t l = simd::sumI(less), le = simd::sumI(less_equal);
    if (l <= half && half < le) return values[static_cast<std::size_t>(i)];
  }
  return values[static_cast<std::size_t>(half)];  // not reached: some element has the median rank
}

// Where the camera ray through (u, v) meets the plane through `m` with normal `n`; false at grazing
// incidence, where the intersection is ill-conditioned.
bool rayPlane(const Intrinsics& k, double u, double v, const Eigen::Vector3d& m, const Eigen::Vector3d& n,
              Eigen::Vector3d* out) {
  const Eigen::Vector3d ray((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
  const double denom = n.dot(ray);
  if (std::abs(denom) < 0.2 * ray.norm()) return false;
  *out = ray * (n.dot(m) / denom);
  return true;
}

// Smallest eigenvalue and its unit eigenvector (the plane normal, either sign) of a covariance.
// Power iteration on the adjugate, whose eigenvectors are those of C with eigenvalues l2*l3 >= l1*l3
// >= l1*l2: the normal dominates by l2/l1, in the hundreds for a surface patch, so a few 3x3
// products converge with no trigonometry (Eigen's closed-form solver spends most of its time in
// acos/atan2/sincos). The iteration runs on the adjugate's square, which the normal dominates by
// (l2/l1)^2: its largest column is already two steps in, and one or two more settle the direction.
// A set whose two smallest eigenvalues are close (a line, a thin strip) does not converge quickly
// and goes to the closed-form solver.
void smallestEigen(const Eigen::Matrix3d& c, Eigen::Vector3d* normal, double* lambda_min) {
  Eigen::Matrix3d adj;
  adj(0, 0) = c(1, 1) * c(2, 2) - c(1, 2) * c(1, 2);
  adj(0, 1) = c(0, 2) * c(1, 2) - c(0, 1) * c(2, 2);
  adj(0, 2) = c(0, 1) * c(1, 2) - c(0, 2) * c(1, 1);
  adj(1, 1) = c(0, 0) * c(2, 2) - c(0, 2) * c(0, 2);
  adj(1, 2) = c(0, 1) * c(0, 2) - c(0, 0) * c(1, 2);
  adj(2, 2) = c(0, 0) * c(1, 1) - c(0, 1) * c(0, 1);
  adj(1, 0) = adj(0, 1);
  adj(2, 0) = adj(0, 2);
  adj(2, 1) = adj(1, 2);
  // Scaled first so that the square of a covariance of centimetre-sized windows (entries ~1e-8)
  // stays far from underflow.
  const double scale = adj.cwiseAbs().maxCoeff();
  if (scale > 0.0 && std::isfinite(scale)) {
    const Eigen::Matrix3d a = adj / scale;
    const Eigen::Matrix3d a2 = a * a;  // symmetric, like a
    Eigen::Index start = 0;
    const double start_norm2 = a2.colwise().squaredNorm().maxCoeff(&start);
    if (start_norm2 > 0.0 && std::isfinite(start_norm2)) {
      Eigen::Vector3d x = a2.col(start) / std::sqrt(start_norm2);
      for (int it = 0; it < 6; ++it) {
        Eigen::Vector3d y = a2 * x;
        const double ny = y.norm();
        if (!(ny > 0.0) || !std::isfinite(ny)) break;
        y /= ny;
        const double change2 = (y - x).squaredNorm();
        x = y;
        if (change2 < 1e-12) {  // direction settled to 1e-6 rad (0.00006 deg)
          *normal = x;
          *lambda_min = std::max(0.0, x.dot(c * x));
          return;
        }
      }
    }
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(c);
  *normal = solver.eigenvectors().col(0).normalized();
  *lambda_min = std::max(0.0, solver.eigenvalues()(0));
}

// Columns of row v that a window ball can reach: the disk of radius span_px around (pu, pv), cut to
// [u0, u1]. False when the row is outside the disk.
bool rowSpanOf(double span_px, int pu, int pv, int u0, int u1, int v, int* ua, int* ub) {
  const double dv = v - pv;
  const double h2 = span_px * span_px - dv * dv;
  if (h2 < 0.0) return false;
  const int half = static_cast<int>(std::ceil(std::sqrt(h2)));
  *ua = std::max(u0, pu - half);
  *ub = std::min(u1, pu + half);
  return *ua <= *ub;
}

// A window over a region whose edge pixels are already masked out (the path fitter's case).
struct MaskedWindow {
  const float* depth;
  const std::uint8_t* mask;
  const float* ray_u;
  int width;
  int u0, u1, v0, v1, pu, pv, row_step;
  double span_px;
  float rx, ry, rz, r2, cy, inv_fy;
};

#if defined(__x86_64__)
// The masked window's sums (n, x, y, z, xx, xy, xz, yy, yz, zz) eight pixels per step with AVX2 and
// FMA; the same sums as the portable four-lane loop up to float rounding. Called only when the CPU
// has both (see hasAvx2Fma()), so the binary still runs on any x86-64.
__attribute__((target("avx2,fma"))) void maskedWindowSumsAvx2(const MaskedWindow& w, double* out) {
  const __m256 rx = _mm256_set1_ps(w.rx), ry = _mm256_set1_ps(w.ry), rz = _mm256_set1_ps(w.rz);
  const __m256 r2 = _mm256_set1_ps(w.r2), one = _mm256_set1_ps(1.0f);
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7), zero_i = _mm256_setzero_si256();
  __m256 n = _mm256_setzero_ps(), sx = n, sy = n, sz = n, sxx = n, sxy = n, sxz = n, syy = n, syz = n, szz = n;
  double tail[10] = {};
  const int v_first = w.v0 + ((w.pv - w.v0) % w.row_step);
  // The rows' half-spans eight rows at a time: one vector square root instead of a scalar one per
  // row, whose latency each row's loop would otherwise wait for. A half-span in float may come out
  // one pixel short of the double one at an exact integer; span_px already holds a pixel of margin.
  const __m256 span2 = _mm256_set1_ps(static_cast<float>(w.span_px * w.span_px));
  const __m256 row_lane = _mm256_mul_ps(_mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7), _mm256_set1_ps(static_cast<float>(w.row_step)));
  for (int v8 = v_first; v8 <= w.v1; v8 += 8 * w.row_step) {
    const __m256 dv = _mm256_add_ps(_mm256_set1_ps(static_cast<float>(v8 - w.pv)), row_lane);
    const __m256 h2 = _mm256_fnmadd_ps(dv, dv, span2);
    alignas(32) std::int32_t halves[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(halves),
                       _mm256_cvtps_epi32(_mm256_min_ps(_mm256_ceil_ps(_mm256_sqrt_ps(_mm256_max_ps(h2, _mm256_setzero_ps()))),
                                                         _mm256_set1_ps(1e6f))));  // a fixed window's span is 1e9
    const unsigned inside = static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(h2, _mm256_setzero_ps(), _CMP_GE_OQ)));
    for (int r = 0; r < 8; ++r) {
      const int v = v8 + r * w.row_step;
      if (v > w.v1) break;
      if (!(inside >> r & 1u)) continue;
      const int ua = std::max(w.u0, w.pu - halves[r]);
      const int ub = std::min(w.u1, w.pu + halves[r]);
      if (ua > ub) continue;
      const float* drow = w.depth + static_cast<std::size_t>(v) * w.width;
      const std::uint8_t* mrow = w.mask + static_cast<std::size_t>(v) * w.width;
      const float ray_v = (static_cast<float>(v) - w.cy) * w.inv_fy;
      const __m256 vrv = _mm256_set1_ps(ray_v);
      const __m256i end = _mm256_set1_epi32(ub + 1);
      int u = ua;
      for (; u <= ub && u + 8 <= w.width; u += 8) {
        const __m256 z = _mm256_loadu_ps(drow + u);
        std::int64_t bytes;
        std::memcpy(&bytes, mrow + u, sizeof bytes);
        const __m256i m = _mm256_cvtepu8_epi32(_mm_cvtsi64_si128(bytes));
        // Only the row's last step reaches past its span and needs the lanes' columns tested.
        const __m256i in = u + 7 <= ub ? _mm256_cmpgt_epi32(m, zero_i)
                                       : _mm256_and_si256(_mm256_cmpgt_epi32(end, _mm256_add_epi32(_mm256_set1_epi32(u), lane)),
                                                          _mm256_cmpgt_epi32(m, zero_i));
        const __m256 dx = _mm256_fmsub_ps(_mm256_loadu_ps(w.ray_u + u), z, rx);
        const __m256 dy = _mm256_fmsub_ps(vrv, z, ry);
        const __m256 dz = _mm256_sub_ps(z, rz);
        const __m256 d2 = _mm256_fmadd_ps(dx, dx, _mm256_fmadd_ps(dy, dy, _mm256_mul_ps(dz, dz)));
        // Lanes off the row span, off the mask or outside the ball are zeroed (NaN included).
        const __m256 ok = _mm256_and_ps(_mm256_castsi256_ps(in), _mm256_cmp_ps(d2, r2, _CMP_LE_OQ));
        const __m256 mx = _mm256_and_ps(ok, dx), my = _mm256_and_ps(ok, dy), mz = _mm256_and_ps(ok, dz);
        n = _mm256_add_ps(n, _mm256_and_ps(ok, one));
        sx = _mm256_add_ps(sx, mx);
        sy = _mm256_add_ps(sy, my);
        sz = _mm256_add_ps(sz, mz);
        sxx = _mm256_fmadd_ps(mx, mx, sxx);
        sxy = _mm256_fmadd_ps(mx, my, sxy);
        sxz = _mm256_fmadd_ps(mx, mz, sxz);
        syy = _mm256_fmadd_ps(my, my, syy);
        syz = _mm256_fmadd_ps(my, mz, syz);
        szz = _mm256_fmadd_ps(mz, mz, szz);
      }
      for (; u <= ub; ++u) {
        if (mrow[u] == 0) continue;
        const float z = drow[u];
        const float dx = w.ray_u[u] * z - w.rx, dy = ray_v * z - w.ry, dz = z - w.rz;
        if (!(dx * dx + dy * dy + dz * dz <= w.r2)) continue;
        const double p[10] = {1.0, dx, dy, dz, dx * dx, dx * dy, dx * dz, dy * dy, dy * dz, dz * dz};
        for (int i = 0; i < 10; ++i) tail[i] += p[i];
      }
    }
  }
  // Lanes folded in float to four, then summed in double: ten short chains the core runs side by
  // side, not ten serial runs of eight additions.
  const __m256 sums[10] = {n, sx, sy, sz, sxx, sxy, sxz, syy, syz, szz};
  for (int i = 0; i < 10; ++i) {
    const __m256d d4 = _mm256_cvtps_pd(_mm_add_ps(_mm256_castps256_ps128(sums[i]), _mm256_extractf128_ps(sums[i], 1)));
    const __m128d d2 = _mm_add_pd(_mm256_castpd256_pd128(d4), _mm256_extractf128_pd(d4, 1));
    out[i] = tail[i] + _mm_cvtsd_f64(_mm_add_sd(d2, _mm_unpackhi_pd(d2, d2)));
  }
}

// maskEdges() for one row, eight pixels per step from u while the right neighbours stay in the row
// and the step inside u_max; returns where the portable loop goes on. The same comparisons as the
// four-lane loop, so the same mask.
__attribute__((target("avx2,fma"))) int edgeRowAvx2(const float* drow, const float* up, const float* down,
                                                   const std::uint8_t* in, std::uint8_t* out, int u, int u_max,
                                                   int width, float edge_step) {
  const __m256 edge = _mm256_set1_ps(edge_step);
  const __m256 sign = _mm256_set1_ps(-0.0f);
  for (; u + 8 < width && u + 7 <= u_max; u += 8) {
    const __m256 z = _mm256_loadu_ps(drow + u);
    const __m256 step = _mm256_mul_ps(edge, z);
    // |neighbour - z| <= step; NaN fails.
#define BATH_NEAR(p) _mm256_cmp_ps(_mm256_andnot_ps(sign, _mm256_sub_ps(_mm256_loadu_ps(p), z)), step, _CMP_LE_OQ)
    std::int64_t region_bytes;
    std::memcpy(&region_bytes, in + u, sizeof region_bytes);
    const __m256i in_region = _mm256_cmpgt_epi32(_mm256_cvtepu8_epi32(_mm_cvtsi64_si128(region_bytes)),
                                                 _mm256_setzero_si256());
    const __m256 ok = _mm256_and_ps(_mm256_and_ps(_mm256_and_ps(BATH_NEAR(drow + u - 1), BATH_NEAR(drow + u + 1)),
                                                  _mm256_and_ps(BATH_NEAR(up + u), BATH_NEAR(down + u))),
                                    _mm256_castsi256_ps(in_region));
#undef BATH_NEAR
    const std::uint64_t bytes = simd::bitsToBytes(static_cast<unsigned>(_mm256_movemask_ps(ok)));
    std::memcpy(out + u, &bytes, sizeof bytes);
  }
  return u;
}
#endif

}  // namespace

SurfacePoseEstimator::SurfacePoseEstimator(SurfacePoseConfig config) { setConfig(config); }

double SurfacePoseEstimator::windowRadius(const DepthFrame& frame, double z_m) const {
  const double step_m = static_cast<double>(frame.depth_step_per_m2) * z_m * z_m;
  if (!(step_m > 0.0)) return config_.window_radius_m;
  const double cap = std::max(config_.window_radius_m, config_.max_resolution_radius_m);
  return std::clamp(config_.min_radius_in_depth_steps * step_m, config_.window_radius_m, cap);
}

void SurfacePoseEstimator::setConfig(const SurfacePoseConfig& config) {
  config_ = config;
  base_rotation_ = Eigen::Quaterniond(config_.camera_to_base.linear());
  config_.max_window_px = std::clamp(config_.max_window_px, 1, 200);
  const auto side = static_cast<std::size_t>(2 * config_.max_window_px + 1);
  xs_.resize(side * side);
  ys_.resize(side * side);
  zs_.resize(side * side);
  quadrant_.resize(side * side);
}

void SurfacePoseEstimator::fitPlane(int n, Eigen::Vector3d* mean, Eigen::Vector3d* normal, double* lambda_min) const {
  // Single pass of sums: the points are already relative to the window's reference point, a few
  // centimetres at most, so float sums lose nothing that matters and the loop vectorises.
  float sx = 0, sy = 0, sz = 0, sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;
  const float* x = xs_.data();
  const float* y = ys_.data();
  const float* z = zs_.data();
  for (int i = 0; i < n; ++i) {
    sx += x[i];
    sy += y[i];
    sz += z[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
    sxz += x[i] * z[i];
    syy += y[i] * y[i];
    syz += y[i] * z[i];
    szz += z[i] * z[i];
  }
  const double inv = 1.0 / n;
  const Eigen::Vector3d m(sx * inv, sy * inv, sz * inv);
  Eigen::Matrix3d c;
  c(0, 0) = sxx * inv - m.x() * m.x();
  c(0, 1) = sxy * inv - m.x() * m.y();
  c(0, 2) = sxz * inv - m.x() * m.z();
  c(1, 1) = syy * inv - m.y() * m.y();
  c(1, 2) = syz * inv - m.y() * m.z();
  c(2, 2) = szz * inv - m.z() * m.z();
  c(1, 0) = c(0, 1);
  c(2, 0) = c(0, 2);
  c(2, 1) = c(1, 2);
  *mean = m;
  smallestEigen(c, normal, lambda_min);
}

// Sums of a point set for its mean and covariance.
struct SurfacePoseEstimator::Moments {
  double n = 0, x = 0, y = 0, z = 0, xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  void add(const Moments& o) {
    n += o.n; x += o.x; y += o.y; z += o.z;
    xx += o.xx; xy += o.xy; xz += o.xz; yy += o.yy; yz += o.yz; zz += o.zz;
  }
  // Plane through the set; false when it has too few points to define one.
  bool plane(Eigen::Vector3d* mean, Eigen::Vector3d* normal, double* lambda_min) const {
    if (n < 6) return false;
    const Eigen::Vector3d m(x / n, y / n, z / n);
    Eigen::Matrix3d c;
    c << xx / n - m.x() * m.x(), xy / n - m.x() * m.y(), xz / n - m.x() * m.z(),
         xy / n - m.x() * m.y(), yy / n - m.y() * m.y(), yz / n - m.y() * m.z(),
         xz / n - m.x() * m.z(), yz / n - m.y() * m.z(), zz / n - m.z() * m.z();
    *mean = m;
    smallestEigen(c, normal, lambda_min);
    return normal->allFinite();
  }
};


struct SurfacePoseEstimator::WindowGeometry {
  int u0, u1, v0, v1;  // inclusive pixel bounds
  int pu, pv;          // centre pixel
  float rx, ry, rz;    // reference point (camera frame)
  float r2;            // squared ball radius
  float edge_step;     // edge test: fraction of the depth
  double span_px;      // image radius the ball can reach (its near side projects largest)
  int row_step;        // rows sampled by the fast path: every row_step-th, through the centre row

  // Columns of row v that the ball can reach: the disk of radius span_px around the centre, cut to
  // the window. False when the row is outside the disk.
  bool rowSpan(int v, int* ua, int* ub) const { return rowSpanOf(span_px, pu, pv, u0, u1, v, ua, ub); }
};

void SurfacePoseEstimator::robustRestart(int n, Eigen::Vector3d* mean, Eigen::Vector3d* normal,
                                         double* lambda_min) const {
  std::array<Moments, 4> q{};
  for (int i = 0; i < n; ++i) {
    Moments& m = q[quadrant_[static_cast<std::size_t>(i)]];
    const double x = xs_[static_cast<std::size_t>(i)], y = ys_[static_cast<std::size_t>(i)], z = zs_[static_cast<std::size_t>(i)];
    m.n += 1; m.x += x; m.y += y; m.z += z;
    m.xx += x * x; m.xy += x * y; m.xz += x * z; m.yy += y * y; m.yz += y * z; m.zz += z * z;
  }
  // Quadrants 0..3 are (u<0,v<0), (u>=0,v<0), (u<0,v>=0), (u>=0,v>=0) around the centre. A crease
  // leaves at least one half wholly on one face, a corner at least one quadrant.
  constexpr std::array<std::array<int, 2>, 8> kCandidates{{{0, -1}, {1, -1}, {2, -1}, {3, -1},
                                                           {0, 1}, {2, 3}, {0, 2}, {1, 3}}};
  struct Candidate { Eigen::Vector3d mean, normal; double lambda; };
  std::array<Candidate, kCandidates.size()> planes{};
  std::array<bool, kCandidates.size()> ok{};
  double best_sigma = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < kCandidates.size(); ++c) {
    Moments m = q[static_cast<std::size_t>(kCandidates[c][0])];
    if (kCandidates[c][1] >= 0) m.add(q[static_cast<std::size_t>(kCandidates[c][1])]);
    ok[c] = m.n >= 0.15 * n && m.plane(&planes[c].mean, &planes[c].normal, &planes[c].lambda);
    if (ok[c]) best_sigma = std::min(best_sigma, std::sqrt(planes[c].lambda));
  }
  if (!std::isfinite(best_sigma)) return;
  // One threshold for all candidates, set by the cleanest, so they compete on equal terms.
  const double tau = std::max(3.0 * best_sigma, config_.trim_floor_m);
  int best_count = -1;
  for (std::size_t c = 0; c < kCandidates.size(); ++c) {
    if (!ok[c]) continue;
    const Eigen::Vector3f nf = planes[c].normal.cast<float>();
    const float offset = static_cast<float>(planes[c].normal.dot(planes[c].mean));
    const float tau_f = static_cast<float>(tau);
    int count = 0;
    for (int i = 0; i < n; ++i) {
      const float d = nf.x() * xs_[static_cast<std::size_t>(i)] + nf.y() * ys_[static_cast<std::size_t>(i)] +
                      nf.z() * zs_[static_cast<std::size_t>(i)] - offset;
      count += std::abs(d) <= tau_f ? 1 : 0;
    }
    if (count > best_count) {
      best_count = count;
      *mean = planes[c].mean;
      *normal = planes[c].normal;
      *lambda_min = planes[c].lambda;
    }
  }
}

template <bool kTestEdges>
SurfacePoseEstimator::Moments SurfacePoseEstimator::windowMoments(const DepthFrame& frame, const Segmentation* region,
                                            const WindowGeometry& g) const {
  using namespace simd;
  const Intrinsics& k = frame.intrinsics;
  const float inv_fy = static_cast<float>(1.0 / k.fy);
  const float cy = static_cast<float>(k.cy);
  const float* depth = frame.depth_m.data();
  const float* ray_u = ray_u_.data();
#if defined(__x86_64__)
  if (!kTestEdges && region && config_.use_avx2 && simd::cpuHasAvx2Fma()) {
    const MaskedWindow w{depth, region->mask.data(), ray_u, k.width, g.u0, g.u1, g.v0, g.v1, g.pu, g.pv,
                         g.row_step, g.span_px, g.rx, g.ry, g.rz, g.r2, cy, inv_fy};
    double s[10];
    maskedWindowSumsAvx2(w, s);
    Moments m;
    m.n = s[0]; m.x = s[1]; m.y = s[2]; m.z = s[3];
    m.xx = s[4]; m.xy = s[5]; m.xz = s[6]; m.yy = s[7]; m.yz = s[8]; m.zz = s[9];
    return m;
  }
#endif
  const FV rx = splat(g.rx), ry = splat(g.ry), rz = splat(g.rz), r2 = splat(g.r2), edge = splat(g.edge_step);
  const FV zero = splat(0.0f);
  // Per-lane partial sums (see simd_lanes.h); folded into doubles once per window.
  FV n8 = zero, x8 = zero, y8 = zero, z8 = zero, xx8 = zero, xy8 = zero, xz8 = zero, yy8 = zero, yz8 = zero, zz8 = zero;
  Moments tail;
  auto scalarPixel = [&](int u, const float* drow, const float* up, const float* down, const std::uint8_t* mrow,
                         float ray_v) {
    if (mrow && mrow[u] == 0) return;
    const float z = drow[u];
    const float dx = ray_u[u] * z - g.rx, dy = ray_v * z - g.ry, dz = z - g.rz;
    const float step = g.edge_step * z;
    const int ul = std::max(u - 1, 0), ur = std::min(u + 1, k.width - 1);
    const bool smooth = !kTestEdges || (std::abs(drow[ul] - z) <= step && std::abs(drow[ur] - z) <= step &&
                                        std::abs(up[u] - z) <= step && std::abs(down[u] - z) <= step);
    if (!smooth || !(dx * dx + dy * dy + dz * dz <= g.r2)) return;
    tail.n += 1; tail.x += dx; tail.y += dy; tail.z += dz;
    tail.xx += dx * dx; tail.xy += dx * dy; tail.xz += dx * dz; tail.yy += dy * dy; tail.yz += dy * dz; tail.zz += dz * dz;
  };
  const int v_first = g.v0 + ((g.pv - g.v0) % g.row_step);
  for (int v = v_first; v <= g.v1; v += g.row_step) {
    int ua = 0, ub = -1;
    if (!g.rowSpan(v, &ua, &ub)) continue;
    const float* drow = depth + static_cast<std::size_t>(v) * k.width;
    const float* up = depth + static_cast<std::size_t>(std::max(v - 1, 0)) * k.width;
    const float* down = depth + static_cast<std::size_t>(std::min(v + 1, k.height - 1)) * k.width;
    const std::uint8_t* mrow = region ? region->mask.data() + static_cast<std::size_t>(v) * k.width : nullptr;
    const float ray_v_s = (static_cast<float>(v) - cy) * inv_fy;
    const FV ray_v = splat(ray_v_s);
    const bool rows_inside = v > 0 && v + 1 < k.height;
    int u = ua;
    if (rows_inside && u > 0) {
      const IV last = splatI(ub);
      // kLanes pixels per step; a step may run past u1 (those lanes are masked off) but never past
      // the row, since its right neighbours must be readable too.
      for (; u <= ub && u + kLanes < k.width; u += kLanes) {
        const FV z = load(drow + u);
        IV ok = iota(u) <= last;
        if constexpr (kTestEdges) {
          const FV step = edge * z;
          const FV dl = load(drow + u - 1) - z, dr = load(drow + u + 1) - z;
          const FV du = load(up + u) - z, dd = load(down + u) - z;
          // |d| <= step; |NaN| is NaN and fails, so holes and their rims drop out.
          ok &= (abs(dl) <= step) & (abs(dr) <= step) & (abs(du) <= step) & (abs(dd) <= step);
        }
        if (mrow) ok &= loadBytesAsInts(mrow + u) != splatI(0);
        const FV dx = load(ray_u + u) * z - rx, dy = ray_v * z - ry, dz = z - rz;
        ok &= (dx * dx + dy * dy + dz * dz) <= r2;
        // Masked lanes may hold NaN coordinates, which a zero weight would not cancel, so the sums
        // take the masked values themselves.
        const FV mx = ok ? dx : zero, my = ok ? dy : zero, mz = ok ? dz : zero;
        n8 += weight(ok);
        x8 += mx; y8 += my; z8 += mz;
        xx8 += mx * mx; xy8 += mx * my; xz8 += mx * mz; yy8 += my * my; yz8 += my * mz; zz8 += mz * mz;
      }
    }
    for (; u <= ub; ++u) scalarPixel(u, drow, up, down, mrow, ray_v_s);
  }
  Moments m;
  m.n = sum(n8) + tail.n;
  m.x = sum(x8) + tail.x; m.y = sum(y8) + tail.y; m.z = sum(z8) + tail.z;
  m.xx = sum(xx8) + tail.xx; m.xy = sum(xy8) + tail.xy; m.xz = sum(xz8) + tail.xz;
  m.yy = sum(yy8) + tail.yy; m.yz = sum(yz8) + tail.yz; m.zz = sum(zz8) + tail.zz;
  return m;
}

int SurfacePoseEstimator::gatherPoints(const DepthFrame& frame, const Segmentation* region, const WindowGeometry& g) {
  const Intrinsics& k = frame.intrinsics;
  const float inv_fy = static_cast<float>(1.0 / k.fy);
  const float cy = static_cast<float>(k.cy);
  const int v0 = g.v0, v1 = g.v1, pu = g.pu, pv = g.pv;
  const float rx = g.rx, ry = g.ry, rz = g.rz, r2 = g.r2, edge_step = g.edge_step;
  int n = 0;
  float* xs = xs_.data();
  float* ys = ys_.data();
  float* zs = zs_.data();
  std::uint8_t* quadrant = quadrant_.data();
  for (int v = v0; v <= v1; ++v) {
    int ua = 0, ub = -1;
    if (!g.rowSpan(v, &ua, &ub)) continue;
    const std::uint8_t q_row = v >= pv ? 2 : 0;
    const float* drow = frame.depth_m.data() + static_cast<std::size_t>(v) * k.width;
    const float* up = frame.depth_m.data() + static_cast<std::size_t>(std::max(v - 1, 0)) * k.width;
    const float* down = frame.depth_m.data() + static_cast<std::size_t>(std::min(v + 1, k.height - 1)) * k.width;
    const std::uint8_t* mrow = region ? region->mask.data() + static_cast<std::size_t>(v) * k.width : nullptr;
    const float ray_v = (static_cast<float>(v) - cy) * inv_fy;
    for (int u = ua; u <= ub; ++u) {
      const float z = drow[u];
      if (mrow && mrow[u] == 0) continue;
      const float dx = ray_u_[static_cast<std::size_t>(u)] * z - rx;
      const float dy = ray_v * z - ry;
      const float dz = z - rz;
      // A pixel beside a depth jump or a hole is a mixed or flying pixel more often than not: on a
      // tilted face such pixels are biased towards one side and bend the fit, so they stay out.
      const float step = edge_step * z;
      const int ul = std::max(u - 1, 0), ur = std::min(u + 1, k.width - 1);
      const bool smooth = std::abs(drow[ul] - z) <= step && std::abs(drow[ur] - z) <= step &&
                          std::abs(up[u] - z) <= step && std::abs(down[u] - z) <= step;
      // NaN depth makes the comparisons false and the pixel drops out.
      if (smooth && dx * dx + dy * dy + dz * dz <= r2) {
        xs[n] = dx;
        ys[n] = dy;
        zs[n] = dz;
        quadrant[n] = static_cast<std::uint8_t>(q_row + (u >= pu ? 1 : 0));
        ++n;
      }
    }
  }
  return n;
}

void SurfacePoseEstimator::maskEdges(const DepthFrame& frame, const Segmentation& region, Segmentation* out) const {
  using namespace simd;
  out->width = region.width;
  out->height = region.height;
  out->bbox = region.bbox;
  out->pixel_count = region.pixel_count;
  out->centroid_px = region.centroid_px;
  out->covariance_px2 = region.covariance_px2;
  out->status = region.status;
  out->reason = region.reason;
  out->mask.resize(region.mask.size());
  std::fill(out->mask.begin(), out->mask.end(), std::uint8_t{0});
  if (!region.valid() || region.bbox.empty()) return;
  const int w = region.width, h = region.height;
  const float* depth = frame.depth_m.data();
  const FV edge = splat(static_cast<float>(config_.edge_step_per_m));
  const float edge_s = static_cast<float>(config_.edge_step_per_m);
#if defined(__x86_64__)
  const bool wide = config_.use_avx2 && cpuHasAvx2Fma();
#endif
  for (int v = region.bbox.v_min; v <= region.bbox.v_max; ++v) {
    const float* drow = depth + static_cast<std::size_t>(v) * w;
    const float* up = depth + static_cast<std::size_t>(std::max(v - 1, 0)) * w;
    const float* down = depth + static_cast<std::size_t>(std::min(v + 1, h - 1)) * w;
    const std::uint8_t* in = region.mask.data() + static_cast<std::size_t>(v) * w;
    std::uint8_t* o = out->mask.data() + static_cast<std::size_t>(v) * w;
    int u = region.bbox.u_min;
#if defined(__x86_64__)
    if (u > 0 && wide) u = edgeRowAvx2(drow, up, down, in, o, u, region.bbox.u_max, w, edge_s);
#endif
    if (u > 0) {
      for (; u + kLanes < w && u + kLanes - 1 <= region.bbox.u_max; u += kLanes) {
        const FV z = load(drow + u);
        const FV step = edge * z;
        const IV ok = (abs(load(drow + u - 1) - z) <= step) & (abs(load(drow + u + 1) - z) <= step) &
                      (abs(load(up + u) - z) <= step) & (abs(load(down + u) - z) <= step) &
                      (loadBytesAsInts(in + u) != splatI(0));
        storeIntsAsBytes(o + u, bit(ok));
      }
    }
    for (; u <= region.bbox.u_max; ++u) {
      const float z = drow[u];
      const float step = edge_s * z;
      const int ul = std::max(u - 1, 0), ur = std::min(u + 1, w - 1);
      o[u] = static_cast<std::uint8_t>(in[u] != 0 && std::abs(drow[ul] - z) <= step && std::abs(drow[ur] - z) <= step &&
                                       std::abs(up[u] - z) <= step && std::abs(down[u] - z) <= step);
    }
  }
}

SurfacePose SurfacePoseEstimator::estimate(const DepthFrame& frame, const Segmentation* region,
                                           const Eigen::Vector2d& pixel, const Eigen::Vector2d& image_direction,
                                           EdgePixels edges, int row_step) {
  SurfacePose pose;
  pose.pixel = pixel;
  const Intrinsics& k = frame.intrinsics;
  if (!pixel.allFinite()) return invalid(pose, PoseStatus::OutsideImage, "image point is not finite");
  if (region && (!region->valid() || region->width != k.width || region->height != k.height))
    return invalid(pose, PoseStatus::NoRegion, "no valid region in this frame");
  const int pu = static_cast<int>(std::lround(pixel.x()));
  const int pv = static_cast<int>(std::lround(pixel.y()));
  if (pu < 0 || pv < 0 || pu >= k.width || pv >= k.height)
    return invalid(pose, PoseStatus::OutsideImage, "image point outside the depth image");

  // Ask for the window's rows now, all at once: a window's dozen rows lie a frame row apart, which the
  // hardware prefetcher does not follow, and fetched one row after another their cache misses would
  // queue behind each other. The size is the last window's (neighbouring windows have nearly the
  // same); a prefetch reads nothing the code below depends on.
  {
    const int r = std::clamp(last_window_px_, 1, config_.max_window_px);
    const int ua = std::max(0, pu - r), ub = std::min(k.width - 1, pu + r);
    const std::size_t w = static_cast<std::size_t>(k.width);
    const int step = std::clamp(row_step, 1, 4);  // the rows the window's sums will read
    for (int v = pv - (std::min(r, pv) / step) * step; v <= std::min(k.height - 1, pv + r); v += step) {
      const float* row = frame.depth_m.data() + static_cast<std::size_t>(v) * w;
      __builtin_prefetch(row + ua);
      __builtin_prefetch(row + (ua + ub) / 2);
      __builtin_prefetch(row + ub);
      if (region) {
        __builtin_prefetch(region->mask.data() + static_cast<std::size_t>(v) * w + ua);
        __builtin_prefetch(region->mask.data() + static_cast<std::size_t>(v) * w + ub);
      }
    }
  }

  if (ray_width_ != k.width || ray_cx_ != k.cx || ray_fx_ != k.fx) {
    // Per-column ray slopes, recomputed only when the intrinsics change.
    ray_u_.resize(static_cast<std::size_t>(k.width));
    for (int u = 0; u < k.width; ++u) ray_u_[static_cast<std::size_t>(u)] = static_cast<float>((u - k.cx) / k.fx);
    ray_width_ = k.width;
    ray_cx_ = k.cx;
    ray_fx_ = k.fx;
  }

  // Reference depth: the median of the 5 x 5 patch, the majority surface at the point.
#if defined(__x86_64__)
  const bool wide = config_.use_avx2 && simd::cpuHasAvx2Fma();
#else
  const bool wide = false;
#endif
  float z_ref = patchMedianDepth(frame, region, pu, pv, 2, wide);
  if (!std::isfinite(z_ref)) z_ref = patchMedianDepth(frame, region, pu, pv, 4, wide);
  if (!std::isfinite(z_ref)) return invalid(pose, PoseStatus::NoDepth, "no valid depth at the image point");

  const double radius_m = windowRadius(frame, z_ref);
  const Eigen::Vector3d ref = k.backProject(pixel.x(), pixel.y(), z_ref);
  const bool fixed = config_.fixed_window_half_px > 0;
  const double radius_px_exact = radius_m * std::max(k.fx, k.fy) / z_ref;
  const int r_px = fixed ? std::min(config_.fixed_window_half_px, config_.max_window_px)
                         : std::clamp(static_cast<int>(std::ceil(radius_px_exact)), 1, config_.max_window_px);
  last_window_px_ = r_px;

  // Gather the window: valid pixels whose 3-D point lies within the ball of radius_m around the
  // reference point. The ball, unlike a pixel square, drops the far side of a depth edge outright.
  const float r2 = fixed ? std::numeric_limits<float>::infinity() : static_cast<float>(radius_m * radius_m);
  const float rx = static_cast<float>(ref.x()), ry = static_cast<float>(ref.y()), rz = static_cast<float>(ref.z());
  const int u0 = std::max(0, pu - r_px), u1 = std::min(k.width - 1, pu + r_px);
  const int v0 = std::max(0, pv - r_px), v1 = std::min(k.height - 1, pv + r_px);
  const float edge_step = static_cast<float>(config_.edge_step_per_m);
  const double span_px =
      !fixed && z_ref > 2.0 * radius_m ? radius_m * std::max(k.fx, k.fy) / (z_ref - radius_m) + 1.0 : 1e9;
  row_step = std::clamp(row_step, 1, 4);
  const WindowGeometry geo{u0, u1, v0, v1, pu, pv, rx, ry, rz, r2, edge_step, span_px, row_step};
  // Fast path: one vectorised pass of sums over the window. Most windows are clean surface, and for
  // them trimming would change nothing; only a window whose first fit leaves a large residual goes
  // through the slow path that keeps the points, restarts from a quadrant and trims.
  const Moments sums = edges == EdgePixels::AlreadyMasked && region ? windowMoments<false>(frame, region, geo)
                                                                     : windowMoments<true>(frame, region, geo);
  int n = static_cast<int>(sums.n);
  pose.points_used = n;
  const double expected =
      (fixed ? (2.0 * r_px + 1.0) * (2.0 * r_px + 1.0) : std::numbers::pi * radius_px_exact * radius_px_exact) / row_step;
  const double window_px = static_cast<double>((u1 - u0 + 1) * (v1 - v0 + 1)) / row_step;
  if (n < config_.min_points || n < config_.min_fill_fraction * std::min(expected, window_px))
    return invalid(pose, PoseStatus::TooFewPoints, "too few valid pixels in the window (hole, edge or occlusion)");
  Eigen::Vector3d mean, normal;
  double lambda_min = 0.0;
  if (!sums.plane(&mean, &normal, &lambda_min)) return invalid(pose, PoseStatus::NotPlanar, "plane fit failed");
  int rejected = 0;
  if (std::sqrt(lambda_min) > config_.clean_residual_m) {
    n = gatherPoints(frame, region, geo);
    fitPlane(n, &mean, &normal, &lambda_min);
    robustRestart(n, &mean, &normal, &lambda_min);
    // Trim the points off the plane and refit: a window across an edge holds a minority of points of
    // another surface, which tilt the first fit; they sit far from the plane of the majority.
    float* xs = xs_.data();
    float* ys = ys_.data();
    float* zs = zs_.data();
    std::uint8_t* quadrant = quadrant_.data();
    for (int it = 0; it < config_.trim_iterations; ++it) {
      const double tau = std::max(config_.trim_sigmas * std::sqrt(lambda_min), config_.trim_floor_m);
      const float nx = static_cast<float>(normal.x()), ny = static_cast<float>(normal.y()), nz = static_cast<float>(normal.z());
      const float offset = static_cast<float>(normal.dot(mean));
      const float tau_f = static_cast<float>(tau);
      int kept = 0;
      for (int i = 0; i < n; ++i) {
        const float d = nx * xs[i] + ny * ys[i] + nz * zs[i] - offset;
        if (std::abs(d) <= tau_f) {
          xs[kept] = xs[i];
          ys[kept] = ys[i];
          zs[kept] = zs[i];
          quadrant[kept] = quadrant[i];
          ++kept;
        }
      }
      if (kept == n) break;
      rejected += n - kept;
      n = kept;
      if (n < config_.min_points)
        return invalid(pose, PoseStatus::TooFewPoints, "too few points left on the plane after trimming outliers");
      fitPlane(n, &mean, &normal, &lambda_min);
    }
  }
  pose.points_used = n;
  pose.points_rejected = rejected;
  pose.residual_rms_m = std::sqrt(lambda_min);
  if (pose.residual_rms_m > config_.max_residual_m)
    return invalid(pose, PoseStatus::NotPlanar, "window is not a surface patch (residual too large)");

  mean += ref;
  if (normal.dot(mean) > 0.0) normal = -normal;  // towards the camera at the origin
  if (!normal.allFinite()) return invalid(pose, PoseStatus::NotPlanar, "plane fit did not converge");

  // The surface point under the requested pixel, not the window mean: where an edge cuts the window
  // the mean slides inwards, while the ray through the pixel stays where the path asked to be.
  Eigen::Vector3d point;
  if (!rayPlane(k, pixel.x(), pixel.y(), mean, normal, &point)) point = mean;

  // Tangent: the path's image direction lifted onto the fitted plane.
  Eigen::Vector2d dir = image_direction;
  if (!(dir.norm() > 1e-12) || !dir.allFinite()) dir = Eigen::Vector2d::UnitX();
  dir.normalize();
  Eigen::Vector3d ahead;
  const Eigen::Vector2d pixel_ahead = pixel + 4.0 * dir;
  Eigen::Vector3d tangent;
  if (rayPlane(k, pixel_ahead.x(), pixel_ahead.y(), mean, normal, &ahead)) tangent = ahead - point;
  else tangent = Eigen::Vector3d(dir.x(), dir.y(), 0.0);
  tangent -= tangent.dot(normal) * normal;
  if (!(tangent.norm() > 1e-12)) {
    // The path direction is along the normal (seen edge-on): any in-plane direction keeps the frame valid.
    tangent = normal.unitOrthogonal();
  }
  tangent.normalize();

  pose.point_cam = point;
  pose.normal_cam = normal;
  pose.tangent_cam = tangent;
  pose.tool_cam.position = point + config_.standoff_m * normal;
  // toolFrame(normal, tangent) without its normalisations: the normal is a unit vector and the tangent
  // is unit and already in the plane, so the frame is orthonormal to rounding, and so are the
  // quaternion made from it and its product with the base rotation.
  Eigen::Matrix3d frame_cam;
  frame_cam.col(0) = tangent;
  frame_cam.col(2) = -normal;
  frame_cam.col(1) = frame_cam.col(2).cross(tangent);
  pose.tool_cam.orientation = Eigen::Quaterniond(frame_cam);
  pose.tool_base.position = config_.camera_to_base * pose.tool_cam.position;
  pose.tool_base.orientation = base_rotation_ * pose.tool_cam.orientation;
  if (!pose.tool_cam.isFinite() || !pose.tool_base.isFinite())
    return invalid(pose, PoseStatus::NotPlanar, "pose is not finite");
  pose.status = PoseStatus::Valid;
  pose.reason = "";
  return pose;
}

}  // namespace bath
