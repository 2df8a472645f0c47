// Lab 04 — the reference bodies (texel::bump::reference). The specification is
// labs/04_bump/bump_steps.def.
//
// Precision. L04.1, L04.2, L04.3 and L04.5 compute in double from the float inputs and round
// once at the end, so each result is within about one float rounding (2^-24 relative) of the
// formula evaluated exactly on the float inputs, except where the formula itself is
// ill-conditioned:
//   L04.1  the differences h(u + du) - h(u) cancel; in double the cancellation costs nothing a
//          float result can see (the error of each h is below 2^-50, divided by du >= 2^-20 for
//          the steps the lab uses).
//   L04.2  a cross product of nearly parallel tangents loses relative accuracy in proportion to
//          1 / sin(angle); in double that is invisible in float for angles above 2^-26.
//   L04.3  T and B divide by r; near the degenerate threshold (|r| = 1e-9 of the uv products)
//          the quotient keeps about 20 correct bits in double, far more than float has.
// L04.4 is computed in float, in exactly the operations and order of the Blinn-Phong shader's
// normal map path it replaces (framework/render/material_shaders.cpp), so that renders are
// bit-identical to the framework's before the lab existed. Its error: m is exact (2 t - 1 of a
// float in [0, 1] rounds at most once, 2^-24); the Gram-Schmidt step and the two normalizations
// each add a few float roundings, so the result is within about 16 * 2^-24 of the exact unit
// vector per component when the tangent is not nearly parallel to the normal (then T's error
// grows as 1 / sin(angle between them)).
#include <cmath>

#include <glm/geometric.hpp>

#include "labs/04_bump/bump.hpp"

