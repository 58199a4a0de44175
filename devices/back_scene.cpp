#include "devices/back_scene.h"

#include "devices/data_dir.h"
#include "devices/obj_mesh_loader.h"
#include "engine/body_part.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>

namespace bath {
namespace {

constexpr float kDeg = static_cast<float>(std::numbers::pi / 180.0);
// Landmarks of the standing SMPL-class body (metres, feet at y = 0).
constexpr float kHipY_m = 0.93f;
constexpr float kKneeY_m = 0.50f;
constexpr float kShoulderX_m = 0.19f;
constexpr float kShoulderY_m = 1.42f;
// Along the arms of the T pose (|x|): where the upper arm leaves the torso (just outside the
// shoulder joint, above the armpit), the elbow and the wrist, read off the mesh's cross-sections
// (the narrowest places between the muscles).
constexpr float kArmRootX_m = 0.20f;
constexpr float kElbowX_m = 0.43f;
constexpr float kWristX_m = 0.72f;
constexpr float kArmAxisY_m = 1.44f;   // height of the arm's axis in the T pose
constexpr float kArmAxisZ_m = -0.03f;  // and its depth
constexpr float kNeckY_m = 1.52f;      // above: head and neck
constexpr float kCrotchY_m = 0.84f;    // below: the legs
constexpr float kAnkleY_m = 0.08f;

float smoothstep(float edge0, float edge1, float x) {
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// Rotates each vertex about an axis through pivot by weight[i] * angle: a one-bone blend that is
// enough to pose a rest mesh without a skeleton.
void bend(std::vector<Eigen::Vector3f>& v, const std::vector<float>& weight, const Eigen::Vector3f& pivot,
          const Eigen::Vector3f& axis, float angle_rad) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (weight[i] <= 0.0f) continue;
    const Eigen::AngleAxisf r(weight[i] * angle_rad, axis);
    v[i] = pivot + r * (v[i] - pivot);
  }
}

// The same with a rotation that is not about one axis: its angle is scaled, the axis kept.
void bend(std::vector<Eigen::Vector3f>& v, const std::vector<float>& weight, const Eigen::Vector3f& pivot,
          const Eigen::Matrix3f& rotation) {
  const Eigen::AngleAxisf full(rotation);
  bend(v, weight, pivot, full.axis(), full.angle());
}

// The body part of a vertex of the standing mesh (T pose, +x = the person's left).
BodyPart partOfRestVertex(const Eigen::Vector3f& r) {
  const bool left = r.x() > 0.0f;
  const float ax = std::abs(r.x());
  auto sided = [&](BodyPart left_part) { return left ? left_part : mirroredBodyPart(left_part); };
  if (r.y() > 1.0f && ax > kArmRootX_m) {
    if (ax > kWristX_m) return sided(BodyPart::LeftHand);
    if (ax > kElbowX_m) return sided(BodyPart::LeftForearm);
    return sided(BodyPart::LeftUpperArm);
  }
  if (r.y() > kNeckY_m) return BodyPart::Head;
  if (r.y() < kAnkleY_m) return sided(BodyPart::LeftFoot);
  if (r.y() < kKneeY_m) return sided(BodyPart::LeftLowerLeg);
  if (r.y() < kCrotchY_m) return sided(BodyPart::LeftThigh);
  return BodyPart::Torso;
}

// A triangle takes the part most of its corners are in (the first corner's when all differ).
std::vector<std::uint8_t> partsOfTriangles(const TriangleMesh& rest) {
  std::vector<std::uint8_t> parts(rest.triangles.size());
  for (std::size_t t = 0; t < rest.triangles.size(); ++t) {
    const Eigen::Vector3i& tri = rest.triangles[t];
    const BodyPart a = partOfRestVertex(rest.vertices[static_cast<std::size_t>(tri[0])]);
    const BodyPart b = partOfRestVertex(rest.vertices[static_cast<std::size_t>(tri[1])]);
    const BodyPart c = partOfRestVertex(rest.vertices[static_cast<std::size_t>(tri[2])]);
    parts[t] = static_cast<std::uint8_t>(b == c ? b : a);
  }
  return parts;
}

// The arms held out to be washed: each raised sideways to 70° from hanging and swung 25° forward
// at the shoulder, the elbow bent 40° (the forearm rises in the arm's plane and turns 10° further
// forward). Skinning weights blend over a few centimetres at each joint.
void raiseArms(const std::vector<Eigen::Vector3f>& rest, std::vector<Eigen::Vector3f>& v) {
  constexpr float kLowered = 20.0f * kDeg, kForward = 25.0f * kDeg;
  constexpr float kElbowBend = 40.0f * kDeg, kElbowForward = 10.0f * kDeg;
  const std::size_t n = v.size();
  std::vector<float> w(n);
  for (int side : {-1, 1}) {
    const auto s = static_cast<float>(side);
    for (std::size_t i = 0; i < n; ++i)
      w[i] = rest[i].y() > 1.2f ? smoothstep(kElbowX_m - 0.02f, kElbowX_m + 0.02f, s * rest[i].x()) : 0.0f;
    const Eigen::Matrix3f elbow = (Eigen::AngleAxisf(-s * kElbowForward, Eigen::Vector3f::UnitY()) *
                                   Eigen::AngleAxisf(s * kElbowBend, Eigen::Vector3f::UnitZ()))
                                      .toRotationMatrix();
    bend(v, w, {s * kElbowX_m, kArmAxisY_m, kArmAxisZ_m}, elbow);
    for (std::size_t i = 0; i < n; ++i)
      w[i] = rest[i].y() > 1.0f ? smoothstep(kShoulderX_m - 0.02f, kShoulderX_m + 0.06f, s * rest[i].x()) : 0.0f;
    const Eigen::Matrix3f shoulder = (Eigen::AngleAxisf(-s * kForward, Eigen::Vector3f::UnitY()) *
                                      Eigen::AngleAxisf(-s * kLowered, Eigen::Vector3f::UnitZ()))
                                         .toRotationMatrix();
    bend(v, w, {s * kShoulderX_m, kShoulderY_m, kArmAxisZ_m}, shoulder);
  }
}

}  // namespace

