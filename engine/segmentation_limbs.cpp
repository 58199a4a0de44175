// The limb presets: a limb found from the depth image alone. How it decides, stage by stage:
//   1. Surfaces: pixels of usable depth joined to their neighbours when the depth steps less than
//      the segmenter's connect step (a person is apart from the wall behind them).
//   2. Trunk and limbs by thickness: each pixel's distance to its surface's outline (a 3-4 chamfer
//      transform). Pixels farther in than core_radius_m (in metres at their depth) are cores: a
//      trunk has one, an arm, a neck or a leg is too thin for any. The trunk is the core the size
//      of a trunk (torso_*_m) that is nearest the camera (the largest of those within half a metre
//      of it), or, with the carer's box, the one on the surface holding most of the box. Grown
//      back by the same radius it is the trunk as the camera sees it, without the limbs (a
//      morphological opening).
//   3. Limbs: what remains of the surface outside every grown core, in connected thin parts; those
//      touching the trunk are limbs. Where one leaves the trunk tells what it is: within
//      arm_max_drop_m of the trunk's top an arm (a head rises from the middle), lower a leg; the
//      image side tells which (the person's left is the image's left seen from behind).
//   4. Along a limb: the geodesic distance from where it leaves the trunk, binned every 1.5 cm,
//      gives its centre line in 3-D. The elbow (knee) is the centre line's point farthest from the
//      chord from the trunk to the tip, when the bend there is at least min_bend_deg, else the
//      anthropometric share of the length. Upper arm = before the elbow; forearm = from it, its
//      share of the rest (the hand beyond). Both cuts are smoothed over frames, so the region holds
//      steady while the person breathes and the sensor's noise flickers at the fingertips.
//   5. The carer's box narrows the search: it chooses the person, and the limb is what of it lies
//      inside the box; a box holding none is refused with the reason.
#include "engine/segmentation_limbs.h"

#include "engine/limb_bend.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

namespace bath {
namespace {

constexpr int kFar = std::numeric_limits<int>::max() / 4;
constexpr double kBinM = 0.015;          // centre line resolution along the limb
constexpr double kKeepCutFraction = 0.15;  // a cut moving less than this share of the limb is smoothed
constexpr double kCutSmoothing = 0.3;      // share of the new cut taken per frame
constexpr double kAgainstBodyShare = 0.6;  // an arm touching the trunk along this share of its length lies on it
// A strip between the trunk's grown core and the outline narrower than this (metres) is the trunk's.
constexpr double kSliverM = 0.012;

// A cut's point held over frames: it moves kCutSmoothing of the way to where this frame puts it, at
// most `limit` a frame (the first frame takes it as it is), and is remembered for the next frame.
template <class Vector>
Vector holdCut(const Vector& now, std::optional<Vector>* previous, double limit) {
  Vector held = now;
  if (*previous) {
    const Vector step = kCutSmoothing * (now - **previous);
    const double n = step.norm();
    held = **previous + (n > limit ? Vector(step * (limit / n)) : step);
  }
  *previous = held;
  return held;
}

const char* const kNoTrunk = "no limb found: nothing near the camera is shaped like a person's trunk";
const char* const kNoTrunkNearBox = "no limb in the box: what the box holds joins no person's trunk";
const char* const kNoArm =
    "no arm found on that side: nothing long and thin leaves the trunk's side there (the arm lies against the "
    "body, or is hidden or out of view)";
const char* const kArmOnBody = "no arm found on that side: the arm lies along the body, not apart from it";
const char* const kNoForearm = "no forearm found: the arm ends at the elbow (the rest is hidden or out of view)";
const char* const kNoLeg =
    "no lower leg found: nothing long and thin leaves the body below the hips on that side (the legs are hidden, "
    "as from behind a seated person)";
const char* const kNoKnee = "no lower leg found: the leg shows no bend at a knee";
const char* const kNoShin = "no lower leg found: the leg ends at the knee (the rest is hidden or out of view)";
const char* const kNotInBox = "no limb in the box: the limb found lies outside the box (drag it over the limb)";

bool isArm(BodyPart p) {
  return p == BodyPart::LeftUpperArm || p == BodyPart::RightUpperArm || p == BodyPart::LeftForearm ||
         p == BodyPart::RightForearm;
}
bool isForearm(BodyPart p) { return p == BodyPart::LeftForearm || p == BodyPart::RightForearm; }

bool inBox(const LimbSearchBox& box, int u, int v) {
  return box.given && u >= box.u0 && u <= box.u1 && v >= box.v0 && v <= box.v1;
}

void grow(int u, int v, double z, auto* part) {
  ++part->size;
  part->depth_sum += z;
  part->u_min = part->size == 1 ? u : std::min(part->u_min, u);
  part->u_max = std::max(part->u_max, u);
  part->v_min = part->size == 1 ? v : std::min(part->v_min, v);
  part->v_max = std::max(part->v_max, v);
}


}  // namespace

void LimbFinder::labelSurfaces(const DepthFrame& frame, double near_m, double far_m, double step_per_m) {
  const int w = frame.width(), h = frame.height();
  const auto n = static_cast<std::size_t>(w) * h;
  const float* depth = frame.depth_m.data();
  surface_.assign(n, 0);
  queue_.resize(n);
  surfaces_.assign(1, Part{});
  const auto step = static_cast<float>(step_per_m);
  auto usable = [&](float z) { return z >= near_m && z <= far_m; };  // NaN fails
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (surface_[seed] != 0 || !usable(depth[seed])) continue;
    const int label = static_cast<int>(surfaces_.size());
    surfaces_.emplace_back();
    Part& part = surfaces_.back();
    int head = 0, tail = 0;
    queue_[static_cast<std::size_t>(tail++)] = static_cast<int>(seed);
    surface_[seed] = label;
    while (head < tail) {
      const int i = queue_[static_cast<std::size_t>(head++)];
      const int v = i / w, u = i - v * w;
      const float z = depth[i];
      grow(u, v, z, &part);
      const float max_step = step * z;
      auto visit = [&](int j) {
        if (surface_[static_cast<std::size_t>(j)] != 0) return;
        const float zj = depth[j];
        if (!usable(zj) || std::abs(zj - z) > max_step) return;
        surface_[static_cast<std::size_t>(j)] = label;
        queue_[static_cast<std::size_t>(tail++)] = j;
      };
      if (u > 0) visit(i - 1);
      if (u + 1 < w) visit(i + 1);
      if (v > 0) visit(i - w);
      if (v + 1 < h) visit(i + w);
    }
  }
}

