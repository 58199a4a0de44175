#include "engine/segmentation.h"

#include "engine/simd_lanes.h"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <bit>
#include <cstring>
#include <cstdlib>
#include <limits>
#include <cmath>

namespace bath {
namespace {

bool parseNumbers(const std::string& text, std::size_t count, std::vector<double>* out) {
  out->clear();
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(v)) return false;
    out->push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out->size() == count;
}

}  // namespace

std::optional<RegionSpec> parseRegionSpec(const std::string& text, std::string* error) {
  auto failWith = [&](const std::string& message) -> std::optional<RegionSpec> {
    if (error) *error = "region \"" + text + "\": " + message;
    return std::nullopt;
  };
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos)
    return failWith("expected box:..., mask:FILE, rect:U0,V0,U1,V1, preset:back or preset:left-upper-arm (a limb)");
  const std::string kind = text.substr(0, colon);
  const std::string rest = text.substr(colon + 1);
  RegionSpec spec;
  std::vector<double> v;
  if (kind == "box") {
    if (!parseNumbers(rest, 6, &v)) return failWith("box needs six numbers XMIN,XMAX,YMIN,YMAX,ZMIN,ZMAX (metres)");
    spec.kind = RegionKind::Box;
    spec.box_min = {v[0], v[2], v[4]};
    spec.box_max = {v[1], v[3], v[5]};
    if ((spec.box_max - spec.box_min).minCoeff() <= 0.0) return failWith("each maximum must exceed its minimum");
    return spec;
  }
  if (kind == "rect") {
    if (!parseNumbers(rest, 4, &v)) return failWith("rect needs four pixel numbers U0,V0,U1,V1");
    for (double x : v)
      if (x < 0.0 || x != std::floor(x)) return failWith("rect corners must be whole, non-negative pixels");
    spec.kind = RegionKind::Rect;
    spec.rect_u0 = static_cast<int>(std::min(v[0], v[2]));
    spec.rect_u1 = static_cast<int>(std::max(v[0], v[2]));
    spec.rect_v0 = static_cast<int>(std::min(v[1], v[3]));
    spec.rect_v1 = static_cast<int>(std::max(v[1], v[3]));
    return spec;
  }
  if (kind == "preset") {
    if (rest == "back") {
      spec.kind = RegionKind::BackPreset;
      return spec;
    }
    const std::size_t at = rest.find('@');
    const std::optional<BodyPart> part = bodyPartFromName(rest.substr(0, at));
    constexpr BodyPart kLimbs[] = {BodyPart::LeftUpperArm, BodyPart::RightUpperArm, BodyPart::LeftForearm,
                                   BodyPart::RightForearm, BodyPart::LeftLowerLeg, BodyPart::RightLowerLeg};
    if (!part || std::find(std::begin(kLimbs), std::end(kLimbs), *part) == std::end(kLimbs))
      return failWith("unknown preset (known: back, left-upper-arm, right-upper-arm, left-forearm, right-forearm, "
                      "left-lower-leg, right-lower-leg)");
    spec.kind = RegionKind::LimbPreset;
    spec.limb = *part;
    if (at != std::string::npos) {
      if (!parseNumbers(rest.substr(at + 1), 4, &v)) return failWith("a limb's box needs four pixel numbers @U0,V0,U1,V1");
      for (double x : v)
        if (x < 0.0 || x != std::floor(x)) return failWith("box corners must be whole, non-negative pixels");
      spec.limb_box = true;
      spec.rect_u0 = static_cast<int>(std::min(v[0], v[2]));
      spec.rect_u1 = static_cast<int>(std::max(v[0], v[2]));
      spec.rect_v0 = static_cast<int>(std::min(v[1], v[3]));
      spec.rect_v1 = static_cast<int>(std::max(v[1], v[3]));
    }
    return spec;
  }
  if (kind == "mask") return failWith("mask regions are read from an image file by the caller");
  return failWith("unknown region kind \"" + kind + "\" (box, mask, rect, preset)");
}

Segmenter::Segmenter(RegionSpec spec, SegmenterConfig config) : spec_(std::move(spec)), config_(config) {}

