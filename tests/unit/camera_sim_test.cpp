// The simulated camera: renderer, noise statistics, scenes and their ground truth.
#include "camera_test_support.h"

#include "devices/back_scene.h"
#include "devices/box_scene.h"
#include "devices/depth_renderer.h"
#include "devices/kinect_noise_model.h"
#include "devices/obj_mesh_loader.h"
#include "devices/simulated_camera.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <chrono>
#include <cmath>
#include <iostream>
#include <numbers>

using namespace bath;
using bath::test::sharedData;

namespace {

std::unique_ptr<SimulatedCamera> boxCamera(BoxMotion motion, NoiseMode noise, unsigned seed = 1) {
  return std::make_unique<SimulatedCamera>(std::make_unique<BoxScene>(motion), 30.0, seed, noise);
}

// Normal of the plane fitted (PCA) to the back-projected points of the given pixels.
Eigen::Vector3d fittedNormal(const DepthFrame& f, const std::vector<std::size_t>& pixels) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> pts;
  for (std::size_t i : pixels) {
    const float z = f.depth_m[i];
    if (!std::isfinite(z)) continue;
    pts.push_back(f.intrinsics.backProject(static_cast<double>(i % f.width()), static_cast<double>(i / f.width()), z));
    mean += pts.back();
  }
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) c += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(c);
  Eigen::Vector3d n = es.eigenvectors().col(0);
  return n.z() > 0 ? -n : n;
}

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

}  // namespace

TEST(CameraSim, renderer_draws_a_plane_at_its_exact_depth_with_a_normal_towards_the_camera) {
  DepthRenderer r(Intrinsics::kinectV2());
  Eigen::Isometry3f at = Eigen::Isometry3f::Identity();
  at.translation() = Eigen::Vector3f(0.0f, 0.0f, 1.25f);
  r.draw(makeQuadMesh(0.3f, 0.2f), at);
  // Pixel 256,212 looks straight at the plane; x = ±0.3 m at 1.25 m is ±87.6 px.
  EXPECT_FLOAT_EQ(r.depth_m()[212 * 512 + 256], 1.25f);
  EXPECT_FLOAT_EQ(r.depth_m()[212 * 512 + 256 + 87], 1.25f);
  EXPECT_TRUE(std::isnan(r.depth_m()[212 * 512 + 256 + 89]));
  EXPECT_TRUE(r.normals()[212 * 512 + 256].isApprox(Eigen::Vector3f(0, 0, -1)));
  // A nearer plane hides the farther one (z-buffer), whatever the drawing order.
  at.translation().z() = 0.9f;
  r.draw(makeQuadMesh(0.05f, 0.05f), at);
  at.translation().z() = 1.1f;
  r.draw(makeQuadMesh(0.05f, 0.05f), at);
  EXPECT_FLOAT_EQ(r.depth_m()[212 * 512 + 256], 0.9f);
}

TEST(CameraSim, measured_noise_on_a_flat_patch_at_one_metre_matches_the_model_within_20_percent) {
  auto cam = boxCamera(BoxMotion::Static, NoiseMode::KinectV2);
  double sum = 0, sum2 = 0;
  std::size_t n = 0;
  for (std::uint64_t s = 0; s < 10; ++s) {
    auto f = cam->renderFrame(s);
    for (int v = 202; v < 222; ++v)
      for (int u = 246; u < 266; ++u) {
        const float z = f->at(u, v);
        ASSERT_TRUE(std::isfinite(z));
        sum += z - 1.0;
        sum2 += (z - 1.0) * (z - 1.0);
        ++n;
      }
  }
  const double mean = sum / n;
  const double measured = std::sqrt(sum2 / n - mean * mean);
  // The model at 1 m head-on plus the variance of 1 mm quantisation.
  const double axial = KinectNoiseModel::axialSigma_m(1.0, 0.0);
  const double model = std::sqrt(axial * axial + 1e-6 / 12.0);
  std::cout << "flat patch at 1 m: measured sigma " << measured * 1000 << " mm, model " << model * 1000 << " mm\n";
  EXPECT_NEAR(axial, 0.0013, 1e-9);
  EXPECT_NEAR(measured, model, 0.2 * model);
  EXPECT_NEAR(mean, 0.0, 0.0003);
}

