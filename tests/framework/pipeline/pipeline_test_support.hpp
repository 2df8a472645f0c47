#pragma once
// Shared helpers of the pipeline tests: small shaders, mesh builders, and an independent
// double-precision model of what a pixel should see (ray through the pixel center meets the
// triangle's plane; no fixed point, no edge functions, no clipping code).
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "framework/mesh/mesh.hpp"
#include "framework/pipeline/pipeline.hpp"

namespace texel::test {

// Records the last fragment shaded at each pixel and how many times each pixel was shaded.
// Pixels belong to one tile, hence to one thread, so the writes never race.
class RecordingShader : public FragmentShader {
 public:
  RecordingShader(int width, int height)
      : width_(width), fragments_(std::size_t(width) * height), counts_(std::size_t(width) * height, 0) {}

  vec4 shade(const Fragment& fragment, ShadingCounters& counters) const override {
    const std::size_t index = std::size_t(fragment.pixel.y) * width_ + fragment.pixel.x;
    fragments_[index] = fragment;
    ++counts_[index];
    ++counters.texture_samples;
    return vec4(fragment.uv, 0.0f, 1.0f);
  }

  const Fragment& at(int x, int y) const { return fragments_[std::size_t(y) * width_ + x]; }
  int count(int x, int y) const { return counts_[std::size_t(y) * width_ + x]; }

 private:
  int width_;
  mutable std::vector<Fragment> fragments_;
  mutable std::vector<int> counts_;
};

class ConstantShader : public FragmentShader {
 public:
  explicit ConstantShader(vec4 color) : color_(color) {}
  vec4 shade(const Fragment&, ShadingCounters&) const override { return color_; }