// Two-pass 3-4 chamfer distance. Sources (distance 0) are the pixels off the surface (and, with
// `from_cores`, the cores); a neighbour on another surface counts as a source, so each surface's
// distances stay its own. With from_cores the nearest core's label travels along in core_.
void LimbFinder::distanceToOutline(int w, int h) {
  const auto n = static_cast<std::size_t>(w) * h;
  dist_.resize(n);
  for (std::size_t i = 0; i < n; ++i) dist_[i] = surface_[i] == 0 ? 0 : kFar;
  auto relax = [&](int i, int u, int v, int du, int dv, int cost) {
    const int uu = u + du, vv = v + dv;
    int d = 0;  // outside the image counts as outline
    if (uu >= 0 && uu < w && vv >= 0 && vv < h) {
      const int j = vv * w + uu;
      d = surface_[static_cast<std::size_t>(j)] == surface_[static_cast<std::size_t>(i)] ? dist_[static_cast<std::size_t>(j)] : 0;
    }
    if (d + cost < dist_[static_cast<std::size_t>(i)]) dist_[static_cast<std::size_t>(i)] = d + cost;
  };
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const int i = v * w + u;
      if (surface_[static_cast<std::size_t>(i)] == 0) continue;
      relax(i, u, v, -1, 0, 3);
      relax(i, u, v, -1, -1, 4);
      relax(i, u, v, 0, -1, 3);
      relax(i, u, v, 1, -1, 4);
    }
  for (int v = h - 1; v >= 0; --v)
    for (int u = w - 1; u >= 0; --u) {
      const int i = v * w + u;
      if (surface_[static_cast<std::size_t>(i)] == 0) continue;
      relax(i, u, v, 1, 0, 3);
      relax(i, u, v, 1, 1, 4);
      relax(i, u, v, 0, 1, 3);
      relax(i, u, v, -1, 1, 4);
    }
}

