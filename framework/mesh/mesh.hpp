#pragma once
// Indexed triangle meshes. Counter-clockwise triangles (seen from outside) are front faces.
#include <cstdint>
#include <string>
#include <vector>

#include "framework/core/types.hpp"

namespace texel {

struct Mesh {
  std::string name;
  std::vector<vec3> positions;
  std::vector<vec3> normals;   // one per position (unit length), or empty
  std::vector<vec2> uvs;       // one per position, or empty
  // Tangent frames (xyz tangent along +u, w = handedness so that bitangent = w * cross(n, t));
  // empty until something asks for them (compute_tangents in tangents.hpp).
  std::vector<vec4> tangents;
  std::vector<std::uint32_t> indices;  // three per triangle
  // Made by make_uv_sphere and its uvs untransformed: they are the lecture's sphere
  // parametrization of the positions around the origin, so a renderer can recompute them with
  // lab 01's sphere_uv.
  bool lecture_sphere = false;

  std::size_t triangle_count() const { return indices.size() / 3; }
};

}  // namespace texel
