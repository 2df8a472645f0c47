// Planted mistake for L04.5: the vertex moved along the normal as given, not normalized. Every other function is correct (correct_steps.inl).
#define TEXEL_PLANTED_DISPLACE_VERTEX
#include "tests/04_bump/mistakes/correct_steps.inl"

namespace texel::bump::student {


vec3 displace_vertex(vec3 position, vec3 normal, float height, const DisplaceOptions& options) {
  return position + options.scale * (height - options.midlevel) * normal;
}

}  // namespace texel::bump::student
