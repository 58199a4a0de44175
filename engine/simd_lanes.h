// Four-lane float/int vectors for the per-pixel loops of the perception job (segmentation, surface
// windows). GCC and Clang vector extensions: the compiler emits SSE2/AVX/NEON as the target allows,
// with no -ffast-math. Per-lane partial sums are kept in vectors, so a float reduction vectorises
// without the compiler having to reassociate it. Four lanes (16 bytes) because that is the width
// every x86-64 and ARM64 target has natively: wider generic vectors are split lane by lane by GCC
// for some operations when AVX is not enabled.
#pragma once

#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#if !defined(__GNUC__)
#error "simd_lanes.h needs the GCC/Clang vector extensions"
#endif

namespace bath::simd {

constexpr int kLanes = 4;
using FV = float __attribute__((vector_size(16)));
using IV = std::int32_t __attribute__((vector_size(16)));
using U8V = std::uint8_t __attribute__((vector_size(4)));

inline FV load(const float* p) {
  FV v;
  std::memcpy(&v, p, sizeof v);  // unaligned load
  return v;
}
inline U8V loadBytes(const std::uint8_t* p) {
  U8V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void storeBytes(std::uint8_t* p, U8V v) { std::memcpy(p, &v, sizeof v); }
inline FV splat(float x) { return FV{x, x, x, x}; }
inline IV splatI(std::int32_t x) { return IV{x, x, x, x}; }
inline IV iota(std::int32_t start) {
  return IV{start, start + 1, start + 2, start + 3};
}
// Comparison results are all-ones (-1) or zero per lane; these turn them into 1.0f / 0.0f and 1 / 0.
inline FV weight(IV mask) {
  const IV one_bits = splatI(0x3f800000);  // bit pattern of 1.0f
  IV bits = mask & one_bits;
  FV out;
  std::memcpy(&out, &bits, sizeof out);
  return out;
}
// Absolute value by clearing the sign bit (NaN stays NaN).
inline FV abs(FV v) {
  IV bits;
  std::memcpy(&bits, &v, sizeof bits);
  bits &= splatI(0x7fffffff);
  FV out;
  std::memcpy(&out, &bits, sizeof out);
  return out;
}
inline IV bit(IV mask) { return mask & splatI(1); }
// Widening bytes to int lanes and narrowing back: __builtin_convertvector lowers these to scalar
// code on SSE2, so the x86 path packs and unpacks explicitly.
inline IV loadBytesAsInts(const std::uint8_t* p) {
#if defined(__SSE2__)
  std::int32_t word;
  std::memcpy(&word, p, sizeof word);
  const __m128i z = _mm_setzero_si128();
  const __m128i v = _mm_unpacklo_epi16(_mm_unpacklo_epi8(_mm_cvtsi32_si128(word), z), z);
  IV out;
  std::memcpy(&out, &v, sizeof out);
  return out;
#else
  return __builtin_convertvector(loadBytes(p), IV);
#endif
}
// Stores lanes holding 0..255 as four bytes.
inline void storeIntsAsBytes(std::uint8_t* p, IV v) {
#if defined(__SSE2__)
  __m128i x;
  std::memcpy(&x, &v, sizeof x);
  const __m128i w16 = _mm_packs_epi32(x, x);
  const std::int32_t word = _mm_cvtsi128_si32(_mm_packus_epi16(w16, w16));
  std::memcpy(p, &word, sizeof word);
#else
  storeBytes(p, __builtin_convertvector(v, U8V));
#endif
}
// Eight comparison results as a bit mask (bit i = lane i, e.g. from _mm256_movemask_ps) spread to
// eight bytes of 0 or 1, byte i for lane i. Multiplying the low seven bits by 2^(7i) for i = 0..6
// puts copies of them at bits 7i..7i+6 without overlap, so bit i lands on bit 8i; bit 7 is shifted.
inline std::uint64_t bitsToBytes(unsigned bits) {
  constexpr std::uint64_t kSpread = 0x40810204081ull;  // sum of 2^(7i), i = 0..6
  return (((bits & 0x7full) * kSpread) & 0x0101010101010101ull) | (static_cast<std::uint64_t>(bits & 0x80u) << 49);
}

#if defined(__x86_64__)
// Whether this CPU runs the AVX2/FMA variants of the hot loops (compiled with target attributes, so
// the binary itself still runs on any x86-64).
inline bool cpuHasAvx2Fma() {
  static const bool has = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  }();
  return has;
}
#endif

inline float sum(FV v) {
  float s = 0.0f;
  for (int i = 0; i < kLanes; ++i) s += v[i];
  return s;
}
inline std::int64_t sumI(IV v) {
  std::int64_t s = 0;
  for (int i = 0; i < kLanes; ++i) s += v[i];
  return s;
}
inline std::int32_t minI(IV v) {
  std::int32_t m = v[0];
  for (int i = 1; i < kLanes; ++i) m = v[i] < m ? v[i] : m;
  return m;
}
inline std::int32_t maxI(IV v) {
  std::int32_t m = v[0];
  for (int i = 1; i < kLanes; ++i) m = v[i] > m ? v[i] : m;
  return m;
}

}  // namespace bath::simd
