// Seeded random scenes: random cameras (field of view 5..150 degrees, near 1e-4..1), meshes
// (planes with uv far from the origin, spheres, cubes, tori, quads; random rotations, scales
// from 1/100 to 100 per axis, mirrored transforms), textures of odd sizes down to 1 x 1,
// samplers (every filter, mip mode and wrap, anisotropy 1..16, bias, lod clamps), materials,
// blend and cull modes, derivative and interpolation modes. For each scene and each of the
// color, uv and level-of-detail outputs:
//   - no pixel may be NaN or infinite (no finite input may produce either);
//   - the student path running the reference bodies (every lab's table entry points at a copy
//     of the reference body, tests/stress/reference_as_student.cpp) must give the same bits as
//     the reference path (which inlines the reference bodies): the choice of path costs time,
//     never a different image;
//   - one thread and all threads give the same bits (run_pass promises it).
#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "tests/stress/stress_support.hpp"

namespace texel::stress {
namespace {

struct RandomSource {
  std::mt19937 engine;
  explicit RandomSource(std::uint32_t seed) : engine(seed) {}
  float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(engine); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine); }
  float log_uniform(float lo, float hi) { return std::exp2(uniform(std::log2(lo), std::log2(hi))); }
  vec3 in_box(float half) { return vec3(uniform(-half, half), uniform(-half, half), uniform(-half, half)); }
};

Sampler random_sampler(RandomSource& r) {
  const Wrap wraps[] = {Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::ClampToBorder};
  Sampler s;
  s.mag_filter = r.integer(0, 1) ? Filter::Linear : Filter::Nearest;
  s.min_filter = r.integer(0, 1) ? Filter::Linear : Filter::Nearest;
  s.mip_mode = MipMode(r.integer(0, 2));
  s.wrap.u = wraps[r.integer(0, 3)];
  s.wrap.v = wraps[r.integer(0, 3)];
  s.wrap.border_color = vec4(r.uniform(0, 1), r.uniform(0, 1), r.uniform(0, 1), r.uniform(0, 1));
  const float anisotropies[] = {1.0f, 1.0f, 2.0f, 4.0f, 8.0f, 16.0f};
  s.max_anisotropy = anisotropies[r.integer(0, 5)];
  if (r.integer(0, 3) == 0) s.lod_bias = r.uniform(-4.0f, 4.0f);
  if (r.integer(0, 4) == 0) s.min_lod = r.uniform(-1.0f, 3.0f);
  if (r.integer(0, 4) == 0) s.max_lod = r.uniform(0.0f, 8.0f);
  return s;
}

Mesh random_mesh(RandomSource& r) {
  switch (r.integer(0, 4)) {
    case 0: {
      Mesh plane = make_plane(r.log_uniform(0.5f, 200.0f), r.log_uniform(0.25f, 64.0f), r.integer(1, 6));
      const float offset = r.integer(0, 1) ? std::ldexp(1.0f, r.integer(0, 20)) : 0.0f;
      for (vec2& uv : plane.uvs) uv += vec2(offset, -offset);
      return plane;
    }
    case 1: return make_uv_sphere(r.log_uniform(0.1f, 3.0f), r.integer(3, 64), r.integer(2, 32));
    case 2: return make_cube();
    case 3: return make_torus(r.uniform(0.5f, 2.0f), r.uniform(0.05f, 0.5f), r.integer(3, 48), r.integer(3, 24));
    default: return make_quad();
  }
}

