// Fuzzes the arm's URDF reader (devices/robot_model.h, `bathassist-cli run --robot-urdf FILE`) and
// the IK and rasteriser behind it: whatever a URDF file says, the model either comes out with
// finite, positive shapes that pose and draw, or the reader says why in one line.
#include "devices/robot_model.h"
#include "devices/robot_raster.h"
#include "fuzz_input.h"

#include <cmath>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string error;
  const auto model = bath::RobotModel::parse(bath::fuzz::asString(data, size), "fuzz.urdf", &error);
  if (!model) {
    if (error.empty() || error.find('\n') != std::string::npos) std::abort();
    return 0;
  }
  for (const auto& link : model->links())
    for (const auto& shape : link.shapes)
      if (!shape.size.allFinite() || !(shape.size.x() > 0.0) || !shape.origin.matrix().allFinite()) std::abort();
  bath::Pose tool;
  tool.position = Eigen::Vector3d(0.0, 0.0, 0.8);
  const bath::RobotPosture posture = bath::solvePosture(*model, bath::RobotMount{}, tool);
  for (const auto& t : posture.link_in_camera)
    if (!t.matrix().allFinite()) std::abort();
  static bath::RobotRaster raster({64, 48, 45.0, 45.0, 32.0, 24.0});
  raster.draw(*model, posture, 0.01, 0.02, true);
  return 0;
}