TEST(CameraSim, axial_noise_grows_with_distance_and_incidence_angle) {
  EXPECT_GT(KinectNoiseModel::axialSigma_m(3.0, 0.0), KinectNoiseModel::axialSigma_m(1.0, 0.0));
  EXPECT_GT(KinectNoiseModel::axialSigma_m(1.0, 1.3), 2.0 * KinectNoiseModel::axialSigma_m(1.0, 0.0));
  EXPECT_TRUE(std::isfinite(KinectNoiseModel::axialSigma_m(1.0, std::numbers::pi / 2)));
}

TEST(CameraSim, sensor_loses_returns_at_grazing_angles_and_depth_edges) {
  // A plane seen at 80° from its normal keeps only some returns; head-on keeps all.
  DepthRenderer r(Intrinsics::kinectV2());
  Eigen::Isometry3f at = Eigen::Isometry3f::Identity();
  at.linear() = Eigen::AngleAxisf(80.0f * std::numbers::pi_v<float> / 180.0f, Eigen::Vector3f::UnitY()).toRotationMatrix();
  at.translation() = Eigen::Vector3f(0, 0, 1.5f);
  r.draw(makeQuadMesh(0.8f, 1.0f), at);  // small enough to stay in front of the camera
  KinectNoiseModel model(5);
  std::vector<float> noisy;
  model.apply(r.intrinsics(), r.depth_m(), r.normals(), &noisy);
  std::size_t clean_valid = 0, noisy_valid = 0;
  for (std::size_t i = 0; i < noisy.size(); ++i) {
    clean_valid += std::isfinite(r.depth_m()[i]);
    noisy_valid += std::isfinite(noisy[i]);
  }
  ASSERT_GT(clean_valid, 10000u);
  EXPECT_LT(noisy_valid, clean_valid * 8 / 10);
  // Box edges: some pixels along the silhouette have no return.
  auto f = boxCamera(BoxMotion::Static, NoiseMode::KinectV2)->renderFrame(0);
  int holes_on_edge = 0;
  for (int v = 170; v < 250; ++v) holes_on_edge += std::isnan(f->at(256 + 73, v)) ? 1 : 0;  // x = 0.2 m at 1 m
  EXPECT_GT(holes_on_edge, 5);
}

TEST(CameraSim, static_box_truth_matches_the_rendered_front_face) {
  auto cam = boxCamera(BoxMotion::Static, NoiseMode::Off);
  auto f = cam->renderFrame(0);
  ASSERT_TRUE(f->truth && f->truth->object_pose);
  EXPECT_FLOAT_EQ(f->at(256, 212), 1.0f);
  EXPECT_TRUE(f->truth->object_pose->translation().isApprox(Eigen::Vector3d(0, 0, 1.0)));
  EXPECT_EQ(f->truth->normals.size(), f->depth_m.size());
  EXPECT_TRUE(f->truth->normals[212 * 512 + 256].isApprox(Eigen::Vector3f(0, 0, -1)));
  EXPECT_FLOAT_EQ(f->at(5, 5), static_cast<float>(BoxScene::kWallDistance_m));
}