Scene random_scene(std::uint32_t seed) {
  RandomSource r(seed);
  Scene scene;
  scene.width = r.integer(1, 4) == 1 ? r.integer(1, 40) : r.integer(96, 176);
  scene.height = r.integer(1, 4) == 1 ? r.integer(1, 40) : r.integer(64, 128);
  scene.color_conversion = r.integer(0, 1) == 0;
  scene.background = vec4(r.uniform(0, 1), r.uniform(0, 1), r.uniform(0, 1), 1.0f);
  Camera& camera = scene.camera;
  camera.eye = r.in_box(6.0f);
  camera.target = r.in_box(1.0f);
  if (glm::length(camera.target - camera.eye) < 1e-3f) camera.target = camera.eye + vec3(0.0f, 0.0f, -1.0f);
  camera.up = r.integer(0, 3) == 0 ? glm::normalize(r.in_box(1.0f) + vec3(0.0f, 1e-3f, 0.0f)) : vec3(0, 1, 0);
  camera.fov_y_degrees = r.uniform(5.0f, 150.0f);
  camera.near = r.log_uniform(1e-4f, 1.0f);
  camera.far = camera.near * r.log_uniform(10.0f, 1e5f);

  const int textures = r.integer(1, 3);
  for (int t = 0; t < textures; ++t) {
    const int w = r.integer(0, 5) == 0 ? 1 : r.integer(1, 300), h = r.integer(0, 5) == 0 ? 1 : r.integer(1, 300);
    TextureLevel level = r.integer(0, 1)
                             ? make_checker(w, h, r.integer(1, 16), r.integer(1, 16), vec4(1.0f), vec4(0, 0, 0, 1))
                             : make_noise(w, h, r.integer(1, 8), r.integer(1, 4), std::uint32_t(r.integer(0, 1000)),
                                          vec4(0.1f, 0.2f, 0.9f, 1.0f), vec4(1.0f, 0.8f, 0.0f, 0.5f));
    std::string name = "texture ";
    name += std::to_string(t);
    scene.textures.push_back(std::make_shared<Texture2D>(name, std::move(level)));
  }
  scene.samplers.clear();
  const int samplers = r.integer(1, 3);
  for (int s = 0; s < samplers; ++s) scene.samplers.push_back(random_sampler(r));

  scene.materials.clear();
  const int materials = r.integer(1, 3);
  for (int m = 0; m < materials; ++m) {
    Material material;
    material.model = r.integer(0, 1) ? MaterialModel::BlinnPhong : MaterialModel::Unlit;
    material.base_color = vec4(r.uniform(0.2f, 1), r.uniform(0.2f, 1), r.uniform(0.2f, 1), r.uniform(0.3f, 1));
    material.base_texture = {r.integer(-1, textures - 1), r.integer(0, samplers - 1)};
    if (r.integer(0, 2) == 0) material.normal_texture = {r.integer(0, textures - 1), r.integer(0, samplers - 1)};
    if (r.integer(0, 2) == 0) material.specular_texture = {r.integer(0, textures - 1), r.integer(0, samplers - 1)};
    material.specular_color = vec3(r.uniform(0, 1));
    material.shininess = r.log_uniform(1.0f, 512.0f);
    material.cull = CullMode(r.integer(0, 2));
    material.blend = BlendMode(r.integer(0, 2));
    scene.materials.push_back(material);
  }
  const int lights = r.integer(0, 2);
  for (int l = 0; l < lights; ++l) {
    Light light;
    light.type = r.integer(0, 1) ? LightType::Point : LightType::Directional;
    light.direction = glm::normalize(r.in_box(1.0f) + vec3(0.0f, -1e-3f, 0.0f));
    light.position = r.in_box(5.0f);
    light.intensity = r.uniform(0.1f, 3.0f);
    light.casts_shadows = r.integer(0, 3) == 0;
    light.shadow_map_size = r.integer(1, 256);
    scene.lights.push_back(light);
  }
  const int objects = r.integer(1, 4);
  for (int o = 0; o < objects; ++o) {
    mat4 transform(1.0f);
    transform = glm::translate(transform, r.in_box(2.0f));
    transform = glm::rotate(transform, r.uniform(0.0f, 6.2831853f), glm::normalize(r.in_box(1.0f) + vec3(1e-3f)));
    vec3 scale(r.log_uniform(0.01f, 100.0f), r.log_uniform(0.01f, 100.0f), r.log_uniform(0.01f, 100.0f));
    if (r.integer(0, 4) == 0) scale = vec3(r.log_uniform(0.1f, 10.0f));  // uniform
    if (r.integer(0, 5) == 0) scale.x = -scale.x;                       // mirrored
    transform = glm::scale(transform, scale);
    add_object(scene, random_mesh(r), transform, r.integer(0, materials - 1));
  }
  return scene;
}

bool same_bits(const Image& a, const Image& b) {
  return a.pixels.size() == b.pixels.size() &&
         std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(vec4)) == 0;
}

