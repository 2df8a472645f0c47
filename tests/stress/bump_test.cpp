// Lab 04's numerical pitfalls (docs/testing.md, "The stress suite"), on the reference bodies:
// height maps of 1 x 1 and 2 x 1 texels, far uv and tiny steps, zero gradients, very large bump
// scales, degenerate and huge or tiny uv triangles, tangents along the normal. Every result
// must be finite, and every direction unit length within 2^-20 (a few float roundings of a
// normalization, computed in double and rounded once, or in float for decode_normal_map); a
// 1 x 1 height map (a constant) has a gradient of exactly 0 for every step.
#include <algorithm>
#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "labs/04_bump/bump.hpp"
#include "tests/stress/stress_support.hpp"

namespace texel::stress {
namespace {

bool finite3(vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

TextureLevel random_level(std::mt19937& random, int w, int h) {
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  TextureLevel level(w, h);
  for (vec4& t : level.texels) t = vec4(unit(random), 0.0f, 0.0f, 1.0f);
  return level;
}

TEST(BumpStress, HeightGradientIsFiniteOnTinyMapsFarUvAndTinySteps) {
  std::mt19937 random(404);
  std::uniform_real_distribution<double> exponent(-6.0, 6.0);
  int non_finite = 0;
  double worst_constant = 0.0;  // a 1 x 1 map is constant: its gradient is 0
  for (const ivec2 size : {ivec2(1, 1), ivec2(2, 1), ivec2(1, 2), ivec2(3, 7), ivec2(256, 1)}) {
    const TextureLevel level = random_level(random, size.x, size.y);
    for (int k = 0; k < 2000; ++k) {
      const float u = float((k % 2 ? -1.0 : 1.0) * std::pow(10.0, exponent(random)));
      const float v = float(std::pow(10.0, exponent(random)));
      bump::GradientOptions options;
      options.difference = k % 3 ? bump::Difference::Central : bump::Difference::Forward;
      if (k % 4 == 0) options.step = vec2(1e-30f, 1e-7f);  // tiny steps: huge quotients, still finite
      if (k % 4 == 1) options.step = vec2(-1.0f, 0.0f);    // not > 0: one texel
      const vec2 g = bump::reference::height_gradient(level, vec2(u, v), options);
      non_finite += std::isfinite(g.x) && std::isfinite(g.y) ? 0 : 1;
      if (size == ivec2(1, 1)) worst_constant = std::max({worst_constant, double(std::abs(g.x)), double(std::abs(g.y))});
    }
  }
  EXPECT_EQ(non_finite, 0);
  report_worst("L04.1 gradient of a 1 x 1 map", worst_constant, 0.0, "per uv");
  EXPECT_EQ(bump::reference::height_gradient(TextureLevel(), vec2(0.5f), {}), vec2(0.0f));
}

TEST(BumpStress, BumpedNormalIsUnitAndOnTheNormalsSideForAnyScale) {
  std::mt19937 random(405);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::uniform_real_distribution<double> exponent(-8.0, 8.0);
  double worst = 0.0, worst_side = 0.0;
  int non_finite = 0;
  for (int k = 0; k < 20000; ++k) {
    const vec3 n(unit(random), unit(random), unit(random));
    const vec3 pu = vec3(unit(random), unit(random), unit(random)) * float(std::pow(10.0, exponent(random) / 2));
    const vec3 pv = k % 7 == 0 ? 3.0f * pu : vec3(unit(random), unit(random), unit(random));
    const vec2 g = k % 5 == 0 ? vec2(0.0f) : vec2(unit(random), unit(random)) * float(std::pow(10.0, exponent(random)));
    bump::BumpOptions options;
    options.scale = float(std::pow(10.0, exponent(random)));
    const vec3 r = bump::reference::bumped_normal(n, pu, pv, g, options);
    if (!finite3(r)) {
      ++non_finite;
      continue;
    }
    worst = std::max(worst, std::abs(double(glm::length(r)) - 1.0));
    // On n's side: for a very large k n' is nearly perpendicular to n, and the rounding of n' to
    // float may then leave a dot product just below 0.
    worst_side = std::max(worst_side, -glm::dot(dvec3(r), glm::normalize(dvec3(n))));
  }
  EXPECT_EQ(non_finite, 0);
  report_worst("L04.2 n' . n / |n| below 0", worst_side, 0x1p-22, "");
  report_worst("L04.2 | |n'| - 1 | for k up to 1e8", worst, 0x1p-20, "");
  EXPECT_EQ(bump::reference::bumped_normal(vec3(0.0f), vec3(1, 0, 0), vec3(0, 1, 0), vec2(1.0f), {}), vec3(0, 0, 1));
}

TEST(BumpStress, TriangleTangentIsFiniteAndUnitForDegenerateHugeAndTinyUv) {
  std::mt19937 random(406);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  double worst = 0.0;
  int non_finite = 0, bad_sign = 0;
  for (int k = 0; k < 20000; ++k) {
    vec3 p[3] = {{unit(random), unit(random), unit(random)}, {unit(random), unit(random), unit(random)},
                 {unit(random), unit(random), unit(random)}};
    vec2 q[3] = {{unit(random), unit(random)}, {unit(random), unit(random)}, {unit(random), unit(random)}};
    switch (k % 8) {
      case 0: q[1] = q[2] = q[0]; break;
      case 1: q[2] = q[0] + 2.5f * (q[1] - q[0]); break;
      case 2: for (vec2& v : q) v *= 1e20f; break;
      case 3: for (vec2& v : q) v *= 1e-30f; break;
      case 4: p[1] = p[0]; break;
      case 5: for (vec3& v : p) v = vec3(0.25f); break;
      case 6: for (vec3& v : p) v *= 1e30f; break;
      default: break;
    }
    const bump::TangentFrame f = bump::reference::triangle_tangent(p[0], p[1], p[2], q[0], q[1], q[2]);
    if (!finite3(f.tangent) || !finite3(f.bitangent)) {
      ++non_finite;
      continue;
    }
    worst = std::max({worst, std::abs(double(glm::length(f.tangent)) - 1.0), std::abs(double(glm::length(f.bitangent)) - 1.0)});
    bad_sign += f.handedness == 1.0f || f.handedness == -1.0f ? 0 : 1;
  }
  EXPECT_EQ(non_finite, 0);
  EXPECT_EQ(bad_sign, 0);
  report_worst("L04.3 | |T| - 1 |, | |B| - 1 | on degenerate uv", worst, 0x1p-20, "");
}

TEST(BumpStress, DecodedNormalIsUnitForTangentsAlongOrAgainstTheNormal) {
  std::mt19937 random(407);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f), texel(0.0f, 1.0f);
  double worst = 0.0;
  int non_finite = 0;
  for (int k = 0; k < 20000; ++k) {
    const vec3 n = glm::normalize(vec3(unit(random), unit(random), unit(random)) + vec3(0.0f, 0.0f, 0.01f));
    vec4 t(unit(random), unit(random), unit(random), k % 2 ? 1.0f : -1.0f);
    if (k % 5 == 0) t = vec4(n * (k % 10 ? 2.0f : -3.0f), 1.0f);  // along the normal: nothing left after Gram-Schmidt
    if (k % 11 == 0) t = vec4(0.0f, 0.0f, 0.0f, -1.0f);
    vec3 c(texel(random), texel(random), texel(random));
    if (k % 13 == 0) c = vec3(0.5f);  // m = 0
    bump::NormalMapOptions options;
    options.directx_green = k % 3 == 0;
    const vec3 r = bump::reference::decode_normal_map(c, n, t, options);
    if (!finite3(r)) {
      ++non_finite;
      continue;
    }
    worst = std::max(worst, std::abs(double(glm::length(r)) - 1.0));
  }
  EXPECT_EQ(non_finite, 0);
  report_worst("L04.4 | |n| - 1 | with degenerate tangents", worst, 0x1p-20, "");
}

TEST(BumpStress, DisplacedVertexIsFiniteForZeroAndTinyNormals) {
  int non_finite = 0;
  for (const vec3 n : {vec3(0.0f), vec3(1e-30f, 0.0f, 0.0f), vec3(0.0f, 1e30f, 0.0f), vec3(1e-45f, 0.0f, 1e-45f)}) {
    for (const float h : {0.0f, 1.0f, 1e30f}) {
      bump::DisplaceOptions options;
      options.scale = 1e8f;
      const vec3 p = bump::reference::displace_vertex(vec3(1.0f, 2.0f, 3.0f), n, h, options);
      non_finite += finite3(p) ? 0 : 1;
    }
  }
  EXPECT_EQ(non_finite, 0);
  EXPECT_EQ(bump::reference::displace_vertex(vec3(1, 2, 3), vec3(0.0f), 1.0f, {}), vec3(1, 2, 3));
}

}  // namespace
}  // namespace texel::stress
