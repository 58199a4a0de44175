#include "devices/camera.h"
#include "devices/simulated_camera.h"

namespace bath {

std::vector<CameraSpecHelp> cameraSpecs() {
  return {{"sim:box-static", "simulated Kinect v2 looking at a box in front of a wall"}};
}

std::unique_ptr<Camera> makeCamera(const std::string& spec, std::string* error) {
  if (spec == "sim:box-static" || spec == "sim" || spec.empty()) return std::make_unique<SimulatedBoxCamera>();
  if (error) *error = "unknown camera \"" + spec + "\": choose one of sim:box-static";
  return nullptr;
}

}  // namespace bath
