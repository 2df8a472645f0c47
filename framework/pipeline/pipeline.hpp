#pragma once
// The rasterization pipeline, stage by stage, in this order:
// vertex -> homogeneous clipping (near and far; guard band for x, y) -> culling ->
// fixed-point triangle setup (8 sub-pixel bits, top-left rule) -> tiled rasterization on all
// cores -> depth test -> fragment stage -> blending -> render target.
#include <cstdint>
#include <string>
#include <vector>

#include "framework/core/types.hpp"
#include "framework/labs/lab_selection.hpp"
#include "framework/mesh/mesh.hpp"
#include "framework/pipeline/fragment.hpp"
#include "framework/pipeline/render_target.hpp"
#include "framework/scene/scene.hpp"
#include "labs/02_perspective/perspective.hpp"

namespace texel {

enum class DerivativeMode {
  Analytic,         // exact d uv / d x and d uv / d y of the perspective-correct uv at the pixel
  QuadDifferences,  // differences within 2x2 pixel quads, as GPUs do
};

struct DrawCall {
  const Mesh* mesh = nullptr;
  mat4 model{1.0f};
  const FragmentShader* shader = nullptr;  // nullptr: depth only
  CullMode cull = CullMode::Back;
  BlendMode blend = BlendMode::Opaque;
  bool depth_test = true;   // less-than
  bool depth_write = true;
  // The wrap on each uv axis is periodic (repeat or mirrored repeat) for every texture the
  // shader reads, so setup may subtract an even integer from a triangle's uvs on that axis
  // to keep float precision far from the origin.
  bool periodic_u = false;
  bool periodic_v = false;
  bool needs_tangents = false;  // interpolate mesh->tangents (must be present)
  // Depth bias as glPolygonOffset(factor, units) in window depth: slope * max|dz| + constant.
  float depth_bias_slope = 0.0f;
  float depth_bias_constant = 0.0f;
};

struct PassDesc {
  std::string name;
  mat4 view{1.0f};
  mat4 projection{1.0f};
  std::vector<DrawCall> draws;
  bool clear = true;
  vec4 clear_color{0.0f, 0.0f, 0.0f, 1.0f};
  float clear_depth = 1.0f;
  // false: nothing reads this pass's depth afterwards, so it is not stored: the target's depth
  // is left as it was (the pass still tests depth in its tile buffers), as with Vulkan's
  // storeOp DONT_CARE or GL's glInvalidateFramebuffer.
  bool store_depth = true;
};

struct PipelineOptions {
  int threads = 0;  // 0: all cores
  DerivativeMode derivatives = DerivativeMode::Analytic;
  InterpolationOptions interpolation;
  LabSelection labs;  // whose perspective_barycentrics and interpolate_uv run
  int tile_size = 64;  // pixels per tile side
};

struct PassStats {
  std::string name;
  std::uint64_t triangles_in = 0;         // submitted
  std::uint64_t triangles_clipped = 0;    // that crossed the near or far plane (or the guard band) and were clipped
  std::uint64_t triangles_culled = 0;     // back/front-face culled, zero-area, or entirely outside
  std::uint64_t triangles_rasterized = 0; // after clipping, set up and binned
  std::uint64_t fragments_shaded = 0;
  std::uint64_t fragments_depth_rejected = 0;
  ShadingCounters shading;
  double milliseconds = 0.0;
};

// Runs one pass into `target` (cleared first if desc.clear). Deterministic: the same inputs
// give the same bits for any thread count (tiles are independent and draws keep their order).
PassStats run_pass(RenderTarget& target, const PassDesc& desc, const PipelineOptions& options);

}  // namespace texel
