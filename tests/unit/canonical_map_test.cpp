// The canonical <-> image bijection: scaling to the bounding box, the optional principal-axis
// rotation, the region-shaped (Rows) map, and the inverses.
#include "engine/canonical_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>

namespace bath {
namespace {

Segmentation maskOf(int w, int h, const std::function<bool(int, int)>& inside) {
  Segmentation s;
  s.width = w;
  s.height = h;
  s.mask.assign(static_cast<std::size_t>(w) * h, 0);
  PixelBox b{w, -1, h, -1};
  double n = 0, su = 0, sv = 0, suu = 0, svv = 0, suv = 0;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      if (inside(u, v)) {
        s.mask[static_cast<std::size_t>(v) * w + u] = 1;
        b.u_min = std::min(b.u_min, u);
        b.u_max = std::max(b.u_max, u);
        b.v_min = std::min(b.v_min, v);
        b.v_max = std::max(b.v_max, v);
        n += 1;
        su += u;
        sv += v;
        suu += u * u;
        svv += v * v;
        suv += u * v;
      }
  s.bbox = b;
  s.pixel_count = static_cast<int>(n);
  s.centroid_px = {su / n, sv / n};
  s.covariance_px2 << suu / n - s.centroid_px.x() * s.centroid_px.x(), suv / n - s.centroid_px.x() * s.centroid_px.y(),
      suv / n - s.centroid_px.x() * s.centroid_px.y(), svv / n - s.centroid_px.y() * s.centroid_px.y();
  s.status = RegionStatus::Valid;
  s.reason = "";
  return s;
}

TEST(CanonicalMap, UnitSquareCornersLandOnTheBoundingBoxCorners) {
  const CanonicalMap map = CanonicalMap::fromBox({100, 300, 50, 250});
  ASSERT_TRUE(map.valid());
  EXPECT_TRUE(map.toImage({0, 0}).isApprox(Eigen::Vector2d(100, 50)));
  EXPECT_TRUE(map.toImage({1, 1}).isApprox(Eigen::Vector2d(300, 250)));
  EXPECT_TRUE(map.toImage({1, 0}).isApprox(Eigen::Vector2d(300, 50)));
  EXPECT_TRUE(map.toImage({0.5, 0.25}).isApprox(Eigen::Vector2d(200, 100)));
  // Anisotropic: a canonical step in x is 200 px, in y 200 px here, and the direction map is linear.
  EXPECT_TRUE(map.directionToImage({0.5, 0.5}, {0, 1}).isApprox(Eigen::Vector2d(0, 200)));
}

TEST(CanonicalMap, ImageToCanonicalInvertsCanonicalToImage) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const CanonicalMap map = CanonicalMap::fromBox({37, 411, 12, 300});
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector2d q(unit(rng), unit(rng));
    EXPECT_LT((map.toCanonical(map.toImage(q)) - q).norm(), 1e-12);
    const Eigen::Vector2d p(37 + 374 * unit(rng), 12 + 288 * unit(rng));
    EXPECT_LT((map.toImage(map.toCanonical(p)) - p).norm(), 1e-9);
  }
}

TEST(CanonicalMap, RotatedMapFollowsATiltedRegionAndStaysABijection) {
  // A 200 x 60 pixel strip turned 30° in the image.
  const double a = 30.0 * std::numbers::pi / 180.0;
  const Eigen::Vector2d c(256, 212), ax(std::cos(a), std::sin(a)), ay(-std::sin(a), std::cos(a));
  const Segmentation seg = maskOf(512, 424, [&](int u, int v) {
    const Eigen::Vector2d d = Eigen::Vector2d(u, v) - c;
    return std::abs(d.dot(ax)) <= 100 && std::abs(d.dot(ay)) <= 30;
  });
  CanonicalMap map;
  map.fit(seg, MapRotation::PrincipalAxis);
  ASSERT_TRUE(map.valid());
  EXPECT_NEAR(map.angle_rad(), a, 0.01);
  // The centre of the unit square is the strip's centre; its x edge runs along the strip.
  EXPECT_LT((map.toImage({0.5, 0.5}) - c).norm(), 1.0);
  EXPECT_NEAR(map.directionToImage({0.5, 0.5}, {1, 0}).norm(), 200.0, 2.0);
  EXPECT_NEAR(map.directionToImage({0.5, 0.5}, {0, 1}).norm(), 60.0, 2.0);
  // Every canonical corner lands on the strip (within a pixel).
  for (const Eigen::Vector2d& q : {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(1, 1)}) {
    const Eigen::Vector2d d = map.toImage(q) - c;
    EXPECT_LT(std::abs(d.dot(ax)), 101.5);
    EXPECT_LT(std::abs(d.dot(ay)), 31.5);
  }
  for (double x = 0; x <= 1.0; x += 0.1)
    for (double y = 0; y <= 1.0; y += 0.1) {
      const Eigen::Vector2d q(x, y);
      EXPECT_LT((map.toCanonical(map.toImage(q)) - q).norm(), 1e-12);
    }
  // The unrotated map of the same region is looser: its box is the axis-aligned hull.
  CanonicalMap plain;
  plain.fit(seg, MapRotation::None);
  EXPECT_DOUBLE_EQ(plain.angle_rad(), 0.0);
  EXPECT_GT(std::abs(plain.jacobian().determinant()), 2.0 * std::abs(map.jacobian().determinant()));
}

