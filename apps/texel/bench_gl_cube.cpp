#include "apps/texel/bench_gl_cube.hpp"

#ifdef TEXEL_BENCH_HAVE_GL

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "framework/texture/cube_sampling.hpp"
#include "glcheck/egl_context.hpp"
#include "glcheck/gl_cube_probe.hpp"
#include "glcheck/gl_renderer.hpp"
#include "glcheck/image_difference.hpp"

namespace texel::app {

namespace {

// The GL side: glcheck's cube panorama in a context of its own (LP_NUM_THREADS = threads), so
// it can run beside a GlRenderer; one draw per frame.
class GlPanorama {
 public:
  GlPanorama(const TextureCube& cube, const std::vector<vec3>& directions, int width, int height, int threads)
      : context_(gl::EglContextOptions{threads, false}),
        panorama_(context_, cube, directions, width, height),
        width_(width),
        height_(height) {}

  // Warm-up frames, then `repeat` timed ones into `times` (wall and CPU per frame); the image.
  Image draw(Filter filter, bool seamless, int warmup, int repeat, Timing& times) {
    panorama_.prepare({filter, seamless});
    // As GlRenderer: the first draws compile llvmpipe's shader variant for this state.
    times = time_repeated([this] { panorama_.draw(); }, repeat, std::max(0, warmup));
    Image image(width_, height_);
    image.pixels = panorama_.read();  // the directions' order: top row first, as the Image wants
    return image;
  }

 private:
  gl::EglContext context_;
  gl::GlCubePanorama panorama_;
  int width_ = 0;
  int height_ = 0;
};

// texel's side: one warm-up, then `repeat` timed passes over the rows (render_timed's scheme;
// the image is allocated once, as a frame's color buffer is).
Image texel_panorama(const TextureCube& cube, const std::vector<vec3>& directions, int width, int height,
                     const CubeSampleOptions& sampling, int threads, int repeat, Timing& times) {
  Image image(width, height);
  const int team = threads > 0 ? threads : std::max(1, omp_get_max_threads());
  const auto pass = [&] {
#pragma omp parallel for schedule(static) num_threads(team)
    for (int y = 0; y < height; ++y) {
      const std::size_t row = std::size_t(y) * std::size_t(width);
      for (int x = 0; x < width; ++x) image.pixels[row + std::size_t(x)] = sample_cube(cube, directions[row + std::size_t(x)], sampling);
    }
  };
  times = time_repeated(pass, repeat);
  return image;
}

}  // namespace

TextureCube make_bench_cube(int face_size) {
  if (face_size < 1) throw std::invalid_argument("make_bench_cube: face size " + std::to_string(face_size) + " < 1");
  // A color per face (so a wrong face is off by about 0.3 in some channel), a smooth wave that
  // linear filtering reproduces and nearest staircases, and a checker of 4-texel cells whose
  // edges the two filters draw differently.
  const vec3 face_color[6] = {{1, 0, 0}, {0, 1, 1}, {0, 1, 0}, {1, 0, 1}, {0, 0, 1}, {1, 1, 0}};
  TextureCube cube;
  cube.name = "bench_cube";
  const double two_pi = 2.0 * std::numbers::pi;
  for (int f = 0; f < 6; ++f) {
    TextureLevel& level = cube.faces[f];
    level = TextureLevel(face_size, face_size);
    for (int j = 0; j < face_size; ++j)
      for (int i = 0; i < face_size; ++i) {
        const double s = (i + 0.5) / face_size, t = (j + 0.5) / face_size;
        const double wave = 0.5 + 0.5 * std::sin(two_pi * s + f) * std::cos(std::numbers::pi * t);
        const double checker = ((i / 4 + j / 4) % 2) ? 0.3 : 0.0;
        const vec3 rgb = vec3(0.3f * face_color[f]) + vec3(float(0.4 * wave + checker));
        level.at(i, j) = vec4(rgb, 1.0f);
      }
  }
  return cube;
}

std::vector<vec3> panorama_directions(int width, int height) {
  if (width < 1 || height < 1)
    throw std::invalid_argument("panorama_directions: size " + std::to_string(width) + "x" + std::to_string(height));
  std::vector<vec3> directions(std::size_t(width) * std::size_t(height));
  const double pi = std::numbers::pi;
  for (int y = 0; y < height; ++y) {
    const double latitude = pi / 2.0 - pi * (y + 0.5) / height;
    for (int x = 0; x < width; ++x) {
      const double longitude = 2.0 * pi * (x + 0.5) / width - pi;
      directions[std::size_t(y) * std::size_t(width) + std::size_t(x)] =
          vec3(float(std::cos(latitude) * std::sin(longitude)), float(std::sin(latitude)),
               float(-std::cos(latitude) * std::cos(longitude)));
    }
  }
  return directions;
}

std::vector<CubeVsGlRow> measure_cube_vs_gl(const CubeVsGlOptions& options) {
  if (options.width < 1 || options.height < 1 || options.face_size < 1 || options.repeat < 1)
    throw std::invalid_argument("measure_cube_vs_gl: sizes and repeat must be at least 1");
  const TextureCube cube = make_bench_cube(options.face_size);
  const std::vector<vec3> directions = panorama_directions(options.width, options.height);
  GlPanorama gl_side(cube, directions, options.width, options.height, options.threads);

  struct Variant {
    const char* name;
    Filter filter;
    bool seamless;
  };
  const Variant variants[] = {{"nearest", Filter::Nearest, true},
                              {"nearest seamless off", Filter::Nearest, false},
                              {"linear", Filter::Linear, true},
                              {"linear seamless off", Filter::Linear, false}};
  std::vector<CubeVsGlRow> rows;
  for (const Variant& variant : variants) {
    CubeVsGlRow row;
    row.scene = "cube_panorama";
    row.lab = "environment";
    row.variant = variant.name;
    row.filter = variant.filter;
    row.seamless = variant.seamless;
    row.width = options.width;
    row.height = options.height;
    Timing gl_times, texel_times;
    Image gl_image = gl_side.draw(variant.filter, variant.seamless, options.warmup_frames, options.repeat, gl_times);
    Image texel_image = texel_panorama(cube, directions, options.width, options.height,
                                       {variant.filter, variant.seamless}, options.threads, options.repeat, texel_times);
    row.compared = true;
    row.gl_ms = gl_times.median_wall_ms();
    row.gl_cpu_ms = gl_times.median_cpu_ms();
    row.texel_ms = texel_times.median_wall_ms();
    row.texel_cpu_ms = texel_times.median_cpu_ms();
    // The panorama shows the cube's values as stored (no scene, no light): FLIP sees them as
    // displayed values, without the sRGB encoding a rendered frame gets.
    row.difference = image_error(gl_image, texel_image, false);
    row.pixels_over_tolerance = gl::compare_images(gl_image, texel_image, kGlColorTolerance).pixels_over_tolerance;
    if (options.keep_images) {
      row.gl_image = std::move(gl_image);
      row.texel_image = std::move(texel_image);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace texel::app

#endif  // TEXEL_BENCH_HAVE_GL
