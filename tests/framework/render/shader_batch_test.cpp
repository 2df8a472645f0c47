// The material shaders' batch entry point (one call per run of fragments) must return exactly
// what shade() returns fragment by fragment, and count the same samples and texels.
#include <gtest/gtest.h>

#include <bit>
#include <memory>
#include <random>
#include <vector>

#include "framework/render/material_shaders.hpp"
#include "framework/texture/procedural.hpp"

namespace texel {
namespace {

Scene checker_scene() {
  Scene scene;
  scene.textures.push_back(std::make_shared<Texture2D>(
      "checker", make_checker(64, 32, 8, 4, vec4(0.9f, 0.8f, 0.7f, 1.0f), vec4(0.1f, 0.2f, 0.3f, 0.5f))));
  scene.samplers[0].mip_mode = MipMode::Linear;
  scene.samplers[0].wrap.u = Wrap::Repeat;
  scene.samplers[0].wrap.v = Wrap::MirroredRepeat;
  Material& material = scene.materials[0];
  material.base_color = vec4(0.5f, 0.75f, 1.0f, 0.5f);
  material.base_texture.texture = 0;
  return scene;
}

// Fragments from far magnification (derivatives of 1/1000 texel) to deep minification.
std::vector<Fragment> random_fragments(int count) {
  std::mt19937 random(5);
  std::uniform_real_distribution<float> uv(-4.0f, 4.0f), exponent(-10.0f, 4.0f), sign(-1.0f, 1.0f);
  std::vector<Fragment> fragments(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    Fragment& f = fragments[std::size_t(i)];
    f.pixel = ivec2(i % 37, i / 37);
    f.uv = vec2(uv(random), uv(random));
    const float scale = std::exp2(exponent(random));
    f.duv_dx = scale * vec2(sign(random), sign(random));
    f.duv_dy = scale * vec2(sign(random), sign(random));
    f.position = vec3(uv(random), uv(random), uv(random));
    f.normal = vec3(sign(random), 1.0f, sign(random));
    f.front_facing = i % 3 != 0;
  }
  return fragments;
}

void expect_batch_matches_shade(const FragmentShader& shader, const std::vector<Fragment>& fragments) {
  ShadingCounters one_by_one, batched;
  std::vector<vec4> expected, actual(fragments.size());
  for (const Fragment& f : fragments) expected.push_back(shader.shade(f, one_by_one));
  shader.shade_batch(fragments.data(), int(fragments.size()), actual.data(), batched);
  for (std::size_t i = 0; i < fragments.size(); ++i) {
    for (int c = 0; c < 4; ++c) {
      ASSERT_EQ(std::bit_cast<std::uint32_t>(actual[i][c]), std::bit_cast<std::uint32_t>(expected[i][c]))
          << "fragment " << i << " channel " << c;
    }
  }
  EXPECT_EQ(batched.texture_samples, one_by_one.texture_samples);
  EXPECT_EQ(batched.texels_fetched, one_by_one.texels_fetched);
  EXPECT_EQ(batched.shadow_lookups, one_by_one.shadow_lookups);
}

TEST(ShaderBatch, UnlitMatchesShadeBitForBit) {
  Scene scene = checker_scene();
  const std::vector<Fragment> fragments = random_fragments(1000);
  const UnlitShader textured(scene, scene.materials[0], SamplingLabs{});
  expect_batch_matches_shade(textured, fragments);
  // Without a texture: the base color alone.
  Material plain = scene.materials[0];
  plain.base_texture.texture = -1;
  const UnlitShader untextured(scene, plain, SamplingLabs{});
  expect_batch_matches_shade(untextured, fragments);
}

TEST(ShaderBatch, BlinnPhongMatchesShadeBitForBit) {
  Scene scene = checker_scene();
  scene.materials[0].model = MaterialModel::BlinnPhong;
  scene.materials[0].specular_color = vec3(0.5f);
  Light light;
  light.type = LightType::Point;
  light.position = vec3(1.0f, 3.0f, 2.0f);
  scene.lights.push_back(light);
  const std::vector<ShadedLight> lights{{&scene.lights[0], nullptr}};
  const BlinnPhongShader shader(scene, scene.materials[0], lights, vec3(0.0f, 1.0f, 5.0f), SamplingLabs{});
  expect_batch_matches_shade(shader, random_fragments(500));
}

}  // namespace
}  // namespace texel
