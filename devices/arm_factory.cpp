#include "devices/arm.h"
#include "devices/simulated_arm.h"

#if BATH_HAVE_DDS && __has_include("devices/dds/dds_arm.h")
#define BATH_DDS_ARM 1
#else
#define BATH_DDS_ARM 0
#endif
#if BATH_DDS_ARM
#include "devices/dds/dds_arm.h"
#endif

namespace bath {

std::unique_ptr<Arm> makeArm(const std::string& spec, const ArmOptions& options, std::string* error) {
  if (spec == "sim" || spec.empty()) {
    SimulatedArmConfig config;
    config.surface = options.surface;
    config.camera_to_base = options.camera_to_base;
    config.initial_pose = options.initial_pose;
    return std::make_unique<SimulatedArm>(config);
  }
  if (spec == "dds") {
#if BATH_DDS_ARM
    return std::make_unique<DdsArm>(options);
#else
    if (error) *error = "arm \"dds\" is not available: this build has no Cyclone DDS (install cyclonedds-dev)";
    return nullptr;
#endif
  }
  if (error) *error = "unknown arm \"" + spec + "\": choose sim or dds";
  return nullptr;
}

}  // namespace bath
