#pragma once
// Rasterization of the triangles binned to one tile, with depth test, the fragment stage
// (lab 02's barycentrics, lab 01's uv, derivatives, the shader) and blending (internal to the
// pipeline).
#include <cstdint>
#include <vector>

#include "framework/pipeline/binning.hpp"
#include "framework/pipeline/fragment.hpp"
#include "framework/pipeline/pipeline.hpp"
#include "framework/pipeline/render_target.hpp"
#include "framework/pipeline/triangle_setup.hpp"
#include "labs/01_uv_mapping/uv_mapping.hpp"
#include "labs/02_perspective/perspective.hpp"

namespace texel::pipeline_detail {

// A draw call's state, resolved once per pass.
struct DrawState {
  const FragmentShader* shader = nullptr;  // nullptr (or a target without color): depth only
  BlendMode blend = BlendMode::Opaque;
  bool depth_test = true;
  bool depth_write = true;
  bool tangents = false;
  FragmentInputs inputs;  // what the shader reads (position and normal may be skipped)
};

// The lab bodies the fragment stage calls, chosen once per pass.
struct FragmentLabs {
  decltype(perspective::Functions::perspective_barycentrics) perspective_barycentrics;
  decltype(perspective::Functions::affine_barycentrics) affine_barycentrics;
  decltype(uv_mapping::Functions::interpolate_uv) interpolate_uv;
  bool any_student = false;  // check for placeholders around every fragment
};

struct RasterContext {
  RenderTarget* target = nullptr;
  const std::vector<const SetupTriangle*>* triangles = nullptr;  // in submission order
  const std::vector<DrawState>* draws = nullptr;
  FragmentLabs labs;
  InterpolationOptions interpolation;
  DerivativeMode derivatives = DerivativeMode::Analytic;
  bool clear = false;
  vec4 clear_color{0.0f};
  float clear_depth = 1.0f;
  bool store_depth = true;
};

struct TileCounters {
  std::uint64_t fragments_shaded = 0;
  std::uint64_t fragments_depth_rejected = 0;
  ShadingCounters shading;
};

// Clears the tile (if the pass clears) or loads it from the target, draws its bin in order, and
// stores the tile to the target.
void rasterize_tile(const RasterContext& context, const TileRect& tile, const std::vector<std::uint32_t>& bin,
                    TileCounters& counters);

}  // namespace texel::pipeline_detail
