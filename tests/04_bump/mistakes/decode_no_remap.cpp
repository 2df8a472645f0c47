// Planted mistake for L04.4: the texel used as the normal directly, without m = 2 texel - 1. Every other function is correct (correct_steps.inl).
#define TEXEL_PLANTED_DECODE_NORMAL_MAP
#include "tests/04_bump/mistakes/correct_steps.inl"

namespace texel::bump::student {


vec3 decode_normal_map(vec3 texel, vec3 normal, vec4 tangent, const NormalMapOptions& options) {
  using planted_detail::length_of;
  vec3 m = texel;
  if (options.directx_green) m.y = -m.y;
  const vec3 t = vec3(tangent) - glm::dot(vec3(tangent), normal) * normal;
  const vec3 unit_t = length_of(t) > 1e-20f ? t / length_of(t) : vec3(1, 0, 0);
  const vec3 b = (tangent.w < 0.0f ? -1.0f : 1.0f) * glm::cross(normal, unit_t);
  const vec3 r = m.x * unit_t + m.y * b + m.z * normal;
  return length_of(r) > 1e-20f ? r / length_of(r) : normal;
}

}  // namespace texel::bump::student