namespace texel::bump::reference {
namespace {

bool finite(const dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// v / |v|, or nullopt-like `ok = false` when |v| is 0 or the quotient is not finite.
bool normalize_into(const dvec3& v, dvec3& out) {
  const double length = glm::length(v);
  if (!(length > 0.0) || !std::isfinite(length)) return false;
  out = v / length;
  return finite(out);
}

double positive_mod(double index, double size) {
  const double r = std::fmod(index, size);
  return r < 0.0 ? r + size : r;
}

// The red channel of `level`, bilinear with repeat wrapping, in double.
double height_at(const TextureLevel& level, double u, double v) {
  const double x = u * level.width - 0.5;
  const double y = v * level.height - 0.5;
  const double fx = std::floor(x);
  const double fy = std::floor(y);
  const double a = x - fx;
  const double b = y - fy;
  const int i0 = int(positive_mod(fx, level.width));
  const int j0 = int(positive_mod(fy, level.height));
  const int i1 = i0 + 1 == level.width ? 0 : i0 + 1;
  const int j1 = j0 + 1 == level.height ? 0 : j0 + 1;
  const double r00 = level.at(i0, j0).r, r10 = level.at(i1, j0).r;
  const double r01 = level.at(i0, j1).r, r11 = level.at(i1, j1).r;
  // The contract's blend (1-a)(1-b) r00 + a(1-b) r10 + (1-a) b r01 + a b r11, as two lerps:
  // equal texels give exactly their value, so a flat region has a gradient of exactly 0.
  const double bottom = r00 + a * (r10 - r00);
  const double top = r01 + a * (r11 - r01);
  return bottom + b * (top - bottom);
}

vec3 safe_normalize(vec3 v, vec3 fallback) {
  const float length = glm::length(v);
  return length > 1e-20f ? v / length : fallback;
}

}  // namespace

vec2 height_gradient(const TextureLevel& height, vec2 uv, const GradientOptions& options) {
  if (height.width <= 0 || height.height <= 0 || height.texels.size() < std::size_t(height.width) * height.height) {
    return vec2(0.0f);
  }
  const double du = options.step.x > 0.0f && std::isfinite(options.step.x) ? double(options.step.x)
                                                                           : 1.0 / height.width;
  const double dv = options.step.y > 0.0f && std::isfinite(options.step.y) ? double(options.step.y)
                                                                           : 1.0 / height.height;
  const double u = uv.x, v = uv.y;
  if (!std::isfinite(u) || !std::isfinite(v)) return vec2(0.0f);
  double gu, gv;
  if (options.difference == Difference::Forward) {
    const double h = height_at(height, u, v);
    gu = (height_at(height, u + du, v) - h) / du;
    gv = (height_at(height, u, v + dv) - h) / dv;
  } else {
    gu = (height_at(height, u + du, v) - height_at(height, u - du, v)) / (2.0 * du);
    gv = (height_at(height, u, v + dv) - height_at(height, u, v - dv)) / (2.0 * dv);
  }
  const vec2 result{float(gu), float(gv)};
  return std::isfinite(result.x) && std::isfinite(result.y) ? result : vec2(0.0f);
}

vec3 bumped_normal(vec3 n, vec3 dp_du, vec3 dp_dv, vec2 gradient, const BumpOptions& options) {
  dvec3 unit_n;
  if (!normalize_into(dvec3(n), unit_n)) return vec3(0.0f, 0.0f, 1.0f);
  const double k = options.scale;
  const dvec3 pu = dvec3(dp_du) + k * double(gradient.x) * unit_n;
  const dvec3 pv = dvec3(dp_dv) + k * double(gradient.y) * unit_n;
  dvec3 bumped;
  if (!normalize_into(glm::cross(pu, pv), bumped)) return vec3(unit_n);
  if (glm::dot(bumped, unit_n) < 0.0) bumped = -bumped;
  return vec3(bumped);
}

TangentFrame triangle_tangent(vec3 p0, vec3 p1, vec3 p2, vec2 uv0, vec2 uv1, vec2 uv2) {
  const dvec3 e1 = dvec3(p1) - dvec3(p0);
  const dvec3 e2 = dvec3(p2) - dvec3(p0);
  const dvec2 d1 = dvec2(uv1) - dvec2(uv0);
  const dvec2 d2 = dvec2(uv2) - dvec2(uv0);
  const double r = d1.x * d2.y - d2.x * d1.y;
  const double scale = std::abs(d1.x * d2.y) + std::abs(d2.x * d1.y);
  if (std::abs(r) > 1e-9 * scale && scale > 0.0) {
    dvec3 t, b;
    if (normalize_into((d2.y * e1 - d1.y * e2) / r, t) && normalize_into((d1.x * e2 - d2.x * e1) / r, b)) {
      return TangentFrame{vec3(t), vec3(b), r > 0.0 ? 1.0f : -1.0f};
    }
  }
  // The uv give no direction: a frame in the triangle's plane.
  dvec3 t(1.0, 0.0, 0.0);
  if (!normalize_into(e1, t) && !normalize_into(e2, t)) t = dvec3(1.0, 0.0, 0.0);
  dvec3 face, b(0.0, 1.0, 0.0);
  if (normalize_into(glm::cross(e1, e2), face) && !normalize_into(glm::cross(face, t), b)) b = dvec3(0.0, 1.0, 0.0);
  return TangentFrame{vec3(t), vec3(b), 1.0f};
}

vec3 decode_normal_map(vec3 texel, vec3 normal, vec4 tangent, const NormalMapOptions& options) {
  // The shader's operations, in its order (see the top of this file).
  vec3 mapped = texel * 2.0f - 1.0f;
  if (options.directx_green) mapped.y = -mapped.y;
  const vec3 t = safe_normalize(vec3(tangent) - normal * glm::dot(normal, vec3(tangent)), vec3(1.0f, 0.0f, 0.0f));
  const vec3 b = (tangent.w < 0.0f ? -1.0f : 1.0f) * glm::cross(normal, t);
  return safe_normalize(mapped.x * t + mapped.y * b + mapped.z * normal, normal);
}

vec3 displace_vertex(vec3 position, vec3 normal, float height, const DisplaceOptions& options) {
  dvec3 unit_n;
  if (!normalize_into(dvec3(normal), unit_n)) return position;
  const dvec3 moved = dvec3(position) + double(options.scale) * (double(height) - double(options.midlevel)) * unit_n;
  const vec3 result(moved);
  return std::isfinite(result.x) && std::isfinite(result.y) && std::isfinite(result.z) ? result : position;
}

}  // namespace texel::bump::reference
