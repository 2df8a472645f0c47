// Every student function of every lab, as a call to the reference body (see CMakeLists.txt):
// with --lab X=student this program runs the lab-table path with the reference's arithmetic.
// A complete replacement of each labs/NN/student/NAME.cpp, so no stub object is linked.
#include "labs/01_uv_mapping/uv_mapping.hpp"
#include "labs/02_perspective/perspective.hpp"
#include "labs/03_mipmap/mipmap.hpp"

namespace texel::uv_mapping::student {
vec2 sphere_uv(vec3 point, vec3 center) { return reference::sphere_uv(point, center); }
vec2 interpolate_uv(vec3 barycentric, vec2 uv0, vec2 uv1, vec2 uv2) {
  return reference::interpolate_uv(barycentric, uv0, uv1, uv2);
}
int wrap_index(int index, int size, Wrap mode) { return reference::wrap_index(index, size, mode); }
vec4 lookup_nearest(const TextureLevel& level, vec2 uv, const WrapModes& wrap) {
  return reference::lookup_nearest(level, uv, wrap);
}
vec4 lookup_bilinear(const TextureLevel& level, vec2 uv, const WrapModes& wrap) {
  return reference::lookup_bilinear(level, uv, wrap);
}
}  // namespace texel::uv_mapping::student

namespace texel::perspective::student {
vec3 perspective_barycentrics(vec3 screen, vec3 inv_w) { return reference::perspective_barycentrics(screen, inv_w); }
vec3 affine_barycentrics(vec3 screen, vec3 inv_w) { return reference::affine_barycentrics(screen, inv_w); }
}  // namespace texel::perspective::student

namespace texel::mipmap::student {
TextureLevel downsample(const TextureLevel& parent) { return reference::downsample(parent); }
float scale_factor(vec2 dtexel_dx, vec2 dtexel_dy) { return reference::scale_factor(dtexel_dx, dtexel_dy); }
float level_of_detail(float rho, const LodOptions& options) { return reference::level_of_detail(rho, options); }
int nearest_level(float lambda, int max_level) { return reference::nearest_level(lambda, max_level); }
LevelBlend trilinear_levels(float lambda, int max_level) { return reference::trilinear_levels(lambda, max_level); }
AnisotropicFootprint anisotropic_footprint(vec2 dtexel_dx, vec2 dtexel_dy, float max_anisotropy) {
  return reference::anisotropic_footprint(dtexel_dx, dtexel_dy, max_anisotropy);
}
}  // namespace texel::mipmap::student
