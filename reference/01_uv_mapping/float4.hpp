#pragma once
// Four float (or int) lanes handled as one value: an SSE register on x86-64 (whose baseline
// has SSE2), a plain array elsewhere or when TEXEL_PORTABLE_FLOAT4 is defined.
// A texel (glm::vec4, 16 bytes) is one Float4.
//
// Only lane-wise IEEE operations that round once (+, -, *, sqrt) and selections are offered,
// so both implementations give the same bits as glm's per-component vec4 arithmetic written
// in the same order. min_of / max_of keep std::min / std::max's operand semantics (the first
// argument wins a tie or a NaN), which is also what minps / maxps do with the operands swapped.
#include <cmath>
#include <cstdint>
#include <cstring>

#include "framework/core/types.hpp"

#if defined(__GNUC__)
#define TEXEL_FLOAT4_INLINE inline __attribute__((always_inline))
#else
#define TEXEL_FLOAT4_INLINE inline
#endif

#if (defined(__x86_64__) || defined(_M_X64)) && !defined(TEXEL_PORTABLE_FLOAT4)
#define TEXEL_FLOAT4_SSE2 1
#include <emmintrin.h>

#include <cstddef>
static_assert(alignof(std::max_align_t) >= 16, "load_texel needs operator new to align texels to 16 bytes");
#else
#define TEXEL_FLOAT4_SSE2 0
#endif

