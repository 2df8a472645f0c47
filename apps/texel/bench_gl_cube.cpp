#include "apps/texel/bench_gl_cube.hpp"

#ifdef TEXEL_BENCH_HAVE_GL

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "framework/texture/cube_sampling.hpp"
#include "glcheck/egl_context.hpp"
#include "glcheck/gl_renderer.hpp"
#include "glcheck/image_difference.hpp"

namespace texel::app {

namespace {

// A full-screen triangle from gl_VertexID alone.
const char* kVertexSource = R"(#version 450 core
void main() {
  vec2 corner = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
  gl_Position = vec4(corner, 0.0, 1.0);
}
)";

// Level 0 explicitly: the cube has no other level, and no derivatives are wanted.
const char* kFragmentSource = R"(#version 450 core
layout(binding = 0) uniform sampler2D directions;
layout(binding = 1) uniform samplerCube cube;
layout(location = 0) out vec4 color;
void main() {
  vec3 direction = texelFetch(directions, ivec2(gl_FragCoord.xy), 0).xyz;
  color = textureLod(cube, direction, 0.0);
}
)";

void check_gl(const char* step) {
  const GLenum error = glGetError();
  if (error == GL_NO_ERROR) return;
  while (glGetError() != GL_NO_ERROR) {
  }
  throw std::runtime_error(std::string("cube panorama: OpenGL error 0x") + std::to_string(unsigned(error)) +
                           " after " + step);
}

GLuint compile(GLenum stage, const char* source) {
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    throw std::runtime_error(std::string("cube panorama: shader does not compile: ") + log);
  }
  return shader;
}

// The GL side: the program, the cube, the directions and the target, made once; one draw per
// frame. Owns its EGL context (glcheck's), so it can run beside a GlRenderer.
class GlPanorama {
 public:
  GlPanorama(const TextureCube& cube, const std::vector<vec3>& directions, int width, int height, int threads)
      : context_(gl::EglContextOptions{threads, false}), width_(width), height_(height) {
    const GLuint vertex = compile(GL_VERTEX_SHADER, kVertexSource);
    GLuint fragment = 0;
    try {
      fragment = compile(GL_FRAGMENT_SHADER, kFragmentSource);
    } catch (...) {
      glDeleteShader(vertex);
      throw;
    }
    program_ = glCreateProgram();
    glAttachShader(program_, vertex);
    glAttachShader(program_, fragment);
    glLinkProgram(program_);
    glDeleteShader(vertex);
    glDeleteShader(fragment);
    GLint ok = GL_FALSE;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) throw std::runtime_error("cube panorama: the program does not link");
    glGenVertexArrays(1, &vertex_array_);
    glGenTextures(3, textures_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);

    std::vector<vec4> packed(directions.size());
    for (std::size_t k = 0; k < directions.size(); ++k) packed[k] = vec4(directions[k], 0.0f);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, textures_[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, packed.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);

    // Face f from faces[f] in storage order: GL's t = 0 is row 0, as cube_sampling.hpp says.
    const int n = cube.faces[0].width;
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_CUBE_MAP, textures_[1]);
    for (int f = 0; f < 6; ++f)
      glTexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), 0, GL_RGBA32F, n, n, 0, GL_RGBA, GL_FLOAT,
                   cube.faces[f].texels.data());
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, 0);
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
      glTexParameteri(GL_TEXTURE_CUBE_MAP, wrap, GL_CLAMP_TO_EDGE);

    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, textures_[2]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    glBindTexture(GL_TEXTURE_2D, 0);  // the target is never sampled
    glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, textures_[2], 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("cube panorama: the RGBA32F framebuffer is not complete");
    check_gl("setting up");
  }

  ~GlPanorama() {
    try {
      context_.make_current();
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glDeleteFramebuffers(1, &framebuffer_);
      glDeleteTextures(3, textures_);
      glDeleteVertexArrays(1, &vertex_array_);
      glDeleteProgram(program_);
      glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    } catch (const gl::GlUnavailable&) {
      // The context goes with its objects.
    }
  }
  GlPanorama(const GlPanorama&) = delete;
  GlPanorama& operator=(const GlPanorama&) = delete;

  // Warm-up frames, then `repeat` timed ones into `times` (wall and CPU per frame); the image.
  Image draw(Filter filter, bool seamless, int warmup, int repeat, Timing& times) {
    context_.make_current();
    const GLint gl_filter = filter == Filter::Nearest ? GL_NEAREST : GL_LINEAR;
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_CUBE_MAP, textures_[1]);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, gl_filter);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, gl_filter);
    if (seamless)
      glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    else
      glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glViewport(0, 0, width_, height_);
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glUseProgram(program_);
    glBindVertexArray(vertex_array_);
    check_gl("choosing the sampler state");

    // As GlRenderer: the first draws compile llvmpipe's shader variant for this state.
    const auto draw = [] {
      glDrawArrays(GL_TRIANGLES, 0, 3);
      glFinish();
    };
    times = time_repeated(draw, repeat, std::max(0, warmup));
    check_gl("drawing the panorama");

    // Row y of the target is row y of the directions texture, so the read-back rows are in the
    // directions' order (top row first, as the Image wants): no flip.
    Image image(width_, height_);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, image.pixels.data());
    check_gl("reading the panorama back");
    return image;
  }

 private:
  gl::EglContext context_;
  int width_ = 0;
  int height_ = 0;
  GLuint program_ = 0;
  GLuint vertex_array_ = 0;
  GLuint textures_[3] = {};  // directions, cube, target
  GLuint framebuffer_ = 0;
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
