// Lab 01 — UV mapping: your code goes here.
//
// Each function below is a stand-in: it returns something harmless and calls
// lab_placeholder("L01.K"), which makes the renderer paint the pixels that used it with a
// magenta checker. Replace the body (and delete the placeholder call) to close the step.
// The specification of every function is its comment in labs/01_uv_mapping/uv_mapping_steps.def;
// labs/01_uv_mapping/README.md walks through the steps, and
//   build/release/grading/lab_grader --rubric tests/01_uv_mapping/rubric.json --step L01.K
// runs one step's graded tests.
#include "framework/labs/placeholder.hpp"
#include "labs/01_uv_mapping/uv_mapping.hpp"

namespace texel::uv_mapping::student {

namespace {
const vec4 kMagenta{1.0f, 0.0f, 1.0f, 1.0f};
}

vec2 sphere_uv([[maybe_unused]] vec3 point, [[maybe_unused]] vec3 center) {
  // L01.1 sphere_uv — TODO: with d = point - center and R = length(d): theta = arccos(d.z / R),
  // the argument clamped to [-1, 1]; phi = atan2(d.y, d.x) (not atan), plus 2 pi if negative;
  // return (phi / 2 pi, (pi - theta) / pi). At a pole (d.x == 0 && d.y == 0, -0 included) phi is
  // 0; at the center (R = 0) return any finite uv, never NaN.
  lab_placeholder("L01.1");
  return vec2(0.0f);
}

vec2 interpolate_uv([[maybe_unused]] vec3 barycentric, vec2 uv0, [[maybe_unused]] vec2 uv1,
                    [[maybe_unused]] vec2 uv2) {
  // L01.2 interpolate_uv — TODO: return b0 * uv0 + b1 * uv1 + b2 * uv2 with (b0, b1, b2) =
  // (barycentric.x, .y, .z): each weight with its own vertex.
  lab_placeholder("L01.2");
  return uv0;
}

int wrap_index([[maybe_unused]] int index, [[maybe_unused]] int size, [[maybe_unused]] Wrap mode) {
  // L01.3 wrap_index — TODO: one case per mode: repeat (i mod n, never negative: C++'s % is
  // negative for negative i), mirrored repeat ((n - 1) - mirror((i mod 2n) - n) with
  // mirror(a) = a >= 0 ? a : -1 - a), clamp to edge (clamp(i, 0, n - 1)) and clamp to border
  // (i if 0 <= i < n, else -1).
  lab_placeholder("L01.3");
  return 0;
}

vec4 lookup_nearest([[maybe_unused]] const TextureLevel& level, [[maybe_unused]] vec2 uv,
                    [[maybe_unused]] const WrapModes& wrap) {
  // L01.4 lookup_nearest — TODO: i = floor(u * W), j = floor(v * H) (std::floor, then int: a
  // cast alone rounds toward zero), wrap each with your wrap_index, and return level.at(i, j),
  // or wrap.border_color if either index is -1.
  lab_placeholder("L01.4");
  return kMagenta;
}

vec4 lookup_bilinear([[maybe_unused]] const TextureLevel& level, [[maybe_unused]] vec2 uv,
                     [[maybe_unused]] const WrapModes& wrap) {
  // L01.5 lookup_bilinear — TODO: x = u * W - 1/2, y = v * H - 1/2; i0 = floor(x), j0 = floor(y),
  // a = x - i0, b = y - j0; return (1-a)(1-b) T(i0, j0) + a(1-b) T(i0+1, j0) + (1-a)b T(i0, j0+1)
  // + ab T(i0+1, j0+1), each index wrapped (-1: wrap.border_color).
  lab_placeholder("L01.5");
  return kMagenta;
}

}  // namespace texel::uv_mapping::student