int LimbFinder::chooseTrunk(const DepthFrame& frame, const LimbSearchBox& box, const LimbConfig& config,
                            int min_pixels) {
  const int w = frame.width(), h = frame.height();
  const auto n = static_cast<std::size_t>(w) * h;
  const float* depth = frame.depth_m.data();
  const double fx = frame.intrinsics.fx, fy = frame.intrinsics.fy;
  // Cores: pixels at least core_radius_m inside their surface's outline, in connected parts.
  core_.assign(n, 0);
  cores_.assign(1, Part{});
  const double r = config.core_radius_m;
  auto isCore = [&](std::size_t i) {
    return surface_[i] != 0 && dist_[i] < kFar && dist_[i] * static_cast<double>(depth[i]) >= 3.0 * r * fx;
  };
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (core_[seed] != 0 || !isCore(seed)) continue;
    const int label = static_cast<int>(cores_.size());
    cores_.emplace_back();
    Part& part = cores_.back();
    part.surface = surface_[seed];
    int head = 0, tail = 0;
    queue_[static_cast<std::size_t>(tail++)] = static_cast<int>(seed);
    core_[seed] = label;
    while (head < tail) {
      const int i = queue_[static_cast<std::size_t>(head++)];
      const int v = i / w, u = i - v * w;
      grow(u, v, depth[i], &part);
      auto visit = [&](int j) {
        if (core_[static_cast<std::size_t>(j)] != 0 || !isCore(static_cast<std::size_t>(j))) return;
        core_[static_cast<std::size_t>(j)] = label;
        queue_[static_cast<std::size_t>(tail++)] = j;
      };
      if (u > 0) visit(i - 1);
      if (u + 1 < w) visit(i + 1);
      if (v > 0) visit(i - w);
      if (v + 1 < h) visit(i + w);
    }
  }
  // Trunk-sized cores (their outline grown back by the radius).
  auto plausible = [&](const Part& c) {
    if (c.size < min_pixels) return false;
    const double z = c.depth_sum / c.size;
    const double width_m = (c.u_max - c.u_min + 1) * z / fx + 2.0 * r;
    const double height_m = (c.v_max - c.v_min + 1) * z / fy + 2.0 * r;
    return width_m >= config.torso_min_width_m && width_m <= config.torso_max_width_m &&
           height_m >= config.torso_min_height_m && height_m <= config.torso_max_height_m;
  };
  auto meanDepth = [&](const Part& c) { return c.depth_sum / c.size; };
  int chosen = 0;
  if (box.given) {
    for (std::size_t c = 1; c < cores_.size(); ++c) {
      const Part& core = cores_[c];
      if (!plausible(core)) continue;
      const int held = surfaces_[static_cast<std::size_t>(core.surface)].in_box;
      if (held == 0) continue;
      const Part* best = chosen ? &cores_[static_cast<std::size_t>(chosen)] : nullptr;
      const int best_held = best ? surfaces_[static_cast<std::size_t>(best->surface)].in_box : 0;
      if (!best || held > best_held || (held == best_held && core.size > best->size)) chosen = static_cast<int>(c);
    }
    return chosen;
  }
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t c = 1; c < cores_.size(); ++c)
    if (plausible(cores_[c])) nearest = std::min(nearest, meanDepth(cores_[c]));
  for (std::size_t c = 1; c < cores_.size(); ++c) {
    if (!plausible(cores_[c]) || meanDepth(cores_[c]) > nearest + 0.5) continue;
    if (chosen == 0 || cores_[c].size > cores_[static_cast<std::size_t>(chosen)].size) chosen = static_cast<int>(c);
  }
  return chosen;
}

void LimbFinder::growTrunk(const DepthFrame& frame, int trunk, const LimbConfig& config) {
  const int w = frame.width(), h = frame.height();
  const auto n = static_cast<std::size_t>(w) * h;
  const float* depth = frame.depth_m.data();
  const int surface = cores_[static_cast<std::size_t>(trunk)].surface;
  // Distance to the nearest core of the trunk's surface, carrying that core's label.
  for (std::size_t i = 0; i < n; ++i) dist_[i] = surface_[i] == surface && core_[i] != 0 ? 0 : kFar;
  auto relax = [&](int i, int j, int cost) {
    if (surface_[static_cast<std::size_t>(j)] != surface || dist_[static_cast<std::size_t>(j)] >= kFar) return;
    if (dist_[static_cast<std::size_t>(j)] + cost < dist_[static_cast<std::size_t>(i)]) {
      dist_[static_cast<std::size_t>(i)] = dist_[static_cast<std::size_t>(j)] + cost;
      core_[static_cast<std::size_t>(i)] = core_[static_cast<std::size_t>(j)];
    }
  };
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const int i = v * w + u;
      if (surface_[static_cast<std::size_t>(i)] != surface) continue;
      if (u > 0) relax(i, i - 1, 3);
      if (v > 0) {
        relax(i, i - w, 3);
        if (u > 0) relax(i, i - w - 1, 4);
        if (u + 1 < w) relax(i, i - w + 1, 4);
      }
    }
  for (int v = h - 1; v >= 0; --v)
    for (int u = w - 1; u >= 0; --u) {
      const int i = v * w + u;
      if (surface_[static_cast<std::size_t>(i)] != surface) continue;
      if (u + 1 < w) relax(i, i + 1, 3);
      if (v + 1 < h) {
        relax(i, i + w, 3);
        if (u + 1 < w) relax(i, i + w + 1, 4);
        if (u > 0) relax(i, i + w - 1, 4);
      }
    }
  torso_.assign(n, 0);
  const double limit = 3.0 * config.core_radius_m * frame.intrinsics.fx;
  // A pixel between the grown cores and the outline where the two are nearer than kSliverM (over a
  // shoulder's top, where the discs' union falls a pixel or two short of the outline) is the trunk's
  // too: such a strip would otherwise join an arm to the neck.
  const double sliver = 3.0 * kSliverM * frame.intrinsics.fx;
  for (std::size_t i = 0; i < n; ++i) {
    const double zi = static_cast<double>(depth[i]);
    const bool grown = surface_[i] == surface && dist_[i] < kFar &&
                       (dist_[i] * zi <= limit || (dist_[i] * zi - limit) + outline_dist_[i] * zi <= sliver);
    if (!grown && surface_[i] == surface) core_[i] = 0;  // not within any core's reach: thin
  }
  // core_ of the trunk's surface now: 0 = thin, else the core whose grown outline holds the pixel.
  // Cores whose grown outlines meet are one trunk (a waist narrowing the core in two, a seat below).
  std::vector<int>& root = core_root_;
  root.resize(cores_.size());
  for (std::size_t c = 0; c < root.size(); ++c) root[c] = static_cast<int>(c);
  auto find = [&](int c) {
    while (root[static_cast<std::size_t>(c)] != c) c = root[static_cast<std::size_t>(c)] = root[static_cast<std::size_t>(root[static_cast<std::size_t>(c)])];
    return c;
  };
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      if (surface_[i] != surface || core_[i] == 0) continue;
      for (const std::size_t j : {u + 1 < w ? i + 1 : i, v + 1 < h ? i + static_cast<std::size_t>(w) : i}) {
        if (j == i || surface_[j] != surface || core_[j] == 0 || core_[j] == core_[i]) continue;
        const int a = find(core_[i]), b = find(core_[j]);
        if (a != b) root[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
      }
    }
  const int trunk_root = find(trunk);
  Part merged = cores_[static_cast<std::size_t>(trunk)];
  for (std::size_t c = 1; c < cores_.size(); ++c) {
    if (static_cast<int>(c) == trunk || find(static_cast<int>(c)) != trunk_root) continue;
    const Part& o = cores_[c];
    merged.size += o.size;
    merged.depth_sum += o.depth_sum;
    merged.u_min = std::min(merged.u_min, o.u_min);
    merged.u_max = std::max(merged.u_max, o.u_max);
    merged.v_min = std::min(merged.v_min, o.v_min);
    merged.v_max = std::max(merged.v_max, o.v_max);
  }
  cores_[static_cast<std::size_t>(trunk)] = merged;
  int count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (surface_[i] != surface || core_[i] == 0 || find(core_[i]) != trunk_root) continue;
    torso_[i] = 1;
    ++count;
  }
  diagnostics_.torso_pixels = count;
}

