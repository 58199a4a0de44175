// The canonical map built in 3-D (engine/plane_map.h): on a box face turned about an image axis
// (a trapezoid in the image) canonical lines run along the face's own edges, where the image-affine
// CanonicalMap's do not; the map is a homography and its inverse; the side face does not tilt it.
#include "engine/plane_map.h"
#include "engine/synthetic_box_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace bath {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Scene {
  SyntheticBoxScene box;
  DepthFrame frame;
  Segmentation region;
  Eigen::Matrix3d r;  // the box's axes
};

// The paper's box experiment: a 0.40 x 0.30 m face 1 m away, turned about y then z, with its side
// face in view, segmented by the paper's Cartesian filter.
Scene boxScene(double about_y_deg, double about_z_deg, DepthNoise noise = DepthNoise::KinectV2, unsigned seed = 7) {
  Scene s;
  s.r = (Eigen::AngleAxisd(about_z_deg * kDeg, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(about_y_deg * kDeg, Eigen::Vector3d::UnitY()))
            .toRotationMatrix();
  s.box.half_extents_m = {0.20, 0.15, 0.15};
  s.box.box_pose = Eigen::Translation3d(0.0, 0.0, 1.15) * Eigen::Isometry3d(s.r);
  s.box.noise = noise;
  std::mt19937 rng(seed);
  s.frame = renderSyntheticBoxScene(s.box, rng);
  RegionSpec spec;
  spec.kind = RegionKind::Box;
  spec.box_min = {-0.6, -0.6, 0.5};
  spec.box_max = {0.6, 0.6, 1.5};
  Segmenter seg(spec);
  s.region = seg.run(s.frame);
  return s;
}

// Where the pixel's ray meets the true face plane, in the face's own coordinates (metres from the
// face's centre along its x and y edges).
Eigen::Vector2d onTrueFace(const Scene& s, const Eigen::Vector2d& px) {
  const Intrinsics& k = s.frame.intrinsics;
  const Eigen::Vector3d ray((px.x() - k.cx) / k.fx, (px.y() - k.cy) / k.fy, 1.0);
  const Eigen::Vector3d n = s.box.frontFaceNormal(), c = s.box.frontFaceCentre();
  const Eigen::Vector3d p = (n.dot(c) / n.dot(ray)) * ray - c;
  return {p.dot(s.r.col(0)), p.dot(s.r.col(1))};
}

// Angle (deg) between the face direction an image step `dir` at `px` takes on the true face and
// the face's own x edge.
double headingOffEdge_deg(const Scene& s, const Eigen::Vector2d& px, const Eigen::Vector2d& dir) {
  const Eigen::Vector2d a = onTrueFace(s, px), b = onTrueFace(s, px + 4.0 * dir.normalized());
  const Eigen::Vector2d d = b - a;
  return std::abs(std::atan2(d.y(), d.x())) / kDeg;
}

TEST(PlaneMap, FitsTheFrontFaceOfATurnedBoxNotItsSideFace) {
  const Scene s = boxScene(15.0, 0.0);
  ASSERT_TRUE(s.region.valid());
  PlaneMap map;
  map.fit(s.frame, s.region);
  ASSERT_TRUE(map.valid());
  const Eigen::Vector3d n = s.box.frontFaceNormal();
  EXPECT_LT(std::acos(std::min(1.0, map.normal().dot(n))) / kDeg, 0.2);
  EXPECT_LT(std::acos(std::min(1.0, map.axisX().dot(s.r.col(0)))) / kDeg, 0.3);
  EXPECT_LT(std::acos(std::min(1.0, map.axisY().dot(s.r.col(1)))) / kDeg, 0.3);
  EXPECT_NEAR(map.width_m(), 0.40, 0.008);
  EXPECT_NEAR(map.height_m(), 0.30, 0.008);
  EXPECT_LT((map.centre() - s.box.frontFaceCentre()).norm(), 0.006);
}

TEST(PlaneMap, CanonicalLinesRunAlongTheFacesOwnEdgesWhereTheImageAffineMapsDoNot) {
  const Scene s = boxScene(15.0, 0.0);
  PlaneMap plane;
  plane.fit(s.frame, s.region);
  ASSERT_TRUE(plane.valid());
  CanonicalMap affine;
  affine.fit(s.region, MapRotation::PrincipalAxis);
  ASSERT_TRUE(affine.valid());
  double worst_plane = 0.0, worst_affine = 0.0;
  for (double y : {0.1, 0.3, 0.5, 0.7, 0.9})
    for (double x : {0.2, 0.5, 0.8}) {
      const Eigen::Vector2d q(x, y), d(1.0, 0.0);
      worst_plane = std::max(worst_plane, headingOffEdge_deg(s, plane.toImage(q), plane.directionToImage(q, d)));
      worst_affine = std::max(worst_affine, headingOffEdge_deg(s, affine.toImage(q), affine.directionToImage(q, d)));
      // And the canonical point lands where it should on the face: x widths and y heights in.
      const Eigen::Vector2d on_face = onTrueFace(s, plane.toImage(q));
      EXPECT_NEAR(on_face.x(), (x - 0.5) * 0.40, 0.006) << x << "," << y;
      EXPECT_NEAR(on_face.y(), (y - 0.5) * 0.30, 0.006) << x << "," << y;
    }
  EXPECT_LT(worst_plane, 0.3);
  // The trapezoid: the affine map's rows off the centre leave the edge by about a degree or more.
  EXPECT_GT(worst_affine, 0.8);
}

TEST(PlaneMap, FollowsATurnAboutTheOpticalAxis) {
  const Scene s = boxScene(0.0, 12.0);
  PlaneMap map;
  map.fit(s.frame, s.region);
  ASSERT_TRUE(map.valid());
  EXPECT_LT(std::acos(std::min(1.0, map.axisX().dot(s.r.col(0)))) / kDeg, 0.3);
  const Eigen::Vector2d q(0.5, 0.2);
  EXPECT_LT(headingOffEdge_deg(s, map.toImage(q), map.directionToImage(q, {1.0, 0.0})), 0.3);
}

TEST(PlaneMap, IsAHomographyWithAnExactInverseAndJacobian) {
  const Scene s = boxScene(10.0, 5.0, DepthNoise::None);
  PlaneMap map;
  map.fit(s.frame, s.region);
  ASSERT_TRUE(map.valid());
  for (const Eigen::Vector2d& q : {Eigen::Vector2d(0.1, 0.2), Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(0.9, 0.95)}) {
    EXPECT_LT((map.toCanonical(map.toImage(q)) - q).norm(), 1e-9);
    const Eigen::Vector2d d(0.3, -0.7);
    const double h = 1e-6;
    const Eigen::Vector2d numeric = (map.toImage(q + h * d) - map.toImage(q - h * d)) / (2.0 * h);
    EXPECT_LT((numeric - map.directionToImage(q, d)).norm(), 1e-4 * numeric.norm());
  }
  // A canonical straight line is a straight image line (a homography), not a curve.
  const Eigen::Vector2d a = map.toImage({0.0, 0.3}), b = map.toImage({1.0, 0.3}), m = map.toImage({0.37, 0.3});
  const Eigen::Vector2d ab = (b - a).normalized();
  EXPECT_LT(std::abs(ab.x() * (m - a).y() - ab.y() * (m - a).x()), 1e-9);
}

TEST(PlaneMap, InsetShrinksTheRectangleAboutItsCentre) {
  const Scene s = boxScene(0.0, 0.0, DepthNoise::None);
  PlaneMap map;
  map.fit(s.frame, s.region);
  ASSERT_TRUE(map.valid());
  const Eigen::Vector3d c = map.centre();
  const double w = map.width_m();
  map.inset(0.1);
  EXPECT_LT((map.centre() - c).norm(), 1e-12);
  EXPECT_NEAR(map.width_m(), 0.8 * w, 1e-12);
}

TEST(PlaneMap, NoFaceGivesNoMapAndNaNPixels) {
  const Scene s = boxScene(0.0, 0.0);
  PlaneMap map;
  EXPECT_EQ(map.status(), CanonicalMapStatus::Unfitted);
  Segmentation empty;
  map.fit(s.frame, empty);
  EXPECT_EQ(map.status(), CanonicalMapStatus::Degenerate);
  EXPECT_FALSE(map.toImage({0.5, 0.5}).allFinite());
  EXPECT_FALSE(map.toCanonical({256.0, 212.0}).allFinite());
  // A region of a few pixels is not a face.
  Segmentation tiny = s.region;
  std::fill(tiny.mask.begin(), tiny.mask.end(), 0);
  tiny.mask[static_cast<std::size_t>(212) * tiny.width + 256] = 1;
  map.fit(s.frame, tiny);
  EXPECT_FALSE(map.valid());
  // Every depth NaN (a dropped frame's content): no map either.
  DepthFrame holes = s.frame;
  std::fill(holes.depth_m.begin(), holes.depth_m.end(), DepthFrame::kNoReturn);
  map.fit(holes, s.region);
  EXPECT_FALSE(map.valid());
}

}  // namespace
}  // namespace bath
