#include "framework/render/lab_sphere_uvs.hpp"

namespace texel {

std::vector<vec2> lab_sphere_uvs(const Mesh& sphere, SphereUvFunction sphere_uv) {
  std::vector<vec2> uvs(sphere.positions.size(), vec2(0.0f));
  const bool has_own_uvs = sphere.uvs.size() == sphere.positions.size();
  for (std::size_t i = 0; i < sphere.positions.size(); ++i) {
    vec2 uv = sphere_uv(sphere.positions[i], vec3(0.0f));
    if (has_own_uvs) {
      const vec2 own = sphere.uvs[i];
      if (own.y == 0.0f || own.y == 1.0f) {
        uv.x = own.x;
      } else if (own.x == 1.0f && uv.x < 0.5f) {
        uv.x += 1.0f;
      }
    }
    uvs[i] = uv;
  }
  return uvs;
}

}  // namespace texel
