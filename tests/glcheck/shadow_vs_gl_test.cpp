// Shadow maps drawn by OpenGL (glcheck's depth pass and lit shader) and by texel::render_scene.
//
// Both renderers run the same rule (material_shaders.cpp, shadow_visibility): a depth pass from
// the light through light_view_projection, a slope-scaled bias in the pass and a constant one
// in the compare, and a nearest lookup of the cell that truncation of (ndc * 0.5 + 0.5) * size
// picks. Their rasterizers differ in rounding only, so a pixel's lit/unlit verdict can differ
// only where the compare is within rounding of a tie: |d2 - bias - d1| tiny, or the point on a
// cell boundary of the map, or the cell's center on a light-space silhouette.
//
// The reference for the verdict is neither renderer: the scene is a box above a ground plane,
// so the first surface along a camera ray (the pixel's point) and along a light ray (a map
// cell's depth d1, with the slope bias the pass adds) are found by ray-triangle intersection in
// double precision. That reference also says which pixels are within rounding of a tie
// (`ambiguous`); everywhere else both renderers must give its verdict.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/matrix.hpp>

#include "framework/mesh/primitives.hpp"
#include "framework/render/bounds.hpp"
#include "framework/render/renderer.hpp"
#include "framework/render/shadow_pass.hpp"
#include "framework/scene/camera.hpp"
#include "framework/scene/transform.hpp"
#include "glcheck/gl_shaders.hpp"
#include "tests/glcheck/gl_test_support.hpp"

