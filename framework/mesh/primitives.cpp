#include "framework/mesh/primitives.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace texel {
namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

void add_vertex(Mesh& mesh, dvec3 position, dvec3 normal, dvec2 uv) {
  mesh.positions.push_back(vec3(position));
  mesh.normals.push_back(vec3(normal));
  mesh.uvs.push_back(vec2(uv));
}

void add_triangle(Mesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

// A grid of (columns + 1) x (rows + 1) vertices, vertex (i, j) at index j * (columns + 1) + i;
// when the surface's d/du x d/dv points outward, (a, b, c) and (a, c, d) are counter-clockwise
// seen from outside.
void add_grid_triangles(Mesh& mesh, std::uint32_t first, int columns, int rows) {
  const auto stride = std::uint32_t(columns + 1);
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < columns; ++i) {
      const std::uint32_t a = first + std::uint32_t(j) * stride + std::uint32_t(i);
      const std::uint32_t b = a + 1;
      const std::uint32_t c = b + stride;
      const std::uint32_t d = a + stride;
      add_triangle(mesh, a, b, c);
      add_triangle(mesh, a, c, d);
    }
  }
}

}  // namespace

Mesh make_quad() {
  Mesh mesh;
  mesh.name = "quad";
  const dvec3 normal(0.0, 0.0, 1.0);
  add_vertex(mesh, {-1.0, -1.0, 0.0}, normal, {0.0, 0.0});
  add_vertex(mesh, {1.0, -1.0, 0.0}, normal, {1.0, 0.0});
  add_vertex(mesh, {1.0, 1.0, 0.0}, normal, {1.0, 1.0});
  add_vertex(mesh, {-1.0, 1.0, 0.0}, normal, {0.0, 1.0});
  add_triangle(mesh, 0, 1, 2);
  add_triangle(mesh, 0, 2, 3);
  return mesh;
}

Mesh make_plane(float half_size, float uv_scale, int segments) {
  segments = std::max(segments, 1);
  Mesh mesh;
  mesh.name = "plane";
  const double h = half_size;
  // Vertex (i, j): x grows with i, z falls with j, so u follows +x and v follows -z, and
  // d/du x d/dv = +x x -z = +y (the plane faces up).
  for (int j = 0; j <= segments; ++j) {
    for (int i = 0; i <= segments; ++i) {
      const double s = double(i) / segments;
      const double t = double(j) / segments;
      add_vertex(mesh, {-h + 2.0 * h * s, 0.0, h - 2.0 * h * t}, {0.0, 1.0, 0.0},
                 {uv_scale * s, uv_scale * t});
    }
  }
  add_grid_triangles(mesh, 0, segments, segments);
  return mesh;
}

