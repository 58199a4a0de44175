// Helpers shared by the fuzz targets: turning libFuzzer's byte buffer into a parser's inputs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

namespace bath::fuzz {

inline std::string asString(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Readers that take two files (an image and its calibration text) get one input: the text, a NUL
// byte, then the image. Text files hold no NUL, so the split is unambiguous and mutations of
// either part stay meaningful. Without a NUL the whole input is the text and the image is empty.
inline std::pair<std::string, std::string> splitAtNul(const std::uint8_t* data, std::size_t size) {
  const std::string all = asString(data, size);
  const std::size_t nul = all.find('\0');
  if (nul == std::string::npos) return {all, std::string()};
  return {all.substr(0, nul), all.substr(nul + 1)};
}

}  // namespace bath::fuzz
