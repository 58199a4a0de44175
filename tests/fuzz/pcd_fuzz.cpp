// Fuzzes the PCD reader (ascii, binary, binary_compressed) and, directly, its LZF decoder.
#include "devices/lzf.h"
#include "devices/pcd_file.h"
#include "fuzz_input.h"

#include <cmath>
#include <cstring>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string error;
  const auto frame = bath::parsePcdDepth(bath::fuzz::asString(data, size), "fuzz.pcd", &error);
  if (frame) {
    // A frame the reader passes on must be consistent: one depth per pixel, positive or NaN.
    if (frame->depth_m.size() != static_cast<std::size_t>(frame->width()) * frame->height()) std::abort();
    for (const float z : frame->depth_m)
      if (!std::isnan(z) && !(z > 0.0f)) std::abort();
  } else if (error.empty()) {
    std::abort();  // every refusal must say why
  }
  // The LZF decoder on its own: the first 4 bytes give the expected size (bounded, as the PCD
  // reader bounds it by the header), the rest is the compressed stream.
  if (size >= 4) {
    std::uint32_t expected = 0;
    std::memcpy(&expected, data, 4);
    std::vector<std::uint8_t> out;
    if (bath::lzfDecompress(data + 4, size - 4, expected % (1u << 20), &out) && out.size() != expected % (1u << 20))
      std::abort();
  }
  return 0;
}
