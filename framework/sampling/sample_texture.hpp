#pragma once
// A full texture lookup, composed from the labs' functions the way OpenGL's sampling works:
// rho and lambda from the uv derivatives (lab 03), magnification (lambda <= 0) or
// minification, level choice (none / nearest / linear, lab 03), anisotropic probes (lab 03),
// and nearest or bilinear lookups in each level (lab 01).
#include "framework/core/types.hpp"
#include "framework/labs/lab_selection.hpp"
#include "framework/pipeline/fragment.hpp"
#include "framework/texture/sampler.hpp"
#include "framework/texture/texture.hpp"
#include "labs/01_uv_mapping/uv_mapping.hpp"
#include "labs/03_mipmap/mipmap.hpp"
#include "labs/04_bump/bump.hpp"

namespace texel {

// The lab bodies one sampling call uses; made once per draw from a LabSelection. `bump` is not
// a sampling lab: the shaders that get these tables decode normal maps with it (lab 04's
// decode_normal_map, framework/render/material_shaders.cpp).
struct SamplingLabs {
  const uv_mapping::Functions* uv_mapping = &uv_mapping::functions(LabImpl::Reference);
  const mipmap::Functions* mipmap = &mipmap::functions(LabImpl::Reference);
  const bump::Functions* bump = &bump::functions(LabImpl::Reference);

  static SamplingLabs from(const LabSelection& selection);
};

// What a lookup decided, for the viewer's pixel inspector and the tests.
struct SampleTrace {
  float rho = 0.0f;
  float lambda = 0.0f;
  bool magnified = false;
  int level_lower = 0;
  int level_upper = 0;
  float level_weight = 0.0f;
  int probes = 1;
};

// Samples `texture` at uv with the pixel's uv derivatives. Builds the texture's pyramid on
// first minification with mipmapping on (counted in `counters`). `trace` may be null.
vec4 sample_texture(const Texture2D& texture, const Sampler& sampler, vec2 uv, vec2 duv_dx, vec2 duv_dy,
                    const SamplingLabs& labs, ShadingCounters& counters, SampleTrace* trace = nullptr);

// sample_texture at fragments[i].uv with fragments[i].duv_dx and duv_dy into colors[i], for
// i < count: the same colors and counters as calling it on each fragment in order. With every
// lab on the reference, the per-fragment coordinate arithmetic runs on several fragments at once.
void sample_texture_batch(const Texture2D& texture, const Sampler& sampler, const Fragment* fragments, int count,
                          vec4* colors, const SamplingLabs& labs, ShadingCounters& counters);

}  // namespace texel