TEST(CameraSim, moving_box_truth_matches_the_rendered_geometry_at_every_sampled_frame) {
  auto cam = boxCamera(BoxMotion::Moving, NoiseMode::Off);
  auto noisy_cam = boxCamera(BoxMotion::Moving, NoiseMode::KinectV2);
  double max_rotation_deg = 0;
  for (std::uint64_t s : {0u, 75u, 150u, 450u, 600u, 750u, 1050u}) {
    auto f = cam->renderFrame(s);
    ASSERT_TRUE(f->truth && f->truth->object_pose);
    const Eigen::Isometry3d face = *f->truth->object_pose;
    const Eigen::Vector3d normal = -face.linear().col(2);
    max_rotation_deg = std::max(max_rotation_deg, angleDeg(face.linear().col(0), Eigen::Vector3d::UnitX()));
    // Every pixel whose true normal is the face normal lies on the face's plane.
    std::vector<std::size_t> face_pixels;
    for (std::size_t i = 0; i < f->depth_m.size(); ++i) {
      const Eigen::Vector3f& n = f->truth->normals[i];
      if (!n.allFinite() || n.cast<double>().dot(normal) < 0.99999 || f->depth_m[i] > 1.5f) continue;  // not the wall
      const Eigen::Vector3d p = f->intrinsics.backProject(static_cast<double>(i % 512), static_cast<double>(i / 512), f->depth_m[i]);
      ASSERT_NEAR((p - face.translation()).dot(normal), 0.0, 1e-4) << "frame " << s << " pixel " << i;
      face_pixels.push_back(i);
    }
    ASSERT_GT(face_pixels.size(), 10000u) << s;
    // The centre of the face is where the truth says, and the noisy image agrees with the normal.
    EXPECT_NEAR(face.translation().z(), 1.0, 0.05);
    auto noisy = noisy_cam->renderFrame(s);
    std::vector<std::size_t> inner;
    for (std::size_t i : face_pixels) {
      const int u = static_cast<int>(i % 512), v = static_cast<int>(i / 512);
      if (std::abs(u - 256) < 50 && std::abs(v - 212) < 40) inner.push_back(i);
    }
    EXPECT_LT(angleDeg(fittedNormal(*noisy, inner), normal), 1.0) << "frame " << s;
  }
  // It really turns: up to about 15°.
  EXPECT_GT(max_rotation_deg, 10.0);
  EXPECT_LT(max_rotation_deg, 15.5);
}

