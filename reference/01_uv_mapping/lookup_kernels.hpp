#pragma once
// The building blocks of lab 01's reference lookups, inline so that the fused reference
// sampler (reference/03_mipmap/reference_sampling.cpp) runs the very same float operations
// as lookup_nearest / lookup_bilinear, only without the calls between them.
//
// They avoid divisions and unpredictable branches, yet compute what the contract's formulas
// say (more precisely, far from the origin: see reduce_periodic). The texel arithmetic runs on
// whole texels (simd::Float4, one SSE register on x86-64) in the same order as the formulas'
// per-component arithmetic, so it gives the same bits.
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "framework/texture/sampler.hpp"
#include "framework/texture/texture.hpp"
#include "reference/01_uv_mapping/float4.hpp"

// The kernels are a handful of instructions each; left to itself the compiler keeps some of
// the template instances out of line, which costs more than their bodies.
#if defined(__GNUC__)
#define TEXEL_KERNEL inline __attribute__((always_inline))
#define TEXEL_KERNEL_LAMBDA __attribute__((always_inline))
#else
#define TEXEL_KERNEL inline
#define TEXEL_KERNEL_LAMBDA
#endif

namespace texel::uv_mapping::kernels {

// Every float of magnitude 2^24 or more is an integer, so clamping a texel coordinate to
// +-2^24 changes neither its fractional part (0) nor which side of the level it lies on.
constexpr float kIntegerFloat = 16777216.0f;
// |u| beyond 2^30 is a multiple of 128, hence of the periods 1 and 2 of the periodic wraps.
constexpr float kPeriodicLimit = 1073741824.0f;

// min/max rather than std::clamp: they compile to minss/maxss, without branches.
// lo first: std::max(lo, NaN) is lo, so a NaN coordinate (from unfinished lab code) reads a
// valid texel instead of an index computed from INT_MIN.
TEXEL_KERNEL float clamp_float(float x, float lo, float hi) { return std::min(std::max(lo, x), hi); }

// floor for |x| < 2^31: truncate, then step down for negative non-integers. No libm call.
TEXEL_KERNEL int fast_floor(float x) {
  const int truncated = int(x);
  return truncated - int(x < float(truncated));
}

// The periodic wraps depend on u only modulo their period (1 for repeat, 2 for mirrored
// repeat). Subtracting that multiple first is exact in float and keeps u * n - 1/2 accurate
// to the last bit of u even at u = 2^14, where the direct product would be off by a texel.
// The result is in [0, period] (period itself only when a tiny negative u rounds up).
template <int Period>
TEXEL_KERNEL float reduce_periodic(float u) {
  const float bounded = clamp_float(u, -kPeriodicLimit, kPeriodicLimit);
  return bounded - float(Period) * float(fast_floor(bounded * (1.0f / float(Period))));  // exact
}

// The part of a coordinate's treatment that does not depend on the level's size, so a
// lookup in two levels (trilinear) does it once: the periodic reduction.
template <Wrap Mode>
TEXEL_KERNEL float prepare(float u) {
  if constexpr (Mode == Wrap::Repeat) {
    return reduce_periodic<1>(u);
  } else if constexpr (Mode == Wrap::MirroredRepeat) {
    return reduce_periodic<2>(u);
  } else {
    return u;
  }
}

template <Wrap U, Wrap V>
TEXEL_KERNEL vec2 prepare(vec2 uv) {
  return {prepare<U>(uv.x), prepare<V>(uv.y)};
}

// reduce_periodic on four lanes at once, with the same operations: clamp_float's min and max
// (in its operand order, so a NaN lane becomes -2^30 too), and as the floor the truncation t
// minus 1 where the lane is below t (then |x| < 2^23, so t - 1 is exact, as is the integer
// fast_floor converts back).
template <int Period>
TEXEL_KERNEL simd::Float4 reduce_periodic(simd::Float4 u) {
  using namespace simd;
  const Float4 bounded = min_of(max_of(splat(-kPeriodicLimit), u), splat(kPeriodicLimit));
  if constexpr (Period == 1) {
    const Float4 truncated = to_float(truncate(bounded));
    return bounded - (truncated - one_where_less(bounded, truncated));
  } else {
    const Float4 scaled = bounded * splat(1.0f / float(Period));
    const Float4 truncated = to_float(truncate(scaled));
    return bounded - splat(float(Period)) * (truncated - one_where_less(scaled, truncated));
  }
}

// Mirrored repeat of t in [-1, 2n]: fold into [0, 2n), then reflect the upper half.
TEXEL_KERNEL int mirror_near(int t, int n) {
  const int two_n = 2 * n;
  const int m = t < 0 ? t + two_n : (t >= two_n ? t - two_n : t);
  return m < n ? m : two_n - 1 - m;
}

// The texel index on one axis for nearest filtering (-1: the border); p is prepare<Mode>(u).
template <Wrap Mode>
TEXEL_KERNEL int nearest_axis(float p, int n) {
  if constexpr (Mode == Wrap::Repeat) {
    const int i = int(p * float(n));  // in [0, n]; truncation is floor here
    return i >= n ? i - n : i;
  } else if constexpr (Mode == Wrap::MirroredRepeat) {
    return mirror_near(int(p * float(n)), n);  // argument in [0, 2n]
  } else if constexpr (Mode == Wrap::ClampToEdge) {
    return std::clamp(fast_floor(clamp_float(p * float(n), -kIntegerFloat, kIntegerFloat)), 0, n - 1);
  } else {
    const int i = fast_floor(clamp_float(p * float(n), -kIntegerFloat, kIntegerFloat));
    return unsigned(i) < unsigned(n) ? i : -1;
  }
}

// The two texel indices on one axis for bilinear filtering, and the weight of the second.
struct AxisTaps {
  int first;   // -1: the border
  int second;  // -1: the border
  float weight;
};

// x = u * n - 1/2 and k = floor(x) as in the contract; p is prepare<Mode>(u). Each case
// shifts x by a small integer s so that x + s >= 0, where truncation is floor:
// k + s = int(x + s), and the weight is (x + s) - (k + s). For the clamped modes x is first
// clamped to just outside the level, where both taps read the same edge texel (or the
// border) whatever the weight.
template <Wrap Mode>
TEXEL_KERNEL AxisTaps bilinear_axis(float p, int n) {
  const float size = float(n);
  if constexpr (Mode == Wrap::Repeat) {
    const float x1 = p * size + 0.5f;  // x + 1, in [1/2, n + 1/2]
    const int k1 = int(x1);            // k + 1, in [0, n]
    return {k1 == 0 ? n - 1 : k1 - 1, k1 >= n ? 0 : k1, x1 - float(k1)};
  } else if constexpr (Mode == Wrap::MirroredRepeat) {
    const float x1 = p * size + 0.5f;  // x + 1, in [1/2, 2n + 1/2]
    const int k1 = int(x1);            // k + 1, in [0, 2n]
    return {mirror_near(k1 - 1, n), mirror_near(k1, n), x1 - float(k1)};
  } else if constexpr (Mode == Wrap::ClampToEdge) {
    const float x1 = clamp_float(p * size - 0.5f, -1.0f, size) + 1.0f;  // in [0, n + 1]
    const int k1 = int(x1);
    return {std::min(std::max(k1 - 1, 0), n - 1), std::min(k1, n - 1), x1 - float(k1)};
  } else {
    const float x2 = clamp_float(p * size - 0.5f, -2.0f, size + 1.0f) + 2.0f;  // in [0, n + 3]
    const int k2 = int(x2);
    const int first = k2 - 2, second = k2 - 1;
    return {unsigned(first) < unsigned(n) ? first : -1, unsigned(second) < unsigned(n) ? second : -1,
            x2 - float(k2)};
  }
}

TEXEL_KERNEL const vec4& texel_or_border(const TextureLevel& level, int i, int j, const WrapModes& wrap) {
  return (i | j) < 0 ? wrap.border_color : level.texels[std::size_t(j) * std::size_t(level.width) + std::size_t(i)];
}

// Nearest lookup at a prepared coordinate.
template <Wrap U, Wrap V>
TEXEL_KERNEL vec4 nearest(const TextureLevel& level, vec2 prepared, const WrapModes& wrap) {
  const int i = nearest_axis<U>(prepared.x, level.width);
  const int j = nearest_axis<V>(prepared.y, level.height);
  if constexpr (U != Wrap::ClampToBorder && V != Wrap::ClampToBorder) {
    return level.texels[std::size_t(j) * std::size_t(level.width) + std::size_t(i)];
  } else {
    return texel_or_border(level, i, j, wrap);
  }
}

// The four bilinear weights ((1-a)(1-b), a(1-b), (1-a)b, ab) of the taps T(i0, j0), T(i1, j0),
// T(i0, j1), T(i1, j1), from the fractions a, b in lanes 0, 1 (low) or 2, 3 (high).
TEXEL_KERNEL simd::Float4 weights_from_pairs(simd::Float4 pairs) {  // pairs: (1-a, a, 1-b, b)
  return simd::repeat_low_pair(pairs) * simd::spread_high_pair(pairs);  // (1-a, a, 1-a, a) * (1-b, 1-b, b, b)
}
TEXEL_KERNEL simd::Float4 low_weights(simd::Float4 fractions) {
  return weights_from_pairs(simd::interleave_low(simd::splat(1.0f) - fractions, fractions));
}
TEXEL_KERNEL simd::Float4 high_weights(simd::Float4 fractions) {
  return weights_from_pairs(simd::interleave_high(simd::splat(1.0f) - fractions, fractions));
}

// w00 T00 + w10 T10 + w01 T01 + w11 T11, summed left to right like the formula.
TEXEL_KERNEL simd::Float4 weighted_taps(simd::Float4 w, simd::Float4 t00, simd::Float4 t10, simd::Float4 t01,
                                        simd::Float4 t11) {
  using namespace simd;
  return broadcast<0>(w) * t00 + broadcast<1>(w) * t10 + broadcast<2>(w) * t01 + broadcast<3>(w) * t11;
}
TEXEL_KERNEL simd::Float4 weighted_texels(simd::Float4 w, const vec4& t00, const vec4& t10, const vec4& t01,
                                          const vec4& t11) {
  using simd::load_texel;
  return weighted_taps(w, load_texel(t00), load_texel(t10), load_texel(t01), load_texel(t11));
}

// Widths and heights of two levels as lanes (w0, h0, w1, h1).
TEXEL_KERNEL simd::Int4 sizes_of(const TextureLevel& first, const TextureLevel& second) {
  return simd::set(first.width, first.height, second.width, second.height);
}

// Where the four taps of a bilinear lookup are in two levels A and B: byte offsets from the
// first texel of T(i0, j0), T(i1, j0), T(i0, j1), T(i1, j1). `low` holds (i0, j0) of A and of B
// in lanes (0, 1) and (2, 3), `high` (i1, j1) likewise, `sizes` the levels' (width, height).
struct TapOffsets {
  std::size_t a00, a10, a01, a11;
  std::size_t b00, b10, b01, b11;
};

template <bool WithB>
TEXEL_KERNEL TapOffsets tap_offsets(simd::Int4 low, simd::Int4 high, simd::Int4 sizes) {
  constexpr int kTexelShift = 4;  // sizeof(vec4) == 16
  static_assert(sizeof(vec4) == std::size_t(1) << kTexelShift);
  TapOffsets out{};
#if TEXEL_FLOAT4_SSE2
  // In 64-bit lanes: row j * width (pmuludq multiplies lanes 0 and 2, here j and width) and
  // column i, both times 16. Indices are never negative, so unsigned arithmetic is exact.
  const __m128i low_lanes = _mm_set_epi32(0, -1, 0, -1);
  const auto rows = [&](__m128i taps) {
    return _mm_slli_epi64(_mm_mul_epu32(_mm_srli_epi64(taps, 32), sizes.v), kTexelShift);
  };
  const auto columns = [&](__m128i taps) { return _mm_slli_epi64(_mm_and_si128(taps, low_lanes), kTexelShift); };
  const __m128i row0 = rows(low.v), row1 = rows(high.v), column0 = columns(low.v), column1 = columns(high.v);
  const __m128i t00 = _mm_add_epi64(row0, column0), t10 = _mm_add_epi64(row0, column1);
  const __m128i t01 = _mm_add_epi64(row1, column0), t11 = _mm_add_epi64(row1, column1);
  out.a00 = std::size_t(_mm_cvtsi128_si64(t00));
  out.a10 = std::size_t(_mm_cvtsi128_si64(t10));
  out.a01 = std::size_t(_mm_cvtsi128_si64(t01));
  out.a11 = std::size_t(_mm_cvtsi128_si64(t11));
  if constexpr (WithB) {
    out.b00 = std::size_t(_mm_cvtsi128_si64(_mm_unpackhi_epi64(t00, t00)));
    out.b10 = std::size_t(_mm_cvtsi128_si64(_mm_unpackhi_epi64(t10, t10)));
    out.b01 = std::size_t(_mm_cvtsi128_si64(_mm_unpackhi_epi64(t01, t01)));
    out.b11 = std::size_t(_mm_cvtsi128_si64(_mm_unpackhi_epi64(t11, t11)));
  }
#else
  const auto offset = [&](int i, int j, int width) {
    return (std::size_t(std::uint32_t(j)) * std::size_t(std::uint32_t(width)) + std::size_t(std::uint32_t(i)))
           << kTexelShift;
  };
  out.a00 = offset(low.v[0], low.v[1], sizes.v[0]);
  out.a10 = offset(high.v[0], low.v[1], sizes.v[0]);
  out.a01 = offset(low.v[0], high.v[1], sizes.v[0]);
  out.a11 = offset(high.v[0], high.v[1], sizes.v[0]);
  if constexpr (WithB) {
    out.b00 = offset(low.v[2], low.v[3], sizes.v[2]);
    out.b10 = offset(high.v[2], low.v[3], sizes.v[2]);
    out.b01 = offset(low.v[2], high.v[3], sizes.v[2]);
    out.b11 = offset(high.v[2], high.v[3], sizes.v[2]);
  }
#endif
  return out;
}

TEXEL_KERNEL const vec4& texel_at_offset(const TextureLevel& level, std::size_t bytes) {
  return *reinterpret_cast<const vec4*>(reinterpret_cast<const unsigned char*>(level.texels.data()) + bytes);
}

// Bilinear lookups with repeat on both axes in one level (Second = false) or two levels at
// once: lanes (u, v) of `prepared` (prepare<Repeat>) go to `first`, lanes 2, 3 to `second`.
// Per lane this is bilinear_axis<Repeat>: x + 1 = p n + 1/2 in [1/2, n + 1/2], k + 1 its
// truncation in [0, n], so the taps k and k + 1 wrap only at k + 1 = 0 and k + 1 = n.
template <bool Second>
TEXEL_KERNEL void bilinear_repeat(const TextureLevel& first, const TextureLevel& second, simd::Float4 prepared,
                                  simd::Float4& first_color, simd::Float4& second_color) {
  using namespace simd;
  const Int4 n = sizes_of(first, second);
  const Float4 x1 = prepared * to_float(n) + splat(0.5f);
  const Int4 k1 = truncate(x1);
  const Float4 fractions = x1 - to_float(k1);
  const Int4 low = (k1 - splat(1)) + (n & mask_equal(k1, splat(0)));  // k, or n - 1 for k = -1
  const Int4 high = k1 - (n & mask_greater(k1, n - splat(1)));        // k + 1, or 0 for k + 1 = n
  const TapOffsets at = tap_offsets<Second>(low, high, n);
  first_color = weighted_texels(low_weights(fractions), texel_at_offset(first, at.a00), texel_at_offset(first, at.a10),
                                texel_at_offset(first, at.a01), texel_at_offset(first, at.a11));
  if constexpr (Second) {
    second_color =
        weighted_texels(high_weights(fractions), texel_at_offset(second, at.b00), texel_at_offset(second, at.b10),
                        texel_at_offset(second, at.b01), texel_at_offset(second, at.b11));
  }
}

// Bilinear lookup at a prepared coordinate:
// (1-a)(1-b) T(i0, j0) + a (1-b) T(i1, j0) + (1-a) b T(i0, j1) + a b T(i1, j1).
template <Wrap U, Wrap V>
TEXEL_KERNEL simd::Float4 bilinear_lanes(const TextureLevel& level, vec2 prepared, const WrapModes& wrap) {
  if constexpr (U == Wrap::Repeat && V == Wrap::Repeat) {
    simd::Float4 color, unused;
    bilinear_repeat<false>(level, level, simd::pair_of(prepared, prepared), color, unused);
    return color;
  } else {
    const AxisTaps s = bilinear_axis<U>(prepared.x, level.width);
    const AxisTaps t = bilinear_axis<V>(prepared.y, level.height);
    const simd::Float4 weights = low_weights(simd::set(s.weight, t.weight, 0.0f, 0.0f));
    if constexpr (U != Wrap::ClampToBorder && V != Wrap::ClampToBorder) {
      // Every index is a texel: no border test per texel.
      const vec4* row0 = level.texels.data() + std::size_t(t.first) * std::size_t(level.width);
      const vec4* row1 = level.texels.data() + std::size_t(t.second) * std::size_t(level.width);
      return weighted_texels(weights, row0[s.first], row0[s.second], row1[s.first], row1[s.second]);
    } else {
      using simd::load;  // the border color is not a texel: no alignment to count on
      return weighted_taps(weights, load(texel_or_border(level, s.first, t.first, wrap)),
                           load(texel_or_border(level, s.second, t.first, wrap)),
                           load(texel_or_border(level, s.first, t.second, wrap)),
                           load(texel_or_border(level, s.second, t.second, wrap)));
    }
  }
}

// A whole bilinear lookup with repeat on both axes, the coordinate reduced on all lanes at
// once (the same bits as prepare<Repeat, Repeat> and bilinear<Repeat, Repeat>).
TEXEL_KERNEL simd::Float4 bilinear_repeat_at(const TextureLevel& level, vec2 uv) {
  simd::Float4 color, unused;
  bilinear_repeat<false>(level, level, reduce_periodic<1>(simd::pair_of(uv, uv)), color, unused);
  return color;
}

template <Wrap U, Wrap V>
TEXEL_KERNEL vec4 bilinear(const TextureLevel& level, vec2 prepared, const WrapModes& wrap) {
  return simd::to_vec4(bilinear_lanes<U, V>(level, prepared, wrap));
}

// The blend of two levels, (1 - weight) * lower + weight * upper, as blend_levels in
// framework/sampling/sample_composition.hpp computes it per component.
TEXEL_KERNEL simd::Float4 blend_levels(simd::Float4 lower, simd::Float4 upper, float weight) {
  return simd::splat(1.0f - weight) * lower + simd::splat(weight) * upper;
}

// Calls f.template operator()<U, V>() with the wrap pair as template arguments: one branch
// on the modes per lookup instead of one per axis and tap.
template <typename F>
inline decltype(auto) with_wrap_pair(Wrap u, Wrap v, F&& f) {
  auto with_v = [&]<Wrap U>() -> decltype(auto) {
    switch (v) {
      case Wrap::MirroredRepeat: return f.template operator()<U, Wrap::MirroredRepeat>();
      case Wrap::ClampToEdge: return f.template operator()<U, Wrap::ClampToEdge>();
      case Wrap::ClampToBorder: return f.template operator()<U, Wrap::ClampToBorder>();
      case Wrap::Repeat: break;
    }
    return f.template operator()<U, Wrap::Repeat>();
  };
  switch (u) {
    case Wrap::MirroredRepeat: return with_v.template operator()<Wrap::MirroredRepeat>();
    case Wrap::ClampToEdge: return with_v.template operator()<Wrap::ClampToEdge>();
    case Wrap::ClampToBorder: return with_v.template operator()<Wrap::ClampToBorder>();
    case Wrap::Repeat: break;
  }
  return with_v.template operator()<Wrap::Repeat>();
}

}  // namespace texel::uv_mapping::kernels
