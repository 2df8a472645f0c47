// sample_texture with the reference bodies of labs 01 and 03 inlined: the renderer's hot path
// when no lab is switched to the student's code. The control flow is the shared
// compose_sample; only the calls between the steps are gone, and a trilinear lookup reduces
// its coordinate once for both levels.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "framework/sampling/sample_composition.hpp"
#include "labs/01_uv_mapping/uv_mapping.hpp"
#include "labs/03_mipmap/mipmap.hpp"
#include "reference/01_uv_mapping/lookup_kernels.hpp"
#include "reference/03_mipmap/level_kernels.hpp"

#if TEXEL_FLOAT4_SSE2 && defined(__GNUC__)
#include <immintrin.h>
#define TEXEL_SAMPLER_BATCH_AVX2 1
#else
#define TEXEL_SAMPLER_BATCH_AVX2 0
#endif

namespace texel {
namespace {

namespace lookups = uv_mapping::kernels;

// Every filter and wrap pair: one or two lookups (`upper` null for one) and their blend.
// Out of line, so that its dispatch and captured state stay off the common case's path.
[[gnu::noinline]] vec4 filtered_lookups(const TextureLevel& lower, const TextureLevel* upper, float weight, vec2 uv,
                                        Filter filter, const WrapModes& wrap) {
  return lookups::with_wrap_pair(wrap.u, wrap.v, [&]<Wrap U, Wrap V>() TEXEL_KERNEL_LAMBDA {
    const vec2 prepared = lookups::prepare<U, V>(uv);  // once for both levels
    const auto lookup = [&](const TextureLevel& level) TEXEL_KERNEL_LAMBDA {
      return filter == Filter::Nearest ? simd::load(lookups::nearest<U, V>(level, prepared, wrap))
                                       : lookups::bilinear_lanes<U, V>(level, prepared, wrap);
    };
    simd::Float4 color = lookup(lower);
    if (upper) color = lookups::blend_levels(color, lookup(*upper), weight);
    return simd::to_vec4(color);
  });
}

struct InlineReferenceLabs {
  float isotropic_rho(vec2 size, vec2 duv_dx, vec2 duv_dy) const {
    return mipmap::kernels::scale_factor_of_uv_derivatives(size, duv_dx, duv_dy,
                                                           sampling_detail::kMaxTexelDerivative);
  }
  float scale_factor(vec2 dx, vec2 dy) const { return mipmap::kernels::scale_factor(dx, dy); }
  float level_of_detail(float rho, const mipmap::LodOptions& options) const {
    return mipmap::kernels::level_of_detail(rho, options);
  }
  int nearest_level(float lambda, int max_level) const { return mipmap::kernels::nearest_level(lambda, max_level); }
  mipmap::LevelBlend trilinear_levels(float lambda, int max_level) const {
    return mipmap::kernels::trilinear_levels(lambda, max_level);
  }
  mipmap::AnisotropicFootprint anisotropic_footprint(vec2 dx, vec2 dy, float max_anisotropy) const {
    return mipmap::kernels::anisotropic_footprint(dx, dy, max_anisotropy);
  }
  // The reference level choice is always in range: nearest_level gives 0..max_level, and
  // trilinear_levels, called only for lambda > 0, lower <= upper <= max_level and a weight in
  // [+0, 1), which sampling_detail::checked would return unchanged.
  mipmap::LevelBlend checked(mipmap::LevelBlend levels, int) const { return levels; }
  DownsampleFunction downsample() const { return &mipmap::reference::downsample; }
  WrapIndexFunction wrap_index() const { return &uv_mapping::reference::wrap_index; }

