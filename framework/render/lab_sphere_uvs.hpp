#pragma once
// Lab 01's first step in the renderer: the uvs of a lecture sphere (make_uv_sphere)
// recomputed by the selected sphere_uv body (the reference's by default), so `texel render
// --lab L01.1=student` shows the student's parametrization on every sphere of a scene.
#include <vector>

#include "framework/core/types.hpp"
#include "framework/mesh/mesh.hpp"

namespace texel {

using SphereUvFunction = vec2 (*)(vec3 point, vec3 center);

// sphere_uv(position, origin) for every vertex of `sphere`, except where one vertex cannot
// hold what a per-point function returns (the mesh's own uvs decide those):
// - the closing seam column, where the mesh has u = 1 and the function gives u near 0 for the
//   same point (its u + 1 is used, so the last column of triangles does not run back across
//   the whole texture);
// - the pole vertices (v = 0 or 1 in the mesh), where phi is undefined: they keep the mesh's
//   u (the middle of their slice) with the function's v.
// Anything else the function returns is used as it is, so its mistakes show (a flipped v, a
// half turn from atan, a u below 0 along the seam).
std::vector<vec2> lab_sphere_uvs(const Mesh& sphere, SphereUvFunction sphere_uv);

}  // namespace texel