std::string BackScene::defaultMeshPath() {
  const char* env = std::getenv("BATH_MESH_DIR");
  const std::filesystem::path dir = env && *env ? std::filesystem::path(env) : dataDir() / "meshes";
  return (dir / kDefaultMeshFile).string();
}

std::unique_ptr<BackScene> BackScene::load(const std::string& mesh_path, std::string* error, SeatedPose pose) {
  auto mesh = loadObjMesh(mesh_path, ObjLoadOptions{}, error);
  if (!mesh) return nullptr;
  const Eigen::Vector3f lo = mesh->minCorner(), hi = mesh->maxCorner();
  if (hi.y() - lo.y() < 1.2f || hi.y() - lo.y() > 2.2f) {
    if (error) *error = mesh_path + ": expected a standing adult in metres (height " +
                        std::to_string(hi.y() - lo.y()) + " m)";
    return nullptr;
  }
  // Normalise: feet at y = 0, centred in x and z.
  const Eigen::Vector3f shift(-(lo.x() + hi.x()) / 2, -lo.y(), 0.0f);
  const std::vector<Eigen::Vector3f> rest = [&] {
    std::vector<Eigen::Vector3f> r = mesh->vertices;
    for (auto& p : r) p += shift;
    return r;
  }();
  TriangleMesh rest_mesh;
  rest_mesh.vertices = rest;
  rest_mesh.triangles = mesh->triangles;
  std::vector<Eigen::Vector3f> v = rest;
  const std::size_t n = v.size();
  std::vector<float> w(n);
  if (pose == SeatedPose::ArmsRaised) {
    raiseArms(rest, v);
  } else {
    // Arms from the T pose down beside the body (about the body's forward axis).
    for (int side : {-1, 1}) {
      for (std::size_t i = 0; i < n; ++i)
        w[i] = rest[i].y() > 1.0f ? smoothstep(kShoulderX_m - 0.02f, kShoulderX_m + 0.08f, side * rest[i].x()) : 0.0f;
      bend(v, w, {side * kShoulderX_m, kShoulderY_m, 0.0f}, Eigen::Vector3f::UnitZ(), -side * 72.0f * kDeg);
    }
  }
  // Knees, then hips, at 90°: shins hang down, thighs point forward (away from the camera).
  for (std::size_t i = 0; i < n; ++i) w[i] = 1.0f - smoothstep(kKneeY_m - 0.05f, kKneeY_m + 0.05f, rest[i].y());
  bend(v, w, {0.0f, kKneeY_m, 0.0f}, Eigen::Vector3f::UnitX(), 90.0f * kDeg);
  for (std::size_t i = 0; i < n; ++i) w[i] = 1.0f - smoothstep(kHipY_m - 0.10f, kHipY_m + 0.02f, rest[i].y());
  bend(v, w, {0.0f, kHipY_m, 0.0f}, Eigen::Vector3f::UnitX(), -90.0f * kDeg);
  mesh->vertices = std::move(v);

  TriangleMesh stool = makeBoxMesh({0.22f, 0.23f, 0.20f});
  for (auto& p : stool.vertices) p += Eigen::Vector3f(0.0f, kHipY_m - 0.12f - 0.23f, 0.05f);

  std::unique_ptr<BackScene> scene(new BackScene(std::move(*mesh), stool, pose));
  scene->triangle_parts_ = partsOfTriangles(rest_mesh);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& r = rest[i];
    // The trunk between waist and shoulders breathes; arms (|x| beyond the shoulders) do not.
    scene->torso_weight_[i] = smoothstep(kHipY_m + 0.05f, kHipY_m + 0.20f, r.y()) *
                              (1.0f - smoothstep(kShoulderY_m - 0.10f, kShoulderY_m + 0.02f, r.y())) *
                              (1.0f - smoothstep(kShoulderX_m - 0.04f, kShoulderX_m + 0.02f, std::abs(r.x())));
    scene->upper_weight_[i] = smoothstep(kHipY_m - 0.02f, kHipY_m + 0.12f, r.y());
    Eigen::Vector2f d(r.x(), r.z());
    scene->radial_[i] = d.norm() > 1e-6f ? Eigen::Vector2f(d.normalized()) : Eigen::Vector2f(0.0f, 0.0f);
  }
  return scene;
}

