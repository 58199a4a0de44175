// LZF compression (the binary_compressed encoding of PCD files), implemented from the format:
// a control byte below 32 starts a run of (control + 1) literal bytes; otherwise its top three
// bits are (length - 2) (7 = read one more length byte) and the rest, with the next byte, the
// back-reference offset minus one into the output produced so far.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace bath {

// Decompresses into exactly expected_size bytes; false when the stream is corrupt or its size differs.
bool lzfDecompress(const std::uint8_t* in, std::size_t in_size, std::size_t expected_size,
                   std::vector<std::uint8_t>* out);
std::vector<std::uint8_t> lzfCompress(const std::uint8_t* in, std::size_t in_size);

}  // namespace bath
