// Eight-lane float/int vectors for the per-pixel loops of the perception job (segmentation, surface
// windows). GCC and Clang vector extensions: the compiler emits SSE2/AVX/NEON as the target allows,
// with no intrinsics and no -ffast-math. Per-lane partial sums are kept in vectors, so a float
// reduction vectorises without the compiler having to reassociate it.
#pragma once

#include <cstdint>
#include <cstring>

#if !defined(__GNUC__)
#error "simd_lanes.h needs the GCC/Clang vector extensions"
#endif

namespace bath::simd {

constexpr int kLanes = 8;
using F8 = float __attribute__((vector_size(32)));
using I8 = std::int32_t __attribute__((vector_size(32)));
using U8x8 = std::uint8_t __attribute__((vector_size(8)));

inline F8 load(const float* p) {
  F8 v;
  std::memcpy(&v, p, sizeof v);  // unaligned load
  return v;
}
inline U8x8 loadBytes(const std::uint8_t* p) {
  U8x8 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void storeBytes(std::uint8_t* p, U8x8 v) { std::memcpy(p, &v, sizeof v); }
inline F8 splat(float x) { return F8{x, x, x, x, x, x, x, x}; }
inline I8 splatI(std::int32_t x) { return I8{x, x, x, x, x, x, x, x}; }
inline I8 iota(std::int32_t start) {
  return I8{start, start + 1, start + 2, start + 3, start + 4, start + 5, start + 6, start + 7};
}
// Comparison results are all-ones (-1) or zero per lane; these turn them into 1.0f / 0.0f and 1 / 0.
inline F8 weight(I8 mask) {
  const I8 one_bits = splatI(0x3f800000);  // bit pattern of 1.0f
  I8 bits = mask & one_bits;
  F8 out;
  std::memcpy(&out, &bits, sizeof out);
  return out;
}
inline I8 bit(I8 mask) { return mask & splatI(1); }
inline I8 fromBytes(U8x8 bytes) { return __builtin_convertvector(bytes, I8); }
inline U8x8 toBytes(I8 v) { return __builtin_convertvector(v, U8x8); }
inline float sum(F8 v) {
  float s = 0.0f;
  for (int i = 0; i < kLanes; ++i) s += v[i];
  return s;
}
inline std::int64_t sumI(I8 v) {
  std::int64_t s = 0;
  for (int i = 0; i < kLanes; ++i) s += v[i];
  return s;
}
inline std::int32_t minI(I8 v) {
  std::int32_t m = v[0];
  for (int i = 1; i < kLanes; ++i) m = v[i] < m ? v[i] : m;
  return m;
}
inline std::int32_t maxI(I8 v) {
  std::int32_t m = v[0];
  for (int i = 1; i < kLanes; ++i) m = v[i] > m ? v[i] : m;
  return m;
}

}  // namespace bath::simd
