// The frame planner skips what a scene does not need, and says so in the statistics.
#include <algorithm>
#include <cmath>
#include <memory>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "framework/mesh/primitives.hpp"
#include "framework/render/renderer.hpp"
#include "framework/texture/procedural.hpp"

namespace texel {
namespace {

bool contains(const std::vector<std::string>& lines, const std::string& a, const std::string& b) {
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& line) {
    return line.find(a) != std::string::npos && line.find(b) != std::string::npos;
  });
}

bool skipped(const FrameStats& stats, const std::string& name_part) {
  return std::any_of(stats.passes_skipped.begin(), stats.passes_skipped.end(),
                     [&](const SkippedPass& p) { return p.name.find(name_part) != std::string::npos; });
}

// A textured unit quad (facing +z, at z = 0) seen by a camera on the +z axis at `distance`.
Scene textured_quad_scene(float distance, int texture_size) {
  Scene scene;
  scene.width = 64;
  scene.height = 64;
  scene.camera.eye = vec3(0.0f, 0.0f, distance);
  scene.camera.target = vec3(0.0f);
  scene.camera.near = 0.01f;
  scene.camera.far = 1000.0f;
  scene.textures.push_back(std::make_shared<Texture2D>(
      "checker", make_checker(texture_size, texture_size, 4, 4, vec4(1.0f), vec4(0.0f, 0.0f, 0.0f, 1.0f))));
  scene.samplers[0].mip_mode = MipMode::Linear;
  scene.materials[0].base_texture.texture = 0;
  scene.objects.push_back(Object{"quad", std::make_shared<Mesh>(make_quad()), mat4(1.0f), 0});
  return scene;
}

TEST(Planner, NoPyramidForATextureThatIsOnlyMagnified) {
  // The quad spans 2 units; at distance 1.5 with a 60 degree field of view it covers more than
  // the 64-pixel view, so an 8 x 8 texture is magnified everywhere (several pixels per texel).
  Scene scene = textured_quad_scene(1.5f, 8);
  const Frame frame = render_scene(scene, {});
  EXPECT_FALSE(scene.textures[0]->pyramid_built());
  EXPECT_TRUE(contains(frame.stats.resources_skipped, "pyramid checker", "never minified"));
  EXPECT_EQ(frame.stats.passes_ran.at(0).shading.mip_levels_built, 0u);
}

TEST(Planner, PyramidBuiltWhenMinified) {
  // Far away, a 256 x 256 texture covers a few pixels: minified, so the pyramid is needed.
  Scene scene = textured_quad_scene(40.0f, 256);
  const Frame frame = render_scene(scene, {});
  EXPECT_TRUE(scene.textures[0]->pyramid_built());
  EXPECT_EQ(frame.stats.passes_ran.at(0).shading.pyramids_built, 1u);
  EXPECT_EQ(frame.stats.passes_ran.at(0).shading.mip_levels_built, 8u);  // 128 ... 1
  EXPECT_TRUE(contains(frame.stats.resources_built, "pyramid checker", "9 levels"));
}

// A lit ground plane with a cube floating above it, lit at 45 degrees from above and -x, so
// the cube's shadow falls on the ground around x = +1.5, seen by a camera looking straight down.
Scene shadow_scene(bool casts_shadows) {
  Scene scene;
  scene.width = 96;
  scene.height = 96;
  scene.camera.eye = vec3(0.0f, 6.0f, 0.0f);
  scene.camera.target = vec3(0.0f);
  scene.camera.up = vec3(0.0f, 0.0f, -1.0f);
  scene.materials[0].model = MaterialModel::BlinnPhong;
  scene.materials[0].ambient = vec3(0.1f);
  scene.materials[0].specular_color = vec3(0.0f);
  scene.materials[0].cull = CullMode::None;
  scene.objects.push_back(Object{"ground", std::make_shared<Mesh>(make_plane(4.0f, 1.0f)), mat4(1.0f), 0});
  mat4 cube_transform(0.5f);
  cube_transform[3] = vec4(0.0f, 1.5f, 0.0f, 1.0f);
  scene.objects.push_back(Object{"cube", std::make_shared<Mesh>(make_cube()), cube_transform, 0});
  Light light;
  light.name = "sun";
  light.direction = glm::normalize(vec3(1.0f, -1.0f, 0.0f));
  light.casts_shadows = casts_shadows;
  scene.lights.push_back(light);
  return scene;
}

