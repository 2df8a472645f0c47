// Planted mistake for L04.1: the difference taken the wrong way round, h(u) - h(u + du). Every other function is correct (correct_steps.inl).
#define TEXEL_PLANTED_HEIGHT_GRADIENT
#include "tests/04_bump/mistakes/correct_steps.inl"

namespace texel::bump::student {


vec2 height_gradient(const TextureLevel& height, vec2 uv, const GradientOptions& options) {
  using planted_detail::height_at;
  if (height.width <= 0 || height.height <= 0) return vec2(0.0f);
  const float du = options.step.x > 0.0f ? options.step.x : 1.0f / float(height.width);
  const float dv = options.step.y > 0.0f ? options.step.y : 1.0f / float(height.height);
  if (options.difference == Difference::Forward) {
    const float h = height_at(height, uv.x, uv.y);
    return {(h - height_at(height, uv.x + du, uv.y)) / du, (h - height_at(height, uv.x, uv.y + dv)) / dv};
  }
  return {(height_at(height, uv.x - du, uv.y) - height_at(height, uv.x + du, uv.y)) / (2.0f * du),
          (height_at(height, uv.x, uv.y - dv) - height_at(height, uv.x, uv.y + dv)) / (2.0f * dv)};
}

}  // namespace texel::bump::student
