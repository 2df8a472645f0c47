#pragma once
// The control flow of sample_texture, written once over a "labs" policy so that it runs
// either through the run-time tables of lab functions (any student/reference selection) or,
// when every lab is the reference, with the reference bodies inlined (no calls, and a
// trilinear lookup prepares its coordinate once for both levels). Both instantiations execute
// the same source, so they give the same bits; the texture tests check that they do.
//
// A Labs policy provides:
//   float isotropic_rho(vec2 size, vec2 duv_dx, vec2 duv_dy) const;
//       // scale_factor(bounded_derivative(duv_dx * size), bounded_derivative(duv_dy * size))
//   float scale_factor(vec2 dtexel_dx, vec2 dtexel_dy) const;
//   float level_of_detail(float rho, const LodOptions&) const;
//   int nearest_level(float lambda, int max_level) const;
//   LevelBlend trilinear_levels(float lambda, int max_level) const;
//   LevelBlend checked(LevelBlend, int max_level) const;
//       // sampling_detail::checked, or the levels unchanged where they are known to be valid
//   AnisotropicFootprint anisotropic_footprint(vec2, vec2, float max_anisotropy) const;
//   DownsampleFunction downsample() const;
//   WrapIndexFunction wrap_index() const;   // lab 01's wrap_index (the EWA filter's wraps)
//   vec4 levels(const Texture2D&, const LevelBlend&, vec2 uv, Filter, const WrapModes&,
//               ShadingCounters&) const;   // the filtered lookup(s) and blend_levels
//
// The isotropic case (every sampler unless max_anisotropy > 1 or the footprint filter is EWA)
// is the renderer's hot path and is kept apart from the anisotropic and EWA ones, so that
// neither's state weighs on the other's code.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "framework/sampling/ewa_filter.hpp"
#include "framework/sampling/sample_texture.hpp"