namespace texel::gl::testing {
namespace {

// A floating box over a ground plane, lit by a low sun and a point lamp, both casting shadows
// with the scene format's default map size and biases, except that each light has only one of
// them: the sun no slope bias, so its constant bias alone keeps its lit surfaces lit (a depth
// variation within a map cell of about 4e-4 against 0.002), and the lamp no constant bias, so
// only the depth pass's slope-scaled offset does. Each bias then decides much of the image.
Scene shadow_scene() {
  Scene scene;
  scene.width = 240;
  scene.height = 160;
  scene.background = vec4(0.0f);  // alpha 0 marks the background
  scene.color_conversion = false;
  scene.camera.eye = vec3(2.2f, 3.4f, 4.6f);
  scene.camera.target = vec3(0.0f, 0.3f, 0.0f);
  scene.camera.fov_y_degrees = 50.0f;
  Material ground;
  ground.name = "ground";
  ground.model = MaterialModel::BlinnPhong;
  ground.base_color = vec4(0.8f, 0.8f, 0.75f, 1.0f);
  ground.ambient = vec3(0.1f);
  ground.specular_color = vec3(0.2f);
  ground.shininess = 8.0f;
  Material box = ground;
  box.name = "box";
  box.base_color = vec4(0.8f, 0.25f, 0.15f, 1.0f);
  box.specular_color = vec3(0.5f);
  box.shininess = 32.0f;
  scene.materials = {ground, box};
  Object ground_object;
  ground_object.name = "ground";
  ground_object.mesh = std::make_shared<Mesh>(make_plane(3.0f, 1.0f, 1));
  ground_object.material = 0;
  Object box_object;
  box_object.name = "box";
  box_object.mesh = std::make_shared<Mesh>(make_cube());
  box_object.transform = compose_transform(vec3(0.0f, 1.0f, 0.0f), vec3(0.0f, 30.0f, 0.0f), vec3(0.5f));
  box_object.material = 1;
  scene.objects = {ground_object, box_object};
  Light sun;
  sun.name = "sun";
  sun.direction = glm::normalize(vec3(0.8f, -1.0f, 0.9f));
  sun.intensity = 0.8f;
  sun.casts_shadows = true;
  sun.shadow_slope_bias = 0.0f;
  Light lamp;
  lamp.name = "lamp";
  lamp.type = LightType::Point;
  // Outside the bounds' sphere: light_view_projection then puts the near plane near the
  // scene (from inside, it is 1e-3 and the constant bias covers every depth difference).
  lamp.position = vec3(-2.0f, 4.5f, -3.0f);
  lamp.color = vec3(0.6f, 0.7f, 1.0f);
  lamp.intensity = 0.6f;
  lamp.casts_shadows = true;
  lamp.shadow_bias = 0.0f;
  scene.lights = {sun, lamp};
  return scene;
}

Scene with_shadows(Scene scene, int casting_light) {  // -1: none casts
  for (std::size_t index = 0; index < scene.lights.size(); ++index)
    scene.lights[index].casts_shadows = int(index) == casting_light;
  return scene;
}

Image render_texel(const Scene& scene) { return render_scene(scene, RenderOptions{}).image; }

// Where a light's shadow changed a renderer's image: shadowed and lit differ by the light's
// whole diffuse term (>= 0.6 * 0.8 * 0.15 * n.l in every channel here), far above rounding.
std::vector<bool> shadowed_pixels(const Image& with_shadow, const Image& without_shadow) {
  std::vector<bool> shadowed(with_shadow.pixels.size());
  for (std::size_t i = 0; i < shadowed.size(); ++i) {
    const vec4 d = glm::abs(with_shadow.pixels[i] - without_shadow.pixels[i]);
    shadowed[i] = std::max({d.r, d.g, d.b}) > 1e-3f;
  }
  return shadowed;
}

// ---- the double-precision reference ----------------------------------------------------------

struct Triangle {
  std::array<dvec3, 3> p;
};

std::vector<Triangle> world_triangles(const Scene& scene) {
  std::vector<Triangle> triangles;
  for (const Object& object : scene.objects) {
    const dmat4 model(object.transform);
    const Mesh& mesh = *object.mesh;
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
      Triangle t;
      for (int k = 0; k < 3; ++k) t.p[std::size_t(k)] = dvec3(model * dvec4(dvec3(mesh.positions[mesh.indices[i + std::size_t(k)]]), 1.0));
      triangles.push_back(t);
    }
  }
  return triangles;
}

struct Hit {
  double t = 0.0;
  int triangle = -1;
};

// The nearest intersection with t in (0, t_max] (Moeller-Trumbore, both faces).
std::optional<Hit> first_hit(const std::vector<Triangle>& triangles, dvec3 origin, dvec3 direction, double t_max) {
  std::optional<Hit> best;
  for (std::size_t index = 0; index < triangles.size(); ++index) {
    const Triangle& tri = triangles[index];
    const dvec3 e1 = tri.p[1] - tri.p[0], e2 = tri.p[2] - tri.p[0];
    const dvec3 pv = glm::cross(direction, e2);
    const double det = glm::dot(e1, pv);
    if (std::fabs(det) < 1e-300) continue;
    const dvec3 tv = origin - tri.p[0];
    const double u = glm::dot(tv, pv) / det;
    if (u < 0.0 || u > 1.0) continue;
    const dvec3 qv = glm::cross(tv, e1);
    const double v = glm::dot(direction, qv) / det;
    if (v < 0.0 || u + v > 1.0) continue;
    const double t = glm::dot(e2, qv) / det;
    if (t <= 0.0 || t > t_max) continue;
    if (!best || t < best->t) best = Hit{t, int(index)};
  }
  return best;
}

dvec3 project(const dmat4& m, dvec3 p) {
  const dvec4 clip = m * dvec4(p, 1.0);
  return dvec3(clip) / clip.w;
}

// One light's map as texel's depth pass makes it, evaluated exactly at any map position.
struct ReferenceMap {
  dmat4 matrix{1.0};
  dmat4 inverse{1.0};
  int size = 0;
  double bias = 0.0, slope_bias = 0.0;
  const std::vector<Triangle>* triangles = nullptr;

