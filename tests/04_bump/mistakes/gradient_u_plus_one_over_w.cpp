// Planted mistake for L04.1: the one-texel step taken as (u + 1) / W instead of u + 1/W. Every other function is correct (correct_steps.inl).
#define TEXEL_PLANTED_HEIGHT_GRADIENT
#include "tests/04_bump/mistakes/correct_steps.inl"

namespace texel::bump::student {


vec2 height_gradient(const TextureLevel& height, vec2 uv, const GradientOptions& options) {
  using planted_detail::height_at;
  if (height.width <= 0 || height.height <= 0) return vec2(0.0f);
  const float w = float(height.width), h = float(height.height);
  const bool given_u = options.step.x > 0.0f, given_v = options.step.y > 0.0f;
  const float du = given_u ? options.step.x : 1.0f / w, dv = given_v ? options.step.y : 1.0f / h;
  const float u_plus = given_u ? uv.x + du : (uv.x + 1.0f) / w, u_minus = given_u ? uv.x - du : (uv.x - 1.0f) / w;
  const float v_plus = given_v ? uv.y + dv : (uv.y + 1.0f) / h, v_minus = given_v ? uv.y - dv : (uv.y - 1.0f) / h;
  if (options.difference == Difference::Forward) {
    const float h0 = height_at(height, uv.x, uv.y);
    return {(height_at(height, u_plus, uv.y) - h0) / du, (height_at(height, uv.x, v_plus) - h0) / dv};
  }
  return {(height_at(height, u_plus, uv.y) - height_at(height, u_minus, uv.y)) / (2.0f * du),
          (height_at(height, uv.x, v_plus) - height_at(height, uv.x, v_minus)) / (2.0f * dv)};
}

}  // namespace texel::bump::student
