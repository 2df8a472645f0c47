// Lab 04 — bump, normal and displacement maps: your code goes here.
//
// Each function below is a stand-in: it returns something harmless and calls
// lab_placeholder("L04.K"), which makes the renderer paint the pixels that used it with a
// magenta checker. Replace the body (and delete the placeholder call) to close the step.
// The specification of every function is its comment in labs/04_bump/bump_steps.def;
// labs/04_bump/README.md walks through the steps, and
//   build/release/grading/lab_grader --rubric tests/04_bump/rubric.json --step L04.K
// runs one step's graded tests.
#include "framework/labs/placeholder.hpp"
#include "labs/04_bump/bump.hpp"

namespace texel::bump::student {

vec2 height_gradient([[maybe_unused]] const TextureLevel& height, [[maybe_unused]] vec2 uv,
                     [[maybe_unused]] const GradientOptions& options) {
  // L04.1 height_gradient — TODO: write h(u, v), the bilinear lookup of the red channel with
  // repeat wrapping; pick du = options.step.x (1 / W when it is not > 0: u + 1/W, not
  // (u + 1) / W) and dv likewise; return the forward or the central difference in u and in v,
  // as options.difference says. An empty level gives (0, 0).
  lab_placeholder("L04.1");
  return vec2(0.0f);
}

vec3 bumped_normal(vec3 n, [[maybe_unused]] vec3 dp_du, [[maybe_unused]] vec3 dp_dv,
                   [[maybe_unused]] vec2 gradient, [[maybe_unused]] const BumpOptions& options) {
  // L04.2 bumped_normal — TODO: N = normalize(n); P_u = dp_du + k h_u N, P_v = dp_dv + k h_v N
  // with k = options.scale; n' = normalize(cross(P_u, P_v)), negated if it points away from n.
  // n of length 0 gives (0, 0, 1), a zero cross product gives N.
  lab_placeholder("L04.2");
  return n;
}

TangentFrame triangle_tangent([[maybe_unused]] vec3 p0, [[maybe_unused]] vec3 p1, [[maybe_unused]] vec3 p2,
                              [[maybe_unused]] vec2 uv0, [[maybe_unused]] vec2 uv1, [[maybe_unused]] vec2 uv2) {
  // L04.3 triangle_tangent — TODO: from the edges e1, e2 and the uv deltas, r = du1 dv2 - du2 dv1,
  // T = (dv2 e1 - dv1 e2) / r, B = (du1 e2 - du2 e1) / r; return them normalized with the
  // handedness sign(r). Degenerate uv (|r| tiny): the fallback frame of the specification.
  lab_placeholder("L04.3");
  return TangentFrame{};
}

vec3 decode_normal_map([[maybe_unused]] vec3 texel, vec3 normal, [[maybe_unused]] vec4 tangent,
                       [[maybe_unused]] const NormalMapOptions& options) {
  // L04.4 decode_normal_map — TODO: m = 2 texel - 1 (flip m.y for DirectX green); T = the part of
  // tangent.xyz perpendicular to normal, normalized; B = sign(tangent.w) cross(normal, T);
  // return normalize(m.x T + m.y B + m.z normal).
  lab_placeholder("L04.4");
  return normal;
}

vec3 displace_vertex(vec3 position, [[maybe_unused]] vec3 normal, [[maybe_unused]] float height,
                     [[maybe_unused]] const DisplaceOptions& options) {
  // L04.5 displace_vertex — TODO: return position + s (height - m) normalize(normal), with
  // s = options.scale and m = options.midlevel; a zero normal leaves the position unchanged.
  lab_placeholder("L04.5");
  return position;
}

}  // namespace texel::bump::student