void LimbFinder::labelThinParts(const DepthFrame& frame, const LimbSearchBox& box, int surface) {
  const int w = frame.width(), h = frame.height();
  const auto n = static_cast<std::size_t>(w) * h;
  const float* depth = frame.depth_m.data();
  thin_.assign(n, 0);
  thins_.assign(1, Part{});
  auto isThin = [&](std::size_t i) { return surface_[i] == surface && core_[i] == 0; };
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (thin_[seed] != 0 || !isThin(seed)) continue;
    const int label = static_cast<int>(thins_.size());
    thins_.emplace_back();
    Part& part = thins_.back();
    part.surface = surface;
    int head = 0, tail = 0;
    queue_[static_cast<std::size_t>(tail++)] = static_cast<int>(seed);
    thin_[seed] = label;
    while (head < tail) {
      const int i = queue_[static_cast<std::size_t>(head++)];
      const int v = i / w, u = i - v * w;
      grow(u, v, depth[i], &part);
      if (inBox(box, u, v)) ++part.in_box;
      bool touches = false;
      auto visit = [&](int j) {
        if (torso_[static_cast<std::size_t>(j)] != 0) touches = true;
        if (thin_[static_cast<std::size_t>(j)] != 0 || !isThin(static_cast<std::size_t>(j))) return;
        if (v > split_below_v_ && ((u < split_u_) != (j % w < split_u_))) return;  // across the midline
        thin_[static_cast<std::size_t>(j)] = label;
        queue_[static_cast<std::size_t>(tail++)] = j;
      };
      if (u > 0) visit(i - 1);
      if (u + 1 < w) visit(i + 1);
      if (v > 0) visit(i - w);
      if (v + 1 < h) visit(i + w);
      if (touches) {
        ++part.touching;
        part.touch_u += u;
        part.touch_v += v;
      }
    }
    if (part.touching > 0) {
      part.touch_u /= part.touching;
      part.touch_v /= part.touching;
    }
  }
}