BackScene::BackScene(TriangleMesh seated, const TriangleMesh& stool, SeatedPose pose)
    : pose_(pose),
      seated_(std::move(seated)),
      torso_weight_(seated_.vertices.size(), 0.0f),
      upper_weight_(seated_.vertices.size(), 0.0f),
      radial_(seated_.vertices.size(), Eigen::Vector2f::Zero()),
      stool_(stool),
      wall_(makeQuadMesh(3.0f, 3.0f)),
      posed_(seated_) {}

double BackScene::breathingOffset_m(double t_s) {
  return kBreathingAmplitude_m * 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * kBreathingRate_hz * t_s));
}

void BackScene::render(double t_s, DepthRenderer& renderer, FrameTruth* truth) const {
  const float breath = static_cast<float>(breathingOffset_m(t_s));
  // Slow sway of the upper body about the hips: sideways and forward/back, incommensurate rates.
  const float roll = 2.0f * kDeg * static_cast<float>(std::sin(2.0 * std::numbers::pi * 0.10 * t_s));
  const float pitch = 1.5f * kDeg * static_cast<float>(std::sin(2.0 * std::numbers::pi * 0.07 * t_s + 1.0));
  const Eigen::Vector3f hip(0.0f, kHipY_m, 0.0f);
  for (std::size_t i = 0; i < seated_.vertices.size(); ++i) {
    Eigen::Vector3f p = seated_.vertices[i];
    const float tw = torso_weight_[i];
    if (tw > 0.0f) {
      p.x() += tw * breath * radial_[i].x();
      p.z() += tw * breath * radial_[i].y();
    }
    const float uw = upper_weight_[i];
    if (uw > 0.0f) {
      const Eigen::Matrix3f r = (Eigen::AngleAxisf(uw * roll, Eigen::Vector3f::UnitZ()) *
                                 Eigen::AngleAxisf(uw * pitch, Eigen::Vector3f::UnitX()))
                                    .toRotationMatrix();
      p = hip + r * (p - hip);
    }
    posed_.vertices[i] = p;
  }
  Eigen::Isometry3f body_to_camera = Eigen::Isometry3f::Identity();
  Eigen::Vector3f eye, wall_at;
  if (pose_ == SeatedPose::LegsFromFront) {
    // In front of the person, looking back at them and down: camera x = body x (the person's left
    // on the image's right), camera z along (0, -sin a, -cos a).
    const auto a = static_cast<float>(kLegsCameraPitch_deg) * kDeg;
    eye = Eigen::Vector3f(0.0f, static_cast<float>(kLegsCameraHeight_m), static_cast<float>(kLegsCameraAhead_m));
    body_to_camera.linear() << 1.0f, 0.0f, 0.0f, 0.0f, -std::cos(a), std::sin(a), 0.0f, -std::sin(a), -std::cos(a);
    wall_at = Eigen::Vector3f(0.0f, 1.0f, -0.8f);  // behind the person
  } else {
    // Behind the person at mid-back height, looking the way they face:
    // camera x = -body x, camera y = -body y (down), camera z = body z.
    const float back_z = -0.12f;  // the back's surface in the body frame
    const auto distance = static_cast<float>(pose_ == SeatedPose::ArmsDown ? kBackDistance_m : kArmsBackDistance_m);
    eye = Eigen::Vector3f(0.0f, 1.20f, back_z - distance);
    body_to_camera.linear() = Eigen::Vector3f(-1.0f, -1.0f, 1.0f).asDiagonal();
    wall_at = Eigen::Vector3f(0.0f, 1.0f, 1.4f);  // beyond the person
  }
  body_to_camera.translation() = -(body_to_camera.linear() * eye);
  renderer.draw(posed_, body_to_camera, &triangle_parts_);
  renderer.draw(stool_, body_to_camera);
  Eigen::Isometry3f wall = body_to_camera;
  wall.translation() = body_to_camera * wall_at;
  renderer.draw(wall_, wall);
  if (truth) {
    truth->object_pose.reset();
    truth->description = "seated person, breathing offset " + std::to_string(breath * 1000.0f) + " mm";
  }
}

}  // namespace bath
