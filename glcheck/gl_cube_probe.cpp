#include "glcheck/gl_cube_probe.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <algorithm>
#include <stdexcept>

#include "framework/texture/cube_sampling.hpp"
#include "glcheck/egl_context.hpp"
#include "glcheck/gl_renderer.hpp"

namespace texel::gl {

namespace {

// One triangle covering the viewport, from gl_VertexID alone.
const char* vertex_source = R"(#version 450 core
void main() {
  vec2 corner = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
  gl_Position = vec4(corner, 0.0, 1.0);
}
)";

// Level 0 explicitly: no derivatives, and the cube has no other level.
const char* fragment_source = R"(#version 450 core
layout(binding = 0) uniform sampler2D directions;
layout(binding = 1) uniform samplerCube cube;
layout(location = 0) out vec4 color;
void main() {
  vec3 direction = texelFetch(directions, ivec2(gl_FragCoord.xy), 0).xyz;
  color = textureLod(cube, direction, 0.0);
}
)";

void check(const char* step) {
  const GLenum error = glGetError();
  if (error == GL_NO_ERROR) return;
  while (glGetError() != GL_NO_ERROR) {
  }
  throw std::runtime_error(std::string("OpenGL error 0x") + std::to_string(unsigned(error)) + " after " + step);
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
    throw std::runtime_error(std::string("cube probe shader does not compile: ") + log);
  }
  return shader;
}

}  // namespace

GlCubePanorama::GlCubePanorama(const EglContext& context, const TextureCube& cube, const std::vector<vec3>& directions,
                               int width, int height)
    : context_(context), width_(width), height_(height) {
  if (!cube_is_complete(cube)) throw std::invalid_argument("GlCubePanorama: the cube is not complete");
  if (width < 1 || height < 1 || directions.size() != std::size_t(width) * std::size_t(height))
    throw std::invalid_argument("GlCubePanorama: " + std::to_string(directions.size()) + " directions for " +
                                std::to_string(width) + "x" + std::to_string(height));
  context_.make_current();
  const GLuint vertex = compile(GL_VERTEX_SHADER, vertex_source);
  GLuint fragment = 0;
  try {
    fragment = compile(GL_FRAGMENT_SHADER, fragment_source);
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
  if (ok != GL_TRUE) throw std::runtime_error("cube probe program does not link");
  GLuint vertex_array = 0;
  glGenVertexArrays(1, &vertex_array);
  vertex_array_ = vertex_array;
  GLuint textures[3] = {};
  glGenTextures(3, textures);
  std::copy(textures, textures + 3, textures_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);

  std::vector<vec4> packed(directions.size());
  for (std::size_t k = 0; k < directions.size(); ++k) packed[k] = vec4(directions[k], 0.0f);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, packed.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);

  const int n = cube.faces[0].width;
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_CUBE_MAP, textures[1]);
  for (int f = 0; f < 6; ++f)
    glTexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), 0, GL_RGBA32F, n, n, 0, GL_RGBA, GL_FLOAT,
                 cube.faces[f].texels.data());
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_BASE_LEVEL, 0);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, 0);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    glTexParameteri(GL_TEXTURE_CUBE_MAP, wrap, GL_CLAMP_TO_EDGE);
  check("uploading the cube");

  glActiveTexture(GL_TEXTURE2);
  glBindTexture(GL_TEXTURE_2D, textures[2]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  glBindTexture(GL_TEXTURE_2D, 0);  // the target is never sampled
  GLuint framebuffer = 0;
  glGenFramebuffers(1, &framebuffer);
  framebuffer_ = framebuffer;
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, textures[2], 0);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("cube probe: the RGBA32F framebuffer is not complete");
  check("cube probe setup");
}

GlCubePanorama::~GlCubePanorama() {
  try {
    context_.make_current();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    const GLuint framebuffer = framebuffer_, vertex_array = vertex_array_;
    const GLuint textures[3] = {textures_[0], textures_[1], textures_[2]};
    glDeleteFramebuffers(1, &framebuffer);
    glDeleteTextures(3, textures);
    glDeleteVertexArrays(1, &vertex_array);
    glDeleteProgram(program_);
    glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
  } catch (const GlUnavailable&) {
    // The context goes with its objects.
  }
}

void GlCubePanorama::prepare(const GlCubeProbeOptions& options) {
  context_.make_current();
  const GLint filter = options.filter == Filter::Nearest ? GL_NEAREST : GL_LINEAR;
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, textures_[0]);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_CUBE_MAP, textures_[1]);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, filter);
  if (options.seamless)
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
  else
    glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, width_, height_);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glUseProgram(program_);
  glBindVertexArray(vertex_array_);
  check("choosing the cube's sampler state");
}

void GlCubePanorama::draw() {
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glFinish();
}

std::vector<vec4> GlCubePanorama::read() {
  context_.make_current();
  std::vector<vec4> pixels(std::size_t(width_) * std::size_t(height_));
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, pixels.data());
  check("reading the cube probe back");
  return pixels;
}

GlCubeProbe::GlCubeProbe() : context_(std::make_unique<EglContext>(EglContextOptions{})) {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  description_ = std::string(renderer ? renderer : "?") + ", " + (version ? version : "?");
}

GlCubeProbe::~GlCubeProbe() = default;

std::vector<vec4> GlCubeProbe::sample(const TextureCube& cube, const std::vector<vec3>& directions,
                                      const GlCubeProbeOptions& options) {
  if (!cube_is_complete(cube)) throw std::invalid_argument("GlCubeProbe::sample: the cube is not complete");
  if (directions.empty()) return {};
  // Rows of 256; the last one padded with +z.
  const int width = 256;
  const int height = int((directions.size() + std::size_t(width) - 1) / std::size_t(width));
  std::vector<vec3> padded(std::size_t(width) * std::size_t(height), vec3(0.0f, 0.0f, 1.0f));
  std::copy(directions.begin(), directions.end(), padded.begin());
  GlCubePanorama panorama(*context_, cube, padded, width, height);
  panorama.prepare(options);
  panorama.draw();
  std::vector<vec4> pixels = panorama.read();
  pixels.resize(directions.size());
  return pixels;
}

std::unique_ptr<GlCubeProbe> try_make_cube_probe(std::string* why_not) {
  try {
    return std::make_unique<GlCubeProbe>();
  } catch (const std::exception& error) {
    if (why_not != nullptr) *why_not = error.what();
    return nullptr;
  }
}

}  // namespace texel::gl
