// Fuzzes one PCL ImageGrabber frame: the intrinsics XML text, a NUL byte, then the 16-bit TIFF.
#include "devices/image_grabber_sequence.h"
#include "fuzz_input.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto [xml, tiff] = bath::fuzz::splitAtNul(data, size);
  std::string error;
  // The XML on its own, at the size of the sequence's real frames.
  bath::Intrinsics k;
  double z_factor = 0.0;
  if (bath::parseGrabberXml(xml, "fuzz.xml", 640, 480, &k, &z_factor, &error)) {
    if (!k.plausible() || !(z_factor > 0.0)) std::abort();
  } else if (error.empty()) {
    std::abort();
  }
  error.clear();
  const auto frame = bath::decodeGrabberFrame(tiff, "fuzz_depth.tiff", xml, "fuzz.xml", &error);
  if (frame) {
    if (frame->depth_m.size() != static_cast<std::size_t>(frame->width()) * frame->height()) std::abort();
  } else if (error.empty()) {
    std::abort();
  }
  return 0;
}
