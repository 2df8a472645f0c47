// The scene loader: every documented key arrives in the Scene (tests/data/scene/full_example.json),
// and every kind of bad input is an InputError naming the file and the JSON path.
#include <gtest/gtest.h>

#include <filesystem>

#include "framework/image/color.hpp"
#include "framework/scene/scene_loader.hpp"
#include "scene_test_support.hpp"

namespace texel {
namespace {

namespace fs = std::filesystem;

std::string scene_data(const std::string& name) { return (test::data_dir() / "scene" / name).string(); }

void expect_vec_near(const vec3& got, const vec3& expected, float tolerance = 1e-6f) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], expected[i], tolerance) << "component " << i;
}

const Object& object_named(const Scene& scene, const std::string& name) {
  for (const Object& object : scene.objects) {
    if (object.name == name) return object;
  }
  ADD_FAILURE() << "no object named " << name;
  return scene.objects.front();
}

// ramp.png (tests/data/scene): 4 x 2; top row red codes 0, 64, 128, 255 (alpha 255), bottom
// row green codes 32, 96, 160, 224 (alpha 128).
constexpr int ramp_top[4] = {0, 64, 128, 255};
constexpr int ramp_bottom[4] = {32, 96, 160, 224};

TEST(SceneLoader, FullExampleSetsEveryDocumentedKey) {
  const Scene scene = load_scene(scene_data("full_example.json"));
  EXPECT_EQ(scene.source, scene_data("full_example.json"));
  EXPECT_EQ(scene.width, 320);
  EXPECT_EQ(scene.height, 200);
  EXPECT_EQ(scene.background, vec4(0.25f, 0.5f, 0.75f, 0.5f));
  EXPECT_TRUE(scene.color_conversion);

  EXPECT_EQ(scene.camera.eye, vec3(1, 2, 3));
  EXPECT_EQ(scene.camera.target, vec3(0, 0.5f, -1));
  EXPECT_EQ(scene.camera.up, vec3(0, 0, 1));
  EXPECT_EQ(scene.camera.fov_y_degrees, 35.0f);
  EXPECT_EQ(scene.camera.near, 0.25f);
  EXPECT_EQ(scene.camera.far, 75.0f);

  // Textures in file order, then the one the OBJ's MTL brings (map_Kd checker.png).
  ASSERT_EQ(scene.textures.size(), 6u);
  EXPECT_EQ(scene.textures[0]->name(), "ramp");
  EXPECT_EQ(scene.textures[1]->name(), "ramp_data");
  EXPECT_EQ(scene.textures[2]->name(), "checker");
  EXPECT_EQ(scene.textures[3]->name(), "grid");
  EXPECT_EQ(scene.textures[4]->name(), "noise");
  EXPECT_EQ(scene.textures[0]->width(), 4);
  EXPECT_EQ(scene.textures[0]->height(), 2);
  EXPECT_EQ(scene.textures[2]->width(), 64);
  EXPECT_EQ(scene.textures[2]->height(), 32);
  EXPECT_EQ(scene.textures[3]->width(), 48);
  EXPECT_EQ(scene.textures[3]->height(), 48);
  EXPECT_EQ(scene.textures[4]->width(), 32);
  EXPECT_EQ(scene.textures[4]->height(), 16);
  EXPECT_EQ(scene.textures[5]->width(), 2);
  // Row j = 0 of a texture is v = 0, the bottom row of the file; srgb decodes, linear does not.
  for (int i = 0; i < 4; ++i) {
    const auto b = static_cast<unsigned char>(ramp_bottom[i]);
    const auto t = static_cast<unsigned char>(ramp_top[i]);
    EXPECT_EQ(scene.textures[0]->base().at(i, 0), vec4(0.0f, srgb8_to_linear(b), 0.0f, 128.0f / 255.0f)) << i;
    EXPECT_EQ(scene.textures[0]->base().at(i, 1), vec4(srgb8_to_linear(t), 0.0f, 0.0f, 1.0f)) << i;
    EXPECT_EQ(scene.textures[1]->base().at(i, 0), vec4(0.0f, ramp_bottom[i] / 255.0f, 0.0f, 128.0f / 255.0f)) << i;
  }
  // The checker's cell at texel (0, 0) has color_a; 64 / 4 = 16 texels per cell.
  EXPECT_EQ(scene.textures[2]->base().at(0, 0), vec4(1, 0, 0, 1));
  EXPECT_EQ(scene.textures[2]->base().at(16, 0), vec4(0, 0, 1, 0.5f));

  ASSERT_EQ(scene.samplers.size(), 3u);
  EXPECT_EQ(scene.samplers[0].mag_filter, Filter::Nearest);  // "default" replaced the built-in one
  EXPECT_EQ(scene.samplers[0].min_filter, Filter::Nearest);
  EXPECT_EQ(scene.samplers[0].mip_mode, MipMode::None);
  const Sampler& fancy = scene.samplers[1];
  EXPECT_EQ(fancy.mag_filter, Filter::Linear);
  EXPECT_EQ(fancy.min_filter, Filter::Linear);
  EXPECT_EQ(fancy.mip_mode, MipMode::Nearest);
  EXPECT_EQ(fancy.wrap.u, Wrap::MirroredRepeat);
  EXPECT_EQ(fancy.wrap.v, Wrap::ClampToBorder);
  EXPECT_EQ(fancy.wrap.border_color, vec4(1, 0, 1, 0.25f));
  EXPECT_EQ(fancy.max_anisotropy, 8.0f);
  EXPECT_EQ(fancy.lod_bias, -0.5f);
  EXPECT_EQ(fancy.min_lod, 1.0f);
  EXPECT_EQ(fancy.max_lod, 4.0f);
  EXPECT_EQ(scene.samplers[2].wrap.u, Wrap::ClampToEdge);
  EXPECT_EQ(scene.samplers[2].wrap.v, Wrap::Repeat);

  // default (replaced), flat, shiny, then the MTL's red and blue.
  ASSERT_EQ(scene.materials.size(), 5u);
  EXPECT_EQ(scene.materials[0].base_color, vec4(0.5f, 0.5f, 0.5f, 1.0f));
  const Material& flat = scene.materials[1];
  EXPECT_EQ(flat.name, "flat");
  EXPECT_EQ(flat.model, MaterialModel::Unlit);
  EXPECT_EQ(flat.base_color, vec4(1, 1, 1, 0.5f));
  EXPECT_EQ(flat.base_texture.texture, 2);
  EXPECT_EQ(flat.base_texture.sampler, 0);
  EXPECT_EQ(flat.cull, CullMode::None);
  EXPECT_EQ(flat.blend, BlendMode::Alpha);
  const Material& shiny = scene.materials[2];
  EXPECT_EQ(shiny.model, MaterialModel::BlinnPhong);
  EXPECT_EQ(shiny.base_color, vec4(0.9f, 0.8f, 0.7f, 1.0f));
  EXPECT_EQ(shiny.base_texture.texture, 0);
  EXPECT_EQ(shiny.base_texture.sampler, 1);
  EXPECT_EQ(shiny.specular_texture.texture, 4);
  EXPECT_EQ(shiny.specular_texture.sampler, 2);
  EXPECT_EQ(shiny.normal_texture.texture, 1);
  EXPECT_EQ(shiny.normal_texture.sampler, 0);
  EXPECT_EQ(shiny.ambient, vec3(0.2f, 0.1f, 0.0f));
  EXPECT_EQ(shiny.specular_color, vec3(0.3f));
  EXPECT_EQ(shiny.shininess, 12.5f);
  EXPECT_EQ(shiny.cull, CullMode::Front);
  EXPECT_EQ(shiny.blend, BlendMode::Additive);
  const Material& red = scene.materials[3];
  EXPECT_EQ(red.name, "quads/red");
  EXPECT_EQ(red.model, MaterialModel::BlinnPhong);
  EXPECT_EQ(red.base_color, vec4(1, 0, 0, 1));
  EXPECT_EQ(red.specular_color, vec3(0.5f));
  EXPECT_EQ(red.shininess, 20.0f);
  EXPECT_EQ(red.base_texture.texture, 5);
  EXPECT_EQ(scene.materials[4].name, "quads/blue");
  EXPECT_FALSE(scene.materials[4].base_texture.bound());

  // floor, card, box, ball, ring, the OBJ split by material, and the OBJ under one material.
  ASSERT_EQ(scene.objects.size(), 8u);
  const Object& floor = object_named(scene, "floor");
  EXPECT_EQ(floor.material, 1);
  EXPECT_EQ(floor.mesh->positions.size(), 9u);  // segments 2
  EXPECT_EQ(floor.mesh->uvs.back(), vec2(3.0f));
  const Object& card = object_named(scene, "card");
  EXPECT_EQ(card.material, 0);
  // uv' = uv * (2, 3) + (-1, 0.5): the quad's (0, 0) and (1, 1) corners
  EXPECT_EQ(card.mesh->uvs[0], vec2(-1.0f, 0.5f));
  EXPECT_EQ(card.mesh->uvs[2], vec2(1.0f, 3.5f));
  // (1, 1, 0) -> scale (2, 1, 1) -> (2, 1, 0) -> 90 degrees about x, y to z -> (2, 0, 1) -> + (1, 2, 3)
  expect_vec_near(vec3(card.transform * vec4(1, 1, 0, 1)), vec3(3, 2, 4));
  const Object& box = object_named(scene, "box");
  EXPECT_EQ(box.mesh->positions.size(), 24u);
  mat4 half(0.5f);
  half[3][3] = 1.0f;
  EXPECT_EQ(box.transform, half);
  const Object& ball = object_named(scene, "ball");
  EXPECT_EQ(ball.mesh->positions.size(), std::size_t(2 * 8 + 3 * 9));
  EXPECT_EQ(ball.transform[3], vec4(4, 5, 6, 1));  // row-major matrix: translation in the last column
  EXPECT_EQ(ball.transform[1], vec4(0, 2, 0, 0));
  EXPECT_EQ(ball.transform[2], vec4(0, 0, 3, 0));
  const Object& ring = object_named(scene, "ring");
  EXPECT_EQ(ring.mesh->positions.size(), std::size_t(7 * 6));
  EXPECT_EQ(ring.transform[0], vec4(0, 1, 0, 0));  // rows [0 -1 0; 1 0 0; ...]: x maps to +y
  const Object& strip_red = object_named(scene, "strip/red");
  const Object& strip_blue = object_named(scene, "strip/blue");
  EXPECT_EQ(strip_red.material, 3);
  EXPECT_EQ(strip_blue.material, 4);
  EXPECT_EQ(strip_red.mesh->triangle_count(), 4u);
  EXPECT_EQ(strip_blue.mesh->triangle_count(), 1u);
  EXPECT_EQ(strip_blue.mesh->positions.size(), 3u);
  const Object& strip_flat = object_named(scene, "strip_flat");
  EXPECT_EQ(strip_flat.material, 1);
  EXPECT_EQ(strip_flat.mesh->triangle_count(), 5u);
  for (std::size_t i = 0; i < strip_flat.mesh->positions.size(); ++i) {
    const vec3 p = strip_flat.mesh->positions[i];
    EXPECT_EQ(strip_flat.mesh->uvs[i], vec2(p.x, 2.0f * p.y));  // the file's (x / 2, y), scaled by 2
  }

  ASSERT_EQ(scene.lights.size(), 2u);
  const Light& key = scene.lights[0];
  EXPECT_EQ(key.name, "key");
  EXPECT_EQ(key.type, LightType::Directional);
  EXPECT_EQ(key.direction, vec3(0, 0, -1));  // normalized on load
  EXPECT_EQ(key.color, vec3(1, 0.5f, 0.25f));
  EXPECT_EQ(key.intensity, 2.0f);
  EXPECT_TRUE(key.casts_shadows);
  EXPECT_EQ(key.shadow_map_size, 512);
  EXPECT_EQ(key.shadow_bias, 0.01f);
  EXPECT_EQ(key.shadow_slope_bias, 3.0f);
  const Light& bulb = scene.lights[1];
  EXPECT_EQ(bulb.type, LightType::Point);
  EXPECT_EQ(bulb.position, vec3(1, 2, 3));
  EXPECT_EQ(bulb.color, vec3(0.5f));
  EXPECT_EQ(bulb.intensity, 0.5f);
  EXPECT_FALSE(bulb.casts_shadows);
}

