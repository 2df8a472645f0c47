// Planted mistake for L04.3: the handedness always +1, also on a mirrored uv chart. Every other function is correct (correct_steps.inl).
#define TEXEL_PLANTED_TRIANGLE_TANGENT
#include "tests/04_bump/mistakes/correct_steps.inl"

namespace texel::bump::student {


TangentFrame triangle_tangent(vec3 p0, vec3 p1, vec3 p2, vec2 uv0, vec2 uv1, vec2 uv2) {
  using planted_detail::length_of;
  const vec3 e1 = p1 - p0, e2 = p2 - p0;
  const vec2 d1 = uv1 - uv0, d2 = uv2 - uv0;
  const float r = d1.x * d2.y - d2.x * d1.y;
  const float scale = std::abs(d1.x * d2.y) + std::abs(d2.x * d1.y);
  if (scale > 0.0f && std::abs(r) > 1e-9f * scale) {
    const vec3 t = (d2.y * e1 - d1.y * e2) / r;
    const vec3 b = (d1.x * e2 - d2.x * e1) / r;
    if (length_of(t) > 0.0f && length_of(b) > 0.0f) return TangentFrame{t / length_of(t), b / length_of(b), 1.0f};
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

}  // namespace texel::bump::student
