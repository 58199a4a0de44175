// Fuzzes the DDS arm's incoming executed poses: serialized geometry_msgs/PoseStamped as a ROS 2
// peer (or anyone on the network) could send them.
#include "devices/dds/dds_arm.h"
#include "fuzz_input.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string error;
  const auto pose = bath::decodeExecutedPose(data, size, &error);
  if (pose) {
    if (!pose->isFinite() || !(pose->orientation.squaredNorm() > 0.0)) std::abort();
  } else if (error.empty()) {
    std::abort();
  }
  return 0;
}