TEST(SceneLoader, DefaultsOfAnEmptyScene) {
  const Scene scene = parse_scene("{}", "empty.json", ".");
  EXPECT_EQ(scene.width, 640);
  EXPECT_EQ(scene.height, 480);
  EXPECT_TRUE(scene.color_conversion);
  EXPECT_EQ(scene.samplers.size(), 1u);
  EXPECT_EQ(scene.materials.size(), 1u);
  EXPECT_TRUE(scene.objects.empty());
  EXPECT_EQ(scene.source, "empty.json");
}

TEST(SceneLoader, SamplerFootprintIsProbesUnlessTheSceneAsksForEwa) {
  const Scene scene = parse_scene(R"({"samplers": {"e": {"footprint": "ewa"}, "p": {"footprint": "probes"}}})",
                                  "footprint.json", ".");
  ASSERT_EQ(scene.samplers.size(), 3u);
  EXPECT_EQ(scene.samplers[0].footprint, FootprintFilter::Probes);  // the built-in default
  EXPECT_EQ(scene.samplers[1].footprint, FootprintFilter::Ewa);
  EXPECT_EQ(scene.samplers[2].footprint, FootprintFilter::Probes);
}

TEST(SceneLoader, ColorConversionOffReadsColorTexturesAsCodes) {
  const std::string text = R"({"color_conversion": false, "textures": {"ramp": {"file": "ramp.png", "encoding": "srgb"}}})";
  const Scene scene = parse_scene(text, "off.json", (test::data_dir() / "scene").string());
  ASSERT_EQ(scene.textures.size(), 1u);
  EXPECT_FALSE(scene.color_conversion);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(scene.textures[0]->base().at(i, 1).r, ramp_top[i] / 255.0f) << i;
}