void Segmenter::resize(int width, int height) {
  const auto n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (out_.width == width && out_.height == height && out_.mask.size() == n) return;
  previous_back_count_ = 0;  // last frame's back was in another image
  limb_finder_.reset();
  out_.width = width;
  out_.height = height;
  out_.mask.assign(n, 0);
  labels_.assign(n, 0);
  queue_.assign(n, 0);
  ray_u_.assign(static_cast<std::size_t>(width), 0.0f);
  ray_v_.assign(static_cast<std::size_t>(height), 0.0f);
  row_first_.assign(static_cast<std::size_t>(height), 0);
  row_last_.assign(static_cast<std::size_t>(height), -1);
  row_depth_m_.assign(static_cast<std::size_t>(height), 0.0);
  facing_.assign(n, 0);
  component_sizes_.reserve(4096);
  component_depth_m_.reserve(4096);
  widths_.reserve(static_cast<std::size_t>(height));
}

const Segmentation& Segmenter::run(const DepthFrame& frame) {
  const Intrinsics& k = frame.intrinsics;
  out_.status = RegionStatus::BadInput;
  if (!k.plausible() || frame.depth_m.size() != static_cast<std::size_t>(k.width) * k.height) {
    out_.reason = "depth frame size does not match its intrinsics";
    out_.pixel_count = 0;
    out_.bbox = {};
    previous_back_count_ = 0;
    return out_;
  }
  resize(k.width, k.height);
  for (int u = 0; u < k.width; ++u) ray_u_[static_cast<std::size_t>(u)] = static_cast<float>((u - k.cx) / k.fx);
  for (int v = 0; v < k.height; ++v) ray_v_[static_cast<std::size_t>(v)] = static_cast<float>((v - k.cy) / k.fy);
  switch (spec_.kind) {
    case RegionKind::Box: runBox(frame); break;
    case RegionKind::Mask:
      if (spec_.mask_width != k.width || spec_.mask_height != k.height ||
          spec_.mask.size() != static_cast<std::size_t>(k.width) * k.height) {
        out_.reason = "mask image size differs from the depth image size";
        out_.pixel_count = 0;
        out_.bbox = {};
        return out_;
      }
      runMask(frame);
      break;
    case RegionKind::Rect: runRect(frame); break;
    case RegionKind::BackPreset: runBack(frame); break;
    case RegionKind::LimbPreset: {
      std::fill(out_.mask.begin(), out_.mask.end(), std::uint8_t{0});
      const LimbSearchBox box{spec_.limb_box, spec_.rect_u0, spec_.rect_v0, spec_.rect_u1, spec_.rect_v1};
      limb_reason_ = limb_finder_.find(frame, spec_.limb, box, config_.limbs, config_.near_m, config_.far_m,
                                       config_.connect_step_per_m, config_.min_pixels, out_.mask.data());
      break;
    }
    case RegionKind::None:
      out_.reason = "no region chosen";
      out_.pixel_count = 0;
      out_.bbox = {};
      return out_;
  }
  dropUnobserved(frame);
  finish();
  rememberBack();
  return out_;
}

void Segmenter::dropUnobserved(const DepthFrame& frame) {
  if (frame.unobserved.size() != out_.mask.size()) return;
  // Both hold 0 or 1 per byte: eight pixels per step.
  std::uint8_t* mask = out_.mask.data();
  const std::uint8_t* unseen = frame.unobserved.data();
  const std::size_t n = out_.mask.size();
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint64_t m, x;
    std::memcpy(&m, mask + i, sizeof m);
    std::memcpy(&x, unseen + i, sizeof x);
    if ((m & x) == 0) continue;
    m &= ~x;
    std::memcpy(mask + i, &m, sizeof m);
  }
  for (; i < n; ++i) mask[i] = static_cast<std::uint8_t>(mask[i] & ~unseen[i] & 1u);
}

#if defined(__x86_64__)
namespace {
// One row of the camera-frame box filter, eight pixels per step from u = 0; returns where the
// portable loop goes on. The same products and comparisons as that loop, so the same mask.
__attribute__((target("avx2,fma"))) int boxRowAvx2(const float* row, const float* ray_u, float rv, int w,
                                                  const float* lo, const float* hi, std::uint8_t* mrow) {
  const __m256 x0 = _mm256_set1_ps(lo[0]), y0 = _mm256_set1_ps(lo[1]), z0 = _mm256_set1_ps(lo[2]);
  const __m256 x1 = _mm256_set1_ps(hi[0]), y1 = _mm256_set1_ps(hi[1]), z1 = _mm256_set1_ps(hi[2]);
  const __m256 vrv = _mm256_set1_ps(rv);
  int u = 0;
  for (; u + 8 <= w; u += 8) {
    const __m256 z = _mm256_loadu_ps(row + u);
    const __m256 x = _mm256_mul_ps(_mm256_loadu_ps(ray_u + u), z);
    const __m256 y = _mm256_mul_ps(vrv, z);
    const __m256 in_z = _mm256_and_ps(_mm256_cmp_ps(z, z0, _CMP_GE_OQ), _mm256_cmp_ps(z, z1, _CMP_LE_OQ));
    const __m256 in_x = _mm256_and_ps(_mm256_cmp_ps(x, x0, _CMP_GE_OQ), _mm256_cmp_ps(x, x1, _CMP_LE_OQ));
    const __m256 in_y = _mm256_and_ps(_mm256_cmp_ps(y, y0, _CMP_GE_OQ), _mm256_cmp_ps(y, y1, _CMP_LE_OQ));
    const std::uint64_t bytes =
        simd::bitsToBytes(static_cast<unsigned>(_mm256_movemask_ps(_mm256_and_ps(in_z, _mm256_and_ps(in_x, in_y)))));
    std::memcpy(mrow + u, &bytes, sizeof bytes);
  }
  return u;
}
}  // namespace
#endif

