// Lab 04's functions done right, for the planted-mistake graders: each mistakes/<name>.cpp
// defines TEXEL_PLANTED_<FUNCTION> for the one function it gets wrong, includes this file for
// the others, and then defines its own wrong version. Written the way the stubs' TODOs describe
// it (the contract's formulas evaluated directly in float), independently of reference/04_bump;
// the helpers in planted_detail are what the wrong versions reuse.
#include <cmath>

#include <glm/geometric.hpp>

#include "labs/04_bump/bump.hpp"

namespace texel::bump::student {

namespace planted_detail {

inline float red(const TextureLevel& level, int i, int j) {
  i %= level.width;
  j %= level.height;
  if (i < 0) i += level.width;
  if (j < 0) j += level.height;
  return level.at(i, j).r;
}

inline float height_at(const TextureLevel& level, float u, float v) {
  const float x = u * float(level.width) - 0.5f;
  const float y = v * float(level.height) - 0.5f;
  const float fx = std::floor(x), fy = std::floor(y);
  const int i = int(fx), j = int(fy);
  const float a = x - fx, b = y - fy;
  return (1 - a) * (1 - b) * red(level, i, j) + a * (1 - b) * red(level, i + 1, j) + (1 - a) * b * red(level, i, j + 1) +
         a * b * red(level, i + 1, j + 1);
}

inline float length_of(vec3 v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

}  // namespace planted_detail

#ifndef TEXEL_PLANTED_HEIGHT_GRADIENT
vec2 height_gradient(const TextureLevel& height, vec2 uv, const GradientOptions& options) {
  using planted_detail::height_at;
  if (height.width <= 0 || height.height <= 0) return vec2(0.0f);
  const float du = options.step.x > 0.0f ? options.step.x : 1.0f / float(height.width);
  const float dv = options.step.y > 0.0f ? options.step.y : 1.0f / float(height.height);
  if (options.difference == Difference::Forward) {
    const float h = height_at(height, uv.x, uv.y);
    return {(height_at(height, uv.x + du, uv.y) - h) / du, (height_at(height, uv.x, uv.y + dv) - h) / dv};
  }
  return {(height_at(height, uv.x + du, uv.y) - height_at(height, uv.x - du, uv.y)) / (2.0f * du),
          (height_at(height, uv.x, uv.y + dv) - height_at(height, uv.x, uv.y - dv)) / (2.0f * dv)};
}
#endif

#ifndef TEXEL_PLANTED_BUMPED_NORMAL
vec3 bumped_normal(vec3 n, vec3 dp_du, vec3 dp_dv, vec2 gradient, const BumpOptions& options) {
  const float n_length = planted_detail::length_of(n);
  if (!(n_length > 0.0f)) return vec3(0.0f, 0.0f, 1.0f);
  const vec3 unit_n = n / n_length;
  const vec3 pu = dp_du + options.scale * gradient.x * unit_n;
  const vec3 pv = dp_dv + options.scale * gradient.y * unit_n;
  const vec3 c = glm::cross(pu, pv);
  const float c_length = planted_detail::length_of(c);
  if (!(c_length > 0.0f) || !std::isfinite(c_length)) return unit_n;
  const vec3 result = c / c_length;
  return glm::dot(result, n) < 0.0f ? -result : result;
}
#endif

#ifndef TEXEL_PLANTED_TRIANGLE_TANGENT
TangentFrame triangle_tangent(vec3 p0, vec3 p1, vec3 p2, vec2 uv0, vec2 uv1, vec2 uv2) {
  using planted_detail::length_of;
  const vec3 e1 = p1 - p0, e2 = p2 - p0;
  const vec2 d1 = uv1 - uv0, d2 = uv2 - uv0;
  const float r = d1.x * d2.y - d2.x * d1.y;
  const float scale = std::abs(d1.x * d2.y) + std::abs(d2.x * d1.y);
  if (scale > 0.0f && std::abs(r) > 1e-9f * scale) {
    const vec3 t = (d2.y * e1 - d1.y * e2) / r;
    const vec3 b = (d1.x * e2 - d2.x * e1) / r;
    if (length_of(t) > 0.0f && length_of(b) > 0.0f) {
      return TangentFrame{t / length_of(t), b / length_of(b), r > 0.0f ? 1.0f : -1.0f};
    }
  }
  TangentFrame frame;
  frame.tangent = length_of(e1) > 0.0f ? e1 / length_of(e1) : (length_of(e2) > 0.0f ? e2 / length_of(e2) : vec3(1, 0, 0));
  const vec3 face = glm::cross(e1, e2);
  if (length_of(face) > 0.0f) {
    const vec3 b = glm::cross(face / length_of(face), frame.tangent);
    frame.bitangent = b / length_of(b);
  }
  return frame;
}
#endif

#ifndef TEXEL_PLANTED_DECODE_NORMAL_MAP
vec3 decode_normal_map(vec3 texel, vec3 normal, vec4 tangent, const NormalMapOptions& options) {
  using planted_detail::length_of;
  vec3 m = 2.0f * texel - vec3(1.0f);
  if (options.directx_green) m.y = -m.y;
  const vec3 t = vec3(tangent) - glm::dot(vec3(tangent), normal) * normal;
  const vec3 unit_t = length_of(t) > 1e-20f ? t / length_of(t) : vec3(1, 0, 0);
  const vec3 b = (tangent.w < 0.0f ? -1.0f : 1.0f) * glm::cross(normal, unit_t);
  const vec3 r = m.x * unit_t + m.y * b + m.z * normal;
  return length_of(r) > 1e-20f ? r / length_of(r) : normal;
}
#endif

#ifndef TEXEL_PLANTED_DISPLACE_VERTEX
vec3 displace_vertex(vec3 position, vec3 normal, float height, const DisplaceOptions& options) {
  const float n_length = planted_detail::length_of(normal);
  if (!(n_length > 0.0f)) return position;
  return position + (options.scale * (height - options.midlevel) / n_length) * normal;
}
#endif

}  // namespace texel::bump::student