TEST(SceneLoader, IdenticalPrimitivesShareOneMesh) {
  const std::string text = R"({"objects": [
      {"mesh": {"primitive": "sphere", "radius": 2}},
      {"mesh": {"primitive": "sphere", "radius": 2}, "transform": {"translate": [1, 0, 0]}},
      {"mesh": {"primitive": "sphere", "radius": 3}}]})";
  const Scene scene = parse_scene(text, "shared.json", ".");
  ASSERT_EQ(scene.objects.size(), 3u);
  EXPECT_EQ(scene.objects[0].mesh, scene.objects[1].mesh);
  EXPECT_NE(scene.objects[0].mesh, scene.objects[2].mesh);
  EXPECT_EQ(scene.objects[0].name, "object 0");
}

TEST(SceneLoader, MissingSceneFileNamesThePath) {
  const std::string path = scene_data("no_such_scene.json");
  const std::string message = test::input_error_message([&] { load_scene(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("not found"), std::string::npos) << message;
}

struct BadScene {
  const char* text;
  const char* path;  // the JSON pointer (or "line N") the message must contain
  const char* says;  // and what it must say
};

// A one-object scene whose transform is `transform`.
std::string with_transform(const std::string& transform) {
  return R"({"objects": [{"mesh": {"primitive": "cube"}, "transform": )" + transform + "}]}";
}

TEST(SceneLoader, BadInputNamesFileAndJsonPath) {
  const std::string translate_nan = with_transform(R"({"translate": [0, "nan", 0]})");
  const std::string translate_inf = with_transform(R"({"translate": [1e999, 0, 0]})");
  const std::string translate_huge = with_transform(R"({"translate": [1e300, 0, 0]})");
  const std::string scale_zero = with_transform(R"({"scale": 0})");
  const std::string scale_flat = with_transform(R"({"scale": [1, 0, 1]})");
  const std::string scale_overflow = with_transform(R"({"scale": 1e30})");
  const std::string translate_far = with_transform(R"({"translate": [2e9, 0, 0]})");
  const std::string rotate_inf = with_transform(R"({"rotate_degrees": [0, -1e999, 0]})");
  const std::string matrix_row = with_transform(R"({"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,1,1]})");
  const std::string matrix_short = with_transform(R"({"matrix": [1, 0, 0]})");
  const std::string matrix_mixed = with_transform(R"({"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], "translate": [1, 0, 0]})");
  const std::string matrix_singular = with_transform(R"({"matrix": [[1,2,3,0],[2,4,6,0],[0,0,1,0],[0,0,0,1]]})");
  const BadScene cases[] = {
      // unknown keys, top level and nested
      {R"({"widht": 640})", "/widht", "unknown key in a scene"},
      {R"({"camera": {"fov": 60}})", "/camera/fov", "unknown key in a camera"},
      {R"({"objects": [{"mesh": {"primitive": "sphere", "slice": 8}}]})", "/objects/0/mesh/slice", "unknown key"},
      {R"({"materials": {"m": {"shininess": 8}}})", "/materials/m/shininess", "unknown key in an unlit material"},
      {R"({"lights": [{"type": "point", "direction": [0, -1, 0]}]})", "/lights/0/direction", "unknown key in a point light"},
      {R"({"samplers": {"s": {"wrap": "repeat"}}})", "/samplers/s/wrap", "known keys: mag_filter"},
      // wrong types
      {R"({"width": "640"})", "/width", "expected an integer from 1 to 16384, got \"640\""},
      {R"({"width": 640.5})", "/width", "expected an integer"},
      {R"({"color_conversion": 1})", "/color_conversion", "expected true or false"},
      {R"({"camera": {"eye": [0, 1]}})", "/camera/eye", "expected an array of 3 numbers"},
      {R"({"camera": []})", "/camera", "expected a camera (a JSON object)"},
      {R"({"objects": {}})", "/objects", "expected an array"},
      {R"({"textures": []})", "/textures", "expected an object of named textures"},
      {R"({"background": [1, 1]})", "/background", "expected a color"},
      {R"({"objects": [{"mesh": "cube"}]})", "/objects/0/mesh", "expected a mesh"},
      {R"([1, 2])", ": /: ", "expected a scene (a JSON object)"},
      // non-finite numbers
      {translate_nan.c_str(), "/objects/0/transform/translate/1", "expected a finite number, got \"nan\""},
      {translate_inf.c_str(), "/objects/0/transform/translate/0", "number 1e999 is not finite (line 1"},
      {translate_huge.c_str(), "/objects/0/transform/translate/0", "too large for a float"},
      {rotate_inf.c_str(), "/objects/0/transform/rotate_degrees/1", "not finite"},
      // transforms the renderer could not use
      {scale_zero.c_str(), "/objects/0/transform", "singular"},
      {scale_flat.c_str(), "/objects/0/transform", "singular"},
      {scale_overflow.c_str(), "/objects/0/transform", "too extreme for float normals"},
      {matrix_singular.c_str(), "/objects/0/transform", "singular"},
      {matrix_row.c_str(), "/objects/0/transform/matrix", "last row must be [0, 0, 0, 1]"},
      {matrix_short.c_str(), "/objects/0/transform/matrix", "expected 16 numbers or 4 rows of 4"},
      {matrix_mixed.c_str(), "/objects/0/transform/translate", "\"matrix\" replaces translate"},
      // out-of-range values
      {R"({"width": 0})", "/width", "from 1 to 16384"},
      {R"({"width": 16385})", "/width", "from 1 to 16384"},
      {R"({"height": -1})", "/height", "from 1 to 16384"},
      {R"({"camera": {"near": 1, "far": 1}})", "/camera/far", "near (1.0) must be less than far (1.0)"},
      {R"({"camera": {"near": 5, "far": 2}})", "/camera/far", "must be less than far"},
      {R"({"camera": {"near": -0.1}})", "/camera/near", "greater than 0"},
      {R"({"camera": {"fov_y_degrees": 0}})", "/camera/fov_y_degrees", "strictly between 0 and 180"},
      {R"({"camera": {"fov_y_degrees": 180}})", "/camera/fov_y_degrees", "strictly between 0 and 180"},
      {R"({"camera": {"eye": [1, 1, 1], "target": [1, 1, 1]}})", "/camera/target", "must differ from the eye"},
      {R"({"camera": {"eye": [0, 5, 0], "target": [0, 0, 0], "up": [0, 2, 0]}})", "/camera/up", "parallel"},
      {R"({"camera": {"up": [0, 0, 0]}})", "/camera/up", "zero vector"},
      {R"({"camera": {"eye": [1e10, 0, 0]}})", "/camera/eye/0", "limited to +-1e9"},
      {R"({"camera": {"far": 1e12}})", "/camera/far", "limited to 1e9"},
      {R"({"lights": [{"type": "point", "position": [0, -2e9, 0]}]})", "/lights/0/position/1", "limited to +-1e9"},
      {translate_far.c_str(), "/objects/0/transform", "in world space; coordinates are limited to +-1e9"},
      {R"({"background": [0.5, -0.1, 0.5]})", "/background/1", "from 0.0 to"},
      {R"({"background": [0.5, 0.5, 0.5, 2]})", "/background/3", "from 0.0 to 1.0"},
      {R"({"objects": [{"mesh": {"primitive": "plane", "half_size": -1}}]})", "/objects/0/mesh/half_size", "greater than 0"},
      {R"({"objects": [{"mesh": {"primitive": "sphere", "slices": 2}}]})", "/objects/0/mesh/slices", "from 3 to 2048"},
      {R"({"objects": [{"mesh": {"primitive": "plane", "segments": 0}}]})", "/objects/0/mesh/segments", "from 1 to 1024"},
      {R"({"textures": {"t": {"procedural": "checker", "size": 0}}})", "/textures/t/size", "from 1 to 8192"},
      {R"({"textures": {"t": {"procedural": "checker", "size": 8, "cells": 9}}})", "/textures/t/cells", "more cells than texels"},
      {R"({"textures": {"t": {"procedural": "grid", "spacing": 4, "line_width": 5}}})", "/textures/t/line_width", "from 1 to 4"},
      {R"({"samplers": {"s": {"max_anisotropy": 32}}})", "/samplers/s/max_anisotropy", "from 1.0 to 16.0"},
      {R"({"samplers": {"s": {"min_lod": 3, "max_lod": 2}}})", "/samplers/s/max_lod", "must not exceed max_lod"},
      {R"({"lights": [{"direction": [0, 0, 0]}]})", "/lights/0/direction", "zero vector"},
      {R"({"lights": [{"shadow_map_size": 8}]})", "/lights/0/shadow_map_size", "from 16 to 16384"},
      {R"({"lights": [{"intensity": -1}]})", "/lights/0/intensity", "from 0.0"},
      // unknown names and choices
      {R"({"samplers": {"s": {"wrap_u": "wrap"}}})", "/samplers/s/wrap_u", "expected one of repeat, mirrored_repeat"},
      {R"({"samplers": {"s": {"footprint": "elliptical"}}})", "/samplers/s/footprint", "expected one of probes, ewa"},
      {R"({"materials": {"m": {"model": "phong"}}})", "/materials/m/model", "expected one of unlit, blinn_phong"},
      {R"({"textures": {"t": {"procedural": "checker"}}, "materials": {"m": {"base_texture": {"texture": "t", "sampler": "nope"}}}})",
       "/materials/m/base_texture/sampler", "unknown sampler \"nope\" (samplers: default)"},
      {R"({"materials": {"m": {"base_texture": "nope"}}})", "/materials/m/base_texture", "unknown texture \"nope\""},
      {R"({"objects": [{"mesh": {"primitive": "cube"}, "material": "nope"}]})", "/objects/0/material",
       "unknown material \"nope\" (materials: default)"},
      {R"({"objects": [{"mesh": {"primitive": "cone"}}]})", "/objects/0/mesh/primitive", "expected one of plane, quad"},
      // structure
      {R"({"objects": [{"name": "x"}]})", "/objects/0", "missing required key \"mesh\""},
      {R"({"objects": [{"mesh": {"primitive": "cube", "obj": "a.obj"}}]})", "/objects/0/mesh", "exactly one of"},
      {R"({"textures": {"t": {"file": "a.png", "procedural": "grid"}}})", "/textures/t", "exactly one of"},
      {R"({"textures": {"": {"procedural": "grid"}}})", "/textures/", "must not be empty"},
      {R"({"width": 1, "width": 2})", "/width", "duplicate key"},
      {R"({"textures": {"a": {"procedural": "grid"}, "a": {"procedural": "noise"}}})", "/textures/a", "duplicate key"},
      // JSON syntax: file, line and column
      {"{\n  \"width\": 640,\n  \"height\" 480\n}", "line 3, column", "syntax error"},
      {"{\n  \"width\": 640,\n  \"height\": 480,\n}", "line 4, column", "syntax error"},
      {"", "line 1, column", "syntax error"},
      {"{\"width\": 640} trailing", "line 1, column", "syntax error"},
  };
  for (const BadScene& bad : cases) {
    const std::string message = test::input_error_message([&] { parse_scene(bad.text, "bad.json", "."); });
    EXPECT_EQ(message.rfind("bad.json: ", 0), 0u) << "input: " << bad.text << "\nmessage: " << message;
    EXPECT_NE(message.find(bad.path), std::string::npos) << "input: " << bad.text << "\nmessage: " << message;
    EXPECT_NE(message.find(bad.says), std::string::npos) << "input: " << bad.text << "\nmessage: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
  }
}

