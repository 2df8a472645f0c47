#include "framework/render/material_shaders.hpp"

#include <cmath>

#include <glm/geometric.hpp>

namespace texel {

namespace {

// A direction pointing from the surface to the light, unit length.
vec3 direction_to_light(const Light& light, vec3 position) {
  if (light.type == LightType::Directional) return -glm::normalize(light.direction);
  const vec3 to_light = light.position - position;
  const float length = glm::length(to_light);
  return length > 0.0f ? to_light / length : vec3(0.0f, 1.0f, 0.0f);
}

vec3 safe_normalize(vec3 v, vec3 fallback) {
  const float length = glm::length(v);
  return length > 1e-20f ? v / length : fallback;
}

}  // namespace

UnlitShader::UnlitShader(const Scene& scene, const Material& material, SamplingLabs labs)
    : scene_(scene), material_(material), labs_(labs) {}

vec4 UnlitShader::shade(const Fragment& fragment, ShadingCounters& counters) const {
  vec4 color = material_.base_color;
  const TextureBinding& base = material_.base_texture;
  if (base.bound()) {
    color *= sample_texture(*scene_.textures[std::size_t(base.texture)], scene_.samplers[std::size_t(base.sampler)],
                            fragment.uv, fragment.duv_dx, fragment.duv_dy, labs_, counters);
  }
  return color;
}

void UnlitShader::shade_batch(const Fragment* fragments, int count, vec4* colors, ShadingCounters& counters) const {
  const vec4 base_color = material_.base_color;
  const TextureBinding& base = material_.base_texture;
  if (!base.bound()) {
    for (int i = 0; i < count; ++i) colors[i] = base_color;
    return;
  }
  // The same product as shade() (IEEE products commute), with the texture and sampler looked
  // up once per run and the run sampled in one call.
  const Texture2D& texture = *scene_.textures[std::size_t(base.texture)];
  const Sampler& sampler = scene_.samplers[std::size_t(base.sampler)];
  sample_texture_batch(texture, sampler, fragments, count, colors, labs_, counters);
  for (int i = 0; i < count; ++i) colors[i] = base_color * colors[i];
}

BlinnPhongShader::BlinnPhongShader(const Scene& scene, const Material& material, std::vector<ShadedLight> lights,
                                   vec3 eye, SamplingLabs labs)
    : scene_(scene), material_(material), lights_(std::move(lights)), eye_(eye), labs_(labs) {}

vec4 BlinnPhongShader::sample(const TextureBinding& binding, const Fragment& fragment,
                              ShadingCounters& counters) const {
  return sample_texture(*scene_.textures[std::size_t(binding.texture)], scene_.samplers[std::size_t(binding.sampler)],
                        fragment.uv, fragment.duv_dx, fragment.duv_dy, labs_, counters);
}

vec4 BlinnPhongShader::shade(const Fragment& fragment, ShadingCounters& counters) const {
  vec4 albedo = material_.base_color;
  if (material_.base_texture.bound()) albedo *= sample(material_.base_texture, fragment, counters);
  vec3 specular = material_.specular_color;
  if (material_.specular_texture.bound()) specular *= vec3(sample(material_.specular_texture, fragment, counters));

  vec3 normal = safe_normalize(fragment.normal, vec3(0.0f, 0.0f, 1.0f));
  if (!fragment.front_facing) normal = -normal;
  if (material_.normal_texture.bound() && fragment.tangent != vec4(0.0f)) {
    // Tangent-space normal maps store n * 0.5 + 0.5 in a data (linear) texture; lab 04's
    // decode_normal_map (L04.4) turns the texel into the shading normal, with the OpenGL (+Y)
    // green convention.
    const vec3 texel = vec3(sample(material_.normal_texture, fragment, counters));
    normal = labs_.bump->decode_normal_map(texel, normal, fragment.tangent, bump::NormalMapOptions{});
  }

  const vec3 to_eye = safe_normalize(eye_ - fragment.position, normal);
  vec3 color = material_.ambient * vec3(albedo);
  for (const ShadedLight& shaded : lights_) {
    const Light& light = *shaded.light;
    const vec3 to_light = direction_to_light(light, fragment.position);
    const float n_dot_l = glm::dot(normal, to_light);
    if (n_dot_l <= 0.0f) continue;
    const float visibility = shaded.shadow ? shadow_visibility(*shaded.shadow, fragment.position, counters) : 1.0f;
    if (visibility <= 0.0f) continue;
    const vec3 half_vector = safe_normalize(to_light + to_eye, normal);
    const float n_dot_h = std::max(0.0f, glm::dot(normal, half_vector));
    const vec3 radiance = light.color * light.intensity * visibility;
    color += radiance * (vec3(albedo) * n_dot_l + specular * std::pow(n_dot_h, material_.shininess));
  }
  return vec4(color, albedo.a);
}

void BlinnPhongShader::shade_batch(const Fragment* fragments, int count, vec4* colors,
                                   ShadingCounters& counters) const {
  for (int i = 0; i < count; ++i) colors[i] = BlinnPhongShader::shade(fragments[i], counters);
}

float shadow_visibility(const ShadowMap& shadow, vec3 world_position, ShadingCounters& counters) {
  ++counters.shadow_lookups;
  const vec4 clip = shadow.light_view_projection * vec4(world_position, 1.0f);
  if (!(clip.w > 0.0f)) return 1.0f;  // behind the light
  const vec3 ndc = vec3(clip) / clip.w;
  if (ndc.x < -1.0f || ndc.x > 1.0f || ndc.y < -1.0f || ndc.y > 1.0f || ndc.z > 1.0f) return 1.0f;
  // M_d2t: NDC [-1, 1] to texture coordinates [0, 1]; cell row j counts up from NDC y = -1,
  // the buffer's rows down from the top.
  const int i = std::min(shadow.width - 1, int((ndc.x * 0.5f + 0.5f) * float(shadow.width)));
  const int j = std::min(shadow.height - 1, int((ndc.y * 0.5f + 0.5f) * float(shadow.height)));
  const float d1 = shadow.depth[std::size_t(shadow.height - 1 - j) * std::size_t(shadow.width) + std::size_t(i)];
  const float d2 = ndc.z * 0.5f + 0.5f;
  return d2 - shadow.bias > d1 ? 0.0f : 1.0f;
}

}  // namespace texel
