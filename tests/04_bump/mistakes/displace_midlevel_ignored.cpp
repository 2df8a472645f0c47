// Planted mistake for L04.5: the midlevel not subtracted from the height. Every other function is correct (correct_steps.inl).
#define TEXEL_PLANTED_DISPLACE_VERTEX
#include "tests/04_bump/mistakes/correct_steps.inl"

namespace texel::bump::student {


vec3 displace_vertex(vec3 position, vec3 normal, float height, const DisplaceOptions& options) {
  const float n_length = planted_detail::length_of(normal);
  if (!(n_length > 0.0f)) return position;
  return position + (options.scale * height / n_length) * normal;
}

}  // namespace texel::bump::student
