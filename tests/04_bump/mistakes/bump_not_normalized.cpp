// Planted mistake for L04.2: the cross product returned without normalizing it. Every other function is correct (correct_steps.inl).
#define TEXEL_PLANTED_BUMPED_NORMAL
#include "tests/04_bump/mistakes/correct_steps.inl"

namespace texel::bump::student {


vec3 bumped_normal(vec3 n, vec3 dp_du, vec3 dp_dv, vec2 gradient, const BumpOptions& options) {
  const float n_length = planted_detail::length_of(n);
  if (!(n_length > 0.0f)) return vec3(0.0f, 0.0f, 1.0f);
  const vec3 unit_n = n / n_length;
  const vec3 c = glm::cross(dp_du + options.scale * gradient.x * unit_n, dp_dv + options.scale * gradient.y * unit_n);
  if (!(planted_detail::length_of(c) > 0.0f)) return unit_n;
  return glm::dot(c, n) < 0.0f ? -c : c;
}

}  // namespace texel::bump::student
