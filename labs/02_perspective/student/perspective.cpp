// Lab 02 — perspective-correct interpolation: your code goes here.
// The specification of each function is its comment in labs/02_perspective/perspective_steps.def;
// the steps, how to see them and how to test them are in labs/02_perspective/README.md.
#include "labs/02_perspective/perspective.hpp"
#include "framework/labs/placeholder.hpp"

namespace texel::perspective::student {

vec3 perspective_barycentrics(vec3 screen, vec3 inv_w) {
  // L02.1 perspective_barycentrics — TODO: weight each screen barycentric by its own vertex's
  // 1/w (b_i * inv_w_i; inv_w already holds 1/w, do not invert it again), divide all three by the
  // sum of the weighted values, and return the result in the same order (it sums to 1).
  // Remove the placeholder call when done.
  (void)inv_w;
  lab_placeholder("L02.1");
  return screen;
}

vec3 affine_barycentrics(vec3 screen, vec3 inv_w) {
  // L02.2 affine_barycentrics — TODO: return the screen-space barycentrics unchanged (the
  // affine interpolation ignores depth). The return value below is already right: remove the
  // placeholder call, then compare --interpolation affine with exact on the ground_plane scene.
  (void)inv_w;
  lab_placeholder("L02.2");
  return screen;
}

}  // namespace texel::perspective::student
