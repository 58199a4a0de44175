// Accuracy on real depth: the three PCL grabber frames of cardboard boxes (Kinect v1 class, 640x480).
// Ground truth, as in the paper, is a plane fitted to the whole front face of the big box (RANSAC,
// then least squares on its inliers); every pose fitted along the path must agree with it.
#include "devices/image_grabber_sequence.h"
#include "engine/path_fit.h"
#include "engine/path_library.h"
#include "unit/perception_support.h"

#include <gtest/gtest.h>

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

// Frame `index` of the folder, read as the `seq:` camera reads it: intrinsics from the frames' XML,
// the sensor's depth steps.
std::shared_ptr<DepthFrame> loadFrame(std::size_t index) {
  auto sequence = ImageGrabberSequence::open(kBoxesDir, nullptr);
  if (!sequence || index >= sequence->size()) return nullptr;
  return sequence->read(index, nullptr);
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
  for (std::size_t i = 0; i < files.size(); ++i) {
    auto frame = loadFrame(i);
    ASSERT_TRUE(frame) << "cannot read " << files[i];
    EXPECT_EQ(frame->width(), 640);
  }
}

struct FaceErrors {
  double mean_deg = 0.0;
  double worst_deg = 0.0;
  double mean_normal_deg = 0.0;  // angle between the average fitted normal and the truth
};

// Fits the sinusoid on the box face of every frame and compares each preview pose with the face.
// `config` holds everything but the region; `sensor_steps` false fits as if the depth were not
// quantised (the window then keeps its configured radius).
void fitOnFace(PathFitterConfig config, bool sensor_steps, const std::function<void(const FaceErrors&)>& check) {
  auto path = makeLibraryPath("sinusoid", nullptr);
  ASSERT_TRUE(path);
  config.region = rect(165, 175, 355, 290);
  PathFitter fitter(config, *path);
  const auto files = depthFiles();
  ASSERT_EQ(files.size(), 3u);
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::string& file = files[i];
    auto frame = loadFrame(i);
    ASSERT_TRUE(frame) << file;
    ASSERT_GT(frame->depth_step_per_m2, 0.0f) << "the grabber reader knows the sensor's depth steps";
    if (!sensor_steps) frame->depth_step_per_m2 = 0.0f;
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
    const double z = truth.point.z();
    std::printf("%s, window %.1f cm at the face's %.2f m: normal vs RANSAC face plane: mean %.2f deg, worst %.2f deg, "
                "average normal %.2f deg off, %zu poses\n",
                std::filesystem::path(file).filename().c_str(), 100 * SurfacePoseEstimator(config.pose).windowRadius(*frame, z),
                z, e.mean_deg, e.worst_deg, e.mean_normal_deg, fitter.preview().size());
    EXPECT_TRUE(fitter.current().valid());
    check(e);
  }
}

// What `bathassist-cli fit` does with its defaults: on this Kinect-v1-class data the window grows
// with the sensor's depth steps (6.1 cm at the face's 0.82 m), and every normal along the path is
// within 2 degrees of the face's RANSAC plane.
TEST(RealBoxes, SinusoidOnTheBoxFaceWithDefaultSettingsIsWithinTwoDegreesOfTheRansacPlane) {
  fitOnFace(PathFitterConfig{}, true, [](const FaceErrors& e) {
    EXPECT_LT(e.worst_deg, 2.0);
    EXPECT_LT(e.mean_deg, 1.0);
  });
}

// A fixed 3 cm window, depth steps ignored: the local normals scatter about the face plane (the
// face's cm-scale relief and the depth terraces) without bias, so their average still agrees.
TEST(RealBoxes, ThreeCentimetreWindowsScatterAboutTheFacePlaneWithoutBias) {
  PathFitterConfig config;
  config.pose.window_radius_m = 0.03;
  fitOnFace(config, false, [](const FaceErrors& e) {
    EXPECT_LT(e.mean_normal_deg, 0.5);
    EXPECT_LT(e.mean_deg, 1.6);
    EXPECT_LT(e.worst_deg, 6.0);
    EXPECT_GT(e.worst_deg, 2.0) << "if this holds, the larger default window on this sensor is no longer needed";
  });
}

TEST(RealBoxes, TheWindowGrowsWithTheSensorsDepthStepsOnlyUpToItsCap) {
  DepthFrame frame;
  SurfacePoseEstimator est;
  EXPECT_DOUBLE_EQ(est.windowRadius(frame, 1.0), 0.03);  // no depth steps: the configured radius
  frame.depth_step_per_m2 = kStructuredLightDepthStepPerM2;
  EXPECT_DOUBLE_EQ(est.windowRadius(frame, 0.5), 0.03);  // 0.7 mm steps: 3 cm is already 32 steps
  EXPECT_NEAR(est.windowRadius(frame, 0.82), 32 * 2.85e-3 * 0.82 * 0.82, 1e-6);
  EXPECT_DOUBLE_EQ(est.windowRadius(frame, 2.0), 0.08);  // capped
}

TEST(RealBoxes, HolesInRealDepthGiveInvalidPosesNotMadeUpOnes) {
  const auto files = depthFiles();
  ASSERT_FALSE(files.empty());
  auto frame = loadFrame(0);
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
