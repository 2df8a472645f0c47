// Planted mistake for L04.3: no test for degenerate uv, so r = 0 divides by zero (NaN). Every other function is correct (correct_steps.inl).
#define TEXEL_PLANTED_TRIANGLE_TANGENT
#include "tests/04_bump/mistakes/correct_steps.inl"

namespace texel::bump::student {


TangentFrame triangle_tangent(vec3 p0, vec3 p1, vec3 p2, vec2 uv0, vec2 uv1, vec2 uv2) {
  const vec3 e1 = p1 - p0, e2 = p2 - p0;
  const vec2 d1 = uv1 - uv0, d2 = uv2 - uv0;
  const float r = d1.x * d2.y - d2.x * d1.y;
  const vec3 t = (d2.y * e1 - d1.y * e2) / r;
  const vec3 b = (d1.x * e2 - d2.x * e1) / r;
  return TangentFrame{t / planted_detail::length_of(t), b / planted_detail::length_of(b), r > 0.0f ? 1.0f : -1.0f};
}

}  // namespace texel::bump::student