TEST(SceneLoader, MissingTextureFileNamesTheResolvedPath) {
  const test::ScratchDir dir;
  const std::string scene = dir.write("s.json", R"({"textures": {"wood": {"file": "assets/wood.png"}}})");
  const std::string message = test::input_error_message([&] { load_scene(scene); });
  EXPECT_EQ(message.rfind(scene + ": /textures/wood/file: file not found: ", 0), 0u) << message;
  EXPECT_NE(message.find((dir.path() / "assets" / "wood.png").string()), std::string::npos) << message;
}

TEST(SceneLoader, UndecodableTextureNamesTheScenePathAndTheImage) {
  const test::ScratchDir dir;
  dir.write("fake.png", "not an image");
  const std::string scene = dir.write("s.json", R"({"textures": {"t": {"file": "fake.png"}}})");
  const std::string message = test::input_error_message([&] { load_scene(scene); });
  EXPECT_NE(message.find("/textures/t/file"), std::string::npos) << message;
  EXPECT_NE(message.find(dir.file("fake.png")), std::string::npos) << message;
}

TEST(SceneLoader, ObjErrorsNameTheSceneTheObjFileAndTheLine) {
  const std::string base = (test::data_dir() / "obj").string();
  std::string message = test::input_error_message(
      [&] { parse_scene(R"({"objects": [{"mesh": {"obj": "bad_number.obj"}}]})", "o.json", base); });
  EXPECT_EQ(message.rfind("o.json: /objects/0/mesh/obj: ", 0), 0u) << message;
  EXPECT_NE(message.find("bad_number.obj: line 3:"), std::string::npos) << message;
  message = test::input_error_message(
      [&] { parse_scene(R"({"objects": [{"mesh": {"obj": "absent.obj"}}]})", "o.json", base); });
  EXPECT_NE(message.find("/objects/0/mesh/obj: file not found"), std::string::npos) << message;
  EXPECT_NE(message.find("absent.obj"), std::string::npos) << message;
}

TEST(SceneLoader, RotationsComposeInTheDocumentedOrder) {
  // p_world = T Rz Ry Rx S p. With rotate [90, 90, 0]: x-axis first (y -> z, z -> -y), then
  // y-axis (z -> x, x -> -z). So +y goes to +z then to +x, and +x stays, then goes to -z.
  const Scene scene = parse_scene(with_transform(R"({"rotate_degrees": [90, 90, 0], "translate": [0, 0, 5]})"), "r.json", ".");
  const mat4& m = scene.objects[0].transform;
  expect_vec_near(vec3(m * vec4(0, 1, 0, 0)), vec3(1, 0, 0));
  expect_vec_near(vec3(m * vec4(1, 0, 0, 0)), vec3(0, 0, -1));
  expect_vec_near(vec3(m * vec4(0, 0, 0, 1)), vec3(0, 0, 5));
  // Quarter turns are exact: no 6e-17 residue in the matrix.
  EXPECT_EQ(m[1], vec4(1, 0, 0, 0));
}

}  // namespace
}  // namespace texel