TEST(CanonicalMap, RotationStaysWithinFortyFiveDegreesOfTheImageAxes) {
  // A strip turned 80° is mapped with canonical x along its short axis (-10°), not flipped around.
  const double a = 80.0 * std::numbers::pi / 180.0;
  const Eigen::Vector2d c(256, 212), ax(std::cos(a), std::sin(a)), ay(-std::sin(a), std::cos(a));
  const Segmentation seg = maskOf(512, 424, [&](int u, int v) {
    const Eigen::Vector2d d = Eigen::Vector2d(u, v) - c;
    return std::abs(d.dot(ax)) <= 150 && std::abs(d.dot(ay)) <= 40;
  });
  CanonicalMap map;
  map.fit(seg, MapRotation::PrincipalAxis);
  ASSERT_TRUE(map.valid());
  EXPECT_NEAR(map.angle_rad(), -10.0 * std::numbers::pi / 180.0, 0.01);
  EXPECT_GT(map.directionToImage({0.5, 0.5}, {1, 0}).x(), 0.0);
  EXPECT_GT(map.directionToImage({0.5, 0.5}, {0, 1}).y(), 0.0);
}

TEST(CanonicalMap, DegenerateOrMissingRegionGivesNoMap) {
  EXPECT_EQ(CanonicalMap::fromBox({10, 10, 0, 100}).status(), CanonicalMapStatus::Degenerate);
  EXPECT_EQ(CanonicalMap::fromBox({}).status(), CanonicalMapStatus::Degenerate);
  EXPECT_EQ(CanonicalMap().status(), CanonicalMapStatus::Unfitted);
  Segmentation empty;
  CanonicalMap map;
  map.fit(empty, MapRotation::None);
  EXPECT_FALSE(map.valid());
}

// A body-like region: a torso narrowing to a waist, with the corners of its box off the body.
double torsoHalfWidth(int v) {
  const double t = (v - 80) / 260.0;                          // 0 at the shoulders, 1 at the hips
  return 120.0 - 60.0 * std::sin(t * std::numbers::pi * 0.8);  // waist in the lower part
}

Segmentation torso() {
  return maskOf(512, 424, [](int u, int v) { return v >= 80 && v <= 340 && std::abs(u - 256.0) <= torsoHalfWidth(v); });
}

double distanceToEdge(const Segmentation& seg, const Eigen::Vector2d& p) {
  const long u0 = std::lround(p.x()), v0 = std::lround(p.y());
  if (u0 < 0 || v0 < 0 || u0 >= seg.width || v0 >= seg.height || !seg.inside(static_cast<int>(u0), static_cast<int>(v0)))
    return -1.0;
  double best = 1e9;
  for (int v = 0; v < seg.height; v += 1)
    for (int u = static_cast<int>(u0) - 60; u <= u0 + 60; ++u) {
      if (u < 0 || u >= seg.width || std::abs(v - v0) > 60) continue;
      if (!seg.inside(u, v)) best = std::min(best, std::hypot(u - p.x(), v - p.y()));
    }
  return best;
}