// The first pixel whose bits differ, as "(x, y): a vs b".
std::string first_difference(const Image& a, const Image& b) {
  for (std::size_t i = 0; i < a.pixels.size() && i < b.pixels.size(); ++i) {
    if (std::memcmp(&a.pixels[i], &b.pixels[i], sizeof(vec4)) == 0) continue;
    char text[256];
    const vec4 p = a.pixels[i], q = b.pixels[i];
    std::snprintf(text, sizeof text, "(%d, %d): (%.9g, %.9g, %.9g, %.9g) vs (%.9g, %.9g, %.9g, %.9g)",
                  int(i % std::size_t(a.width)), int(i / std::size_t(a.width)), p.x, p.y, p.z, p.w, q.x, q.y, q.z, q.w);
    return text;
  }
  return "none";
}

std::string describe(const RenderOptions& options) {
  static const char* const modes[] = {"exact", "affine", "spans"};
  return std::string(options.pipeline.derivatives == DerivativeMode::Analytic ? "analytic" : "quad differences") +
         ", " + modes[int(options.pipeline.interpolation.mode)] + " " +
         std::to_string(options.pipeline.interpolation.span) + ", tile " + std::to_string(options.pipeline.tile_size);
}

int differing_pixels(const Image& a, const Image& b) {
  if (a.pixels.size() != b.pixels.size()) return -1;
  int count = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    count += std::memcmp(&a.pixels[i], &b.pixels[i], sizeof(vec4)) != 0 ? 1 : 0;
  return count;
}

constexpr int kScenes = 40;

TEST(RandomScenes, FiniteAndTheSameBitsOnEveryPath) {
  int non_finite_total = 0, path_mismatches = 0, thread_mismatches = 0, images = 0;
  for (std::uint32_t seed = 1; seed <= kScenes; ++seed) {
    const Scene scene = random_scene(seed);
    RandomSource r(seed * 7919u);
    RenderOptions options;
    options.pipeline.derivatives = r.integer(0, 1) ? DerivativeMode::QuadDifferences : DerivativeMode::Analytic;
    options.pipeline.interpolation.mode = perspective::InterpolationMode(r.integer(0, 2));
    options.pipeline.interpolation.span = r.integer(1, 64);
    options.pipeline.tile_size = r.integer(0, 1) ? 64 : r.integer(8, 128);
    LabSelection all_student;
    apply_lab_choice(all_student, "all=student");
    for (const FrameOutput output : {FrameOutput::Color, FrameOutput::Uv, FrameOutput::Lod}) {
      options.output = output;
      options.pipeline.threads = 0;
      options.pipeline.labs = LabSelection{};  // every lab on the reference (the inlined path)
      const Image reference = render_scene(scene, options).image;
      options.pipeline.labs = all_student;
      const Image student = render_scene(scene, options).image;
      options.pipeline.threads = 1;
      const Image one_thread = render_scene(scene, options).image;
      ++images;
      const int non_finite = count_non_finite(reference) + count_non_finite(student);
      non_finite_total += non_finite;
      EXPECT_EQ(non_finite, 0) << "seed " << seed << " output " << int(output);
      if (!same_bits(reference, student)) {
        ++path_mismatches;
        ADD_FAILURE() << "seed " << seed << " output " << int(output) << ": student path (reference bodies) differs "
                      << "from the reference path in " << differing_pixels(reference, student) << " pixels ("
                      << describe(options) << "); first " << first_difference(reference, student);
      }
      if (!same_bits(student, one_thread)) {
        ++thread_mismatches;
        ADD_FAILURE() << "seed " << seed << " output " << int(output) << ": one thread differs from all threads in "
                      << differing_pixels(student, one_thread) << " pixels (" << describe(options) << "); first "
                      << first_difference(student, one_thread);
      }
    }
  }
  std::printf("stress info  | random scenes: %d scenes, %d images per path\n", kScenes, images);
  report_worst("random scenes: NaN/Inf pixels", non_finite_total, 0, "pixels");
  report_worst("random scenes: student path != reference path", path_mismatches, 0, "images");
  report_worst("random scenes: 1 thread != all threads", thread_mismatches, 0, "images");
}

}  // namespace
}  // namespace texel::stress
