// run_pass: the pipeline's stages in order. Per draw: vertex stage, primitive assembly (with the
// periodic uv shift), clipping and triangle setup, in parallel over triangles with the results
// kept in submission order; then binning to tiles and tiled rasterization in parallel.
#include "framework/pipeline/pipeline.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "framework/pipeline/binning.hpp"
#include "framework/pipeline/clipping.hpp"
#include "framework/pipeline/rasterizer.hpp"
#include "framework/pipeline/triangle_setup.hpp"
#include "framework/pipeline/vertex_stage.hpp"

namespace texel {
namespace {

using namespace pipeline_detail;

// Counts of one thread's share of primitive assembly.
struct AssemblyCounters {
  std::uint64_t clipped = 0;
  std::uint64_t culled = 0;
};

// On an axis whose wrap is periodic with period 1 (or 2, mirrored), subtracting an even integer
// changes no texel; choosing 2 floor(min / 2) brings the triangle near the origin, where float
// uv keeps its precision (uv near 2^14 has only 2^-9 of resolution otherwise).
void shift_periodic(ClipVertex& a, ClipVertex& b, ClipVertex& c, int axis) {
  const double smallest = std::min({double(a.uv[axis]), double(b.uv[axis]), double(c.uv[axis])});
  if (!std::isfinite(smallest)) return;
  const double shift = 2.0 * std::floor(smallest / 2.0);
  if (shift == 0.0) return;
  for (ClipVertex* v : {&a, &b, &c}) v->uv[axis] = float(double(v->uv[axis]) - shift);
}

void assemble_draw(const DrawCall& draw, std::uint32_t draw_index, const std::vector<ClipVertex>& vertices,
                   const std::vector<std::uint8_t>& valid, const GuardBand& guard, const SetupParameters& base,
                   int threads, std::vector<std::vector<SetupTriangle>>& per_thread,
                   std::vector<AssemblyCounters>& counters) {
  const Mesh& mesh = *draw.mesh;
  const std::int64_t triangle_count = std::int64_t(mesh.triangle_count());
  const std::size_t vertex_count = vertices.size();
  SetupParameters params = base;
  params.cull = draw.cull;
  params.depth_bias_slope = draw.depth_bias_slope;
  params.depth_bias_constant = draw.depth_bias_constant;
  params.draw = draw_index;

  // schedule(static) gives each thread one contiguous block, in thread order: concatenating the
  // per-thread lists afterwards restores submission order exactly.
#pragma omp parallel num_threads(threads) if (triangle_count > 512)
  {
    const std::size_t thread = std::size_t(omp_get_thread_num());
    std::vector<SetupTriangle>& out = per_thread[thread];
    // Most triangles make one setup: reserving this thread's share avoids regrowing (and
    // copying) a list of large records.
    const std::size_t share = std::size_t(triangle_count) / std::size_t(omp_get_num_threads()) + 16;
    if (out.capacity() < out.size() + share) out.reserve(out.size() + share);
    AssemblyCounters local;
    ClippedPolygon polygon;
#pragma omp for schedule(static)
    for (std::int64_t t = 0; t < triangle_count; ++t) {
      const std::uint32_t i0 = mesh.indices[std::size_t(3 * t)];
      const std::uint32_t i1 = mesh.indices[std::size_t(3 * t + 1)];
      const std::uint32_t i2 = mesh.indices[std::size_t(3 * t + 2)];
      if (i0 >= vertex_count || i1 >= vertex_count || i2 >= vertex_count || !valid[i0] || !valid[i1] || !valid[i2]) {
        ++local.culled;
        continue;
      }
      ClipVertex a = vertices[i0];
      ClipVertex b = vertices[i1];
      ClipVertex c = vertices[i2];
      if (draw.periodic_u) shift_periodic(a, b, c, 0);
      if (draw.periodic_v) shift_periodic(a, b, c, 1);

      const ClipOutcome outcome = clip_triangle(a, b, c, guard, polygon);
      if (outcome == ClipOutcome::Outside) {
        ++local.culled;
        continue;
      }
      if (outcome == ClipOutcome::Clipped) ++local.clipped;
      bool any_ready = false;
      for (int k = 1; k + 1 < polygon.count; ++k) {
        // Set up in place (the records are large); a rejected one is taken back.
        SetupTriangle& setup = out.emplace_back();
        if (setup_triangle(polygon.vertices[0], polygon.vertices[std::size_t(k)], polygon.vertices[std::size_t(k + 1)],
                           params, setup) == SetupOutcome::Ready) {
          any_ready = true;
        } else {
          out.pop_back();
        }
      }
      if (!any_ready) ++local.culled;
    }
    counters[thread].clipped += local.clipped;
    counters[thread].culled += local.culled;
  }
}

void check_target(const RenderTarget& target) {
  const std::size_t pixels = std::size_t(std::max(target.width, 0)) * std::size_t(std::max(target.height, 0));
  if ((target.has_color() && target.color.size() != pixels) || (target.has_depth() && target.depth.size() != pixels)) {
    throw std::invalid_argument("run_pass: the render target's buffers do not match its size");
  }
  if (target.width > kMaxViewportSize || target.height > kMaxViewportSize) {
    throw std::invalid_argument("run_pass: render targets are limited to " + std::to_string(kMaxViewportSize) +
                                " pixels a side");
  }
}

FragmentLabs choose_labs(const LabSelection& selection) {
  FragmentLabs labs;
  // Each step's body as the selection says (the reference's are the plain functions).
  const perspective::Functions& perspective_functions = perspective::functions(selection);
  labs.perspective_barycentrics = perspective_functions.perspective_barycentrics;
  labs.affine_barycentrics = perspective_functions.affine_barycentrics;
  labs.interpolate_uv = uv_mapping::functions(selection).interpolate_uv;
  labs.any_student = selection.any_student();
  return labs;
}

// Buffers that keep their capacity from one pass to the next (per calling thread), so a steady
// stream of frames allocates and page-faults nothing.
struct PassScratch {
  std::vector<std::vector<SetupTriangle>> per_thread;  // setups, by the thread that made them
  std::vector<AssemblyCounters> assembly;
  std::vector<ClipVertex> vertices;
  std::vector<std::uint8_t> valid;
  std::vector<const SetupTriangle*> ordered;  // all setups in submission order
  std::vector<std::vector<std::uint32_t>> bins;
  std::vector<TileCounters> tile_counters;
};

}  // namespace

PassStats run_pass(RenderTarget& target, const PassDesc& desc, const PipelineOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  check_target(target);
  PassStats stats;
  stats.name = desc.name;
  const int threads = options.threads > 0 ? options.threads : std::max(1, omp_get_max_threads());
  const int width = target.width;
  const int height = target.height;
  thread_local PassScratch scratch;
  const std::size_t thread_slots = static_cast<std::size_t>(threads);
  if (scratch.per_thread.size() < thread_slots) scratch.per_thread.resize(thread_slots);
  for (auto& list : scratch.per_thread) list.clear();
  scratch.assembly.assign(thread_slots, AssemblyCounters{});
  scratch.ordered.clear();

  // Vertex stage and primitive assembly, draw by draw. Draw d's setups are, in order, the
  // slices [begin, end) that it appended to each thread's list.
  std::vector<DrawState> draws(desc.draws.size());
  struct Slice {
    std::size_t thread, begin, end;
  };
  std::vector<Slice> slices;
  if (width > 0 && height > 0) {
    const GuardBand guard = guard_band_for(width, height);
    SetupParameters base;
    base.width = width;
    base.height = height;
    base.guard = guard;
    std::vector<std::size_t> begins(thread_slots);
    for (std::size_t d = 0; d < desc.draws.size(); ++d) {
      const DrawCall& draw = desc.draws[d];
      draws[d] = DrawState{draw.shader, draw.blend, draw.depth_test, draw.depth_write, draw.needs_tangents,
                           draw.shader != nullptr ? draw.shader->inputs() : FragmentInputs{}};
      if (draw.mesh == nullptr) continue;
      stats.triangles_in += draw.mesh->triangle_count();
      const VertexTransform transform =
          make_vertex_transform(draw.model, desc.view, desc.projection, draw.needs_tangents);
      transform_vertices(*draw.mesh, transform, scratch.vertices, scratch.valid, threads);
      for (std::size_t t = 0; t < thread_slots; ++t) begins[t] = scratch.per_thread[t].size();
      assemble_draw(draw, std::uint32_t(d), scratch.vertices, scratch.valid, guard, base, threads, scratch.per_thread,
                    scratch.assembly);
      for (std::size_t t = 0; t < thread_slots; ++t) {
        if (scratch.per_thread[t].size() > begins[t]) slices.push_back({t, begins[t], scratch.per_thread[t].size()});
      }
    }
  }
  // Every list is complete, so pointers into them are stable now.
  for (const Slice& slice : slices) {
    for (std::size_t i = slice.begin; i < slice.end; ++i)
      scratch.ordered.push_back(&scratch.per_thread[slice.thread][i]);
  }
  for (const AssemblyCounters& counters : scratch.assembly) {
    stats.triangles_clipped += counters.clipped;
    stats.triangles_culled += counters.culled;
  }
  stats.triangles_rasterized = scratch.ordered.size();

  if (width > 0 && height > 0 && (desc.clear || !scratch.ordered.empty())) {
    const TileGrid grid = make_tile_grid(width, height, options.tile_size);
    bin_triangles(scratch.ordered, grid, scratch.bins);

    RasterContext context;
    context.target = &target;
    context.triangles = &scratch.ordered;
    context.draws = &draws;
    context.labs = choose_labs(options.labs);
    context.interpolation = options.interpolation;
    context.derivatives = options.derivatives;
    context.clear = desc.clear;
    context.clear_color = desc.clear_color;
    context.clear_depth = desc.clear_depth;
    context.store_depth = desc.store_depth;

    scratch.tile_counters.assign(thread_slots, TileCounters{});
    const int tile_count = grid.tile_count();
    const auto& bins = scratch.bins;
    auto& tile_counters = scratch.tile_counters;
#pragma omp parallel num_threads(threads)
    {
      TileCounters local;  // one per thread, merged once: no false sharing in the pixel loops
#pragma omp for schedule(dynamic, 1)
      for (int t = 0; t < tile_count; ++t) rasterize_tile(context, grid.tile(t), bins[std::size_t(t)], local);
      tile_counters[std::size_t(omp_get_thread_num())] = local;
    }
    for (const TileCounters& counters : tile_counters) {
      stats.fragments_shaded += counters.fragments_shaded;
      stats.fragments_depth_rejected += counters.fragments_depth_rejected;
      stats.shading += counters.shading;
    }
  }

  stats.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

}  // namespace texel
