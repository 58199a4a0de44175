// Fuzzes one PNG depth frame: the OpenCV FileStorage calibration text, a NUL byte, then the PNG.
#include "devices/png_depth_sequence.h"
#include "fuzz_input.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto [calibration, png] = bath::fuzz::splitAtNul(data, size);
  std::string error;
  bath::Intrinsics k;
  double scale = 0.0;
  if (bath::parseFileStorageCalibration(calibration, "fuzz_camera.xml", 640, 480, &k, &scale, &error)) {
    if (!k.plausible() || !(scale > 0.0)) std::abort();
  } else if (error.empty()) {
    std::abort();
  }
  error.clear();
  const auto frame = bath::decodePngDepthFrame(png, "fuzz_depth.png", calibration, "fuzz_camera.xml", &error);
  if (frame) {
    if (frame->depth_m.size() != static_cast<std::size_t>(frame->width()) * frame->height()) std::abort();
  } else if (error.empty()) {
    std::abort();
  }
  return 0;
}
