#pragma once
// Fragment shaders for the scene's material models.
#include <vector>

#include "framework/pipeline/fragment.hpp"
#include "framework/sampling/sample_texture.hpp"
#include "framework/scene/scene.hpp"

namespace texel {

// A depth map rendered from a light, and how to find a world point in it.
// The depth pass's buffer itself, kept as the pass wrote it (a copy into a texture level of
// vec4 would cost a frame 64 MB of fresh memory for a 2048^2 map).
struct ShadowMap {
  int width = 0;
  int height = 0;
  std::vector<float> depth;      // window depth in [0, 1], rows top first: row 0 is NDC y = +1
  mat4 light_view_projection{1.0f};
  float bias = 0.0f;             // subtracted from the point's depth before comparing
};

// One light as the shader sees it: direction towards the light, and an optional shadow map.
struct ShadedLight {
  const Light* light = nullptr;
  const ShadowMap* shadow = nullptr;  // null: the light casts no shadow
};

// output = base_color * base texture
class UnlitShader final : public FragmentShader {
 public:
  UnlitShader(const Scene& scene, const Material& material, SamplingLabs labs);
  vec4 shade(const Fragment& fragment, ShadingCounters& counters) const override;
  void shade_batch(const Fragment* fragments, int count, vec4* colors, ShadingCounters& counters) const override;
  FragmentInputs inputs() const override { return {.position = false, .normal = false}; }

 private:
  const Scene& scene_;
  const Material& material_;
  SamplingLabs labs_;
};

// ambient * albedo + sum over lights of (albedo * max(0, n.l) + specular * max(0, n.h)^shininess)
// * color * intensity * visibility; n from the normal map (tangent space) when one is bound.
// Lights do not fall off with distance. Back faces are lit with the flipped normal.
class BlinnPhongShader final : public FragmentShader {
 public:
  BlinnPhongShader(const Scene& scene, const Material& material, std::vector<ShadedLight> lights, vec3 eye,
                   SamplingLabs labs);
  vec4 shade(const Fragment& fragment, ShadingCounters& counters) const override;
  void shade_batch(const Fragment* fragments, int count, vec4* colors, ShadingCounters& counters) const override;

 private:
  vec4 sample(const TextureBinding& binding, const Fragment& fragment, ShadingCounters& counters) const;

  const Scene& scene_;
  const Material& material_;
  std::vector<ShadedLight> lights_;
  vec3 eye_;
  SamplingLabs labs_;
};

// 1 if the world point is lit by the shadow map's light, 0 if in shadow (d2 - bias > d1).
// Points outside the light's frustum are lit.
float shadow_visibility(const ShadowMap& shadow, vec3 world_position, ShadingCounters& counters);

}  // namespace texel
