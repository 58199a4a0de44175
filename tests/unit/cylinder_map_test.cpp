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
#include "unit/perception_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace bath {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
using test::angleDeg;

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
  o.end_radius_m = 0.028;  // a forearm: 2.3° of taper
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

namespace bath {
namespace {

CylinderMap fittedLimb(const DepthFrame& frame, CylinderMapConfig config = {}) {
  Segmenter segmenter(limbBox());
  CylinderMap map(config);
  map.fit(frame, segmenter.run(frame), 0.03);
  return map;
}

// toCanonical() inverts toImage(), directionToImage() is its derivative, the map's points lie on
// the limb's surface and canonical (0.5, y) faces the camera.
TEST(CylinderMap, InverseAndJacobianAreTheMapsOwn) {
  const Frames f = limbFrames({}, 1);
  const CylinderMap map = fittedLimb(*f.frames[0]);
  ASSERT_TRUE(map.valid()) << map.reason();
  EXPECT_NEAR(map.radius_m(), 0.045, 0.003);
  EXPECT_LT(std::abs(map.axisDirection().dot(Eigen::Vector3d::UnitY())), 0.02);
  EXPECT_GT(map.axisDirection().x(), 0.99);  // a level limb's axis points to +u
  for (double x : {0.0, 0.2, 0.5, 0.8, 1.0})
    for (double y : {0.0, 0.3, 1.0}) {
      const Eigen::Vector2d q(x, y);
      const Eigen::Vector2d px = map.toImage(q);
      ASSERT_TRUE(px.allFinite());
      EXPECT_NEAR((map.toCanonical(px) - q).norm(), 0.0, 1e-9) << x << ", " << y;
      for (const Eigen::Vector2d& d : {Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(0.6, -0.8)}) {
        const double e = 1e-6;
        const Eigen::Vector2d numeric = (map.toImage(q + e * d) - map.toImage(q - e * d)) / (2 * e);
        EXPECT_NEAR((map.directionToImage(q, d) - numeric).norm(), 0.0, 1e-3 * numeric.norm() + 1e-6);
      }
      // On the true surface within the fit's error, and the map's normal there is the true one.
      const Eigen::Vector3d p = map.toSurface(q);
      const Eigen::Vector3d local = f.scene.axisPose(0.0).inverse() * p;
      EXPECT_NEAR(std::hypot(local.y(), local.z()), 0.045, 0.003);
      EXPECT_LT(angleDeg(map.normalAt(q), f.scene.trueNormal(p, 0.0)), 3.0);
    }
  EXPECT_NEAR(f.scene.trueAngle(map.toSurface({0.5, 0.5}), 0.0), 0.0, 0.05);
  EXPECT_NEAR(f.scene.trueAngle(map.toSurface({1.0, 0.5}), 0.0) * kDeg, 75.0, 3.0);
  // A pixel off the limb has no canonical point.
  EXPECT_FALSE(map.toCanonical({256.0, 20.0}).allFinite());
  // The parameters make the same map.
  const CylinderMap copy = CylinderMap::fromParams(map.params(), f.frames[0]->intrinsics);
  ASSERT_TRUE(copy.valid());
  EXPECT_NEAR((copy.toImage({0.3, 0.7}) - map.toImage({0.3, 0.7})).norm(), 0.0, 1e-9);
}

// A flat face, a back-sized cylinder and too few points are refused with a reason.
TEST(CylinderMap, RefusesWhatIsNotALimb) {
  SyntheticBoxScene box;
  std::mt19937 rng(3);
  const DepthFrame flat = renderSyntheticBoxScene(box, rng);
  RegionSpec front;
  front.kind = RegionKind::Box;
  front.box_min = {-0.4, -0.4, 0.5};
  front.box_max = {0.4, 0.4, 1.05};
  Segmenter segmenter(front);
  CylinderMap map;
  map.fit(flat, segmenter.run(flat), 0.03);
  EXPECT_FALSE(map.valid());
  EXPECT_NE(std::string(map.reason()).find("not cylinder-like"), std::string::npos) << map.reason();

  CylinderSceneOptions trunk;
  trunk.radius_m = trunk.end_radius_m = 0.16;  // a torso's size
  trunk.half_length_m = 0.3;
  trunk.axis_distance_m = 1.2;
  const Frames big = limbFrames(trunk, 1);
  RegionSpec wide = limbBox();
  wide.box_min = {-0.6, -0.4, 0.5};
  wide.box_max = {0.6, 0.4, 1.5};
  Segmenter s2(wide);
  map.fit(*big.frames[0], s2.run(*big.frames[0]), 0.03);
  EXPECT_FALSE(map.valid());
  EXPECT_NE(std::string(map.reason()).find("not cylinder-like"), std::string::npos) << map.reason();
  // The same limb with a narrower radius range accepted: the radius test is what refused it.
  CylinderMapConfig any;
  any.max_radius_m = 0.3;
  CylinderMap loose(any);
  loose.fit(*big.frames[0], s2.run(*big.frames[0]), 0.03);
  EXPECT_TRUE(loose.valid()) << loose.reason();
  EXPECT_NEAR(loose.radius_m(), 0.16, 0.01);
}

// The engine's mapper wraps a limb routine's square round the limb and follows a moving one: the
// point under a fixed canonical point moves smoothly and stays on the limb, normals near the truth.
TEST(CylinderMap, FitterMapperUsesItForLimbsAndFollowsAMovingOne) {
  std::string error;
  auto routine = routineForPath("sinusoid", &error);
  ASSERT_TRUE(routine) << error;
  routine->region_spec = "box:-0.3,0.3,-0.2,0.2,0.5,1.3";
  FitterMapper back_mapper;
  ASSERT_TRUE(back_mapper.configure(*routine, &error)) << error;
  EXPECT_EQ(back_mapper.fitter().config().shape, MapShape::Rows);
  routine->region = "arm";
  FitterMapper mapper;
  ASSERT_TRUE(mapper.configure(*routine, &error)) << error;
  EXPECT_EQ(mapper.fitter().config().shape, MapShape::Cylinder);

  CylinderSceneOptions o;
  o.moving = true;
  const CylinderScene scene(o);
  SimulatedCamera camera(std::make_unique<CylinderScene>(o), 30.0, 9, NoiseMode::KinectV2);
  Eigen::Vector2d last_px = Eigen::Vector2d::Constant(std::nan(""));
  double worst_deg = 0.0, worst_jump_px = 0.0;
  int ok = 0;
  // Five seconds at 30 frames a second (poses on every third): the limb swings by up to 8° and bobs 2 cm.
  for (int i = 0; i < 150; ++i) {
    const std::uint64_t seq = static_cast<std::uint64_t>(i);
    const double t = static_cast<double>(seq) / 30.0;
    ASSERT_TRUE(mapper.update(camera.renderFrame(seq)).ok()) << "frame " << i;
    const Eigen::Vector2d px = mapper.pixelOf({0.5, 0.5});
    if (last_px.allFinite()) worst_jump_px = std::max(worst_jump_px, (px - last_px).norm());
    last_px = px;
    if (i % 3 != 0) continue;
    for (const Eigen::Vector2d& q : {Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(0.2, 0.3), Eigen::Vector2d(0.8, 0.8)}) {
      const MappedPose p = mapper.map(q, Eigen::Vector2d::UnitY(), 0.0);
      if (!p.ok()) {
        std::printf("frame %d (%.1f, %.1f): %s\n", i, q.x(), q.y(), p.reason.c_str());
        continue;
      }
      ++ok;
      const Eigen::Vector3d n = p.pose.orientation.toRotationMatrix() * -Eigen::Vector3d::UnitZ();
      if (i >= 30) worst_deg = std::max(worst_deg, angleDeg(n, scene.trueNormal(p.pose.position, t)));
    }
  }
  std::printf("moving limb: %d of 150 poses, worst normal %.2f° (after 1 s), worst step of the map %.2f px/frame\n", ok,
              worst_deg, worst_jump_px);
  EXPECT_EQ(ok, 150);
  EXPECT_LT(worst_deg, 3.0);
  // The rate limit: the axis point moves at most map_max_step_px (2 px at its depth) a frame.
  EXPECT_LT(worst_jump_px, 4.0);
}

}  // namespace
}  // namespace bath
