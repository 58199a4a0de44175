// Accuracy on real depth: the three PCL grabber frames of cardboard boxes (Kinect v1 class, 640x480).
// Ground truth, as in the paper, is a plane fitted to the whole front face of the big box (RANSAC,
// then least squares on its inliers); every pose fitted along the path must agree with it.
#include "engine/path_fit.h"
#include "engine/path_library.h"
#include "unit/perception_support.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace bath {
namespace {

const std::string kBoxesDir = std::string(BATH_SHARED_DATA_DIR) + "/pcl_grabber_boxes";

std::vector<std::string> depthFiles() {
  std::vector<std::string> files;
  if (!std::filesystem::is_directory(kBoxesDir)) return files;
  for (const auto& entry : std::filesystem::directory_iterator(kBoxesDir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 11 && name.substr(name.size() - 11) == "_depth.tiff") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// 16-bit depth in millimetres, 0 = no return; intrinsics from the frames' XML (fx=fy=525, c=(320,240)).
std::shared_ptr<DepthFrame> loadFrame(const std::string& path) {
  const cv::Mat mm = cv::imread(path, cv::IMREAD_ANYDEPTH);
  if (mm.empty() || mm.type() != CV_16UC1) return nullptr;
  auto frame = std::make_shared<DepthFrame>();
  frame->intrinsics = Intrinsics::kinectV1();
  frame->depth_m.resize(static_cast<std::size_t>(mm.cols) * mm.rows);
  for (int v = 0; v < mm.rows; ++v)
    for (int u = 0; u < mm.cols; ++u) {
      const std::uint16_t z = mm.at<std::uint16_t>(v, u);
      frame->depth_m[static_cast<std::size_t>(v) * mm.cols + u] = z == 0 ? DepthFrame::kNoReturn : z * 0.001f;
    }
  return frame;
}

RegionSpec rect(int u0, int v0, int u1, int v1) {
  RegionSpec spec;
  spec.kind = RegionKind::Rect;
  spec.rect_u0 = u0;
  spec.rect_v0 = v0;
  spec.rect_u1 = u1;
  spec.rect_v1 = v1;
  return spec;
}

// The front face of the big box spans roughly u 130..380, v 145..310 in these frames; the table it
// stands on continues its lower edge, so the truth is the dominant plane of a generous rectangle.
test::Plane faceTruth(const DepthFrame& frame) {
  Segmenter seg(rect(135, 150, 375, 305));
  const Segmentation& s = seg.run(frame);
  std::vector<Eigen::Vector3d> pts;
  for (int v = 0; v < s.height; ++v)
    for (int u = 0; u < s.width; ++u)
      if (s.inside(u, v)) pts.push_back(frame.intrinsics.backProject(u, v, frame.at(u, v)));
  return test::ransacPlane(pts, 0.006);
}

TEST(RealBoxes, TheThreeGrabberFramesAreThere) {
  const auto files = depthFiles();
  ASSERT_EQ(files.size(), 3u) << "expected three *_depth.tiff files in " << kBoxesDir;
  for (const auto& f : files) ASSERT_TRUE(loadFrame(f)) << "cannot read " << f;
}

struct FaceErrors {
  double mean_deg = 0.0;
  double worst_deg = 0.0;
  double mean_normal_deg = 0.0;  // angle between the average fitted normal and the truth
};

// Fits the sinusoid on the box face of every frame and compares each preview pose with the face.
void fitOnFace(double window_radius_m, const std::function<void(const FaceErrors&)>& check) {
  auto path = makeLibraryPath("sinusoid", nullptr);
  ASSERT_TRUE(path);
  PathFitterConfig config;
  config.region = rect(165, 175, 355, 290);
  config.pose.window_radius_m = window_radius_m;
  config.pose.max_window_px = 80;
  PathFitter fitter(config, *path);
  const auto files = depthFiles();
  ASSERT_EQ(files.size(), 3u);
  for (const auto& file : files) {
    auto frame = loadFrame(file);
    ASSERT_TRUE(frame);
    const test::Plane truth = faceTruth(*frame);
    ASSERT_GT(truth.inliers, 20000) << "the face plane should hold most of the rectangle";
    fitter.update(frame, 0.5);
    ASSERT_TRUE(fitter.segmentation().valid()) << fitter.segmentation().reason;
    ASSERT_EQ(fitter.validPreviewCount(), static_cast<int>(fitter.preview().size()));
    FaceErrors e;
    Eigen::Vector3d normal_sum = Eigen::Vector3d::Zero();
    for (const SurfacePose& pose : fitter.preview()) {
      ASSERT_TRUE(pose.valid()) << pose.reason << " at pixel " << pose.pixel.transpose();
      const double err = test::angleDeg(pose.normal_cam, truth.normal);
      e.worst_deg = std::max(e.worst_deg, err);
      e.mean_deg += err / static_cast<double>(fitter.preview().size());
      normal_sum += pose.normal_cam;
      // The point lies on the face plane too (quantisation is about 2 mm at this range).
      EXPECT_LT(std::abs(truth.normal.dot(pose.point_cam - truth.point)), 0.006);
    }
    e.mean_normal_deg = test::angleDeg(normal_sum.normalized(), truth.normal);
    std::printf("%s, %.0f cm window: normal vs RANSAC face plane: mean %.2f deg, worst %.2f deg, "
                "average normal %.2f deg off, %zu poses\n",
                std::filesystem::path(file).filename().c_str(), window_radius_m * 100, e.mean_deg, e.worst_deg,
                e.mean_normal_deg, fitter.preview().size());
    EXPECT_TRUE(fitter.current().valid());
    check(e);
  }
}

// The cardboard face is not flat at the scale of a 3 cm window (it bows by a few millimetres), so
// the truth of the whole face is met by windows the size of a palm.
TEST(RealBoxes, SinusoidOnTheBoxFaceWithSixCentimetreWindowsIsWithinTwoDegreesOfTheRansacPlane) {
  fitOnFace(0.06, [](const FaceErrors& e) {
    EXPECT_LT(e.worst_deg, 2.0);
    EXPECT_LT(e.mean_deg, 1.0);
  });
}

// With the default 3 cm window the local normals scatter about the face plane without bias: their
// average agrees with it, so the scatter is the surface, not the estimator.
TEST(RealBoxes, ThreeCentimetreWindowsScatterAboutTheFacePlaneWithoutBias) {
  fitOnFace(0.03, [](const FaceErrors& e) {
    EXPECT_LT(e.mean_normal_deg, 0.5);
    EXPECT_LT(e.mean_deg, 1.6);
    EXPECT_LT(e.worst_deg, 6.0);
  });
}

TEST(RealBoxes, HolesInRealDepthGiveInvalidPosesNotMadeUpOnes) {
  const auto files = depthFiles();
  ASSERT_FALSE(files.empty());
  auto frame = loadFrame(files.front());
  ASSERT_TRUE(frame);
  // Punch a hole the size of a hand into the face, as an occluding arm would.
  for (int v = 200; v < 260; ++v)
    for (int u = 220; u < 290; ++u) frame->depth_m[static_cast<std::size_t>(v) * 640 + u] = DepthFrame::kNoReturn;
  SurfacePoseEstimator est;
  const SurfacePose pose = est.estimate(*frame, nullptr, {255.0, 230.0}, {1.0, 0.0});
  EXPECT_FALSE(pose.valid());
  EXPECT_STRNE(pose.reason, "");
}

}  // namespace
}  // namespace bath
