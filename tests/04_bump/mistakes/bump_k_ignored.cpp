// Planted mistake for L04.2: the bump scale k left out (as if k were 1). Every other function is correct (correct_steps.inl).
#define TEXEL_PLANTED_BUMPED_NORMAL
#include "tests/04_bump/mistakes/correct_steps.inl"

namespace texel::bump::student {


vec3 bumped_normal(vec3 n, vec3 dp_du, vec3 dp_dv, vec2 gradient, const BumpOptions&) {
  const float n_length = planted_detail::length_of(n);
  if (!(n_length > 0.0f)) return vec3(0.0f, 0.0f, 1.0f);
  const vec3 unit_n = n / n_length;
  const vec3 c = glm::cross(dp_du + gradient.x * unit_n, dp_dv + gradient.y * unit_n);
  const float c_length = planted_detail::length_of(c);
  if (!(c_length > 0.0f) || !std::isfinite(c_length)) return unit_n;
  const vec3 result = c / c_length;
  return glm::dot(result, n) < 0.0f ? -result : result;
}

}  // namespace texel::bump::student