  // Window depth at map position (s, t) in texels (cell centers at +0.5): the nearest surface
  // plus slope_bias * max(|dz/ds|, |dz/dt|) of its triangle, clamped to [0, 1]; 1 where empty.
  double depth_at(double s, double t) const {
    const double x = s / size * 2.0 - 1.0, y = t / size * 2.0 - 1.0;
    const dvec3 a = project(inverse, dvec3(x, y, -1.0)), b = project(inverse, dvec3(x, y, 1.0));
    const std::optional<Hit> hit = first_hit(*triangles, a, b - a, 1.0);
    if (!hit) return 1.0;
    const double z = project(matrix, a + hit->t * (b - a)).z * 0.5 + 0.5;
    std::array<dvec3, 3> w;
    for (int k = 0; k < 3; ++k) {
      const dvec3 ndc = project(matrix, (*triangles)[std::size_t(hit->triangle)].p[std::size_t(k)]);
      w[std::size_t(k)] = dvec3((ndc.x * 0.5 + 0.5) * size, (ndc.y * 0.5 + 0.5) * size, ndc.z * 0.5 + 0.5);
    }
    // The plane's gradient: n = e1 x e2, dz/ds = -n.x / n.z, dz/dt = -n.y / n.z.
    const dvec3 n = glm::cross(w[1] - w[0], w[2] - w[0]);
    const double slope = std::max(std::fabs(n.x / n.z), std::fabs(n.y / n.z));
    return std::clamp(z + slope_bias * slope, 0.0, 1.0);
  }
};

struct Verdict {
  bool shadowed = false;
  bool ambiguous = false;
};

// texel's rule at world point p, tried over every map position the point may round to: the
// cells within `cell_slack` texels of its map coordinate, each probed at its center and
// 1/64 texel around it (vertex snapping moves a silhouette by at most 1/512 texel), and
// with the point's depth off by up to `depth_slack`. Ambiguous if any two disagree.
Verdict reference_verdict(const ReferenceMap& map, dvec3 p, double cell_slack, double depth_slack) {
  const dvec4 clip = map.matrix * dvec4(p, 1.0);
  if (!(clip.w > 0.0)) return {};
  const dvec3 ndc = dvec3(clip) / clip.w;
  const double margin = 1e-6;  // the frustum test itself at rounding distance
  const bool inside = ndc.x >= -1.0 && ndc.x <= 1.0 && ndc.y >= -1.0 && ndc.y <= 1.0 && ndc.z <= 1.0;
  const bool surely_inside = ndc.x >= -1.0 + margin && ndc.x <= 1.0 - margin && ndc.y >= -1.0 + margin &&
                             ndc.y <= 1.0 - margin && ndc.z <= 1.0 - margin;
  if (!inside) return {false, surely_inside != inside};
  const double s = (ndc.x * 0.5 + 0.5) * map.size, t = (ndc.y * 0.5 + 0.5) * map.size;
  const double d2 = ndc.z * 0.5 + 0.5;
  const auto cell = [&](double c) { return std::clamp(int(std::floor(c)), 0, map.size - 1); };
  int shadowed = 0, lit = 0;
  bool tie = false;
  for (int i = cell(s - cell_slack); i <= cell(s + cell_slack); ++i) {
    for (int j = cell(t - cell_slack); j <= cell(t + cell_slack); ++j) {
      for (const dvec2 probe : {dvec2(0.0), dvec2(1.0, 0.0), dvec2(-1.0, 0.0), dvec2(0.0, 1.0), dvec2(0.0, -1.0)}) {
        const double d1 = map.depth_at(i + 0.5 + probe.x / 64.0, j + 0.5 + probe.y / 64.0);
        const double compare = d2 - map.bias - d1;
        if (std::fabs(compare) <= depth_slack) tie = true;
        ++(compare > 0.0 ? shadowed : lit);
      }
    }
  }
  return {shadowed > 0 && lit == 0, tie || (shadowed > 0 && lit > 0)};
}

struct PixelPoint {
  bool covered = false;
  dvec3 position{0.0};
  dvec3 normal{0.0};  // the front face's, unit
  int triangle = -1;
};

std::vector<PixelPoint> pixel_points(const Scene& scene, const std::vector<Triangle>& triangles) {
  const int width = scene.width, height = scene.height;
  const dmat4 view_projection =
      dmat4(projection_matrix(scene.camera, float(width) / float(height))) * dmat4(view_matrix(scene.camera));
  const dmat4 inverse = glm::inverse(view_projection);
  std::vector<PixelPoint> points(std::size_t(width) * std::size_t(height));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double nx = (x + 0.5) / width * 2.0 - 1.0, ny = 1.0 - (y + 0.5) / height * 2.0;
      const dvec3 a = project(inverse, dvec3(nx, ny, -1.0)), b = project(inverse, dvec3(nx, ny, 1.0));
      const std::optional<Hit> hit = first_hit(triangles, a, b - a, 1.0);
      if (!hit) continue;
      PixelPoint& point = points[std::size_t(y) * std::size_t(width) + std::size_t(x)];
      point.covered = true;
      point.position = a + hit->t * (b - a);
      point.triangle = hit->triangle;
      const Triangle& tri = triangles[std::size_t(hit->triangle)];
      point.normal = glm::normalize(glm::cross(tri.p[1] - tri.p[0], tri.p[2] - tri.p[0]));
    }
  }
  return points;
}

