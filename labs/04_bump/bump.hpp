#pragma once
// Lab 04 — bump, normal and displacement maps: the contract. Students never edit this file.
//
// The steps are listed once, in bump_steps.def, whose comments are the specification.
// framework/labs/declare_lab.inl declares them twice from that list: in texel::bump::student
// (bodies in labs/04_bump/student/) and in texel::bump::reference (the reference bodies), with
// texel::bump::Functions, the table callers choose at run time through functions().
#include "framework/core/types.hpp"
#include "framework/texture/texture.hpp"

namespace texel::bump {

// How L04.1 differentiates the height map.
enum class Difference {
  Forward,  // (h(u + du) - h(u)) / du
  Central,  // (h(u + du) - h(u - du)) / (2 du)
};

struct GradientOptions {
  Difference difference = Difference::Central;
  vec2 step{0.0f};  // (du, dv) in uv units; a component <= 0 means one texel (1/W, 1/H)
};

struct BumpOptions {
  float scale = 1.0f;  // k: the height h is k times the map's value, in world units
};

// L04.3's result: unit tangent (along +u) and bitangent (along +v) of a triangle, and the
// handedness (+1 or -1) of (tangent, bitangent, face normal).
struct TangentFrame {
  vec3 tangent{1.0f, 0.0f, 0.0f};
  vec3 bitangent{0.0f, 1.0f, 0.0f};
  float handedness = 1.0f;
};

struct NormalMapOptions {
  bool directx_green = false;  // the map stores -Y in green (DirectX); false: +Y (OpenGL, glTF)
};

struct DisplaceOptions {
  float scale = 1.0f;     // s: world units per unit of height
  float midlevel = 0.0f;  // m: the height that does not move the surface
};

}  // namespace texel::bump

#define TEXEL_LAB_NAME bump
#define TEXEL_LAB_NUMBER 04
#define TEXEL_LAB_STEPS "labs/04_bump/bump_steps.def"
#include "framework/labs/declare_lab.inl"
