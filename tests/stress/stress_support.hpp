#pragma once
// Shared by the stress tests: finiteness checks, the worst-error report, small scenes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "framework/image/image.hpp"
#include "framework/mesh/primitives.hpp"
#include "framework/render/renderer.hpp"
#include "framework/scene/scene.hpp"
#include "framework/texture/procedural.hpp"

namespace texel::stress {

// Prints one row of the worst-error table ("stress worst | case | worst | bound | unit") and
// records it on the current test, so it is in the XML report too; then checks the bound.
inline void report_worst(const std::string& name, double worst, double bound, const std::string& unit) {
  std::printf("stress worst | %-44s | %12.6g | %12.6g | %s\n", name.c_str(), worst, bound, unit.c_str());
  std::fflush(stdout);
  ::testing::Test::RecordProperty("worst " + name, std::to_string(worst) + " " + unit);
  ::testing::Test::RecordProperty("bound " + name, std::to_string(bound) + " " + unit);
  EXPECT_LE(worst, bound) << name << ": worst " << worst << " " << unit << " above the bound " << bound;
}

inline bool finite(vec4 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

// The number of pixels with a NaN or infinite channel.
inline int count_non_finite(const Image& image) {
  int count = 0;
  for (const vec4& p : image.pixels) count += finite(p) ? 0 : 1;
  return count;
}

inline RenderOptions output_options(FrameOutput output, int threads = 0) {
  RenderOptions options;
  options.output = output;
  options.pipeline.threads = threads;
  return options;
}

// A checker texture bound to material 0 (unlit, no culling) through sampler 0.
inline void add_checker_material(Scene& scene, int size_x, int size_y, int cells_x, int cells_y) {
  scene.textures.push_back(std::make_shared<Texture2D>(
      "checker", make_checker(size_x, size_y, cells_x, cells_y, vec4(1.0f), vec4(0.0f, 0.0f, 0.0f, 1.0f))));
  scene.materials[0].base_texture.texture = 0;
  scene.materials[0].base_texture.sampler = 0;
  scene.materials[0].cull = CullMode::None;
}

inline void add_object(Scene& scene, Mesh mesh, mat4 transform = mat4(1.0f), int material = 0) {
  std::string name = mesh.name.empty() ? "object" : mesh.name;
  scene.objects.push_back(Object{name, std::make_shared<Mesh>(std::move(mesh)), transform, material});
}

}  // namespace texel::stress