Mesh make_cube() {
  struct Face {
    dvec3 normal, u_axis, v_axis;  // u_axis x v_axis = normal, so uv squares read unmirrored
  };
  static const Face faces[6] = {
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
  };
  Mesh mesh;
  mesh.name = "cube";
  for (const Face& face : faces) {
    const auto first = std::uint32_t(mesh.positions.size());
    const dvec2 corners[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (const dvec2& uv : corners) {
      add_vertex(mesh, face.normal + (2.0 * uv.x - 1.0) * face.u_axis + (2.0 * uv.y - 1.0) * face.v_axis,
                 face.normal, uv);
    }
    add_triangle(mesh, first, first + 1, first + 2);
    add_triangle(mesh, first, first + 2, first + 3);
  }
  return mesh;
}

Mesh make_uv_sphere(float radius, int slices, int stacks) {
  slices = std::max(slices, 3);
  stacks = std::max(stacks, 2);
  Mesh mesh;
  mesh.name = "uv_sphere";
  mesh.lecture_sphere = true;
  const double r = radius;

  // Ring k (1 .. stacks - 1) sits at v = k / stacks, i.e. theta = pi (1 - v); slice s at
  // u = s / slices, phi = 2 pi u. Column s = slices repeats s = 0 with u = 1 (the seam); its
  // position is computed from s mod slices so both copies are bitwise equal.
  auto ring_vertex = [&](int k, int s) {
    const double v = double(k) / stacks;
    const double theta = std::numbers::pi * (1.0 - v);
    const double phi = two_pi * double(s % slices) / slices;
    const dvec3 direction(std::cos(phi) * std::sin(theta), std::sin(phi) * std::sin(theta), std::cos(theta));
    add_vertex(mesh, r * direction, direction, {double(s) / slices, v});
  };

  // South pole (v = 0, -z): one vertex per slice, u at the slice's center, so no pole
  // triangle collapses in uv.
  const std::uint32_t south = 0;
  for (int s = 0; s < slices; ++s) add_vertex(mesh, {0.0, 0.0, -r}, {0.0, 0.0, -1.0}, {(s + 0.5) / slices, 0.0});
  const auto first_ring = std::uint32_t(mesh.positions.size());
  for (int k = 1; k < stacks; ++k) {
    for (int s = 0; s <= slices; ++s) ring_vertex(k, s);
  }
  const auto north = std::uint32_t(mesh.positions.size());
  for (int s = 0; s < slices; ++s) add_vertex(mesh, {0.0, 0.0, r}, {0.0, 0.0, 1.0}, {(s + 0.5) / slices, 1.0});

  const auto stride = std::uint32_t(slices + 1);
  const auto last_ring = first_ring + std::uint32_t(stacks - 2) * stride;
  for (int s = 0; s < slices; ++s) {
    const auto su = std::uint32_t(s);
    // d/du points east and d/dv north, so (pole, east, west) is counter-clockwise from outside
    // at the south pole and (west, east, pole) at the north pole.
    add_triangle(mesh, south + su, first_ring + su + 1, first_ring + su);
    add_triangle(mesh, last_ring + su, last_ring + su + 1, north + su);
  }
  add_grid_triangles(mesh, first_ring, slices, stacks - 2);
  return mesh;
}

Mesh make_torus(float major_radius, float minor_radius, int major_segments, int minor_segments) {
  major_segments = std::max(major_segments, 3);
  minor_segments = std::max(minor_segments, 3);
  Mesh mesh;
  mesh.name = "torus";
  const double big = major_radius;
  const double small = minor_radius;
  // Vertex (i, j): phi = 2 pi i / major_segments around z, psi = 2 pi j / minor_segments around
  // the tube (psi = 0 on the outer equator, growing toward +z). Both seams are duplicated.
  for (int j = 0; j <= minor_segments; ++j) {
    const double psi = two_pi * double(j % minor_segments) / minor_segments;
    for (int i = 0; i <= major_segments; ++i) {
      const double phi = two_pi * double(i % major_segments) / major_segments;
      const dvec3 normal(std::cos(psi) * std::cos(phi), std::cos(psi) * std::sin(phi), std::sin(psi));
      const dvec3 center(big * std::cos(phi), big * std::sin(phi), 0.0);
      add_vertex(mesh, center + small * normal, normal,
                 {double(i) / major_segments, double(j) / minor_segments});
    }
  }
  add_grid_triangles(mesh, 0, major_segments, minor_segments);
  return mesh;
}

void compute_vertex_normals(Mesh& mesh) {
  std::vector<dvec3> sums(mesh.positions.size(), dvec3(0.0));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    const dvec3 p0(mesh.positions[a]), p1(mesh.positions[b]), p2(mesh.positions[c]);
    // The cross product's length is twice the area: the sum is area weighted.
    const dvec3 weighted = glm::cross(p1 - p0, p2 - p0);
    sums[a] += weighted;
    sums[b] += weighted;
    sums[c] += weighted;
  }
  mesh.normals.resize(mesh.positions.size());
  for (std::size_t i = 0; i < sums.size(); ++i) {
    const double length = glm::length(sums[i]);
    // A vertex touched only by degenerate triangles (or by none) still gets a unit normal.
    mesh.normals[i] = (length > 0.0 && std::isfinite(length)) ? vec3(sums[i] / length) : vec3(0.0f, 0.0f, 1.0f);
  }
}

}  // namespace texel