dvec3 to_light(const Light& light, dvec3 p) {
  return light.type == LightType::Directional ? -glm::normalize(dvec3(light.direction))
                                              : glm::normalize(dvec3(light.position) - p);
}

// ---- the test ----------------------------------------------------------------------------------

// Tolerances.
// - Depth: a tie is |d2 - bias - d1| <= 1e-4 (a twentieth of the default bias) plus how far the point's depth moves
//   over 1/128 of a camera pixel. What the two rasterizers round differently is far below it:
//   float depth storage (6e-8), the map's vertices snapped to 1/256 texel (a depth error of at
//   most 2/256 of the per-texel slope, under 1e-5 for these surfaces), llvmpipe's bias from
//   unsnapped float vertices against texel's from snapped ones in double (a relative 1e-4 of a
//   1e-3 offset), and the pixel's interpolated world position, which is exact at a point at
//   most 1/512 pixel from the pixel center (camera-side snapping) up to float rounding.
// - Map position: the cells within 1/128 of a camera pixel's footprint in the map (plus 1e-3
//   texel of float rounding) of the point are all tried, for the same reason.
// - Color: where both renderers pick the same verdict, the shading is BlinnPhong's and the
//   tolerance is that test's (gl_vs_texel_test.cpp, AgreesWithinRoundingAwayFromSilhouettes):
//   1e-3, two orders above the float rounding of the same formulas.
TEST(ShadowMaps, GlAndTexelGiveTheDoublePrecisionVerdictAwayFromTies) {
  TEXEL_REQUIRE_GL(renderer);
  const Scene scene = shadow_scene();
  const int width = scene.width, height = scene.height;
  const std::size_t pixels = std::size_t(width) * std::size_t(height);

  const GlFrame gl_frame = renderer->render(scene);
  for (const std::string& note : gl_frame.notes)
    EXPECT_EQ(note.find("shadow"), std::string::npos) << "GL drew a shadow differently: " << note;
  const Image gl = gl_frame.image;
  const Image ours = render_texel(scene);
  const Image gl_unshadowed = renderer->render(with_shadows(scene, -1)).image;
  const Image ours_unshadowed = render_texel(with_shadows(scene, -1));

  const std::vector<Triangle> triangles = world_triangles(scene);
  const std::vector<PixelPoint> points = pixel_points(scene, triangles);
  Bounds bounds;
  for (const Object& object : scene.objects) bounds.include(world_bounds(*object.mesh, object.transform));

  const std::vector<bool> boundary = coverage_boundary(gl, ours);
  const std::vector<bool> near_edge = edge_mask(scene, width, height, 1.0f);
  int covered = 0;
  for (const PixelPoint& point : points) covered += point.covered ? 1 : 0;
  ASSERT_GT(covered, int(pixels) / 3) << "the scene should cover a good part of the image";

  // Per light: texel's and GL's shadow as seen in their images, and the reference's verdict.
  std::vector<bool> texel_visibility_edge(pixels, false);  // a shadow boundary of texel's in the 3x3
  std::vector<bool> ambiguous_any(pixels, false);
  for (std::size_t light_index = 0; light_index < scene.lights.size(); ++light_index) {
    const Light& light = scene.lights[light_index];
    SCOPED_TRACE("light " + light.name);
    const Scene single = with_shadows(scene, int(light_index));
    const std::vector<bool> texel_shadow = shadowed_pixels(render_texel(single), ours_unshadowed);
    const std::vector<bool> gl_shadow = shadowed_pixels(renderer->render(single).image, gl_unshadowed);

    ReferenceMap map;
    map.matrix = dmat4(light_view_projection(light, bounds));
    map.inverse = glm::inverse(map.matrix);
    map.size = light.shadow_map_size;
    map.bias = light.shadow_bias;
    map.slope_bias = light.shadow_slope_bias;
    map.triangles = &triangles;

    int reference_shadowed = 0, texel_shadowed = 0, ambiguous = 0, compared = 0;
    int texel_wrong = 0, gl_wrong = 0, renderers_disagree = 0;
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const std::size_t index = std::size_t(y) * std::size_t(width) + std::size_t(x);
        const PixelPoint& point = points[index];
        if (!point.covered) continue;
        texel_shadowed += texel_shadow[index] ? 1 : 0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = std::clamp(x + dx, 0, width - 1), ny = std::clamp(y + dy, 0, height - 1);
            if (texel_shadow[std::size_t(ny) * std::size_t(width) + std::size_t(nx)] != texel_shadow[index])
              texel_visibility_edge[index] = true;
          }
        // A shadow shows only where the light reaches the face.
        const double n_dot_l = glm::dot(point.normal, to_light(light, point.position));
        if (n_dot_l <= 0.0 || near_edge[index] || boundary[index]) continue;
        // The point's footprint: how far its map position and depth move to the next pixel.
        double footprint_cells = 0.0, footprint_depth = 0.0;
        const dvec3 here = project(map.matrix, point.position);
        for (const ivec2 step : {ivec2(1, 0), ivec2(0, 1), ivec2(-1, 0), ivec2(0, -1)}) {
          const int nx = x + step.x, ny = y + step.y;
          if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
          const PixelPoint& next = points[std::size_t(ny) * std::size_t(width) + std::size_t(nx)];
          if (!next.covered || glm::dot(next.normal, point.normal) < 0.9999) continue;  // another face
          const dvec3 there = project(map.matrix, next.position);
          footprint_cells = std::max({footprint_cells, std::fabs(there.x - here.x) * 0.5 * map.size,
                                      std::fabs(there.y - here.y) * 0.5 * map.size});
          footprint_depth = std::max(footprint_depth, std::fabs(there.z - here.z) * 0.5);
        }
        const Verdict verdict =
            reference_verdict(map, point.position, footprint_cells / 128.0 + 1e-3, 1e-4 + footprint_depth / 128.0);
        if (texel_shadow[index] != gl_shadow[index]) ++renderers_disagree;
        if (verdict.ambiguous) {
          ++ambiguous;
          ambiguous_any[index] = true;
          continue;
        }
        // Below n.l = 0.01 the light's diffuse term may be under the 1e-3 that shadowed_pixels sees.
        if (n_dot_l < 1e-2) continue;
        ++compared;
        reference_shadowed += verdict.shadowed ? 1 : 0;
        if (texel_shadow[index] != verdict.shadowed && texel_wrong++ < 5)
          ADD_FAILURE() << "texel's verdict at (" << x << ", " << y << ") is " << texel_shadow[index];
        if (gl_shadow[index] != verdict.shadowed && gl_wrong++ < 5)
          ADD_FAILURE() << "GL's verdict at (" << x << ", " << y << ") is " << gl_shadow[index];
      }
    }
    std::cout << "[ measured ] light " << light.name << ": " << covered << " covered pixels, " << compared
              << " compared with the reference, " << reference_shadowed << " in its shadow (texel shows "
              << texel_shadowed << "), " << ambiguous << " lit ones within rounding of a tie, " << renderers_disagree
              << " lit ones where GL and texel disagree\n";
    // The shadow is really there: not a test both renderers pass by drawing none.
    EXPECT_GT(reference_shadowed, covered / 20);
    EXPECT_GT(texel_shadowed, covered / 20);
    EXPECT_EQ(texel_wrong, 0);
    EXPECT_EQ(gl_wrong, 0);
    // Ties are a band about a pixel wide along the shadow's outline, and GL and texel can part
    // only there: 2 % of the covered pixels is several times that band here.
    EXPECT_LT(ambiguous, covered / 50);
    EXPECT_LE(renderers_disagree, ambiguous);
  }

  // Colors, away from silhouettes, from texel's shadow boundaries and from ties.
  const float tolerance = 1e-3f;
  int compared = 0, over = 0;
  float worst = 0.0f;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::size_t index = std::size_t(y) * std::size_t(width) + std::size_t(x);
      if (!points[index].covered || boundary[index] || near_edge[index] || texel_visibility_edge[index] ||
          ambiguous_any[index])
        continue;
      ++compared;
      float largest = 0.0f;
      for (int c = 0; c < 4; ++c) largest = std::max(largest, std::fabs(gl.at(x, y)[c] - ours.at(x, y)[c]));
      worst = std::max(worst, largest);
      if (largest > tolerance && over++ < 5)
        ADD_FAILURE() << "pixel (" << x << ", " << y << ") differs by " << largest << " (GL " << gl.at(x, y).r << ", "
                      << gl.at(x, y).g << ", " << gl.at(x, y).b << "; texel " << ours.at(x, y).r << ", "
                      << ours.at(x, y).g << ", " << ours.at(x, y).b << ")";
    }
  }
  std::cout << "[ measured ] shadowed scene " << width << "x" << height << ": " << compared
            << " pixels compared, worst difference " << worst << "\n";
  EXPECT_GT(compared, covered / 2);
  EXPECT_EQ(over, 0) << "pixels off by more than " << tolerance << " away from edges and shadow boundaries";
}

// Lights past what the GL shader takes are said to be drawn without shadows; lights it takes
// are not mentioned.
TEST(ShadowMaps, NotesNameOnlyTheShadowsGlCannotDraw) {
  TEXEL_REQUIRE_GL(renderer);
  Scene scene = shadow_scene();
  scene.width = 32;
  scene.height = 24;
  const GlFrame frame = renderer->render(scene);
  for (const std::string& note : frame.notes) EXPECT_EQ(note.find("shadow"), std::string::npos) << note;
  Light extra = scene.lights[0];
  extra.intensity = 0.0f;
  extra.shadow_map_size = 16;
  for (int index = 0; index < max_shader_shadow_maps; ++index) {
    extra.name = "extra" + std::to_string(index);
    scene.lights.push_back(extra);
  }
  const GlFrame crowded = renderer->render(scene);
  int without = 0;
  for (const std::string& note : crowded.notes)
    if (note.find("drawn without them") != std::string::npos) ++without;
  EXPECT_EQ(without, 2) << "2 + " << max_shader_shadow_maps << " casting lights, " << max_shader_shadow_maps
                        << " maps";
}

}  // namespace
}  // namespace texel::gl::testing