TEST(CanonicalMap, RowsMapKeepsTheWholeSquareAMarginInsideTheRegion) {
  const Segmentation seg = torso();
  CanonicalMap rows, box;
  rows.fit(seg, MapRotation::None, MapShape::Rows, 10.0);
  box.fit(seg, MapRotation::None, MapShape::Box);
  ASSERT_TRUE(rows.valid());
  ASSERT_EQ(rows.shape(), MapShape::Rows);
  int box_off = 0;
  for (double x = 0.0; x <= 1.0001; x += 0.05)
    for (double y = 0.0; y <= 1.0001; y += 0.05) {
      // Interpolation between profile rows may cut a corner by a few pixels: 7 of the 10 px remain.
      EXPECT_GE(distanceToEdge(seg, rows.toImage({x, y})), 7.0) << "canonical " << x << ", " << y;
      if (distanceToEdge(seg, box.toImage({x, y})) < 0.0) ++box_off;
    }
  // The check can fail: on the bounding box the corners beside the waist are off the region.
  EXPECT_GT(box_off, 20);
  // The rows still reach the region's extent, less the margin: at the top, the narrowest row a window
  // there reaches (10 px below the inset top, at v = 100).
  EXPECT_NEAR(rows.toImage({0.0, 0.0}).x(), 256 - torsoHalfWidth(100) + 10, 2.0);
  EXPECT_GT(rows.toImage({0.0, 0.75}).x(), box.toImage({0.0, 0.75}).x() + 30.0);
  EXPECT_LT(rows.meanRowWidth(), 0.9);
}

TEST(CanonicalMap, RowsMapIsABijectionWithItsOwnJacobian) {
  const Segmentation seg = torso();
  CanonicalMap map;
  map.fit(seg, MapRotation::None, MapShape::Rows, 10.0);
  ASSERT_TRUE(map.valid());
  for (double x = 0.02; x <= 1.0; x += 0.1)
    for (double y = 0.02; y <= 1.0; y += 0.1) {
      const Eigen::Vector2d q(x, y);
      EXPECT_LT((map.toCanonical(map.toImage(q)) - q).norm(), 1e-9);
      // The direction map is the derivative of toImage (within one profile row: finite differences).
      for (const Eigen::Vector2d& d : {Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(0.6, -0.8)}) {
        const double h = 1e-6;
        const Eigen::Vector2d numeric = (map.toImage(q + h * d) - map.toImage(q)) / h;
        EXPECT_LT((map.directionToImage(q, d) - numeric).norm(), 1e-3 * numeric.norm() + 1e-6);
      }
    }
  // The parameters carry the whole map.
  const CanonicalMap copy = CanonicalMap::fromParams(map.params());
  ASSERT_TRUE(copy.valid());
  EXPECT_EQ(copy.shape(), MapShape::Rows);
  EXPECT_LT((copy.toImage({0.3, 0.8}) - map.toImage({0.3, 0.8})).norm(), 1e-12);
  EXPECT_EQ(CanonicalMap::fromParams(CanonicalMap::fromBox({1, 100, 1, 50}).params()).shape(), MapShape::Box);
}

TEST(CanonicalMap, RowsMapFollowsATiltedRegion) {
  // A trapezoid turned 20°: the rotated Rows map keeps every point on it too.
  const double a = 20.0 * std::numbers::pi / 180.0;
  const Eigen::Vector2d c(256, 212), ax(std::cos(a), std::sin(a)), ay(-std::sin(a), std::cos(a));
  const Segmentation seg = maskOf(512, 424, [&](int u, int v) {
    const Eigen::Vector2d d = Eigen::Vector2d(u, v) - c;
    const double along = d.dot(ay);  // -80 .. 80
    return std::abs(along) <= 80 && std::abs(d.dot(ax)) <= 140 - 0.5 * (along + 80);
  });
  CanonicalMap map;
  map.fit(seg, MapRotation::PrincipalAxis, MapShape::Rows, 8.0);
  ASSERT_TRUE(map.valid());
  for (double x = 0.0; x <= 1.0001; x += 0.1)
    for (double y = 0.0; y <= 1.0001; y += 0.1) EXPECT_GE(distanceToEdge(seg, map.toImage({x, y})), 5.0);
}

TEST(CanonicalMap, RowsMapOfARegionWithARowMissingStaysContinuous) {
  // A gap across the region (a towel over the back): the rows there take their neighbours' extent.
  const Segmentation seg = maskOf(512, 424, [](int u, int v) {
    return v >= 100 && v <= 300 && !(v >= 190 && v <= 205) && std::abs(u - 256) <= (v < 200 ? 100 : 60);
  });
  CanonicalMap map;
  map.fit(seg, MapRotation::None, MapShape::Rows, 6.0);
  ASSERT_TRUE(map.valid());
  double prev = map.toImage({0.0, 0.0}).x();
  for (double y = 0.0; y <= 1.0001; y += 0.01) {
    const double u = map.toImage({0.0, y}).x();
    EXPECT_LT(std::abs(u - prev), 15.0);  // no jump bigger than the step between two profile rows
    prev = u;
  }
}

}  // namespace
}  // namespace bath