void Segmenter::runBox(const DepthFrame& frame) {
  const int w = frame.width();
  const int h = frame.height();
  const float* depth = frame.depth_m.data();
  std::uint8_t* mask = out_.mask.data();
  const float* ray_u = ray_u_.data();
  const Eigen::Isometry3d t = spec_.box_frame == BoxFrame::Base ? config_.camera_to_base : Eigen::Isometry3d::Identity();
  const Eigen::Matrix3f r = t.linear().cast<float>();
  const Eigen::Vector3f o = t.translation().cast<float>();
  const float x0 = static_cast<float>(spec_.box_min.x()), x1 = static_cast<float>(spec_.box_max.x());
  const float y0 = static_cast<float>(spec_.box_min.y()), y1 = static_cast<float>(spec_.box_max.y());
  const float z0 = static_cast<float>(spec_.box_min.z()), z1 = static_cast<float>(spec_.box_max.z());
  using namespace simd;
  const FV vx0 = splat(x0), vx1 = splat(x1), vy0 = splat(y0), vy1 = splat(y1), vz0 = splat(z0), vz1 = splat(z1);
  const FV zpos = splat(0.0f);
  if (spec_.box_frame == BoxFrame::Camera) {
    // Camera-frame box: x = ru z and y = rv z, two multiplications per pixel.
#if defined(__x86_64__)
    const bool wide = config_.use_avx2 && cpuHasAvx2Fma();
    const float lo[3] = {x0, y0, z0}, hi[3] = {x1, y1, z1};
#endif
    for (int v = 0; v < h; ++v) {
      const float rv = ray_v_[static_cast<std::size_t>(v)];
      const FV vrv = splat(rv);
      const float* row = depth + static_cast<std::size_t>(v) * w;
      std::uint8_t* mrow = mask + static_cast<std::size_t>(v) * w;
      int u = 0;
#if defined(__x86_64__)
      if (wide) u = boxRowAvx2(row, ray_u, rv, w, lo, hi, mrow);
#endif
      // Comparisons with NaN are false, so holes drop out without a separate test.
      for (; u + kLanes <= w; u += kLanes) {
        const FV z = load(row + u);
        const FV x = load(ray_u + u) * z;
        const FV y = vrv * z;
        const IV in = (z >= vz0) & (z <= vz1) & (x >= vx0) & (x <= vx1) & (y >= vy0) & (y <= vy1);
        storeIntsAsBytes(mrow + u, bit(in));
      }
      for (; u < w; ++u) {
        const float z = row[u];
        const float x = ray_u[u] * z, y = rv * z;
        mrow[u] = static_cast<std::uint8_t>((z >= z0) & (z <= z1) & (x >= x0) & (x <= x1) & (y >= y0) & (y <= y1));
      }
    }
    return;
  }
  for (int v = 0; v < h; ++v) {
    const float rv = ray_v_[static_cast<std::size_t>(v)];
    const float* row = depth + static_cast<std::size_t>(v) * w;
    std::uint8_t* mrow = mask + static_cast<std::size_t>(v) * w;
    // Base-frame ray direction for this row, without the per-column part.
    const float ax = r(0, 1) * rv + r(0, 2), ay = r(1, 1) * rv + r(1, 2), az = r(2, 1) * rv + r(2, 2);
    const float bx = r(0, 0), by = r(1, 0), bz = r(2, 0);
    const float ox = o.x(), oy = o.y(), oz = o.z();
    int u = 0;
    for (; u + kLanes <= w; u += kLanes) {
      const FV z = load(row + u);
      const FV ru = load(ray_u + u);
      const FV x = (splat(ax) + splat(bx) * ru) * z + splat(ox);
      const FV y = (splat(ay) + splat(by) * ru) * z + splat(oy);
      const FV zb = (splat(az) + splat(bz) * ru) * z + splat(oz);
      const IV in = (zb >= vz0) & (zb <= vz1) & (x >= vx0) & (x <= vx1) & (y >= vy0) & (y <= vy1) & (z > zpos);
      storeIntsAsBytes(mrow + u, bit(in));
    }
    for (; u < w; ++u) {
      const float z = row[u];
      const float ru = ray_u[u];
      const float x = (ax + bx * ru) * z + ox;
      const float y = (ay + by * ru) * z + oy;
      const float zb = (az + bz * ru) * z + oz;
      mrow[u] = static_cast<std::uint8_t>((zb >= z0) & (zb <= z1) & (x >= x0) & (x <= x1) & (y >= y0) & (y <= y1) &
                                          (z > 0.0f));
    }
  }
}