namespace texel::simd {

#if TEXEL_FLOAT4_SSE2

struct Float4 {
  __m128 v;
};
struct Int4 {
  __m128i v;
};

TEXEL_FLOAT4_INLINE Float4 load(const vec4& t) { return {_mm_loadu_ps(&t.x)}; }
// A texel of a TextureLevel: its storage comes from std::allocator, i.e. operator new, whose
// blocks are aligned for any fundamental type (16 bytes on x86-64), and texels are 16 bytes.
TEXEL_FLOAT4_INLINE Float4 load_texel(const vec4& t) { return {_mm_load_ps(&t.x)}; }
TEXEL_FLOAT4_INLINE __m128 low_pair_of(vec2 a) {
  double bits;
  std::memcpy(&bits, &a, sizeof bits);
  return _mm_castpd_ps(_mm_set_sd(bits));
}
// (a.x, a.y, b.x, b.y).
TEXEL_FLOAT4_INLINE Float4 pair_of(vec2 a, vec2 b) { return {_mm_movelh_ps(low_pair_of(a), low_pair_of(b))}; }
TEXEL_FLOAT4_INLINE vec4 to_vec4(Float4 a) {
  vec4 out;
  _mm_storeu_ps(&out.x, a.v);
  return out;
}
// Writes the lanes to memory directly (no vec4 return value in two registers to reassemble).
TEXEL_FLOAT4_INLINE void store(vec4& out, Float4 a) { _mm_storeu_ps(&out.x, a.v); }
TEXEL_FLOAT4_INLINE Float4 set(float a, float b, float c, float d) { return {_mm_setr_ps(a, b, c, d)}; }
TEXEL_FLOAT4_INLINE Float4 splat(float a) { return {_mm_set1_ps(a)}; }
TEXEL_FLOAT4_INLINE Float4 operator+(Float4 a, Float4 b) { return {_mm_add_ps(a.v, b.v)}; }
TEXEL_FLOAT4_INLINE Float4 operator-(Float4 a, Float4 b) { return {_mm_sub_ps(a.v, b.v)}; }
TEXEL_FLOAT4_INLINE Float4 operator*(Float4 a, Float4 b) { return {_mm_mul_ps(a.v, b.v)}; }
// std::max(a, b) is (a < b) ? b : a; maxps(x, y) is x > y ? x : y, else y.
TEXEL_FLOAT4_INLINE Float4 max_of(Float4 a, Float4 b) { return {_mm_max_ps(b.v, a.v)}; }
// std::min(a, b) is (b < a) ? b : a; minps(x, y) is x < y ? x : y, else y.
TEXEL_FLOAT4_INLINE Float4 min_of(Float4 a, Float4 b) { return {_mm_min_ps(b.v, a.v)}; }
// Lane I of a in every lane.
template <int I>
TEXEL_FLOAT4_INLINE Float4 broadcast(Float4 a) {  // pshufd: one instruction, the source kept
  return {_mm_castsi128_ps(_mm_shuffle_epi32(_mm_castps_si128(a.v), _MM_SHUFFLE(I, I, I, I)))};
}
// (a0, b0, a1, b1) and (a2, b2, a3, b3).
TEXEL_FLOAT4_INLINE Float4 interleave_low(Float4 a, Float4 b) { return {_mm_unpacklo_ps(a.v, b.v)}; }
TEXEL_FLOAT4_INLINE Float4 interleave_high(Float4 a, Float4 b) { return {_mm_unpackhi_ps(a.v, b.v)}; }
// (a0, a1, a0, a1) and (a2, a2, a3, a3).
TEXEL_FLOAT4_INLINE Float4 repeat_low_pair(Float4 a) { return {_mm_movelh_ps(a.v, a.v)}; }
TEXEL_FLOAT4_INLINE Float4 spread_high_pair(Float4 a) { return {_mm_shuffle_ps(a.v, a.v, _MM_SHUFFLE(3, 3, 2, 2))}; }
// (a1, a0, a3, a2).
TEXEL_FLOAT4_INLINE Float4 swap_pairs(Float4 a) { return {_mm_shuffle_ps(a.v, a.v, _MM_SHUFFLE(2, 3, 0, 1))}; }
// (a2, a3, a2, a3).
TEXEL_FLOAT4_INLINE Float4 high_pair(Float4 a) { return {_mm_movehl_ps(a.v, a.v)}; }
TEXEL_FLOAT4_INLINE float first_lane(Float4 a) { return _mm_cvtss_f32(a.v); }
TEXEL_FLOAT4_INLINE Float4 sqrt(Float4 a) { return {_mm_sqrt_ps(a.v)}; }
// 1.0f where a < b, else 0.0f.
TEXEL_FLOAT4_INLINE Float4 one_where_less(Float4 a, Float4 b) {
  return {_mm_and_ps(_mm_cmplt_ps(a.v, b.v), _mm_set1_ps(1.0f))};
}
// Bit i set where lane i of a is below lane i of b.
TEXEL_FLOAT4_INLINE int less_bits(Float4 a, Float4 b) { return _mm_movemask_ps(_mm_cmplt_ps(a.v, b.v)); }

// The C++ conversion int(x) for |x| < 2^31 (truncation toward zero).
TEXEL_FLOAT4_INLINE Int4 truncate(Float4 a) { return {_mm_cvttps_epi32(a.v)}; }
TEXEL_FLOAT4_INLINE Float4 to_float(Int4 a) { return {_mm_cvtepi32_ps(a.v)}; }
TEXEL_FLOAT4_INLINE Int4 set(int a, int b, int c, int d) { return {_mm_setr_epi32(a, b, c, d)}; }
TEXEL_FLOAT4_INLINE Int4 splat(int a) { return {_mm_set1_epi32(a)}; }
TEXEL_FLOAT4_INLINE Int4 operator+(Int4 a, Int4 b) { return {_mm_add_epi32(a.v, b.v)}; }
TEXEL_FLOAT4_INLINE Int4 operator-(Int4 a, Int4 b) { return {_mm_sub_epi32(a.v, b.v)}; }
TEXEL_FLOAT4_INLINE Int4 operator&(Int4 a, Int4 b) { return {_mm_and_si128(a.v, b.v)}; }
// All bits set where the comparison holds (signed), else 0.
TEXEL_FLOAT4_INLINE Int4 mask_equal(Int4 a, Int4 b) { return {_mm_cmpeq_epi32(a.v, b.v)}; }
TEXEL_FLOAT4_INLINE Int4 mask_greater(Int4 a, Int4 b) { return {_mm_cmpgt_epi32(a.v, b.v)}; }

#else  // the portable lanes: the same operations one lane at a time

struct Float4 {
  float v[4];
};
struct Int4 {
  std::int32_t v[4];
};

template <typename F>
TEXEL_FLOAT4_INLINE Float4 lanes(F&& f) {
  return {{f(0), f(1), f(2), f(3)}};
}
template <typename F>
TEXEL_FLOAT4_INLINE Int4 int_lanes(F&& f) {
  return {{f(0), f(1), f(2), f(3)}};
}

TEXEL_FLOAT4_INLINE Float4 load(const vec4& t) { return {{t.x, t.y, t.z, t.w}}; }
TEXEL_FLOAT4_INLINE Float4 load_texel(const vec4& t) { return load(t); }
TEXEL_FLOAT4_INLINE Float4 pair_of(vec2 a, vec2 b) { return {{a.x, a.y, b.x, b.y}}; }
TEXEL_FLOAT4_INLINE vec4 to_vec4(Float4 a) { return {a.v[0], a.v[1], a.v[2], a.v[3]}; }
TEXEL_FLOAT4_INLINE void store(vec4& out, Float4 a) { out = to_vec4(a); }
TEXEL_FLOAT4_INLINE Float4 set(float a, float b, float c, float d) { return {{a, b, c, d}}; }
TEXEL_FLOAT4_INLINE Float4 splat(float a) { return {{a, a, a, a}}; }
TEXEL_FLOAT4_INLINE Float4 operator+(Float4 a, Float4 b) {
  return lanes([&](int i) { return a.v[i] + b.v[i]; });
}
TEXEL_FLOAT4_INLINE Float4 operator-(Float4 a, Float4 b) {
  return lanes([&](int i) { return a.v[i] - b.v[i]; });
}
TEXEL_FLOAT4_INLINE Float4 operator*(Float4 a, Float4 b) {
  return lanes([&](int i) { return a.v[i] * b.v[i]; });
}
TEXEL_FLOAT4_INLINE Float4 max_of(Float4 a, Float4 b) {
  return lanes([&](int i) { return a.v[i] < b.v[i] ? b.v[i] : a.v[i]; });
}
TEXEL_FLOAT4_INLINE Float4 min_of(Float4 a, Float4 b) {
  return lanes([&](int i) { return b.v[i] < a.v[i] ? b.v[i] : a.v[i]; });
}
template <int I>
TEXEL_FLOAT4_INLINE Float4 broadcast(Float4 a) {
  return splat(a.v[I]);
}
TEXEL_FLOAT4_INLINE Float4 interleave_low(Float4 a, Float4 b) { return {{a.v[0], b.v[0], a.v[1], b.v[1]}}; }
TEXEL_FLOAT4_INLINE Float4 interleave_high(Float4 a, Float4 b) { return {{a.v[2], b.v[2], a.v[3], b.v[3]}}; }
TEXEL_FLOAT4_INLINE Float4 repeat_low_pair(Float4 a) { return {{a.v[0], a.v[1], a.v[0], a.v[1]}}; }
TEXEL_FLOAT4_INLINE Float4 spread_high_pair(Float4 a) { return {{a.v[2], a.v[2], a.v[3], a.v[3]}}; }
TEXEL_FLOAT4_INLINE Float4 swap_pairs(Float4 a) { return {{a.v[1], a.v[0], a.v[3], a.v[2]}}; }
TEXEL_FLOAT4_INLINE Float4 high_pair(Float4 a) { return {{a.v[2], a.v[3], a.v[2], a.v[3]}}; }
TEXEL_FLOAT4_INLINE float first_lane(Float4 a) { return a.v[0]; }
TEXEL_FLOAT4_INLINE Float4 sqrt(Float4 a) {
  return lanes([&](int i) { return std::sqrt(a.v[i]); });
}
TEXEL_FLOAT4_INLINE Float4 one_where_less(Float4 a, Float4 b) {
  return lanes([&](int i) { return a.v[i] < b.v[i] ? 1.0f : 0.0f; });
}
TEXEL_FLOAT4_INLINE int less_bits(Float4 a, Float4 b) {
  int bits = 0;
  for (int i = 0; i < 4; ++i) bits |= (a.v[i] < b.v[i] ? 1 : 0) << i;
  return bits;
}

TEXEL_FLOAT4_INLINE Int4 truncate(Float4 a) {
  return int_lanes([&](int i) { return std::int32_t(a.v[i]); });
}
TEXEL_FLOAT4_INLINE Float4 to_float(Int4 a) {
  return lanes([&](int i) { return float(a.v[i]); });
}
TEXEL_FLOAT4_INLINE Int4 set(int a, int b, int c, int d) { return {{a, b, c, d}}; }
TEXEL_FLOAT4_INLINE Int4 splat(int a) { return {{a, a, a, a}}; }
TEXEL_FLOAT4_INLINE Int4 operator+(Int4 a, Int4 b) {
  return int_lanes([&](int i) { return std::int32_t(std::uint32_t(a.v[i]) + std::uint32_t(b.v[i])); });
}
TEXEL_FLOAT4_INLINE Int4 operator-(Int4 a, Int4 b) {
  return int_lanes([&](int i) { return std::int32_t(std::uint32_t(a.v[i]) - std::uint32_t(b.v[i])); });
}
TEXEL_FLOAT4_INLINE Int4 operator&(Int4 a, Int4 b) {
  return int_lanes([&](int i) { return a.v[i] & b.v[i]; });
}
TEXEL_FLOAT4_INLINE Int4 mask_equal(Int4 a, Int4 b) {
  return int_lanes([&](int i) { return a.v[i] == b.v[i] ? -1 : 0; });
}
TEXEL_FLOAT4_INLINE Int4 mask_greater(Int4 a, Int4 b) {
  return int_lanes([&](int i) { return a.v[i] > b.v[i] ? -1 : 0; });
}

#endif

}  // namespace texel::simd