void LimbFinder::walkLimb(const DepthFrame& frame, int c, double bin_px) {
  const int w = frame.width(), h = frame.height();
  const auto n = static_cast<std::size_t>(w) * h;
  const Part& part = thins_[static_cast<std::size_t>(c)];
  geodesic_.assign(n, -1);
  int head = 0, tail = 0;
  for (int v = part.v_min; v <= part.v_max; ++v)
    for (int u = part.u_min; u <= part.u_max; ++u) {
      const int i = v * w + u;
      if (thin_[static_cast<std::size_t>(i)] != c) continue;
      if (!touchesTrunk(i, u, v, w, h)) continue;
      geodesic_[static_cast<std::size_t>(i)] = 0;
      queue_[static_cast<std::size_t>(tail++)] = i;
    }
  // Eight neighbours, one step each: breadth first, so each pixel gets its fewest steps.
  while (head < tail) {
    const int i = queue_[static_cast<std::size_t>(head++)];
    const int v = i / w, u = i - v * w;
    const int g = geodesic_[static_cast<std::size_t>(i)] + 1;
    for (int dv = -1; dv <= 1; ++dv)
      for (int du = -1; du <= 1; ++du) {
        const int uu = u + du, vv = v + dv;
        if ((du == 0 && dv == 0) || uu < 0 || uu >= w || vv < 0 || vv >= h) continue;
        const int j = vv * w + uu;
        if (thin_[static_cast<std::size_t>(j)] != c || geodesic_[static_cast<std::size_t>(j)] >= 0) continue;
        geodesic_[static_cast<std::size_t>(j)] = g;
        queue_[static_cast<std::size_t>(tail++)] = j;
      }
  }
  // The centre line: per bin of geodesic distance, the mean 3-D point.
  int max_g = 0;
  for (int t = 0; t < tail; ++t) max_g = std::max(max_g, geodesic_[static_cast<std::size_t>(queue_[static_cast<std::size_t>(t)])]);
  const auto bins = static_cast<std::size_t>(max_g / bin_px) + 1;
  line_sum_.assign(bins, Eigen::Vector3d::Zero());
  line_count_.assign(bins, 0);
  const Intrinsics& k = frame.intrinsics;
  for (int t = 0; t < tail; ++t) {
    const int i = queue_[static_cast<std::size_t>(t)];
    const int v = i / w, u = i - v * w;
    const auto b = static_cast<std::size_t>(geodesic_[static_cast<std::size_t>(i)] / bin_px);
    line_sum_[b] += k.backProject(u, v, frame.depth_m[static_cast<std::size_t>(i)]);
    ++line_count_[b];
  }
}

// The upper arm begins on the line from the armpit to the top of the shoulder, not where the trunk's
// grown core happens to end: that core's outline bulges towards the arm (it is a union of discs), so
// the trunk's pixels between the bulge and the straight line joining its two ends, where the arm
// leaves the trunk, are the arm's, and the thin pixels behind the line the trunk's. The line's ends
// are held over frames (each moves at most a pixel per frame), so the shoulder's cut holds steady
// while the noise reshapes the grown core from frame to frame.
bool LimbFinder::shoulderChord(const DepthFrame& frame, int c, const Eigen::Vector3d& start,
                               const Eigen::Vector3d& axis, double thickness_px, Eigen::Vector2d* lo_end,
                               Eigen::Vector2d* hi_end, Eigen::Vector2d* towards_arm) {
  const int w = frame.width(), h = frame.height();
  const Intrinsics& k = frame.intrinsics;
  const Part& limb = thins_[static_cast<std::size_t>(c)];
  auto project = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector2d(k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy);
  };
  const Eigen::Vector2d start_px = project(start);
  const Eigen::Vector2d ahead_px = project(start + 0.1 * axis);
  const Eigen::Vector2d across = Eigen::Vector2d(-(ahead_px - start_px).y(), (ahead_px - start_px).x()).normalized();
  // The two ends of the line where the arm leaves the trunk: extremes across the arm's axis.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  Eigen::Vector2d lo_px(-1, -1), hi_px(-1, -1);
  for (int v = limb.v_min; v <= limb.v_max; ++v)
    for (int u = limb.u_min; u <= limb.u_max; ++u) {
      const int i = v * w + u;
      if (thin_[static_cast<std::size_t>(i)] != c) continue;
      if (!touchesTrunk(i, u, v, w, h)) continue;
      const double s = (Eigen::Vector2d(u, v) - start_px).dot(across);
      if (s < lo) {
        lo = s;
        lo_px = {u, v};
      }
      if (s > hi) {
        hi = s;
        hi_px = {u, v};
      }
    }
  // A line much longer than the arm is thick runs along the trunk's side, not across the shoulder.
  if (lo_px.x() < 0 || (hi_px - lo_px).norm() < 2.0 || (hi_px - lo_px).norm() > 2.0 * thickness_px) {
    previous_shoulder_lo_.reset();
    previous_shoulder_hi_.reset();
    return false;
  }
  lo_px = holdCut(lo_px, &previous_shoulder_lo_, 1.0);
  hi_px = holdCut(hi_px, &previous_shoulder_hi_, 1.0);
  const Eigen::Vector2d chord = (hi_px - lo_px).normalized();
  Eigen::Vector2d normal(-chord.y(), chord.x());
  if ((ahead_px - lo_px).dot(normal) < 0.0) normal = -normal;
  *lo_end = lo_px;
  *hi_end = hi_px;
  *towards_arm = normal;
  return true;
}

