#pragma once
// An independent OpenGL renderer of the project's scenes, for cross-checking the software
// rasterizer's images and speed. It draws through EGL without a window or a pbuffer (Mesa's
// surfaceless platform; llvmpipe on a machine without a GPU) into an offscreen framebuffer
// object, with the same camera matrices, culling, textures, pyramid levels, sampler state and
// shadow maps as texel::render_scene, and reads the result back into an Image (linear floats, top row first).
//
// Nothing under framework/ includes this: only glcheck/, its tool and its tests link GL.
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/image/image.hpp"
#include "framework/labs/lab_selection.hpp"
#include "framework/scene/scene.hpp"
#include "labs/02_perspective/perspective.hpp"

namespace texel::gl {

// Thrown when no EGL display or no OpenGL 4.5 core context can be had (no libEGL driver, no
// surfaceless platform, a driver without GL 4.5). Callers that only cross-check skip on it.
class GlUnavailable : public std::runtime_error {
 public:
  explicit GlUnavailable(const std::string& reason) : std::runtime_error(reason) {}
};

struct GlContextOptions {
  // llvmpipe's rasterizer threads (LP_NUM_THREADS). Read by Mesa when the display is
  // initialized, so it only takes effect for the first live renderer of the process;
  // 0 leaves the environment as it is (llvmpipe then uses every core).
  int threads = 0;
  // llvmpipe computes one level of detail per 2x2 quad by default; true asks for one per pixel
  // (GALLIVM_PERF=no_quad_lod). Mesa reads it once per process, at the first context.
  bool per_pixel_lod = false;
};

enum class ColorFormat { Rgba32F, Rgba8 };
// How texture levels are stored on the GL side. Rgba32F keeps texel's floats exactly; the 8-bit
// formats quantize them (Srgb8 encodes, and GL decodes before filtering) and are what most GL
// programs use: llvmpipe samples them on a faster path.
enum class TextureFormat { Rgba32F, Rgba8, Srgb8Alpha8 };
enum class DepthFormat { Depth24, Depth32F };
// Where the texture levels beyond the base come from.
enum class PyramidSource {
  Ours,         // Texture2D::ensure_pyramid with lab 03's downsample (both renderers filter the same levels)
  GlGenerated,  // glGenerateMipmap (the driver's own box filter)
};

struct GlRenderOptions {
  int width = 0;                                    // 0: the scene's
  int height = 0;                                   // 0: the scene's
  ColorFormat color_format = ColorFormat::Rgba32F;  // Rgba8 clamps and quantizes (no sRGB encode)
  DepthFormat depth_format = DepthFormat::Depth32F;
  TextureFormat texture_format = TextureFormat::Rgba32F;
  // Exact: perspective-correct varyings; Affine: `noperspective` varyings. AffineSpans has no
  // GL equivalent: it is drawn perspective-correct and a note says so.
  perspective::InterpolationMode interpolation = perspective::InterpolationMode::Exact;
  PyramidSource pyramids = PyramidSource::Ours;
  LabImpl downsample = LabImpl::Reference;  // whose downsample builds our pyramids
  // Timing: `timed_frames` frames are drawn after `warmup_frames` untimed ones (the first
  // draws compile llvmpipe's shader variants); 0 timed frames draws once, untimed.
  int timed_frames = 0;
  int warmup_frames = 3;
};

struct FrameTimes {
  // GL_TIME_ELAPSED around clear + draws, per frame. Caution on llvmpipe: it records the
  // query's start and end per tile in each rasterizer thread, overwriting them tile after
  // tile, so the result spans about the last tile each thread drew, not the frame.
  std::vector<double> gpu_milliseconds;
  std::vector<double> wall_milliseconds;  // steady clock around clear + draws + glFinish, per frame
  // CPU time of the whole process (every llvmpipe thread) over the same span: on a loaded
  // machine the wall clock also counts waiting for a core, this does not.
  std::vector<double> cpu_milliseconds;
  double median_gpu_milliseconds = 0.0;
  double median_wall_milliseconds = 0.0;
  double median_cpu_milliseconds = 0.0;
};

struct GlFrame {
  Image image;                     // linear color, top row first
  FrameTimes times;                // empty unless timed_frames > 0
  std::vector<std::string> notes;  // what was drawn differently from texel::render_scene, and why
};

class GlRenderer {
 public:
  // Makes the EGL display and a GL 4.5 core context. Throws GlUnavailable with the reason.
  explicit GlRenderer(const GlContextOptions& options = {});
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  // GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6".
  std::string description() const;
  // The llvmpipe thread count in force (LP_NUM_THREADS as read at creation), or -1 if unset.
  int threads() const;

  // Uploads the scene (meshes, textures, samplers), draws it, reads it back, and frees the
  // GPU objects again. Builds our pyramids on the scene's textures when a sampler mipmaps.
  // Throws std::runtime_error on a GL error (with the call that failed).
  GlFrame render(const Scene& scene, const GlRenderOptions& options = {});

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Tries to make a renderer; on failure returns null and puts the reason in `why_not`.
std::unique_ptr<GlRenderer> try_make_renderer(const GlContextOptions& options, std::string* why_not);

}  // namespace texel::gl