void Segmenter::runMask(const DepthFrame& frame) {
  const std::size_t n = frame.depth_m.size();
  const float* depth = frame.depth_m.data();
  const std::uint8_t* in = spec_.mask.data();
  std::uint8_t* mask = out_.mask.data();
  for (std::size_t i = 0; i < n; ++i) {
    const float z = depth[i];
    mask[i] = static_cast<std::uint8_t>((in[i] != 0) & (z > 0.0f) & (z < 1e4f));
  }
}

int Segmenter::floodFill(const DepthFrame& frame, int seed, int label, int u0, int v0, int u1, int v1,
                         const std::uint8_t* allowed) {
  const int w = frame.width();
  const float* depth = frame.depth_m.data();
  int* labels = labels_.data();
  int* queue = queue_.data();
  const float step = static_cast<float>(config_.connect_step_per_m);
  const double near_m = config_.near_m, far_m = config_.far_m;
  int head = 0, tail = 0;
  labels[seed] = label;
  queue[tail++] = seed;
  // Row of index i without an integer division: (i + 0.5) / w is at least 0.5 / w from a whole number,
  // and its rounding in double is far smaller for any image size, so the truncation is exact.
  const double inv_w = 1.0 / w;
  // The cheap byte test first: a pixel not allowed is rejected without reading its label or depth.
  auto accept = [&](int j, float z, float max_step) {
    if (allowed && allowed[j] == 0) return;
    if (labels[j] != 0) return;
    const float zj = depth[j];
    if (!usableDepth(zj, near_m, far_m) || std::abs(zj - z) > max_step) return;
    labels[j] = label;
    queue[tail++] = j;
  };
  while (head < tail) {
    const int i = queue[head++];
    const int v = static_cast<int>((static_cast<double>(i) + 0.5) * inv_w);
    const int u = i - v * w;
    const float z = depth[i];
    const float max_step = step * z;
    if (u > u0) accept(i - 1, z, max_step);
    if (u < u1) accept(i + 1, z, max_step);
    if (v > v0) accept(i - w, z, max_step);
    if (v < v1) accept(i + w, z, max_step);
  }
  return tail;
}

void Segmenter::runRect(const DepthFrame& frame) {
  const int w = frame.width();
  const int h = frame.height();
  std::fill(out_.mask.begin(), out_.mask.end(), std::uint8_t{0});
  const int u0 = std::clamp(spec_.rect_u0, 0, w - 1), u1 = std::clamp(spec_.rect_u1, 0, w - 1);
  const int v0 = std::clamp(spec_.rect_v0, 0, h - 1), v1 = std::clamp(spec_.rect_v1, 0, h - 1);
  for (int v = v0; v <= v1; ++v)
    std::fill_n(labels_.begin() + static_cast<std::ptrdiff_t>(v) * w + u0, u1 - u0 + 1, 0);
  const float* depth = frame.depth_m.data();
  const float step = static_cast<float>(config_.connect_step_per_m);
  // The nearest surface is where the carer's rectangle points; a seed must agree with its right and
  // lower neighbours so a lone flying pixel in front of the body cannot be chosen. If the nearest
  // surface is only a speck, the next-nearest unlabelled one gets its turn.
  for (int attempt = 1; attempt <= 8; ++attempt) {
    int seed = -1;
    float best = std::numeric_limits<float>::infinity();
    for (int v = v0; v < v1; ++v) {
      for (int u = u0; u < u1; ++u) {
        const int i = v * w + u;
        const float z = depth[i];
        if (!(z < best) || labels_[static_cast<std::size_t>(i)] != 0 || !usableDepth(z, config_.near_m, config_.far_m))
          continue;
        if (std::abs(depth[i + 1] - z) > step * z || std::abs(depth[i + w] - z) > step * z) continue;  // NaN: skip too
        best = z;
        seed = i;
      }
    }
    if (seed < 0) break;
    const int reached = floodFill(frame, seed, attempt, u0, v0, u1, v1);
    if (reached >= config_.min_pixels) {
      for (int t = 0; t < reached; ++t) out_.mask[static_cast<std::size_t>(queue_[static_cast<std::size_t>(t)])] = 1;
      return;
    }
  }
}