const char* LimbFinder::find(const DepthFrame& frame, BodyPart part, const LimbSearchBox& box,
                             const LimbConfig& config, double near_m, double far_m, double connect_step_per_m,
                             int min_pixels, std::uint8_t* mask) {
  diagnostics_ = {};
  const int w = frame.width(), h = frame.height();
  const double fx = frame.intrinsics.fx, fy = frame.intrinsics.fy;
  labelSurfaces(frame, near_m, far_m, connect_step_per_m);
  if (box.given) {
    for (int v = std::max(box.v0, 0); v <= std::min(box.v1, h - 1); ++v)
      for (int u = std::max(box.u0, 0); u <= std::min(box.u1, w - 1); ++u)
        ++surfaces_[static_cast<std::size_t>(surface_[static_cast<std::size_t>(v) * w + u])].in_box;
    surfaces_[0].in_box = 0;
  }
  distanceToOutline(w, h);
  outline_dist_ = dist_;
  const int trunk = chooseTrunk(frame, box, config, min_pixels);
  trunk_ = trunk;
  if (trunk == 0) {
    reset();
    return box.given ? kNoTrunkNearBox : kNoTrunk;
  }
  growTrunk(frame, trunk, config);
  const Part& core = cores_[static_cast<std::size_t>(trunk)];
  const double z_trunk = core.depth_sum / core.size;
  const double r_px = config.core_radius_m * fx / z_trunk;
  const double top_v = core.v_min - config.core_radius_m * fy / z_trunk;
  const double centre_u = 0.5 * (core.u_min + core.u_max);
  const bool want_arm = isArm(part);
  // Below the trunk's middle the body's midline parts the thin pixels: seen from in front the two
  // thighs come towards the camera as thin as limbs and join at the crotch, so one part would hold
  // both legs.
  split_u_ = want_arm ? -1 : static_cast<int>(std::lround(centre_u));
  split_below_v_ = want_arm ? h : (core.v_min + core.v_max) / 2;
  labelThinParts(frame, box, core.surface);

  // What each thin part touching the trunk is, from where it leaves the trunk.
  const bool want_left = isLeftBodyPart(part);
  int chosen = 0;
  for (std::size_t c = 1; c < thins_.size(); ++c) {
    const Part& t = thins_[c];
    if (t.touching < 3 || t.size < min_pixels / 4) continue;
    const double z = t.depth_sum / t.size;
    const double extent_m = std::max(t.u_max - t.u_min + 1, t.v_max - t.v_min + 1) * z / fx;
    if (extent_m < config.min_length_m) continue;
    ++diagnostics_.candidates;
    const double drop_m = (t.touch_v - top_v) * z_trunk / fy;
    const double lateral_m = (t.touch_u - centre_u) * z_trunk / fx;
    const bool image_left = lateral_m < 0.0;
    const bool person_left = config.seen_from_front ? !image_left : image_left;
    // A head and neck rise from the middle of the trunk's top; neither arm nor leg.
    if (std::abs(lateral_m) < 0.10 && drop_m < 0.15 && t.v_max < t.touch_v + r_px) continue;
    const bool arm = drop_m <= config.arm_max_drop_m;
    // A leg leaves the trunk's lower end and reaches down (a lower leg alone is ~0.4 m).
    const double bottom_v = core.v_max + r_px;
    const bool leg = !arm && t.v_max > t.touch_v + r_px && (bottom_v - t.touch_v) * z_trunk / fy < 0.15 &&
                     extent_m >= 2.5 * config.min_length_m;
    if ((want_arm && !arm) || (!want_arm && !leg) || person_left != want_left) continue;
    const Part* best = chosen ? &thins_[static_cast<std::size_t>(chosen)] : nullptr;
    const bool better = !best || (box.given ? (t.in_box > best->in_box || (t.in_box == best->in_box && t.size > best->size))
                                            : t.size > best->size);
    if (better) chosen = static_cast<int>(c);
  }
  if (chosen == 0) {
    reset();
    return want_arm ? kNoArm : kNoLeg;
  }
  const Part& limb = thins_[static_cast<std::size_t>(chosen)];
  const double z_limb = limb.depth_sum / limb.size;
  const double bin_px = std::max(2.0, kBinM * fx / z_limb);
  walkLimb(frame, chosen, bin_px);

  // Centre line, its length, and the bend.
  std::vector<Eigen::Vector3d>& line = line_sum_;
  std::size_t m = 0;
  std::vector<double> at_px;  // geodesic distance of each kept bin's middle
  at_px.reserve(line.size());
  for (std::size_t b = 0; b < line.size(); ++b) {
    if (line_count_[b] < 3) continue;
    line[m] = line[b] / line_count_[b];
    line_count_[m] = line_count_[b];
    at_px.push_back((static_cast<double>(b) + 0.5) * bin_px);
    ++m;
  }
  if (m < 3) {
    reset();
    return want_arm ? kNoArm : kNoLeg;
  }
  double length_m = 0.0;
  for (std::size_t i = 1; i < m; ++i) length_m += (line[i] - line[i - 1]).norm();
  diagnostics_.length_m = length_m;
  if (want_arm && limb.touching * z_limb / fx > kAgainstBodyShare * length_m) {
    reset();
    return kArmOnBody;
  }
  // The elbow (knee): the centre line as two straight pieces, the break where they fit it best
  // (least squared distance of the points to their piece's line), looked for in the middle of the
  // limb only, so a fingertip's noise or a hand's tilt cannot win over the elbow.
  const double thickness_px = static_cast<double>(limb.size) / std::max(at_px[m - 1], 1.0);
  const Bend bend = fitTwoLines(line, line_count_, at_px, m, thickness_px);
  const double bend_deg = bend.deg;
  diagnostics_.bend_deg = bend_deg;
  const double end_px = at_px[m - 1];
  double split_px;
  if (bend.found && bend_deg >= config.min_bend_deg) {
    split_px = bend.at_px;
    diagnostics_.split_by_bend = true;
  } else if (want_arm) {
    split_px = config.straight_upper_arm_share * end_px;
  } else {
    reset();
    return kNoKnee;
  }
  // A cut moves at most kKeepCutFraction * kCutSmoothing of the limb per frame: a frame whose bend
  // the noise put elsewhere (at the wrist, say) pulls it a little, a real move gets there in frames.
  auto smooth = [&](double now, double* previous) {
    if (*previous >= 0.0) {
      const double limit = kKeepCutFraction * kCutSmoothing * end_px;
      now = *previous + std::clamp(kCutSmoothing * (now - *previous), -limit, limit);
    }
    *previous = now;
    return now;
  };
  split_px = smooth(split_px, &previous_split_px_);
  const double smooth_end_px = smooth(end_px, &previous_end_px_);
  diagnostics_.chosen_pixels = limb.size;
  diagnostics_.split_px = split_px;
  diagnostics_.end_px = smooth_end_px;
  // Each cut is a plane across the limb through its centre-line point: at the elbow (knee) the plane
  // halves the bend, at the wrist it is square to the forearm. The geodesic distance decides
  // outright away from a cut (more than the limb's thickness), the plane near it, where the
  // geodesic front would run square to where the limb left the trunk rather than to the limb.
  auto pointAt = [&](double g_px) {
    std::size_t i = 0;
    while (i + 1 < m && at_px[i + 1] < g_px) ++i;
    if (i + 1 >= m) return line[m - 1];
    const double t = std::clamp((g_px - at_px[i]) / (at_px[i + 1] - at_px[i]), 0.0, 1.0);
    return Eigen::Vector3d(line[i] + t * (line[i + 1] - line[i]));
  };
  struct Cut {
    double at_px;
    Eigen::Vector3d point, normal;  // distal side: (p - point) . normal > 0
  };
  // By the bend, the cut passes through the crease (arms) or the two lines' meeting point (legs),
  // held over frames: it moves at most a pixel's width per frame (the back preset's armpit row
  // moves a row).
  Eigen::Vector3d elbow = pointAt(split_px);
  // An arm's elbow cut starts at the crease (the inside of the bend, where the outline turns in),
  // square to the forearm: the forearm begins there. The crease: the mean of the few outline pixels
  // on the bend's inside nearest the pieces' meeting point.
  bool at_crease = false;
  if (diagnostics_.split_by_bend && want_arm) {
    const Intrinsics& kk = frame.intrinsics;
    auto project = [&](const Eigen::Vector3d& p) { return Eigen::Vector2d(kk.fx * p.x() / p.z() + kk.cx, kk.fy * p.y() / p.z() + kk.cy); };
    const Eigen::Vector2d meet_px = project(bend.meet);
    // Towards the bend's inside: the way the centre line turns there.
    const Eigen::Vector2d turn = (project(bend.meet + 0.05 * bend.out) - meet_px).normalized() -
                                 (meet_px - project(bend.meet - 0.05 * bend.in)).normalized();
    const double reach = 1.5 * thickness_px;
    std::vector<std::pair<double, int>> near;
    for (int v = std::max(0, static_cast<int>(meet_px.y() - reach)); v <= std::min(h - 1, static_cast<int>(meet_px.y() + reach)); ++v)
      for (int u = std::max(0, static_cast<int>(meet_px.x() - reach)); u <= std::min(w - 1, static_cast<int>(meet_px.x() + reach)); ++u) {
        const int i = v * w + u;
        if (thin_[static_cast<std::size_t>(i)] != chosen) continue;
        const bool edge = u == 0 || u + 1 == w || v == 0 || v + 1 == h || thin_[static_cast<std::size_t>(i - 1)] != chosen ||
                          thin_[static_cast<std::size_t>(i + 1)] != chosen || thin_[static_cast<std::size_t>(i - w)] != chosen ||
                          thin_[static_cast<std::size_t>(i + w)] != chosen;
        if (!edge) continue;
        const Eigen::Vector2d d = Eigen::Vector2d(u, v) - meet_px;
        if (d.dot(turn) <= 0.0 || d.norm() > reach) continue;
        near.emplace_back(d.norm(), i);
      }
    if (near.size() >= 3) {
      const std::size_t keep = std::min<std::size_t>(5, near.size());
      std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(keep), near.end());
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (std::size_t q = 0; q < keep; ++q) {
        const int i = near[q].second, v = i / w, u = i - v * w;
        sum += kk.backProject(u, v, frame.depth_m[static_cast<std::size_t>(i)]);
      }
      elbow = sum / static_cast<double>(keep);
      at_crease = true;
    }
  }
  if (diagnostics_.split_by_bend) {
    if (!at_crease) elbow = bend.meet;
    elbow = holdCut(elbow, &previous_elbow_, z_limb / fx);
  }
  const bool fitted = diagnostics_.split_by_bend;
  const Eigen::Vector3d along_in = fitted ? bend.in : Eigen::Vector3d((elbow - line[0]).normalized());
  const Eigen::Vector3d along_out = fitted ? bend.out : Eigen::Vector3d((line[m - 1] - elbow).normalized());
  const Cut first{split_px, elbow, at_crease ? along_out : Eigen::Vector3d((along_in + along_out).normalized())};
  diagnostics_.elbow = first.point;
  diagnostics_.elbow_normal = first.normal;
  const double far_px = split_px + (isForearm(part) ? config.forearm_share : config.lower_leg_share) *
                                       (smooth_end_px - split_px);
  const Cut second{far_px, pointAt(far_px), along_out};
  const double band_px = thickness_px;
  const Intrinsics& k = frame.intrinsics;
  auto beyond = [&](const Cut& cut, int u, int v, int g) {
    if (g < cut.at_px - band_px) return false;
    if (g > cut.at_px + band_px) return true;
    const std::size_t i = static_cast<std::size_t>(v) * w + u;
    return (k.backProject(u, v, frame.depth_m[i]) - cut.point).dot(cut.normal) > 0.0;
  };
  // A leg whose thigh the trunk took in (seen from in front, the thighs come towards the camera and
  // are as thick as the trunk's core) leaves the trunk at the knee: its bend is the ankle, and the
  // lower leg is the piece before it, the one that hangs down.
  const bool arm_root = part == BodyPart::LeftUpperArm || part == BodyPart::RightUpperArm;
  // "Down" is the camera's y axis (an upright camera, however it is pitched): a shin hangs along it,
  // a foot seen from in front points much more towards the camera.
  const bool shin_first = !want_arm && fitted && along_in.y() > along_out.y();
  const bool proximal = arm_root || shin_first;
  if (!proximal && (end_px - split_px) * z_limb / fx < 0.05) return want_arm ? kNoForearm : kNoShin;
  // Before the ankle, the knee: the same two-piece fit on the centre line short of the ankle (the
  // thigh seen end-on is short; without a bend there the leg begins at the knee).
  std::optional<Cut> knee;
  if (shin_first) {
    std::size_t before = 0;
    while (before < m && at_px[before] < split_px - 0.5 * thickness_px) ++before;
    const Bend k2 = fitTwoLines(line, line_count_, at_px, before, 0.5 * thickness_px);
    if (k2.found && k2.deg >= config.min_bend_deg) {
      const Eigen::Vector3d point = holdCut(Eigen::Vector3d(k2.meet), &previous_knee_, z_limb / fx);
      knee = Cut{k2.at_px, point, (k2.in + k2.out).normalized()};
    }
  }
  // The upper arm: what lies on the arm's side of the shoulder's line.
  Eigen::Vector2d lo_px, hi_px, towards_arm;
  const bool shoulder =
      arm_root && shoulderChord(frame, chosen, line[0], along_in, band_px, &lo_px, &hi_px, &towards_arm);
  auto lateral = [&](int u, int v) { return !shoulder || (Eigen::Vector2d(u, v) - lo_px).dot(towards_arm) > 0.0; };
  int kept = 0;
  for (int v = limb.v_min; v <= limb.v_max; ++v)
    for (int u = limb.u_min; u <= limb.u_max; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      if (thin_[i] != chosen || (box.given && !inBox(box, u, v)) || !lateral(u, v)) continue;
      const int g = geodesic_[i];
      if (g < 0) continue;
      const bool past_first = beyond(first, u, v, g);
      if (proximal ? past_first : (!past_first || beyond(second, u, v, g))) continue;
      if (knee && !beyond(*knee, u, v, g)) continue;
      mask[i] = 1;
      ++kept;
    }
  if (shoulder) {  // the trunk's pixels between the line and the grown core's bulge
    const Eigen::Vector2d chord = (hi_px - lo_px).normalized();
    const double length = (hi_px - lo_px).norm();
    const int reach = static_cast<int>(std::ceil(std::max(length, band_px)));
    const Eigen::Vector2d mid = 0.5 * (lo_px + hi_px);
    const int su = static_cast<int>(std::lround(mid.x())), sv = static_cast<int>(std::lround(mid.y()));
    for (int v = std::max(0, sv - reach); v <= std::min(h - 1, sv + reach); ++v)
      for (int u = std::max(0, su - reach); u <= std::min(w - 1, su + reach); ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * w + u;
        if (!torso_[i] || mask[i] || !lateral(u, v) || (box.given && !inBox(box, u, v))) continue;
        const double along = (Eigen::Vector2d(u, v) - lo_px).dot(chord);
        if (along < 0.0 || along > length) continue;
        mask[i] = 1;
        ++kept;
      }
  }
  if (box.given && kept < min_pixels) return kNotInBox;
  return nullptr;
}

}  // namespace bath
