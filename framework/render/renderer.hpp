#pragma once
// Renders a scene: plans the frame's passes from the scene (skipping what nothing visible
// needs), runs them, and reports what ran and what was skipped.
#include <string>
#include <vector>

#include "framework/image/image.hpp"
#include "framework/labs/lab_selection.hpp"
#include "framework/pipeline/pipeline.hpp"
#include "framework/scene/scene.hpp"

namespace texel {

// What the main pass writes: the shaded color, or one of the intermediate quantities (raw
// floats, for the viewer's buffer views and pixel inspector; a view maps them to colors).
enum class FrameOutput {
  Color,
  Uv,           // (u, v, 0, 1), uv as interpolated (before wrapping)
  Derivatives,  // (du/dx, dv/dx, du/dy, dv/dy) in uv units per pixel
  Lod,          // (rho, lambda, lower level + blend weight toward the upper, probes) of the base texture
  Normal,       // (nx, ny, nz, 1) world space, unit length
  Depth,        // (window depth, view distance, 0, 1)
};

struct RenderOptions {
  int width = 0;   // 0: the scene's
  int height = 0;  // 0: the scene's
  PipelineOptions pipeline;
  FrameOutput output = FrameOutput::Color;
};

struct SkippedPass {
  std::string name;
  std::string reason;
};

struct FrameStats {
  std::vector<PassStats> passes_ran;
  std::vector<SkippedPass> passes_skipped;
  std::vector<std::string> resources_built;    // e.g. "pyramid checker (10 levels)", "tangents plane"
  std::vector<std::string> resources_skipped;  // with the reason
  double milliseconds = 0.0;                   // the whole frame
};

struct Frame {
  Image image;  // linear color
  FrameStats stats;
};

Frame render_scene(const Scene& scene, const RenderOptions& options);

// The same, reusing the image buffer of an earlier frame (moved in): a stream of frames of one
// size then neither allocates nor zero-fills a color buffer per frame, as a GL application keeps
// its framebuffer. The result does not depend on what `previous` held.
Frame render_scene(const Scene& scene, const RenderOptions& options, Frame&& previous);

// The statistics as JSON text (the `texel render --stats` output).
std::string frame_stats_json(const FrameStats& stats, const Scene& scene, const RenderOptions& options);

}  // namespace texel