void Segmenter::finish() {
  const int w = out_.width;
  const int h = out_.height;
  PixelBox box{w, -1, h, -1};
  std::int64_t count = 0, su = 0, sv = 0, suu = 0, svv = 0, suv = 0;
  for (int v = 0; v < h; ++v) {
    const std::uint8_t* row = out_.mask.data() + static_cast<std::size_t>(v) * w;
    std::int64_t c = 0, s1 = 0, s2 = 0;
    int first = w, last = -1;
    int u = 0;
    // Eight mask bytes (each 0 or 1) per 64-bit word. One multiplication sums a word's bytes into
    // its top byte; with weights i and i^2 in the multiplier it sums i*m_i and i^2*m_i instead
    // (at most 28 and 140, so no byte overflows). Background words cost one comparison.
    static_assert(std::endian::native == std::endian::little, "byte i of the word must be pixel u + i");
    constexpr std::uint64_t kOnes = 0x0101010101010101ull;
    constexpr std::uint64_t kIndex = 0x0001020304050607ull;    // byte j holds 7 - j
    constexpr std::uint64_t kIndex2 = 0x0001040910192431ull;  // byte j holds (7 - j)^2
    for (; u + 8 <= w; u += 8) {
      std::uint64_t word;
      std::memcpy(&word, row + u, sizeof word);
      if (word == 0) continue;
      const std::int64_t n = static_cast<std::int64_t>((word * kOnes) >> 56);
      const std::int64_t si = static_cast<std::int64_t>((word * kIndex) >> 56);
      const std::int64_t si2 = static_cast<std::int64_t>((word * kIndex2) >> 56);
      c += n;
      s1 += n * u + si;
      s2 += n * u * u + 2 * u * si + si2;
      first = std::min(first, u + std::countr_zero(word) / 8);
      last = std::max(last, u + (63 - std::countl_zero(word)) / 8);
    }
    for (; u < w; ++u) {
      if (row[u] == 0) continue;
      ++c;
      s1 += u;
      s2 += static_cast<std::int64_t>(u) * u;
      first = std::min(first, u);
      last = std::max(last, u);
    }
    if (c == 0) continue;
    box.u_min = std::min(box.u_min, first);
    box.u_max = std::max(box.u_max, last);
    box.v_min = std::min(box.v_min, v);
    box.v_max = v;
    count += c;
    su += s1;
    suu += s2;
    sv += c * v;
    svv += c * v * v;
    suv += s1 * v;
  }
  out_.pixel_count = static_cast<int>(count);
  if (spec_.kind == RegionKind::LimbPreset && limb_reason_) {  // the reason is worth more than "empty"
    out_.bbox = count > 0 ? box : PixelBox{};
    out_.status = RegionStatus::NotALimb;
    out_.reason = limb_reason_;
    return;
  }
  if (count == 0) {
    out_.bbox = {};
    out_.status = RegionStatus::Empty;
    out_.reason = "no valid pixel in the region";
    return;
  }
  out_.bbox = box;
  const double nc = static_cast<double>(count);
  const double mu = static_cast<double>(su) / nc, mv = static_cast<double>(sv) / nc;
  out_.centroid_px = {mu, mv};
  const double cuu = static_cast<double>(suu) / nc - mu * mu;
  const double cvv = static_cast<double>(svv) / nc - mv * mv;
  const double cuv = static_cast<double>(suv) / nc - mu * mv;
  out_.covariance_px2 << cuu, cuv, cuv, cvv;
  if (count < config_.min_pixels || box.width() < 3 || box.height() < 3) {
    out_.status = RegionStatus::TooSmall;
    out_.reason = "region too small to be a body part (fewer valid pixels than the minimum)";
    return;
  }
  if (spec_.kind == RegionKind::BackPreset && back_reason_) {
    out_.status = RegionStatus::NotABack;
    out_.reason = back_reason_;
    return;
  }
  out_.status = RegionStatus::Valid;
  out_.reason = "";
}

}  // namespace bath
