// One texture lookup in OpenGL 4.6's order (section 8.14): scale factor and level of detail,
// magnification or minification, level selection, anisotropic probes, filtered lookups.
// The steps are in sample_composition.hpp; here they run through the labs' tables.
#include "framework/sampling/sample_texture.hpp"

#include "framework/sampling/sample_composition.hpp"

namespace texel {
namespace {

// The composition's policy over the run-time tables: every step is one indirect call.
struct TableLabs {
  const uv_mapping::Functions& lab01;
  const mipmap::Functions& lab03;

  float isotropic_rho(vec2 size, vec2 duv_dx, vec2 duv_dy) const {
    return lab03.scale_factor(sampling_detail::bounded_derivative(duv_dx * size),
                              sampling_detail::bounded_derivative(duv_dy * size));
  }
  float scale_factor(vec2 dx, vec2 dy) const { return lab03.scale_factor(dx, dy); }
  float level_of_detail(float rho, const LodOptions& options) const {
    return lab03.level_of_detail(rho, options);
  }
  int nearest_level(float lambda, int max_level) const { return lab03.nearest_level(lambda, max_level); }
  LevelBlend trilinear_levels(float lambda, int max_level) const {
    return lab03.trilinear_levels(lambda, max_level);
  }
  AnisotropicFootprint anisotropic_footprint(vec2 dx, vec2 dy, float max_anisotropy) const {
    return lab03.anisotropic_footprint(dx, dy, max_anisotropy);
  }
  // Lab code may return any levels.
  LevelBlend checked(LevelBlend levels, int max_level) const {
    return sampling_detail::checked(levels, max_level);
  }
  DownsampleFunction downsample() const { return lab03.downsample; }
  WrapIndexFunction wrap_index() const { return lab01.wrap_index; }

  vec4 levels(const Texture2D& texture, const LevelBlend& levels, vec2 uv, Filter filter,
              const WrapModes& wrap, ShadingCounters& counters) const {
    const auto lookup = filter == Filter::Nearest ? lab01.lookup_nearest : lab01.lookup_bilinear;
    const std::uint64_t texels = sampling_detail::texels_per_lookup(filter);
    vec4 color = lookup(texture.level(levels.lower), uv, wrap);
    counters.texels_fetched += texels;
    if (levels.weight > 0.0f && levels.upper != levels.lower) {
      counters.texels_fetched += texels;
      color = sampling_detail::blend_levels(color, lookup(texture.level(levels.upper), uv, wrap), levels.weight);
    }
    return color;
  }
};

// The reference tables, looked up once. (Should a static initializer elsewhere sample before
// these are set, the comparison below fails and that sample takes the table path: same bits.)
const uv_mapping::Functions* const kReference01 = &uv_mapping::functions(LabImpl::Reference);
const mipmap::Functions* const kReference03 = &mipmap::functions(LabImpl::Reference);

// Kept out of line so that the all-reference path below pays nothing for this one's frame.
[[gnu::noinline]] vec4 sample_through_tables(const Texture2D& texture, const Sampler& sampler, vec2 uv, vec2 duv_dx,
                                             vec2 duv_dy, const SamplingLabs& labs, ShadingCounters& counters,
                                             SampleTrace* trace) {
  return sampling_detail::compose_sample(TableLabs{*labs.uv_mapping, *labs.mipmap}, texture, sampler, uv, duv_dx,
                                         duv_dy, counters, trace);
}

}  // namespace

SamplingLabs SamplingLabs::from(const LabSelection& selection) {
  SamplingLabs labs;
  labs.uv_mapping = &uv_mapping::functions(selection);
  labs.mipmap = &mipmap::functions(selection);
  labs.bump = &bump::functions(selection);
  return labs;
}

vec4 sample_texture(const Texture2D& texture, const Sampler& sampler, vec2 uv, vec2 duv_dx, vec2 duv_dy,
                    const SamplingLabs& labs, ShadingCounters& counters, SampleTrace* trace) {
  // Every lab on the reference: the same composition with the reference bodies inlined.
  if (labs.uv_mapping == kReference01 && labs.mipmap == kReference03) {
    return sample_texture_all_reference(texture, sampler, uv, duv_dx, duv_dy, counters, trace);
  }
  return sample_through_tables(texture, sampler, uv, duv_dx, duv_dy, labs, counters, trace);
}

void sample_texture_batch(const Texture2D& texture, const Sampler& sampler, const Fragment* fragments, int count,
                          vec4* colors, const SamplingLabs& labs, ShadingCounters& counters) {
  // The batched reference sampler, when linked (its address is null where it is not).
  const auto batched = static_cast<void (*)(const Texture2D&, const Sampler&, const Fragment*, int, vec4*,
                                            ShadingCounters&, SamplerBatchIsa)>(&sample_texture_all_reference);
  if (labs.uv_mapping == kReference01 && labs.mipmap == kReference03 && batched != nullptr) {
    batched(texture, sampler, fragments, count, colors, counters, SamplerBatchIsa::Best);
    return;
  }
  for (int i = 0; i < count; ++i) {
    const Fragment& f = fragments[i];
    colors[i] = sample_texture(texture, sampler, f.uv, f.duv_dx, f.duv_dy, labs, counters);
  }
}

}  // namespace texel