// The pixel a world point lands on.
ivec2 pixel_of(const Scene& scene, vec3 world) {
  const vec4 clip = projection_matrix(scene.camera, float(scene.width) / float(scene.height)) *
                    view_matrix(scene.camera) * vec4(world, 1.0f);
  const vec2 ndc = vec2(clip) / clip.w;
  return ivec2(int((ndc.x * 0.5f + 0.5f) * float(scene.width)), int((0.5f - ndc.y * 0.5f) * float(scene.height)));
}

TEST(Planner, NoDepthPassWhenNoLightCastsShadows) {
  const Scene scene = shadow_scene(false);
  const Frame frame = render_scene(scene, {});
  ASSERT_EQ(frame.stats.passes_ran.size(), 1u);
  EXPECT_EQ(frame.stats.passes_ran[0].name, "main");
  EXPECT_TRUE(skipped(frame.stats, "shadow sun"));
  // Without a shadow pass, the ground where the shadow would fall is lit.
  const ivec2 p = pixel_of(scene, vec3(1.5f, 0.0f, 0.0f));
  EXPECT_NEAR(frame.image.at(p.x, p.y).r, 0.1f + std::sqrt(0.5f), 1e-4f);
}

TEST(Planner, DepthPassRunsAndShadowsWhenTheLightCastsShadows) {
  const Scene scene = shadow_scene(true);
  const Frame frame = render_scene(scene, {});
  ASSERT_EQ(frame.stats.passes_ran.size(), 2u);
  EXPECT_EQ(frame.stats.passes_ran[0].name, "shadow sun");
  EXPECT_FALSE(skipped(frame.stats, "shadow sun"));
  // Lit ground: ambient 0.1 + n.l = cos 45 degrees (albedo 1, no specular).
  const ivec2 lit = pixel_of(scene, vec3(-1.5f, 0.0f, 0.0f));
  EXPECT_NEAR(frame.image.at(lit.x, lit.y).r, 0.1f + std::sqrt(0.5f), 1e-4f);
  // Under the cube's shadow (the cube spans x in [-0.5, 0.5] at heights 1..2, so its shadow
  // covers x in [0.5, 2.5]): ambient only.
  const ivec2 dark = pixel_of(scene, vec3(1.5f, 0.0f, 0.0f));
  EXPECT_NEAR(frame.image.at(dark.x, dark.y).r, 0.1f, 1e-4f);
}

TEST(Planner, ObjectsOutsideTheViewAreNotDrawn) {
  Scene scene = shadow_scene(false);
  mat4 behind(1.0f);
  behind[3] = vec4(0.0f, 20.0f, 0.0f, 1.0f);  // above the camera, which looks down
  scene.objects.push_back(Object{"behind", std::make_shared<Mesh>(make_cube()), behind, 0});
  const Frame frame = render_scene(scene, {});
  EXPECT_TRUE(skipped(frame.stats, "draw behind"));
  EXPECT_FALSE(skipped(frame.stats, "draw ground"));
  EXPECT_EQ(frame.stats.passes_ran[0].triangles_in, 2u + 12u);  // plane and the visible cube only
}

TEST(Planner, StudentStubsPaintTheMagentaChecker) {
  Scene scene = textured_quad_scene(1.5f, 8);
  RenderOptions options;
  options.pipeline.labs.set_lab("uv_mapping", LabImpl::Student);
  const Frame frame = render_scene(scene, options);
  int magenta = 0;
  for (const vec4& p : frame.image.pixels) magenta += (p == vec4(1.0f, 0.0f, 1.0f, 1.0f));
  // The quad covers the whole view; half of the 8-pixel checker cells are magenta.
  EXPECT_EQ(magenta, 64 * 64 / 2);
}

}  // namespace
}  // namespace texel
