// The default SurfaceMapper on synthetic depth: a tilted plane in front of a far wall.
#include "engine/window_pca_mapper.h"

#include <gtest/gtest.h>

#include <cmath>

namespace bath {
namespace {

// A plane through (0, 0, 1) with normal n (towards the camera), limited to |x|,|y| <= half_m,
// in front of a wall at 2.5 m. Optional hole: pixels with u in [hole_u0, hole_u1) give no return.
DepthFramePtr planeFrame(const Eigen::Vector3d& n, double half_m = 0.2, int hole_u0 = -1, int hole_u1 = -1) {
  auto f = std::make_shared<DepthFrame>();
  f->intrinsics = Intrinsics::kinectV2();
  const Intrinsics& k = f->intrinsics;
  f->depth_m.resize(static_cast<std::size_t>(k.width) * k.height);
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const Eigen::Vector3d ray((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      // n . (t*ray - p0) = 0
      const double t = n.dot(Eigen::Vector3d(0, 0, 1)) / n.dot(ray);
      const Eigen::Vector3d p = t * ray;
      float z = (std::abs(p.x()) <= half_m && std::abs(p.y()) <= half_m) ? static_cast<float>(p.z()) : 2.5f;
      if (u >= hole_u0 && u < hole_u1) z = DepthFrame::kNoReturn;
      f->depth_m[static_cast<std::size_t>(v) * k.width + u] = z;
    }
  }
  return f;
}

TEST(WindowPcaMapper, FindsTheNormalOfATiltedPlaneAndAppliesTheStandoff) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.2, -0.1, -1.0).normalized();  // towards the camera
  WindowPcaMapper mapper;
  ASSERT_TRUE(mapper.update(planeFrame(n)).ok());
  const MappedPose p = mapper.map({0.5, 0.5}, {1.0, 0.0}, 0.2);
  ASSERT_TRUE(p.ok()) << p.reason;
  const Eigen::Matrix3d r = p.pose.rotation();
  EXPECT_NEAR(r.col(2).dot(-n), 1.0, 1e-6) << "tool z axis points into the surface";
  EXPECT_GT(r.col(0).x(), 0.9) << "tool x axis follows the canonical +x tangent";
  // The surface point is 0.2 m behind the pose along the tool axis.
  const Eigen::Vector3d surface = p.pose.position + 0.2 * r.col(2);
  EXPECT_NEAR(n.dot(surface - Eigen::Vector3d(0, 0, 1)), 0.0, 1e-3);
  EXPECT_GT(mapper.metresPerUnit(), 0.3);
  EXPECT_LT(mapper.metresPerUnit(), 0.5);
}

TEST(WindowPcaMapper, CanonicalCornersMapToTheRegionsBoundingBox) {
  WindowPcaMapper mapper;
  ASSERT_TRUE(mapper.update(planeFrame(Eigen::Vector3d(0, 0, -1))).ok());
  const Eigen::Vector4i box = mapper.boundingBox();
  // 0.2 m at 1 m with fx = 365 -> 73 px either side of cx = 256.
  EXPECT_NEAR(box[0], 256 - 73, 1);
  EXPECT_NEAR(box[2], 256 + 73, 1);
  const MappedPose near_corner = mapper.map({0.1, 0.1}, {1.0, 0.0}, 0.0);
  ASSERT_TRUE(near_corner.ok()) << near_corner.reason;
  EXPECT_NEAR(near_corner.pose.position.x(), -0.16, 0.005);
  EXPECT_NEAR(near_corner.pose.position.y(), -0.16, 0.005);
  // At the very corner only a quarter of the window lies on the region: no trustworthy pose.
  EXPECT_EQ(mapper.map({0.0, 0.0}, {1.0, 0.0}, 0.0).status, MapStatus::TooFewPixels);
}

TEST(WindowPcaMapper, AWindowInAHoleSaysTooFewPixelsInsteadOfInventingAPose) {
  WindowPcaMapper mapper;
  ASSERT_TRUE(mapper.update(planeFrame(Eigen::Vector3d(0, 0, -1), 0.2, 236, 276)).ok());
  const MappedPose p = mapper.map({0.5, 0.5}, {1.0, 0.0}, 0.2);
  EXPECT_EQ(p.status, MapStatus::TooFewPixels);
  EXPECT_NE(p.reason.find("valid pixels"), std::string::npos);
}

TEST(WindowPcaMapper, AnEmptyFrameIsRegionLostAndMapsNothing) {
  auto f = std::make_shared<DepthFrame>();
  f->intrinsics = Intrinsics::kinectV2();
  f->depth_m.assign(static_cast<std::size_t>(512) * 424, DepthFrame::kNoReturn);
  WindowPcaMapper mapper;
  EXPECT_EQ(mapper.update(f).status, MapStatus::RegionLost);
  EXPECT_EQ(mapper.map({0.5, 0.5}, {1.0, 0.0}, 0.2).status, MapStatus::RegionLost);
  EXPECT_EQ(mapper.update(nullptr).status, MapStatus::NoFrame);
}

}  // namespace
}  // namespace bath