  vec4 levels(const Texture2D& texture, const mipmap::LevelBlend& levels, vec2 uv, Filter filter,
              const WrapModes& wrap, ShadingCounters& counters) const {
    const bool two_levels = levels.weight > 0.0f && levels.upper != levels.lower;
    const std::uint64_t texels = sampling_detail::texels_per_lookup(filter);
    counters.texels_fetched += two_levels ? 2 * texels : texels;
    const TextureLevel& lower = texture.level(levels.lower);
    if (filter == Filter::Linear && wrap.u == Wrap::Repeat && wrap.v == Wrap::Repeat) [[likely]] {
      // The common case: both levels' taps and weights in one pass over four lanes.
      const simd::Float4 prepared = lookups::reduce_periodic<1>(simd::pair_of(uv, uv));
      simd::Float4 color, upper_color;
      if (!two_levels) {
        lookups::bilinear_repeat<false>(lower, lower, prepared, color, upper_color);
        return simd::to_vec4(color);
      }
      lookups::bilinear_repeat<true>(lower, texture.level(levels.upper), prepared, color, upper_color);
      return simd::to_vec4(lookups::blend_levels(color, upper_color, levels.weight));
    }
    return filtered_lookups(lower, two_levels ? &texture.level(levels.upper) : nullptr, levels.weight, uv, filter,
                            wrap);
  }
};

// ---- batches of fragments ---------------------------------------------------------------------
//
// sample_texture_batch over runs of fragments, in groups of kLanes fragments. With AVX2 (chosen
// at run time): the scale factors on all lanes at once, the level of detail per lane (libm's
// log2f, as the per-fragment path calls it, skipped where the lane is magnified whatever it
// returns), the level choice on all lanes, then, for linear filtering with repeat on both axes,
// the texel coordinates, taps and bilinear weights of both levels on all lanes, and last the
// fetches and blends per fragment. Without AVX2 (or other filters and wraps), the per-fragment
// kernels lane by lane. Every lane runs the very operations of compose_isotropic with the inline
// reference labs above, in their order; the tests compare the two bit for bit.

constexpr int kLanes = 8;

// One group's lanes. Lanes past the run's end repeat its last fragment (their results are
// dropped), so every lane holds valid inputs.
struct alignas(32) LaneGroup {
  float u[kLanes], v[kLanes];
  float dx_u[kLanes], dx_v[kLanes], dy_u[kLanes], dy_v[kLanes];
  float rho[kLanes];
  float weight[kLanes];              // of the upper level
  int lower[kLanes], upper[kLanes];  // level indices (upper = lower when one level is read)
  int lower_width[kLanes], lower_height[kLanes], upper_width[kLanes], upper_height[kLanes];
  // The taps of both levels: texel indices in their level and the bilinear weights.
  int lower_tap[4][kLanes], upper_tap[4][kLanes];
  float lower_weight[4][kLanes], upper_weight[4][kLanes];
  unsigned two_levels = 0;  // bit k: lane k reads the upper level too, and blends
  unsigned magnified = 0;   // bit k: lane k is magnified (the mag filter on level 0)
};
// The eight-lane kernels load and store whole rows of 32 bytes.
static_assert(sizeof(float) * kLanes == 32 && alignof(LaneGroup) == 32);
static_assert(offsetof(LaneGroup, lower_width) % 32 == 0 && offsetof(LaneGroup, upper_tap) % 32 == 0 &&
              offsetof(LaneGroup, upper_weight) % 32 == 0);

void gather_lanes(const Fragment* fragments, int n, LaneGroup& group) {
  for (int k = 0; k < kLanes; ++k) {
    const Fragment& f = fragments[std::min(k, n - 1)];
    group.u[k] = f.uv.x;
    group.v[k] = f.uv.y;
    group.dx_u[k] = f.duv_dx.x;
    group.dx_v[k] = f.duv_dx.y;
    group.dy_u[k] = f.duv_dy.x;
    group.dy_v[k] = f.duv_dy.y;
  }
}

void scale_factors_portable(vec2 size, LaneGroup& group) {
  const InlineReferenceLabs labs{};
  for (int k = 0; k < kLanes; ++k) {
    group.rho[k] = labs.isotropic_rho(size, vec2(group.dx_u[k], group.dx_v[k]), vec2(group.dy_u[k], group.dy_v[k]));
  }
}

// The level of detail and the levels of every lane (choose_levels, which also builds the
// pyramid on first need), and the sizes of the levels each lane reads.
void choose_lane_levels(const Texture2D& texture, const Sampler& sampler, int n, LaneGroup& group,
                        ShadingCounters& counters) {
  const InlineReferenceLabs labs{};
  const mipmap::LodOptions options = sampling_detail::lod_options(sampler);
  group.magnified = group.two_levels = 0;
  for (int k = 0; k < kLanes; ++k) {
    if (k >= n) {  // a padding lane: the last fragment's choice, without a second pyramid check
      group.magnified |= ((group.magnified >> (n - 1)) & 1u) << k;
      group.lower[k] = group.lower[n - 1];
      group.upper[k] = group.upper[n - 1];
      group.weight[k] = group.weight[n - 1];
      group.two_levels |= ((group.two_levels >> (n - 1)) & 1u) << k;
    } else {
      const float lambda = labs.level_of_detail(group.rho[k], options);
      const sampling_detail::LevelChoice choice = sampling_detail::choose_levels(labs, texture, sampler, lambda, counters);
      const mipmap::LevelBlend& levels = choice.levels;
      const bool two_levels = levels.weight > 0.0f && levels.upper != levels.lower;
      group.magnified |= unsigned(choice.magnified) << k;
      group.lower[k] = levels.lower;
      group.upper[k] = two_levels ? levels.upper : levels.lower;
      group.weight[k] = levels.weight;
      group.two_levels |= unsigned(two_levels) << k;
    }
    const TextureLevel& lower = texture.level(group.lower[k]);
    const TextureLevel& upper = texture.level(group.upper[k]);
    group.lower_width[k] = lower.width;
    group.lower_height[k] = lower.height;
    group.upper_width[k] = upper.width;
    group.upper_height[k] = upper.height;
  }
}

// InlineReferenceLabs::levels into `out`; returns the texels read.
TEXEL_KERNEL std::uint64_t lookup_into(const Texture2D& texture, const mipmap::LevelBlend& levels, vec2 uv,
                                       Filter filter, const WrapModes& wrap, vec4& out) {
  const bool two_levels = levels.weight > 0.0f && levels.upper != levels.lower;
  const std::uint64_t texels = sampling_detail::texels_per_lookup(filter);
  const TextureLevel& lower = texture.level(levels.lower);
  if (filter == Filter::Linear && wrap.u == Wrap::Repeat && wrap.v == Wrap::Repeat) [[likely]] {
    const simd::Float4 prepared = lookups::reduce_periodic<1>(simd::pair_of(uv, uv));
    simd::Float4 color, upper_color;
    if (!two_levels) {
      lookups::bilinear_repeat<false>(lower, lower, prepared, color, upper_color);
      simd::store(out, color);
      return texels;
    }
    lookups::bilinear_repeat<true>(lower, texture.level(levels.upper), prepared, color, upper_color);
    simd::store(out, lookups::blend_levels(color, upper_color, levels.weight));
    return 2 * texels;
  }
  out = filtered_lookups(lower, two_levels ? &texture.level(levels.upper) : nullptr, levels.weight, uv, filter, wrap);
  return two_levels ? 2 * texels : texels;
}

// Per lane, any filter and wrap pair: the lookups of compose_isotropic.
std::uint64_t lookup_lanes(const Texture2D& texture, const Sampler& sampler, const Fragment* fragments, int n,
                           const LaneGroup& group, vec4* colors) {
  std::uint64_t texels = 0;
  for (int k = 0; k < n; ++k) {
    // One level read as (lower, lower, 0): the same lookup as the chosen levels with no blend.
    const bool two_levels = (group.two_levels >> k) & 1u;
    const mipmap::LevelBlend levels{group.lower[k], group.upper[k], two_levels ? group.weight[k] : 0.0f};
    const Filter filter = (group.magnified >> k) & 1u ? sampler.mag_filter : sampler.min_filter;
    texels += lookup_into(texture, levels, fragments[k].uv, filter, sampler.wrap, colors[k]);
  }
  return texels;
}

#if TEXEL_SAMPLER_BATCH_AVX2

// A fragment's uv and derivatives are six consecutive floats: (u, v, dx_u, dx_v) and
// (dx_u, dx_v, dy_u, dy_v) are two 16-byte loads.
static_assert(offsetof(Fragment, duv_dx) == offsetof(Fragment, uv) + sizeof(vec2) &&
              offsetof(Fragment, duv_dy) == offsetof(Fragment, duv_dx) + sizeof(vec2));

// Lanes k and k + 4 of rows 0..3 from eight four-float values (a 4 x 4 transpose per half).
[[gnu::target("avx2"), gnu::always_inline]] inline void transpose_lanes_avx2(const __m128 (&in)[kLanes],
                                                                            __m256 (&rows)[4]) {
  __m256 r[4];
  for (int j = 0; j < 4; ++j) r[j] = _mm256_set_m128(in[j + 4], in[j]);
  const __m256 t0 = _mm256_unpacklo_ps(r[0], r[1]), t1 = _mm256_unpacklo_ps(r[2], r[3]);
  const __m256 t2 = _mm256_unpackhi_ps(r[0], r[1]), t3 = _mm256_unpackhi_ps(r[2], r[3]);
  rows[0] = _mm256_shuffle_ps(t0, t1, _MM_SHUFFLE(1, 0, 1, 0));
  rows[1] = _mm256_shuffle_ps(t0, t1, _MM_SHUFFLE(3, 2, 3, 2));
  rows[2] = _mm256_shuffle_ps(t2, t3, _MM_SHUFFLE(1, 0, 1, 0));
  rows[3] = _mm256_shuffle_ps(t2, t3, _MM_SHUFFLE(3, 2, 3, 2));
}

// gather_lanes with whole-row stores (which the eight-lane loads after it can forward from).
[[gnu::target("avx2")]] void gather_lanes_avx2(const Fragment* fragments, int n, LaneGroup& group) {
  __m128 uv_dx[kLanes], dx_dy[kLanes];
  for (int k = 0; k < kLanes; ++k) {
    const Fragment& f = fragments[std::min(k, n - 1)];
    uv_dx[k] = _mm_loadu_ps(&f.uv.x);
    dx_dy[k] = _mm_loadu_ps(&f.duv_dx.x);
  }
  __m256 rows[4];
  transpose_lanes_avx2(uv_dx, rows);
  _mm256_store_ps(group.u, rows[0]);
  _mm256_store_ps(group.v, rows[1]);
  transpose_lanes_avx2(dx_dy, rows);
  _mm256_store_ps(group.dx_u, rows[0]);
  _mm256_store_ps(group.dx_v, rows[1]);
  _mm256_store_ps(group.dy_u, rows[2]);
  _mm256_store_ps(group.dy_v, rows[3]);
}

bool cpu_has_avx2() {
  static const bool has = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return has;
}

// scale_factor_of_uv_derivatives on eight lanes: the product with the size, the clamp (its
// min/max operand order), a.x * a.x + a.y * a.y, the square roots and their max. Lanes whose
// sums reach 1e36 (or are NaN) take the per-fragment kernel, as it does itself.
// min_of(max_of(d, -bound), bound): max_of(a, b) is maxps(b, a), min_of(a, b) is minps(b, a).
[[gnu::target("avx2"), gnu::always_inline]] inline __m256 clamped_avx2(__m256 d, __m256 low, __m256 high) {
  return _mm256_min_ps(high, _mm256_max_ps(low, d));
}

[[gnu::target("avx2")]] void scale_factors_avx2(vec2 size, float bound, LaneGroup& group) {
  const __m256 width = _mm256_set1_ps(size.x), height = _mm256_set1_ps(size.y);
  const __m256 high = _mm256_set1_ps(bound), low = _mm256_set1_ps(-bound);
  const __m256 dx_u = clamped_avx2(_mm256_mul_ps(_mm256_load_ps(group.dx_u), width), low, high);
  const __m256 dx_v = clamped_avx2(_mm256_mul_ps(_mm256_load_ps(group.dx_v), height), low, high);
  const __m256 dy_u = clamped_avx2(_mm256_mul_ps(_mm256_load_ps(group.dy_u), width), low, high);
  const __m256 dy_v = clamped_avx2(_mm256_mul_ps(_mm256_load_ps(group.dy_v), height), low, high);
  const __m256 sum_x = _mm256_add_ps(_mm256_mul_ps(dx_u, dx_u), _mm256_mul_ps(dx_v, dx_v));
  const __m256 sum_y = _mm256_add_ps(_mm256_mul_ps(dy_u, dy_u), _mm256_mul_ps(dy_v, dy_v));
  const __m256 limit = _mm256_set1_ps(1e36f);
  const int in_float = _mm256_movemask_ps(
      _mm256_and_ps(_mm256_cmp_ps(sum_x, limit, _CMP_LT_OQ), _mm256_cmp_ps(sum_y, limit, _CMP_LT_OQ)));
  // std::max(|dx|, |dy|) is maxps(|dy|, |dx|).
  _mm256_store_ps(group.rho, _mm256_max_ps(_mm256_sqrt_ps(sum_y), _mm256_sqrt_ps(sum_x)));
  if (in_float != 0xff) [[unlikely]] {
    const InlineReferenceLabs labs{};
    for (int k = 0; k < kLanes; ++k) {
      if ((in_float >> k) & 1) continue;
      group.rho[k] =
          labs.isotropic_rho(size, vec2(group.dx_u[k], group.dx_v[k]), vec2(group.dy_u[k], group.dy_v[k]));
    }
  }
}

// choose_levels with the inline reference labs on eight lanes (padding lanes repeat a real
// one, so they decide nothing new): lambda per lane by level_of_detail (libm's log2f), then the
// switch-over test !(lambda > c), and for minified lanes nearest_level or trilinear_levels with
// their comparisons and conversions (int() of a lambda in [0, max_level) is cvttps; lanes
// beyond those ranges are selected away). Then the sizes of the levels each lane reads.
//
// The switch-over point c (choose_levels) and, below, the scale factors that are magnified
// whatever log2f rounds to, so that their level of detail (which nothing after the choice
// reads) is not computed. With min_lod <= c, rho < 2^(c - bias - 2^-8) is such a factor:
// |log2 rho| <= 150 for any float rho, so log2f's error (1 ulp in glibc, and in any libm worth
// the name) is below 2^-16, log2f(rho) + bias < c - 2^-9 before rounding and at most c - 2^-9
// after (rounding is monotonic and c - 2^-9 is a float), and the clamp gives at most
// max(that, min_lod) <= c: !(lambda > c). Elsewhere the bound is 0, which no rho is below.
struct SwitchOver {
  float c;
  double certainly_magnified;  // rho below this is magnified
};

SwitchOver switch_over_of(const Sampler& sampler) {
  const bool nearest_mipmap = sampler.min_filter == Filter::Nearest && sampler.mip_mode != MipMode::None;
  const float c = sampler.mag_filter == Filter::Linear && nearest_mipmap ? 0.5f : 0.0f;
  const bool bounded = sampler.min_lod <= c && std::isfinite(sampler.lod_bias);
  return {c, bounded ? std::exp2(double(c) - double(sampler.lod_bias) - 0x1p-8) * (1.0 - 0x1p-20) : 0.0};
}

// The sizes and texels of the levels available now (a texture has at most 32 levels: its
// sizes are ints), as tables the eight lanes gather from.
struct LevelSizes {
  int count = 0;
  alignas(32) int width[32]{};
  alignas(32) int height[32]{};
  const vec4* texels[32]{};

