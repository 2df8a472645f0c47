// Lab 03 — MIP mapping: your code goes here.
//
// Each function below is a stand-in: it returns something harmless and calls
// lab_placeholder("L03.K"), which makes the renderer paint the pixels that used it with a
// magenta checker. Replace the body (and delete the placeholder call) to close the step.
// The specification of every function is its comment in labs/03_mipmap/mipmap_steps.def.
#include <algorithm>

#include "framework/labs/placeholder.hpp"
#include "labs/03_mipmap/mipmap.hpp"

namespace texel::mipmap::student {

TextureLevel downsample(const TextureLevel& parent) {
  // L03.1 downsample — TODO: return the max(1, W / 2) x max(1, H / 2) child (W' x H'). Child texel
  // (i, j) is the area-weighted mean of the parent region [i W / W', (i + 1) W / W') x
  // [j H / H', (j + 1) H / H'): on each axis parent texel k weighs overlap([k, k + 1), region) / (W / W'),
  // and the 2D weight is the product. Even sizes: a 2 x 2 block, 1/4 each; odd sizes: three texels
  // per axis (W = 5: 2/5, 2/5, 1/5). TextureLevel(w, h) makes a level; .at(i, j) reads texel (i, j).
  lab_placeholder("L03.1");
  return TextureLevel(std::max(1, parent.width / 2), std::max(1, parent.height / 2), vec4(1.0f, 0.0f, 1.0f, 1.0f));
}

float scale_factor([[maybe_unused]] vec2 dtexel_dx, [[maybe_unused]] vec2 dtexel_dy) {
  // L03.2 scale_factor — TODO: return rho = max(length(dtexel_dx), length(dtexel_dy)), the longer of
  // the two derivatives (already in texels: do not multiply by the texture size again).
  lab_placeholder("L03.2");
  return 0.0f;
}

float level_of_detail([[maybe_unused]] float rho, [[maybe_unused]] const LodOptions& options) {
  // L03.3 level_of_detail — TODO: return clamp(log2(rho) + options.bias, options.min_lod,
  // options.max_lod): bias first, then the clamp. rho = 0 must give min_lod (not NaN, not -inf).
  lab_placeholder("L03.3");
  return 0.0f;
}

int nearest_level([[maybe_unused]] float lambda, [[maybe_unused]] int max_level) {
  // L03.4 nearest_level — TODO: 0 for lambda <= 1/2, else ceil(lambda + 1/2) - 1, at most max_level.
  // Exact halves round down (1.5 -> level 1). Clamp before converting: int(1e30f) is undefined.
  lab_placeholder("L03.4");
  return 0;
}

LevelBlend trilinear_levels([[maybe_unused]] float lambda, [[maybe_unused]] int max_level) {
  // L03.5 trilinear_levels — TODO: lower = floor(lambda), upper = lower + 1, weight = lambda - lower
  // (the upper, coarser level's share); lambda < 0 gives {0, 0, 0} and lambda >= max_level gives
  // {max_level, max_level, 0}.
  lab_placeholder("L03.5");
  return {0, 0, 0.0f};
}

AnisotropicFootprint anisotropic_footprint([[maybe_unused]] vec2 dtexel_dx, [[maybe_unused]] vec2 dtexel_dy,
                                           [[maybe_unused]] float max_anisotropy) {
  // L03.6 anisotropic_footprint — TODO: P_max, P_min = the longer and shorter derivative lengths;
  // N = min(ceil(P_max / P_min), floor(max_anisotropy)) probes (the limit itself when P_min = 0; one
  // probe when max_anisotropy < 2); return {N, the longer derivative, P_max / N}.
  lab_placeholder("L03.6");
  return {1, vec2(0.0f), 0.0f};
}

}  // namespace texel::mipmap::student
