#include "devices/back_scene.h"
#include "devices/box_scene.h"
#include "devices/camera.h"
#include "devices/cylinder_scene.h"
#include "devices/pcd_sequence.h"
#include "devices/sequence_camera.h"
#include "devices/simulated_camera.h"

#include <filesystem>
#include <utility>

#if BATH_HAVE_OPENNI2
#include "devices/openni2/openni2_camera.h"
#endif
#if BATH_HAVE_DDS
#include "devices/dds/ros2_camera.h"
#endif

namespace bath {

std::vector<CameraSpecHelp> cameraSpecs() {
  std::vector<CameraSpecHelp> specs = {
      {"sim:box-static", "simulated Kinect v2, a box 1 m away before a wall (paper experiment 1)"},
      {"sim:box-moving", "simulated Kinect v2, the box turning ±15° about y, then about z (experiment 2)"},
      {"sim:back", "simulated Kinect v2, a seated person's back, breathing and swaying (experiment 3)"},
      {"sim:cylinder", "simulated Kinect v2, a limb stand-in: a 4.5 cm-radius cylinder 1 m away, level"},
      {"sim:cylinder-moving", "simulated Kinect v2, the cylinder swinging ±10° and bobbing 2 cm (20 s cycle)"},
      {"sim:arms", "simulated Kinect v2, the seated person from behind holding both arms out to be washed"},
      {"sim:legs", "simulated Kinect v2, the seated person from in front and above, the lower legs in view"},
      {"seq:DIR", "a recorded folder: own recording, PCL ImageGrabber TIFF, PNG + calibration, or PCD files"},
      {"pcd:FILE", "one organized .pcd file (ascii, binary or binary_compressed), repeated"},
  };
#if BATH_HAVE_DDS
  specs.push_back({"ros2:TOPIC", "a ROS 2 depth camera: sensor_msgs/Image (16UC1, 32FC1) + camera_info over DDS"});
#endif
#if BATH_HAVE_OPENNI2
  specs.push_back({"openni2[:URI]", "live OpenNI2 camera (Kinect v1, Xtion, Orbbec); first device without URI"});
#endif
  return specs;
}

std::unique_ptr<Camera> makeCamera(const std::string& spec, std::string* error) {
  return makeCamera(spec, CameraOptions{}, error);
}

std::unique_ptr<Camera> makeCamera(const std::string& spec, const CameraOptions& options, std::string* error) {
  auto rest = [&](const std::string& prefix) { return spec.substr(prefix.size()); };
  const double rate = options.rate_hz > 0.0 ? options.rate_hz : 30.0;
  const NoiseMode noise = options.noise;
  auto simulated = [&](std::unique_ptr<SimScene> scene) -> std::unique_ptr<Camera> {
    auto camera = std::make_unique<SimulatedCamera>(std::move(scene), rate, options.seed, noise);
    camera->setArmVisible(options.arm_visible);
    return camera;
  };
  if (spec == "sim:box-static" || spec == "sim" || spec.empty())
    return simulated(std::make_unique<BoxScene>(BoxMotion::Static));
  if (spec == "sim:box-moving")
    return simulated(std::make_unique<BoxScene>(BoxMotion::Moving));
  if (spec == "sim:cylinder" || spec == "sim:cylinder-moving") {
    CylinderSceneOptions cylinder;
    cylinder.moving = spec == "sim:cylinder-moving";
    return simulated(std::make_unique<CylinderScene>(cylinder));
  }
  for (const auto& [name, pose] : {std::pair{"sim:back", SeatedPose::ArmsDown}, std::pair{"sim:arms", SeatedPose::ArmsRaised},
                                   std::pair{"sim:legs", SeatedPose::LegsFromFront}}) {
    const std::string prefix = std::string(name) + ":";
    if (spec != name && spec.rfind(prefix, 0) != 0) continue;
    const std::string mesh = spec == name ? BackScene::defaultMeshPath() : rest(prefix);
    auto scene = BackScene::load(mesh, error, pose);
    if (!scene) {
      // The default mesh comes with the program; say which setting moves it, not only the path.
      std::error_code ec;
      if (spec == name && error && !std::filesystem::exists(mesh, ec))
        *error = spec + ": no body mesh at " + mesh + " (it comes with the program; BATH_DATA_DIR overrides its folder)";
      return nullptr;
    }
    return simulated(std::move(scene));
  }
  if (spec.rfind("seq:", 0) == 0 || spec.rfind("pcd:", 0) == 0) {
    const std::string path = rest("seq:");
    if (path.empty()) {
      if (error) *error = "camera \"" + spec + "\": give a path after the colon";
      return nullptr;
    }
    std::unique_ptr<FrameSequence> sequence =
        spec[0] == 's' ? openSequence(path, error) : std::unique_ptr<FrameSequence>(PcdSequence::open(path, error));
    if (!sequence) return nullptr;
    return std::make_unique<SequenceCamera>(std::move(sequence), options);
  }
  if (spec == "openni2" || spec.rfind("openni2:", 0) == 0) {
#if BATH_HAVE_OPENNI2
    return OpenNi2Camera::open(spec == "openni2" ? std::string() : rest("openni2:"), error);
#else
    if (error) *error = "this build has no OpenNI2 support (libopenni2-dev was not found at build time)";
    return nullptr;
#endif
  }
  if (spec.rfind("ros2:", 0) == 0) {
#if BATH_HAVE_DDS
    Ros2CameraOptions ros2;
    if (!Ros2Camera::parseSpec(spec, &ros2, error)) return nullptr;
    ros2.rate_hz = rate;
    return Ros2Camera::open(ros2, error);
#else
    if (error) *error = "this build has no ROS 2 / DDS support (cyclonedds-dev was not found at build time)";
    return nullptr;
#endif
  }
  if (error) {
    std::string list;
    for (const auto& s : cameraSpecs()) list += (list.empty() ? "" : ", ") + s.spec;
    *error = "unknown camera \"" + spec + "\": choose one of " + list;
  }
  return nullptr;
}

}  // namespace bath