  static LevelSizes of(const Texture2D& texture) {
    LevelSizes sizes;
    sizes.count = std::min(texture.level_count(), 32);
    for (int i = 0; i < sizes.count; ++i) {
      const TextureLevel& level = texture.level(i);
      sizes.width[i] = level.width;
      sizes.height[i] = level.height;
      sizes.texels[i] = level.texels.data();
    }
    return sizes;
  }
};

[[gnu::target("avx2")]] void choose_lane_levels_avx2(const Texture2D& texture, const Sampler& sampler,
                                                     const SwitchOver& switch_over_point, LevelSizes& sizes,
                                                     LaneGroup& group, ShadingCounters& counters) {
  const InlineReferenceLabs labs{};
  const mipmap::LodOptions options = sampling_detail::lod_options(sampler);
  alignas(32) float lambdas[kLanes];
  for (int k = 0; k < kLanes; ++k) {
    lambdas[k] = double(group.rho[k]) < switch_over_point.certainly_magnified
                     ? -std::numeric_limits<float>::infinity()  // magnified: see SwitchOver
                     : labs.level_of_detail(group.rho[k], options);
  }
  // Lane by lane (one wide load of eight fresh narrow stores would wait for all of them).
  const __m256 lambda = _mm256_setr_ps(lambdas[0], lambdas[1], lambdas[2], lambdas[3], lambdas[4], lambdas[5],
                                       lambdas[6], lambdas[7]);
  const float switch_over = switch_over_point.c;
  const __m256 minified = _mm256_cmp_ps(lambda, _mm256_set1_ps(switch_over), _CMP_GT_OQ);
  const int minified_lanes = _mm256_movemask_ps(minified);
  __m256i lower = _mm256_setzero_si256(), upper = _mm256_setzero_si256();
  __m256 weight = _mm256_setzero_ps();
  if (minified_lanes != 0 && sampler.mip_mode != MipMode::None) {
    if (!texture.pyramid_built()) [[unlikely]] {  // as choose_levels
      if (const_cast<Texture2D&>(texture).ensure_pyramid(labs.downsample())) {
        counters.pyramids_built += 1;
        counters.mip_levels_built += std::uint64_t(texture.level_count() - 1);
      }
    }
    const int max_level = std::max(texture.level_count() - 1, 0);
    const __m256 max_float = _mm256_set1_ps(float(max_level));
    const __m256i max_int = _mm256_set1_epi32(max_level);
    const __m256i one = _mm256_set1_epi32(1);
    const __m256i in_minified = _mm256_castps_si256(minified);
    if (sampler.mip_mode == MipMode::Nearest) {
      // nearest_level: 0 unless lambda > 1/2; max_level where lambda - 1/2 >= max_level; else
      // t = int(lambda - 1/2) plus one where float(t) < lambda - 1/2.
      const __m256 x = _mm256_sub_ps(lambda, _mm256_set1_ps(0.5f));
      const __m256 above_half = _mm256_cmp_ps(lambda, _mm256_set1_ps(0.5f), _CMP_GT_OQ);
      const __m256 at_top = _mm256_cmp_ps(x, max_float, _CMP_GE_OQ);
      const __m256i truncated = _mm256_cvttps_epi32(x);
      const __m256i rounded_up = _mm256_sub_epi32(
          truncated, _mm256_castps_si256(_mm256_cmp_ps(_mm256_cvtepi32_ps(truncated), x, _CMP_LT_OQ)));  // -(-1)
      __m256i level = _mm256_blendv_epi8(rounded_up, max_int, _mm256_castps_si256(at_top));
      level = _mm256_and_si256(level, _mm256_castps_si256(above_half));
      lower = upper = _mm256_and_si256(level, in_minified);
    } else {
      // trilinear_levels (lambda > c >= 0 on minified lanes): max_level twice with weight 0
      // where lambda >= max_level, else int(lambda), int(lambda) + 1, lambda - float(int(lambda)).
      const __m256 at_top = _mm256_cmp_ps(lambda, max_float, _CMP_GE_OQ);
      const __m256i truncated = _mm256_cvttps_epi32(lambda);
      const __m256 fraction = _mm256_sub_ps(lambda, _mm256_cvtepi32_ps(truncated));
      const __m256i top = _mm256_castps_si256(at_top);
      lower = _mm256_and_si256(_mm256_blendv_epi8(truncated, max_int, top), in_minified);
      upper = _mm256_and_si256(_mm256_blendv_epi8(_mm256_add_epi32(truncated, one), max_int, top), in_minified);
      weight = _mm256_and_ps(_mm256_andnot_ps(at_top, fraction), minified);
    }
  }
  // two_levels = weight > 0 && upper != lower; one level is read as (lower, lower).
  const __m256i two = _mm256_andnot_si256(_mm256_cmpeq_epi32(upper, lower),
                                          _mm256_castps_si256(_mm256_cmp_ps(weight, _mm256_setzero_ps(), _CMP_GT_OQ)));
  upper = _mm256_blendv_epi8(lower, upper, two);
  _mm256_store_si256(reinterpret_cast<__m256i*>(group.lower), lower);
  _mm256_store_si256(reinterpret_cast<__m256i*>(group.upper), upper);
  _mm256_store_ps(group.weight, weight);
  group.two_levels = unsigned(_mm256_movemask_ps(_mm256_castsi256_ps(two)));
  group.magnified = ~unsigned(minified_lanes) & 0xffu;
  if (texture.level_count() != sizes.count) sizes = LevelSizes::of(texture);  // the pyramid was just built
  const __m256i mask = _mm256_set1_epi32(-1);  // every level index is below sizes.count
  _mm256_store_si256(reinterpret_cast<__m256i*>(group.lower_width),
                     _mm256_mask_i32gather_epi32(_mm256_setzero_si256(), sizes.width, lower, mask, 4));
  _mm256_store_si256(reinterpret_cast<__m256i*>(group.lower_height),
                     _mm256_mask_i32gather_epi32(_mm256_setzero_si256(), sizes.height, lower, mask, 4));
  _mm256_store_si256(reinterpret_cast<__m256i*>(group.upper_width),
                     _mm256_mask_i32gather_epi32(_mm256_setzero_si256(), sizes.width, upper, mask, 4));
  _mm256_store_si256(reinterpret_cast<__m256i*>(group.upper_height),
                     _mm256_mask_i32gather_epi32(_mm256_setzero_si256(), sizes.height, upper, mask, 4));
}

// reduce_periodic<1> on eight lanes (the Float4 version's operations).
[[gnu::target("avx2"), gnu::always_inline]] inline __m256 reduce_repeat_avx2(__m256 u) {
  const __m256 bounded = _mm256_min_ps(_mm256_set1_ps(lookups::kPeriodicLimit),
                                       _mm256_max_ps(u, _mm256_set1_ps(-lookups::kPeriodicLimit)));
  const __m256 truncated = _mm256_cvtepi32_ps(_mm256_cvttps_epi32(bounded));
  const __m256 one_where_less = _mm256_and_ps(_mm256_cmp_ps(bounded, truncated, _CMP_LT_OQ), _mm256_set1_ps(1.0f));
  return _mm256_sub_ps(bounded, _mm256_sub_ps(truncated, one_where_less));
}

// bilinear_repeat's coordinate arithmetic for one level on eight lanes: x + 1 = p n + 1/2, its
// truncation k + 1, the fractions, the taps k and k + 1 wrapped, the texel indices j w + i of
// T(i0, j0), T(i1, j0), T(i0, j1), T(i1, j1) and the weights ((1-a)(1-b), a(1-b), (1-a)b, ab).
// One axis of bilinear_repeat: the taps k (or n - 1 for k = -1) and k + 1 (or 0 for k + 1 = n)
// and the fraction (x + 1) - (k + 1).
[[gnu::target("avx2"), gnu::always_inline]] inline __m256 repeat_axis_avx2(__m256 p, __m256i n, __m256i& first,
                                                                          __m256i& second) {
  const __m256i one = _mm256_set1_epi32(1);
  const __m256 x1 = _mm256_add_ps(_mm256_mul_ps(p, _mm256_cvtepi32_ps(n)), _mm256_set1_ps(0.5f));
  const __m256i k1 = _mm256_cvttps_epi32(x1);
  first = _mm256_add_epi32(_mm256_sub_epi32(k1, one), _mm256_and_si256(n, _mm256_cmpeq_epi32(k1, _mm256_setzero_si256())));
  second = _mm256_sub_epi32(k1, _mm256_and_si256(n, _mm256_cmpgt_epi32(k1, _mm256_sub_epi32(n, one))));
  return _mm256_sub_ps(x1, _mm256_cvtepi32_ps(k1));
}

[[gnu::target("avx2"), gnu::always_inline]] inline void repeat_taps_avx2(__m256 pu, __m256 pv, const int* widths,
                                                                        const int* heights, int (*taps)[kLanes],
                                                                        float (*weights)[kLanes]) {
  const __m256i width = _mm256_load_si256(reinterpret_cast<const __m256i*>(widths));
  const __m256i height = _mm256_load_si256(reinterpret_cast<const __m256i*>(heights));
  __m256i i0, i1, j0, j1;
  const __m256 a = repeat_axis_avx2(pu, width, i0, i1);
  const __m256 b = repeat_axis_avx2(pv, height, j0, j1);
  const __m256i row0 = _mm256_mullo_epi32(j0, width), row1 = _mm256_mullo_epi32(j1, width);
  _mm256_store_si256(reinterpret_cast<__m256i*>(taps[0]), _mm256_add_epi32(row0, i0));
  _mm256_store_si256(reinterpret_cast<__m256i*>(taps[1]), _mm256_add_epi32(row0, i1));
  _mm256_store_si256(reinterpret_cast<__m256i*>(taps[2]), _mm256_add_epi32(row1, i0));
  _mm256_store_si256(reinterpret_cast<__m256i*>(taps[3]), _mm256_add_epi32(row1, i1));
  const __m256 one_f = _mm256_set1_ps(1.0f);
  const __m256 not_a = _mm256_sub_ps(one_f, a), not_b = _mm256_sub_ps(one_f, b);
  _mm256_store_ps(weights[0], _mm256_mul_ps(not_a, not_b));
  _mm256_store_ps(weights[1], _mm256_mul_ps(a, not_b));
  _mm256_store_ps(weights[2], _mm256_mul_ps(not_a, b));
  _mm256_store_ps(weights[3], _mm256_mul_ps(a, b));
}

// w00 T00 + w10 T10 + w01 T01 + w11 T11 of lane k, summed left to right (weighted_taps).
[[gnu::target("avx2"), gnu::always_inline]] inline __m128 weighted_lane_avx2(const vec4* texels,
                                                                            const int (*taps)[kLanes],
                                                                            const float (*weights)[kLanes], int k) {
  __m128 sum = _mm_mul_ps(_mm_broadcast_ss(&weights[0][k]), _mm_load_ps(&texels[std::size_t(taps[0][k])].x));
  for (int t = 1; t < 4; ++t) {
    sum = _mm_add_ps(sum, _mm_mul_ps(_mm_broadcast_ss(&weights[t][k]), _mm_load_ps(&texels[std::size_t(taps[t][k])].x)));
  }
  return sum;
}

// Linear filtering (both filters) with repeat on both axes, eight lanes.
[[gnu::target("avx2")]] std::uint64_t lookup_repeat_linear_avx2(const LevelSizes& sizes, int n, LaneGroup& group,
                                                                vec4* colors) {
  const __m256 pu = reduce_repeat_avx2(_mm256_load_ps(group.u));
  const __m256 pv = reduce_repeat_avx2(_mm256_load_ps(group.v));
  repeat_taps_avx2(pu, pv, group.lower_width, group.lower_height, group.lower_tap, group.lower_weight);
  repeat_taps_avx2(pu, pv, group.upper_width, group.upper_height, group.upper_tap, group.upper_weight);
  std::uint64_t texels = 0;
  for (int k = 0; k < n; ++k) {
    const __m128 lower =
        weighted_lane_avx2(sizes.texels[group.lower[k]], group.lower_tap, group.lower_weight, k);
    if (!((group.two_levels >> k) & 1u)) {
      _mm_storeu_ps(&colors[k].x, lower);
      texels += 4;
      continue;
    }
    const __m128 upper =
        weighted_lane_avx2(sizes.texels[group.upper[k]], group.upper_tap, group.upper_weight, k);
    // blend_levels: (1 - weight) * lower + weight * upper.
    const float weight = group.weight[k];
    _mm_storeu_ps(&colors[k].x, _mm_add_ps(_mm_mul_ps(_mm_set1_ps(1.0f - weight), lower),
                                           _mm_mul_ps(_mm_set1_ps(weight), upper)));
    texels += 8;
  }
  return texels;
}

#endif  // TEXEL_SAMPLER_BATCH_AVX2

}  // namespace

void sample_texture_all_reference(const Texture2D& texture, const Sampler& sampler, const Fragment* fragments,
                                  int count, vec4* colors, ShadingCounters& counters, SamplerBatchIsa isa) {
  if (count <= 0) return;
  if (!sampling_detail::isotropic_path(sampler)) [[unlikely]] {  // anisotropic or EWA: fragment by fragment
    for (int i = 0; i < count; ++i) {
      const Fragment& f = fragments[i];
      colors[i] = sample_texture_all_reference(texture, sampler, f.uv, f.duv_dx, f.duv_dy, counters, nullptr);
    }
    return;
  }
#if TEXEL_SAMPLER_BATCH_AVX2
  const bool avx2 = isa != SamplerBatchIsa::Portable && cpu_has_avx2();
  // The eight-lane lookups: linear filtering on both sides of the switch-over, repeat on both
  // axes, and texel indices within int (every level has at most the base level's texels).
  const bool repeat_linear = avx2 && sampler.mag_filter == Filter::Linear && sampler.min_filter == Filter::Linear &&
                             sampler.wrap.u == Wrap::Repeat && sampler.wrap.v == Wrap::Repeat &&
                             std::int64_t(texture.width()) * std::int64_t(texture.height()) < (std::int64_t(1) << 31);
#else
  (void)isa;
#endif
  const vec2 size(float(texture.width()), float(texture.height()));
#if TEXEL_SAMPLER_BATCH_AVX2
  const SwitchOver switch_over = switch_over_of(sampler);
  LevelSizes sizes;
  if (avx2) sizes = LevelSizes::of(texture);
#endif
  counters.texture_samples += std::uint64_t(count);
  std::uint64_t texels = 0;
  LaneGroup group;
  for (int first = 0; first < count; first += kLanes) {
    const int n = std::min(kLanes, count - first);
    const Fragment* run = fragments + first;
#if TEXEL_SAMPLER_BATCH_AVX2
    if (avx2) {
      gather_lanes_avx2(run, n, group);
      scale_factors_avx2(size, sampling_detail::kMaxTexelDerivative, group);
      choose_lane_levels_avx2(texture, sampler, switch_over, sizes, group, counters);
    } else {
      gather_lanes(run, n, group);
      scale_factors_portable(size, group);
      choose_lane_levels(texture, sampler, n, group, counters);
    }
    texels += repeat_linear ? lookup_repeat_linear_avx2(sizes, n, group, colors + first)
                            : lookup_lanes(texture, sampler, run, n, group, colors + first);
#else
    gather_lanes(run, n, group);
    scale_factors_portable(size, group);
    choose_lane_levels(texture, sampler, n, group, counters);
    texels += lookup_lanes(texture, sampler, run, n, group, colors + first);
#endif
  }
  counters.texels_fetched += texels;
}

vec4 sample_texture_all_reference(const Texture2D& texture, const Sampler& sampler, vec2 uv, vec2 duv_dx, vec2 duv_dy,
                                  ShadingCounters& counters, SampleTrace* trace) {
  return sampling_detail::compose_sample(InlineReferenceLabs{}, texture, sampler, uv, duv_dx, duv_dy, counters, trace);
}

}  // namespace texel