namespace texel {

namespace sampling_detail {

// Texel-space derivatives are clamped to +-2^60: their squares stay finite in float, and
// log2 of anything that large is already beyond the last level of any texture (< 32 levels),
// so no level choice changes.
constexpr float kMaxTexelDerivative = 0x1p60f;
// The most probes a footprint may ask for (unfinished lab code could ask for anything).
constexpr int kMaxProbes = 16;

// min/max rather than std::clamp: minss/maxss, no branches.
inline vec2 bounded_derivative(vec2 d) {
  return {std::min(std::max(d.x, -kMaxTexelDerivative), kMaxTexelDerivative),
          std::min(std::max(d.y, -kMaxTexelDerivative), kMaxTexelDerivative)};
}

// Texels a lookup with `filter` reads (the counters' texels_fetched).
inline std::uint64_t texels_per_lookup(Filter filter) { return filter == Filter::Nearest ? 1 : 4; }

// The blend of two levels, (1 - weight) * lower + weight * upper. Callers skip the upper
// level when its weight is 0: 1 * lower + 0 * upper is exactly lower.
inline vec4 blend_levels(vec4 lower, vec4 upper, float weight) { return (1.0f - weight) * lower + weight * upper; }

// uv minus a whole number of periods on each periodic axis (exact), so that adding the small
// probe offsets keeps every bit of their precision far from the origin.
inline float rebase(float u, Wrap wrap) {
  if (wrap == Wrap::Repeat) return u - std::floor(u);
  if (wrap == Wrap::MirroredRepeat) return u - 2.0f * std::floor(0.5f * u);
  return u;
}

// Level indices from lab code, made safe to index with.
inline LevelBlend checked(LevelBlend levels, int max_level) {
  levels.lower = std::clamp(levels.lower, 0, max_level);
  levels.upper = std::clamp(levels.upper, 0, max_level);
  levels.weight = levels.weight > 0.0f ? std::min(levels.weight, 1.0f) : 0.0f;  // NaN -> 0
  return levels;
}

// What lambda decides (shared by both cases): magnification, or minification from `levels`.
struct LevelChoice {
  bool magnified;
  LevelBlend levels;
};

// The pyramid is a cache built once behind a call_once; every Texture2D lives in a
// non-const object (Scene holds shared_ptr<Texture2D>), so casting const away is sound.
template <class Labs>
inline void ensure_pyramid(const Labs& labs, const Texture2D& texture, ShadingCounters& counters) {
  if (!texture.pyramid_built()) [[unlikely]] {
    if (const_cast<Texture2D&>(texture).ensure_pyramid(labs.downsample())) {
      counters.pyramids_built += 1;
      counters.mip_levels_built += std::uint64_t(texture.level_count() - 1);
    }
  }
}

template <class Labs>
inline LevelChoice choose_levels(const Labs& labs, const Texture2D& texture, const Sampler& sampler, float lambda,
                                 ShadingCounters& counters) {
  // Magnification (and a NaN from unfinished lab code): the mag filter on the base level.
  // OpenGL 4.6 eq. 8.11: the switch-over point c is 0.5 when the mag filter is linear and the
  // min filter is NEAREST_MIPMAP_*, so that the transition is continuous; otherwise 0.
  const bool nearest_mipmap = sampler.min_filter == Filter::Nearest && sampler.mip_mode != MipMode::None;
  const float switch_over = sampler.mag_filter == Filter::Linear && nearest_mipmap ? 0.5f : 0.0f;
  if (!(lambda > switch_over)) return {true, LevelBlend{0, 0, 0.0f}};

  // Minification: choose the levels (building the pyramid on first need).
  if (sampler.mip_mode == MipMode::None) return {false, LevelBlend{0, 0, 0.0f}};
  ensure_pyramid(labs, texture, counters);
  const int max_level = texture.level_count() - 1;
  if (sampler.mip_mode == MipMode::Nearest) {
    const int level = labs.nearest_level(lambda, max_level);
    return {false, labs.checked({level, level, 0.0f}, max_level)};
  }
  return {false, labs.checked(labs.trilinear_levels(lambda, max_level), max_level)};
}

inline LodOptions lod_options(const Sampler& sampler) {
  return {sampler.lod_bias, sampler.min_lod, sampler.max_lod};
}

template <class Labs>
inline vec4 compose_isotropic(const Labs& labs, const Texture2D& texture, const Sampler& sampler, vec2 uv,
                              vec2 duv_dx, vec2 duv_dy, ShadingCounters& counters, SampleTrace* trace) {
  ++counters.texture_samples;
  // Derivatives in texels of the base level (GL: u = s * w_t, v = t * h_t).
  const vec2 size(float(texture.width()), float(texture.height()));
  const float rho = labs.isotropic_rho(size, duv_dx, duv_dy);
  const float lambda = labs.level_of_detail(rho, lod_options(sampler));
  const LevelChoice choice = choose_levels(labs, texture, sampler, lambda, counters);
  const LevelBlend& levels = choice.levels;
  if (trace) *trace = SampleTrace{rho, lambda, choice.magnified, levels.lower, levels.upper, levels.weight, 1};
  return labs.levels(texture, levels, uv, choice.magnified ? sampler.mag_filter : sampler.min_filter, sampler.wrap,
                     counters);
}

template <class Labs>
inline vec4 compose_anisotropic(const Labs& labs, const Texture2D& texture, const Sampler& sampler, vec2 uv,
                                vec2 duv_dx, vec2 duv_dy, ShadingCounters& counters, SampleTrace* trace) {
  ++counters.texture_samples;
  const vec2 size(float(texture.width()), float(texture.height()));
  const vec2 dtexel_dx = bounded_derivative(duv_dx * size);
  const vec2 dtexel_dy = bounded_derivative(duv_dy * size);
  const AnisotropicFootprint footprint =
      labs.anisotropic_footprint(dtexel_dx, dtexel_dy, sampler.max_anisotropy);
  const float rho = footprint.rho;
  const float lambda = labs.level_of_detail(rho, lod_options(sampler));
  const LevelChoice choice = choose_levels(labs, texture, sampler, lambda, counters);
  const LevelBlend& levels = choice.levels;
  if (choice.magnified) {
    if (trace) *trace = SampleTrace{rho, lambda, true, 0, 0, 0.0f, 1};
    return labs.levels(texture, levels, uv, sampler.mag_filter, sampler.wrap, counters);
  }
  const int probes = std::clamp(footprint.probe_count, 1, kMaxProbes);
  if (trace) *trace = SampleTrace{rho, lambda, false, levels.lower, levels.upper, levels.weight, probes};
  if (probes == 1) return labs.levels(texture, levels, uv, sampler.min_filter, sampler.wrap, counters);

  // EXT_texture_filter_anisotropic: N probes at offsets i / (N + 1) - 1/2 (i = 1..N) of the
  // major axis, centered on uv, averaged.
  const vec2 axis_uv = footprint.major_axis / size;
  const vec2 center{rebase(uv.x, sampler.wrap.u), rebase(uv.y, sampler.wrap.v)};
  vec4 sum(0.0f);
  for (int i = 1; i <= probes; ++i) {
    const float offset = float(i) / float(probes + 1) - 0.5f;
    sum += labs.levels(texture, levels, center + offset * axis_uv, sampler.min_filter, sampler.wrap, counters);
  }
  return sum / float(probes);
}

// EWA (framework/sampling/ewa_filter.hpp): its own level choice from the minor axis, blended
// between floor(lambda) and the next level as trilinear does (min_filter and mip_mode are not
// used). Magnification is decided on the major axis, as GL decides it on rho: only a footprint
// at most one texel long in every direction (log2(major) + bias, clamped, <= 0) takes the mag
// filter on the base level. A footprint longer than a texel in one direction but narrower in
// the other is averaged by EWA on the base level (Heckbert 1989; pbrt does the same): the mag
// filter there would be one bilinear tap for a footprint many texels long, and alias.
template <class Labs>
inline vec4 compose_ewa(const Labs& labs, const Texture2D& texture, const Sampler& sampler, vec2 uv, vec2 duv_dx,
                        vec2 duv_dy, ShadingCounters& counters, SampleTrace* trace) {
  ++counters.texture_samples;
  const vec2 size(float(texture.width()), float(texture.height()));
  const EwaFootprint footprint = ewa_footprint(duv_dx * size, duv_dy * size, sampler.max_anisotropy);
  const float rho = float(footprint.minor);
  const float major_lambda = ewa_lod(footprint.major, sampler.lod_bias, sampler.min_lod, sampler.max_lod);
  if (!(major_lambda > 0.0f)) {
    if (trace) *trace = SampleTrace{float(footprint.major), major_lambda, true, 0, 0, 0.0f, 1};
    return labs.levels(texture, LevelBlend{0, 0, 0.0f}, uv, sampler.mag_filter, sampler.wrap, counters);
  }
  // Minified along the major axis: the level follows the minor one, the base level at least.
  const float lambda = std::max(ewa_lod(footprint.minor, sampler.lod_bias, sampler.min_lod, sampler.max_lod), 0.0f);
  // A footprint whose minor axis is under a texel reads the base level only: no pyramid.
  if (lambda > 0.0f) ensure_pyramid(labs, texture, counters);
  const int max_level = texture.level_count() - 1;
  // lambda >= 0 here; above 64 it is past the last level of any texture (< 32 levels), and
  // floor of it fits an int whatever max_lod a program sets.
  const float whole = std::floor(std::min(lambda, 64.0f));
  const int lower = std::min(int(whole), max_level);
  const int upper = std::min(lower + 1, max_level);
  const float weight = upper > lower ? lambda - whole : 0.0f;
  if (trace) *trace = SampleTrace{rho, lambda, false, lower, upper, weight, 1};
  const auto level_average = [&](int index) {
    const TextureLevel& level = texture.level(index);
    const vec2 level_scale(float(level.width) / size.x, float(level.height) / size.y);
    return ewa_level_average(level, uv, ewa_level_ellipse(footprint, level_scale), sampler.wrap, labs.wrap_index(),
                             counters.texels_fetched);
  };
  const vec4 color = level_average(lower);
  if (!(weight > 0.0f)) return color;
  return blend_levels(color, level_average(upper), weight);
}

// The whole lookup. The anisotropic and EWA cases stay out of line: they are rare, and their
// footprints, loops and registers would otherwise be paid for on every isotropic sample.
template <class Labs>
[[gnu::noinline]] vec4 compose_footprint_out_of_line(const Labs& labs, const Texture2D& texture,
                                                     const Sampler& sampler, vec2 uv, vec2 duv_dx, vec2 duv_dy,
                                                     ShadingCounters& counters, SampleTrace* trace) {
  if (sampler.footprint == FootprintFilter::Ewa) {
    return compose_ewa(labs, texture, sampler, uv, duv_dx, duv_dy, counters, trace);
  }
  return compose_anisotropic(labs, texture, sampler, uv, duv_dx, duv_dy, counters, trace);
}

// Whether a sampler takes the isotropic hot path (the batched samplers ask this too).
inline bool isotropic_path(const Sampler& sampler) {
  return !(sampler.max_anisotropy > 1.0f) && sampler.footprint == FootprintFilter::Probes;
}

template <class Labs>
inline vec4 compose_sample(const Labs& labs, const Texture2D& texture, const Sampler& sampler, vec2 uv, vec2 duv_dx,
                           vec2 duv_dy, ShadingCounters& counters, SampleTrace* trace) {
  if (!isotropic_path(sampler)) [[unlikely]] {
    return compose_footprint_out_of_line(labs, texture, sampler, uv, duv_dx, duv_dy, counters, trace);
  }
  return compose_isotropic(labs, texture, sampler, uv, duv_dx, duv_dy, counters, trace);
}

}  // namespace sampling_detail

// sample_texture with every lab's reference body inlined (defined beside those bodies, in
// reference/03_mipmap/reference_sampling.cpp). Same results as sample_texture with
// SamplingLabs pointing at the reference tables, bit for bit.
vec4 sample_texture_all_reference(const Texture2D& texture, const Sampler& sampler, vec2 uv, vec2 duv_dx, vec2 duv_dy,
                                  ShadingCounters& counters, SampleTrace* trace);

// Which instruction set the batched all-reference sampler uses for its coordinate arithmetic.
// Best (the default) is the widest this CPU has; Portable is the per-fragment kernels in a
// loop. Every choice gives the same bits (a choice the CPU lacks falls back to Portable).
enum class SamplerBatchIsa { Best, Portable, Avx2 };

// sample_texture_batch with every lab's reference body inlined, beside the one above. Declared
// weak where the compiler allows it: a program linked without the fused reference (a grading
// runner for lab 01 or 03) sees a null address, and sample_texture_batch then samples fragment
// by fragment through sample_texture.
#if defined(__GNUC__) && defined(__ELF__)
[[gnu::weak]]
#endif
void sample_texture_all_reference(const Texture2D& texture, const Sampler& sampler, const Fragment* fragments,
                                  int count, vec4* colors, ShadingCounters& counters,
                                  SamplerBatchIsa isa = SamplerBatchIsa::Best);

}  // namespace texel
