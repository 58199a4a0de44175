#include "devices/lzf.h"

#include <algorithm>
#include <cstring>

namespace bath {

bool lzfDecompress(const std::uint8_t* in, std::size_t in_size, std::size_t expected_size,
                   std::vector<std::uint8_t>* out) {
  // No stream expands more than 88-fold (a 3-byte back-reference yields at most 264 bytes): refuse a
  // claimed size it cannot reach before allocating it.
  if (expected_size / 88 > in_size) return false;
  out->assign(expected_size, 0);
  std::uint8_t* op = out->data();
  std::size_t o = 0;
  std::size_t i = 0;
  while (i < in_size) {
    const unsigned ctrl = in[i++];
    if (ctrl < 32) {
      const std::size_t run = ctrl + 1;
      if (i + run > in_size || o + run > expected_size) return false;
      std::memcpy(op + o, in + i, run);
      i += run;
      o += run;
      continue;
    }
    std::size_t len = ctrl >> 5;
    if (len == 7) {
      if (i >= in_size) return false;
      len += in[i++];
    }
    if (i >= in_size) return false;
    const std::size_t offset = ((static_cast<std::size_t>(ctrl & 0x1f) << 8) | in[i++]) + 1;
    len += 2;
    if (offset > o || o + len > expected_size) return false;
    // Byte by byte: a reference may overlap the bytes it produces (run-length encoding).
    for (std::size_t k = 0; k < len; ++k, ++o) op[o] = op[o - offset];
  }
  return o == expected_size;
}

std::vector<std::uint8_t> lzfCompress(const std::uint8_t* in, std::size_t n) {
  constexpr std::size_t kHashBits = 14;
  constexpr std::size_t kMaxOffset = 8192;
  constexpr std::size_t kMaxLength = 264;  // 7 + 255 + 2
  std::vector<std::uint8_t> out;
  out.reserve(n + n / 32 + 16);
  std::vector<std::int64_t> table(std::size_t{1} << kHashBits, -1);
  std::size_t literal_start = 0;
  auto flushLiterals = [&](std::size_t end) {
    while (literal_start < end) {
      const std::size_t run = std::min<std::size_t>(32, end - literal_start);
      out.push_back(static_cast<std::uint8_t>(run - 1));
      out.insert(out.end(), in + literal_start, in + literal_start + run);
      literal_start += run;
    }
  };
  std::size_t ip = 0;
  while (ip + 2 < n) {
    const std::uint32_t key = (std::uint32_t{in[ip]} << 16) | (std::uint32_t{in[ip + 1]} << 8) | in[ip + 2];
    const std::size_t h = ((key * 2654435761u) >> (32 - kHashBits)) & ((std::size_t{1} << kHashBits) - 1);
    const std::int64_t ref = table[h];
    table[h] = static_cast<std::int64_t>(ip);
    if (ref >= 0 && ip - static_cast<std::size_t>(ref) <= kMaxOffset &&
        std::memcmp(in + ref, in + ip, 3) == 0) {
      const std::size_t r = static_cast<std::size_t>(ref);
      const std::size_t max_len = std::min(kMaxLength, n - ip);
      std::size_t len = 3;
      while (len < max_len && in[r + len] == in[ip + len]) ++len;
      flushLiterals(ip);
      const std::size_t offset = ip - r - 1;
      const std::size_t l = len - 2;
      if (l < 7) {
        out.push_back(static_cast<std::uint8_t>((l << 5) | (offset >> 8)));
      } else {
        out.push_back(static_cast<std::uint8_t>((7 << 5) | (offset >> 8)));
        out.push_back(static_cast<std::uint8_t>(l - 7));
      }
      out.push_back(static_cast<std::uint8_t>(offset & 0xff));
      ip += len;
      literal_start = ip;
    } else {
      ++ip;
    }
  }
  flushLiterals(n);
  return out;
}

}  // namespace bath
