#pragma once
// Samples a cube map with OpenGL, to cross-check texel's cube lookup
// (framework/texture/cube_sampling.hpp). One fragment per direction: the directions go in an
// RGBA32F texture of width x height, a full-screen triangle's fragment shader reads its own and
// writes textureLod(cube, d, 0) to an RGBA32F target of the same size, which is read back (row y
// of the directions is row y of the result). The cube is uploaded as RGBA32F, face f from
// faces[f].texels in storage order (row j = 0 first, so GL's t = 0 is row 0), base level only.
#include <memory>
#include <string>
#include <vector>

#include "framework/core/types.hpp"
#include "framework/texture/sampler.hpp"
#include "framework/texture/texture.hpp"

namespace texel::gl {

class EglContext;

struct GlCubeProbeOptions {
  Filter filter = Filter::Linear;  // both GL_TEXTURE_MIN_FILTER and GL_TEXTURE_MAG_FILTER
  bool seamless = true;            // GL_TEXTURE_CUBE_MAP_SEAMLESS; off, the faces clamp to edge
};

// The GL objects of one cube and one image of directions, made once in `context` (which must
// outlive this), drawn as often as wanted: the bench times draw(), the probe draws once.
class GlCubePanorama {
 public:
  // The cube must be complete (cube_is_complete); directions.size() == width * height.
  // Throws std::invalid_argument on bad sizes, std::runtime_error on a GL error.
  GlCubePanorama(const EglContext& context, const TextureCube& cube, const std::vector<vec3>& directions, int width,
                 int height);
  ~GlCubePanorama();
  GlCubePanorama(const GlCubePanorama&) = delete;
  GlCubePanorama& operator=(const GlCubePanorama&) = delete;

  // The filter and seamless state, and everything else a draw needs bound.
  void prepare(const GlCubeProbeOptions& options);
  // One draw of the whole image, finished (glFinish). Call prepare first.
  void draw();
  // The target, row-major in the directions' order.
  std::vector<vec4> read();

 private:
  const EglContext& context_;
  int width_ = 0;
  int height_ = 0;
  unsigned program_ = 0;
  unsigned vertex_array_ = 0;
  unsigned textures_[3] = {};  // directions, cube, target
  unsigned framebuffer_ = 0;
};

// A probe with its own EGL context, for lists of directions.
class GlCubeProbe {
 public:
  // Makes its own EGL display connection and GL 4.5 core context. Throws GlUnavailable.
  GlCubeProbe();
  ~GlCubeProbe();
  GlCubeProbe(const GlCubeProbe&) = delete;
  GlCubeProbe& operator=(const GlCubeProbe&) = delete;

  // GL_RENDERER and GL_VERSION.
  const std::string& description() const { return description_; }

  // texture(cube, direction) for each direction, as GL computes it. The cube must be complete
  // (cube_is_complete). Throws std::runtime_error on a GL error.
  std::vector<vec4> sample(const TextureCube& cube, const std::vector<vec3>& directions,
                           const GlCubeProbeOptions& options = {});

 private:
  std::unique_ptr<EglContext> context_;
  std::string description_;
};

// Tries to make a probe; on failure returns null and puts the reason in `why_not`.
std::unique_ptr<GlCubeProbe> try_make_cube_probe(std::string* why_not);

}  // namespace texel::gl
