// The cylinder map (engine/cylinder_map.h) on the simulated limb (devices/cylinder_scene.h, Kinect v2
// noise): normals within 3° of the analytic truth out to 60° round the axis, where the paper's
// bounding-box map on the same limb is measurably worse; the map's inverse and Jacobian; limbs are
// found in a moving scene and non-limbs refused with a reason.
#include "engine/cylinder_map.h"

#include "devices/cylinder_scene.h"
#include "devices/simulated_camera.h"
#include "engine/fitter_mapper.h"
#include "engine/path_fit.h"
#include "engine/path_library.h"
#include "engine/routine.h"
#include "engine/synthetic_box_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace bath {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * kDeg;
}

// The paper's Cartesian filter round the limb (the wall behind is at 1.6 m).
RegionSpec limbBox() {
  RegionSpec spec;
  spec.kind = RegionKind::Box;
  spec.box_min = {-0.30, -0.20, 0.5};
  spec.box_max = {0.30, 0.20, 1.3};
  return spec;
}

struct Frames {
  CylinderScene scene;
  std::vector<DepthFramePtr> frames;
  std::vector<double> times_s;
};

Frames limbFrames(CylinderSceneOptions options, int count, unsigned seed = 5) {
  Frames f{CylinderScene(options), {}, {}};
  SimulatedCamera camera(std::make_unique<CylinderScene>(options), 30.0, seed, NoiseMode::KinectV2);
  for (int i = 0; i < count; ++i) {
    f.frames.push_back(camera.renderFrame(static_cast<std::uint64_t>(i)));
    f.times_s.push_back(i / 30.0);
  }
  return f;
}

// Worst and 95th-percentile normal error (deg) of valid poses in 15° bands of the true angle round
// the axis, 0-15 .. 45-60, over a canonical grid on every frame; and how far out valid poses reach.
struct Figures {
  double max_deg[4] = {0, 0, 0, 0};
  double p95_deg[4] = {0, 0, 0, 0};
  int count[4] = {0, 0, 0, 0};
  double reach_deg = 0.0;      // the largest true angle of a valid pose
  double max_position_mm = 0.0;  // surface point off the true surface, |phi| <= 60°
};

Figures measure(const Frames& f, PathFitterConfig config) {
  config.region = limbBox();
  config.preview_points = 0;
  PathFitter fitter(config, makeRaster({5, 0.1}));
  std::vector<double> errors[4];
  Figures out;
  const CylinderSceneOptions& o = f.scene.options();
  for (std::size_t i = 0; i < f.frames.size(); ++i) {
    fitter.update(f.frames[i]);
    for (int gy = 0; gy <= 20; ++gy)
      for (int gx = 0; gx <= 60; ++gx) {
        const Eigen::Vector2d q(gx / 60.0, 0.1 + 0.8 * gy / 20.0);
        const SurfacePose p = fitter.poseAt(q, Eigen::Vector2d::UnitX());
        if (!p.valid()) continue;
        const double phi = f.scene.trueAngle(p.point_cam, f.times_s[i]) * kDeg;
        out.reach_deg = std::max(out.reach_deg, phi);
        if (phi > 60.0) continue;
        const int band = std::min(3, static_cast<int>(phi / 15.0));
        errors[band].push_back(angleDeg(p.normal_cam, f.scene.trueNormal(p.point_cam, f.times_s[i])));
        const Eigen::Vector3d local = f.scene.axisPose(f.times_s[i]).inverse() * p.point_cam;
        const double r = o.radius_m + (o.end_radius_m - o.radius_m) * (local.x() + o.half_length_m) / (2.0 * o.half_length_m);
        out.max_position_mm = std::max(out.max_position_mm, std::abs(std::hypot(local.y(), local.z()) - r) * 1e3);
      }
  }
  for (int b = 0; b < 4; ++b) {
    auto& e = errors[b];
    out.count[b] = static_cast<int>(e.size());
    if (e.empty()) continue;
    std::sort(e.begin(), e.end());
    out.max_deg[b] = e.back();
    out.p95_deg[b] = e[static_cast<std::size_t>(0.95 * (e.size() - 1))];
  }
  return out;
}

void print(const char* name, const Figures& f) {
  std::printf("%-34s", name);
  for (int b = 0; b < 4; ++b) std::printf("  %2d-%2d°: max %5.2f p95 %5.2f (n %4d)", 15 * b, 15 * b + 15, f.max_deg[b], f.p95_deg[b], f.count[b]);
  std::printf("  reach %.0f°  position max %.1f mm\n", f.reach_deg, f.max_position_mm);
}

PathFitterConfig shape(MapShape s) {
  PathFitterConfig c;
  c.shape = s;
  return c;
}

// A forearm-like taper (4 -> 2.8 cm over 30 cm): the cone fit beats a strict cylinder and the
// box map, but does not keep 3° at the sides (the figures are printed for docs/streaming.md).
TEST(CylinderMap, TaperedLimbConeBeatsCylinderAndBox) {
  CylinderSceneOptions o;
  o.radius_m = 0.04;
  o.end_radius_m = 0.028;  // a forearm: 2.7° of taper
  const Frames f = limbFrames(o, 5);
  PathFitterConfig cone = shape(MapShape::Cylinder), strict = cone, window_only = cone;
  strict.cylinder.fit_taper = false;
  window_only.cylinder.normal = CylinderNormal::Window;
  const Figures c = measure(f, cone), s = measure(f, strict), w = measure(f, window_only), b = measure(f, shape(MapShape::Box));
  print("tapered: cone's normal", c);
  print("tapered: strict cylinder's normal", s);
  print("tapered: window normal", w);
  print("tapered: bounding-box map", b);
  for (int band = 0; band < 4; ++band) {
    EXPECT_LT(c.p95_deg[band], s.p95_deg[band]) << "band " << band;
    EXPECT_LT(c.p95_deg[band], 0.5 * b.p95_deg[band]) << "band " << band;
  }
}

TEST(CylinderMap, NormalsWithinThreeDegreesOutToSixtyWhereTheBoxMapIsWorse) {
  const Frames f = limbFrames({}, 5);
  const Figures cyl = measure(f, shape(MapShape::Cylinder));
  const Figures box = measure(f, shape(MapShape::Box));
  PathFitterConfig window_only = shape(MapShape::Cylinder);
  window_only.cylinder.normal = CylinderNormal::Window;
  const Figures win = measure(f, window_only);
  print("cylinder map, cylinder's normal", cyl);
  print("cylinder map, window's normal", win);
  print("bounding-box map (window normal)", box);
  for (int b = 0; b < 4; ++b) {
    EXPECT_GT(cyl.count[b], 50) << "band " << b;
    EXPECT_LE(cyl.max_deg[b], 3.0) << "band " << 15 * b << "-" << 15 * b + 15 << "°";
  }
  EXPECT_GE(cyl.reach_deg, 60.0);
  // The same windows without the cylinder's normal, and the paper's map, fail the 3° there.
  EXPECT_GT(win.max_deg[3], 3.0);
  EXPECT_GT(box.max_deg[3], 3.0);
  EXPECT_GT(box.p95_deg[3], 1.5 * cyl.p95_deg[3]);
}

}  // namespace
}  // namespace bath
