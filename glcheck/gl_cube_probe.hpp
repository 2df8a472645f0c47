#pragma once
// Samples a cube map with OpenGL at a list of directions, to cross-check texel's cube lookup
// (framework/texture/cube_sampling.hpp). One fragment per direction: the directions go in an
// RGBA32F texture, a fragment shader reads its own and writes textureLod(cube, d, 0) to an
// RGBA32F target, which is read back. The cube is uploaded as RGBA32F, face f from
// faces[f].texels in storage order (row j = 0 first, so GL's t = 0 is row 0), base level only.
// Internal to glcheck; it has its own EGL context (glcheck/egl_context.hpp).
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
  unsigned program_ = 0;
  unsigned vertex_array_ = 0;
  std::string description_;
};

// Tries to make a probe; on failure returns null and puts the reason in `why_not`.
std::unique_ptr<GlCubeProbe> try_make_cube_probe(std::string* why_not);

}  // namespace texel::gl
