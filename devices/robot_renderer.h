// The arm in the simulated camera's frames: its links drawn from the camera into the scene's clean
// depth (nearest surface wins), and the depth shadow a time-of-flight camera sees beside a link: its
// illuminator sits beside the lens, so the background just past one edge of a near object gets no
// light and gives no return. The sensor noise model then acts on the arm as on everything else
// (edge drop-outs, lateral and axial noise).
#pragma once

#include "devices/robot_model.h"
#include "devices/robot_raster.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace bath {

// Per-pixel ground truth of the arm in a frame (FrameTruth::robot).
enum RobotTruthLabel : std::uint8_t { kTruthBody = 0, kTruthRobot = 1, kTruthShadow = 2 };

class RobotRenderer {
 public:
  RobotRenderer(std::shared_ptr<const RobotModel> model, RobotMount mount, const Intrinsics& intrinsics);

  // Draws the arm posed for `tool_in_camera` into `depth_m` / `normals` (the scene's clean image)
  // and writes each pixel's label into *labels (resized to the image).
  void composite(const Pose& tool_in_camera, std::vector<float>* depth_m, std::vector<Eigen::Vector3f>* normals,
                 std::vector<std::uint8_t>* labels);

  // Illuminator offset beside the lens (metres, along the camera's +x): about the Kinect v2's.
  static constexpr double kIlluminatorOffset_m = 0.025;

 private:
  std::shared_ptr<const RobotModel> model_;
  RobotMount mount_;
  RobotRaster raster_;
};

}  // namespace bath