TEST(CameraSim, moving_box_turns_about_y_then_about_z_a_few_degrees_per_second) {
  BoxScene scene(BoxMotion::Moving);
  const Eigen::Matrix3d r1 = scene.rotationAt(5.0);   // quarter of the first half cycle: +15° about y
  const Eigen::Matrix3d r2 = scene.rotationAt(25.0);  // +15° about z
  EXPECT_NEAR(Eigen::AngleAxisd(r1).angle() * 180 / std::numbers::pi, 15.0, 1e-6);
  EXPECT_TRUE(Eigen::AngleAxisd(r1).axis().isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(Eigen::AngleAxisd(r2).axis().isApprox(Eigen::Vector3d::UnitZ()));
  const double rate_deg_s = Eigen::AngleAxisd(scene.rotationAt(0.1)).angle() * 180 / std::numbers::pi / 0.1;
  EXPECT_GT(rate_deg_s, 2.0);
  EXPECT_LT(rate_deg_s, 6.0);
}

TEST(CameraSim, obj_loader_keeps_the_makehuman_skin_and_converts_decimetres) {
  std::string error;
  ObjLoadOptions options;
  options.scale_to_m = 0.1;
  auto mesh = loadObjMesh(sharedData("meshes/makehuman_base.obj"), options, &error);
  ASSERT_TRUE(mesh) << error;
  const float height = mesh->maxCorner().y() - mesh->minCorner().y();
  EXPECT_GT(height, 1.5f);
  EXPECT_LT(height, 2.0f);
  EXPECT_LT(mesh->vertices.size(), 19158u);  // helper geometry dropped
  EXPECT_GT(mesh->vertices.size(), 10000u);
  auto all = loadObjMesh(sharedData("meshes/makehuman_base.obj"), ObjLoadOptions{0.1, {}}, &error);
  ASSERT_TRUE(all) << error;
  EXPECT_EQ(all->vertices.size(), 19158u);
  EXPECT_FALSE(loadObjMesh("/nonexistent/body.obj", options, &error));
  EXPECT_NE(error.find("/nonexistent/body.obj"), std::string::npos);
}

TEST(CameraSim, back_scene_shows_a_back_about_a_metre_away_that_breathes) {
  std::string error;
  auto scene = BackScene::load(BackScene::defaultMeshPath(), &error);
  ASSERT_TRUE(scene) << error;
  SimulatedCamera cam(std::move(scene), 30.0, 1, NoiseMode::Off);
  // Frame 0: breathing offset 0; frame 60 (2 s, half a breath at 0.25 Hz): fully expanded.
  auto f0 = cam.renderFrame(0);
  auto f1 = cam.renderFrame(60);
  const float z0 = f0->at(256, 200);
  ASSERT_TRUE(std::isfinite(z0));
  EXPECT_NEAR(z0, BackScene::kBackDistance_m, 0.1);
  // The mid-back moves towards the camera by a few millimetres (and sways).
  double moved = 0;
  int n = 0;
  for (int v = 180; v < 230; v += 5)
    for (int u = 236; u < 276; u += 5) {
      moved += f0->at(u, v) - f1->at(u, v);
      ++n;
    }
  moved /= n;
  EXPECT_GT(std::abs(moved), 0.001);
  EXPECT_LT(std::abs(moved), 0.02);
  // A person-sized silhouette: the body covers a good part of the image, normals face the camera.
  std::size_t body = 0;
  for (std::size_t i = 0; i < f0->depth_m.size(); ++i) {
    if (!(f0->depth_m[i] < 1.3f)) continue;
    ++body;
    const Eigen::Vector3f& nrm = f0->truth->normals[i];
    ASSERT_NEAR(nrm.norm(), 1.0f, 1e-4f);
    const Eigen::Vector3d ray = f0->intrinsics.backProject(static_cast<double>(i % 512), static_cast<double>(i / 512), 1.0);
    ASSERT_LE(nrm.cast<double>().dot(ray), 1e-6);
  }
  EXPECT_GT(body, 25000u);
  EXPECT_LT(body, 150000u);
}

TEST(CameraSim, back_scene_truth_normals_agree_with_the_rendered_surface) {
  std::string error;
  auto scene = BackScene::load(BackScene::defaultMeshPath(), &error);
  ASSERT_TRUE(scene) << error;
  SimulatedCamera cam(std::move(scene), 30.0, 1, NoiseMode::Off);
  auto f = cam.renderFrame(45);
  int checked = 0;
  double worst = 0, sum = 0;
  for (int v = 120; v < 280; v += 8)
    for (int u = 216; u < 296; u += 8) {
      std::vector<std::size_t> window;
      bool complete = true;
      for (int dv = -3; dv <= 3; ++dv)
        for (int du = -3; du <= 3; ++du) {
          const std::size_t i = static_cast<std::size_t>(v + dv) * 512 + static_cast<std::size_t>(u + du);
          if (!(f->depth_m[i] < 1.3f)) complete = false;
          window.push_back(i);
        }
      if (!complete) continue;
      const Eigen::Vector3f truth = f->truth->normals[static_cast<std::size_t>(v) * 512 + static_cast<std::size_t>(u)];
      const double a = angleDeg(fittedNormal(*f, window), truth.cast<double>());
      worst = std::max(worst, a);
      sum += a;
      ++checked;
    }
  ASSERT_GT(checked, 100);
  std::cout << "back: truth vs fitted normal over " << checked << " windows: mean " << sum / checked << " deg, worst "
            << worst << " deg\n";
  EXPECT_LT(sum / checked, 3.0);  // a 7x7 window spans a few triangles of the faceted mesh
  EXPECT_LT(worst, 20.0);
}