 private:
  vec4 color_;
};

// Window coordinates (pixels, y from the top) to NDC; exact in float for multiples of 1/256
// pixel on power-of-two viewports up to 2^15.
inline vec3 ndc_from_window(double x, double y, int width, int height, double z_ndc = 0.0) {
  return vec3(float(x / width * 2.0 - 1.0), float(1.0 - y / height * 2.0), float(z_ndc));
}

inline Mesh triangle_mesh(const std::vector<vec3>& positions, const std::vector<vec2>& uvs,
                          const std::vector<std::uint32_t>& indices) {
  Mesh mesh;
  mesh.positions = positions;
  mesh.uvs = uvs;
  mesh.indices = indices;
  return mesh;
}

// A projection that maps object (x, y, z) to clip (x, y, 0, z): the mesh's z becomes w, so a
// test can place vertices at any w (including w near 0 and negative).
inline mat4 w_from_z_projection() {
  mat4 m(0.0f);
  m[0][0] = 1.0f;  // x -> x
  m[1][1] = 1.0f;  // y -> y
  m[2][3] = 1.0f;  // z -> w
  return m;
}

// An axis-aligned rectangle in NDC at depth z_ndc (window depth (z_ndc + 1) / 2), counter-
// clockwise (front-facing), with uv 0..1 across it.
inline Mesh ndc_rectangle(float x0, float y0, float x1, float y1, float z_ndc) {
  return triangle_mesh({{x0, y0, z_ndc}, {x1, y0, z_ndc}, {x1, y1, z_ndc}, {x0, y1, z_ndc}},
                       {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {0, 1, 2, 0, 2, 3});
}

inline PassDesc single_draw_pass(const Mesh& mesh, const FragmentShader* shader, CullMode cull = CullMode::None) {
  PassDesc pass;
  pass.name = "test";
  DrawCall draw;
  draw.mesh = &mesh;
  draw.shader = shader;
  draw.cull = cull;
  pass.draws.push_back(draw);
  pass.clear_color = vec4(0.0f);
  return pass;
}

// ---- the double-precision model --------------------------------------------------------------

struct ReferenceTriangle {
  dvec4 clip[3];
  dvec2 uv[3];
};

inline ReferenceTriangle reference_triangle(const Mesh& mesh, std::size_t triangle, const mat4& model, const mat4& view,
                                            const mat4& projection) {
  const dmat4 mvp = dmat4(projection) * dmat4(view) * dmat4(model);
  ReferenceTriangle t;
  for (int k = 0; k < 3; ++k) {
    const std::uint32_t i = mesh.indices[3 * triangle + std::size_t(k)];
    t.clip[k] = mvp * dvec4(dvec3(mesh.positions[i]), 1.0);
    t.uv[k] = mesh.uvs.empty() ? dvec2(0.0) : dvec2(mesh.uvs[i]);
  }
  return t;
}

inline dvec2 ndc_of_pixel(double x, double y, int width, int height) {
  return dvec2(x / width * 2.0 - 1.0, 1.0 - y / height * 2.0);
}

// World-space barycentrics of the point of the triangle's plane that projects to `ndc`:
// sum b_i (x_i - x w_i) = 0, sum b_i (y_i - y w_i) = 0, sum b_i = 1 (Cramer's rule).
inline std::optional<dvec3> world_barycentrics(const ReferenceTriangle& t, dvec2 ndc) {
  double a[3][3];
  for (int k = 0; k < 3; ++k) {
    a[0][k] = t.clip[k].x - ndc.x * t.clip[k].w;
    a[1][k] = t.clip[k].y - ndc.y * t.clip[k].w;
    a[2][k] = 1.0;
  }
  auto det3 = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double det = det3(a);
  if (det == 0.0 || !std::isfinite(det)) return std::nullopt;
  dvec3 b;
  for (int k = 0; k < 3; ++k) {
    double m[3][3];
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m[r][c] = c == k ? (r == 2 ? 1.0 : 0.0) : a[r][c];
    }
    b[k] = det3(m) / det;
  }
  return b;
}

// Whether that point is on the triangle and inside the view volume's near and far planes
// (in front of the eye).
inline bool visible(const ReferenceTriangle& t, const dvec3& b) {
  if (b.x < 0.0 || b.y < 0.0 || b.z < 0.0) return false;
  const dvec4 p = b.x * t.clip[0] + b.y * t.clip[1] + b.z * t.clip[2];
  return p.w > 0.0 && p.z + p.w >= 0.0 && p.w - p.z >= 0.0;
}

inline bool visible_at(const ReferenceTriangle& t, double x, double y, int width, int height) {
  const auto b = world_barycentrics(t, ndc_of_pixel(x, y, width, height));
  return b && visible(t, *b);
}

// Inside (1), outside (0), or too close to the boundary to tell (-1): the snap to 1/256 pixel
// moves edges by at most 1/512 pixel per axis, far less than the 1/64 pixel probed here.
inline int classify_pixel(const ReferenceTriangle& t, int x, int y, int width, int height) {
  const double cx = x + 0.5, cy = y + 0.5, d = 1.0 / 64.0;
  const bool center = visible_at(t, cx, cy, width, height);
  const double offsets[4][2] = {{d, 0}, {-d, 0}, {0, d}, {0, -d}};
  for (const auto& o : offsets) {
    if (visible_at(t, cx + o[0], cy + o[1], width, height) != center) return -1;
  }
  return center ? 1 : 0;
}

inline std::optional<dvec2> reference_uv(const ReferenceTriangle& t, double x, double y, int width, int height) {
  const auto b = world_barycentrics(t, ndc_of_pixel(x, y, width, height));
  if (!b) return std::nullopt;
  return b->x * t.uv[0] + b->y * t.uv[1] + b->z * t.uv[2];
}

inline double max_abs_uv(const ReferenceTriangle& t) {
  double m = 0.0;
  for (const dvec2& uv : t.uv) m = std::max({m, std::abs(uv.x), std::abs(uv.y)});
  return m;
}

// The error bound for the uv the pipeline writes at a pixel, per axis:
//  * snapping: setup moves each vertex by at most 1/512 pixel per axis; the rendered uv is the
//    exact uv composed with that (affine) warp of the screen, which displaces every point by at
//    most 1/512 pixel per axis, so the uv moves by at most (|du/dx| + |du/dy|) / 512; doubled
//    for the change of the gradient over that distance;
//  * float: the pipeline's float steps (screen barycentrics, 1/w, the lab's normalization,
//    interpolate_uv, a clipped vertex's attributes) each err by a few ulps relative to the
//    largest |uv_i|; 32 ulps covers their sum with room.
inline dvec2 uv_tolerance(const ReferenceTriangle& t, double x, double y, int width, int height) {
  const auto left = reference_uv(t, x - 0.5, y, width, height);
  const auto right = reference_uv(t, x + 0.5, y, width, height);
  const auto up = reference_uv(t, x, y - 0.5, width, height);
  const auto down = reference_uv(t, x, y + 0.5, width, height);
  const double float_term = 32.0 * 0x1p-24 * max_abs_uv(t);
  if (!left || !right || !up || !down) return dvec2(float_term);
  const dvec2 gradient_sum = glm::abs(*right - *left) + glm::abs(*down - *up);
  return 2.0 * gradient_sum / 512.0 + float_term;
}

}  // namespace texel::test
