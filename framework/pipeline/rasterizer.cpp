// Tile rasterization: coverage by exact integer edge functions, early depth test, the fragment
// stage and blending. Two fragment stages compute the same bits: per fragment (any student body
// selected: the lab functions through the pass's pointers, a placeholder check around each
// fragment, one virtual shade() per fragment), and in runs of a row's pixels when every lab is
// the reference (SIMD kernels for depth and derivatives, one shade_batch() per run).
#include "framework/pipeline/rasterizer.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "framework/labs/placeholder.hpp"
#include "framework/pipeline/fragment_kernels.hpp"

namespace texel::pipeline_detail {
namespace {

float finite_channel(float c) {
  if (c != c) return 0.0f;
  return std::clamp(c, -std::numeric_limits<float>::max(), std::numeric_limits<float>::max());
}

[[gnu::noinline, gnu::cold]] vec4 finite_color_slow(vec4 c) {
  return vec4(finite_channel(c.x), finite_channel(c.y), finite_channel(c.z), finite_channel(c.w));
}

// Blends the shader's color into the target. Also the last line of defence for "no NaN or
// Inf in a target": a shader (a student's lab body, say) may still produce one.
#if defined(__SSE2__)
// The x86-64 ABI returns a vec4 in two registers; GCC stores both halves and reloads them as
// one 16-byte value, which stalls store forwarding (~15 cycles a pixel). Loading the halves
// separately forwards each from its own store.
[[gnu::always_inline]] inline void write_color(vec4& destination, const vec4& color, BlendMode mode) {
  __m128 source = _mm_loadh_pi(_mm_loadl_pi(_mm_setzero_ps(), reinterpret_cast<const __m64*>(&color.x)),
                               reinterpret_cast<const __m64*>(&color.z));
  __m128 sum = _mm_add_ps(source, _mm_movehl_ps(source, source));
  sum = _mm_add_ss(sum, _mm_shuffle_ps(sum, sum, 1));
  if (!std::isfinite(_mm_cvtss_f32(sum))) {
    const vec4 finite = finite_color_slow(color);
    source = _mm_loadu_ps(&finite.x);
  }
  float* target = &destination.x;
  if (mode == BlendMode::Alpha) {
    const __m128 alpha = _mm_shuffle_ps(source, source, 0xff);
    source =
        _mm_add_ps(_mm_mul_ps(source, alpha), _mm_mul_ps(_mm_loadu_ps(target), _mm_sub_ps(_mm_set1_ps(1.0f), alpha)));
  } else if (mode == BlendMode::Additive) {
    source = _mm_add_ps(source, _mm_loadu_ps(target));
  }
  _mm_storeu_ps(target, source);
}
#else
[[gnu::always_inline]] inline void write_color(vec4& destination, vec4 source, BlendMode mode) {
  if (!std::isfinite(source.x + source.y + source.z + source.w)) source = finite_color_slow(source);
  switch (mode) {
    case BlendMode::Opaque:
      destination = source;
      break;
    case BlendMode::Alpha:
      destination = source * source.a + destination * (1.0f - source.a);
      break;
    case BlendMode::Additive:
      destination = source + destination;
      break;
  }
}
#endif

vec4 placeholder_color(int x, int y) {
  return placeholder_is_magenta(x, y) ? vec4(1.0f, 0.0f, 1.0f, 1.0f) : vec4(0.0f, 0.0f, 0.0f, 1.0f);
}

std::int64_t floor_div(std::int64_t numerator, std::int64_t denominator) {  // denominator > 0
  std::int64_t q = numerator / denominator;
  if (numerator % denominator != 0 && numerator < 0) --q;
  return q;
}

// The covered pixels of one row, [first, last]; convex triangles cover one interval per row.
struct RowCoverage {
  int first = 0;
  int last = -1;
  bool empty() const { return first > last; }
};

// Solves E_i + bias_i + x * step_i >= 0 exactly for each edge: the same test as stepping the
// edge functions pixel by pixel, without the per-pixel test.
RowCoverage row_coverage(const SetupTriangle& triangle, int y) {
  std::int64_t first = triangle.min_x;
  std::int64_t last = triangle.max_x;
  for (int i = 0; i < 3; ++i) {
    const std::int64_t at_zero =
        triangle.edge_origin[i] + std::int64_t(y) * triangle.edge_step_y[i] + triangle.edge_bias[i];
    const std::int64_t step = triangle.edge_step_x[i];
    if (step > 0) {
      first = std::max(first, -floor_div(at_zero, step));  // ceil(-at_zero / step)
    } else if (step < 0) {
      last = std::min(last, floor_div(at_zero, -step));
    } else if (at_zero < 0) {
      return RowCoverage{};
    }
    if (first > last) return RowCoverage{};
  }
  return RowCoverage{int(first), int(last)};
}

// Edge values at x = 0 of row y (unbiased: they are the true sample values for barycentrics).
struct RowEdges {
  std::int64_t at_zero[3];
};
RowEdges row_edges(const SetupTriangle& triangle, int y) {
  RowEdges row;
  for (int i = 0; i < 3; ++i) row.at_zero[i] = triangle.edge_origin[i] + std::int64_t(y) * triangle.edge_step_y[i];
  return row;
}

// Screen-space barycentrics at pixel x of a row: exact integers times 1/A in double.
dvec3 screen_barycentrics(const SetupTriangle& triangle, const RowEdges& row, int x) {
  return dvec3(double(row.at_zero[0] + std::int64_t(x) * triangle.edge_step_x[0]),
               double(row.at_zero[1] + std::int64_t(x) * triangle.edge_step_x[1]),
               double(row.at_zero[2] + std::int64_t(x) * triangle.edge_step_x[2])) *
         triangle.inv_area;
}

DepthPlane depth_plane(const SetupTriangle& triangle) {
  return DepthPlane{{triangle.depth[0], triangle.depth[1], triangle.depth[2]}, triangle.depth_offset};
}

float window_depth(const SetupTriangle& triangle, const dvec3& b) { return window_depth(depth_plane(triangle), b); }

// Where a tile is drawn: its own buffers, row by row `stride` pixels apart, whose first pixel
// is window pixel (x0, y0). A null pointer: the target has no such buffer.
struct TileTarget {
  vec4* color = nullptr;
  float* depth = nullptr;
  int stride = 0;
  int x0 = 0;
  int y0 = 0;
  std::size_t index(int x, int y) const {
    return std::size_t(y - y0) * std::size_t(stride) + std::size_t(x - x0);
  }
};

// Less-than depth test with optional write. A target without depth passes everything.
bool depth_pass(float* depth_buffer, std::size_t index, float z, const DrawState& draw) {
  if (depth_buffer == nullptr) return true;
  if (draw.depth_test && !(z < depth_buffer[index])) return false;
  if (draw.depth_write) depth_buffer[index] = z;
  return true;
}

// The planes of U and Q (fragment_kernels.hpp), made per triangle and tile so that the setup
// records stay small.
PerspectivePlanes perspective_planes(const SetupTriangle& triangle) {
  PerspectivePlanes planes;
  for (int i = 0; i < 3; ++i) {
    const double db_dx = double(triangle.edge_step_x[i]) * triangle.inv_area;
    const double db_dy = double(triangle.edge_step_y[i]) * triangle.inv_area;
    planes.inv_w[i] = double(triangle.inv_w[i]);
    planes.uv_over_w[i] = dvec2(triangle.uv[i]) * planes.inv_w[i];
    planes.dq_dx += planes.inv_w[i] * db_dx;
    planes.dq_dy += planes.inv_w[i] * db_dy;
    planes.du_dx += planes.uv_over_w[i] * db_dx;
    planes.du_dy += planes.uv_over_w[i] * db_dy;
  }
  return planes;
}

vec3 to_float(const dvec3& b) { return vec3(float(b.x), float(b.y), float(b.z)); }

// AffineSpans: perspective-correct barycentrics at span ends, linear in between. Spans are
// anchored at multiples of `span` in window x and their ends are clamped to the row's covered
// pixels (never extrapolated), so the result depends neither on tiles nor on threads.
struct SpanCursor {
  int block = -1;
  int left = 0;
  int right = -1;
  vec3 left_world{0.0f};
  vec3 right_world{0.0f};
  bool placeholder = false;  // a placeholder ran while computing the ends
};

vec3 span_world(SpanCursor& cursor, const SetupTriangle& triangle, const RowEdges& row, RowCoverage coverage, int x,
                int span, const FragmentLabs& labs) {
  const int block = x / span;
  if (block != cursor.block) {
    const int left = std::max(block * span, coverage.first);
    const int right = std::min(block * span + span, coverage.last);
    const bool reuse = cursor.block >= 0 && left == cursor.right;
    const bool reused_placeholder = reuse && cursor.placeholder;
    if (labs.any_student) reset_placeholder();
    cursor.left_world =
        reuse ? cursor.right_world
              : labs.perspective_barycentrics(to_float(screen_barycentrics(triangle, row, left)), triangle.inv_w);
    cursor.right_world = right == left ? cursor.left_world
                                       : labs.perspective_barycentrics(
                                             to_float(screen_barycentrics(triangle, row, right)), triangle.inv_w);
    cursor.placeholder = reused_placeholder || (labs.any_student && placeholder_hit());
    cursor.block = block;
    cursor.left = left;
    cursor.right = right;
  }
  if (cursor.right == cursor.left) return cursor.left_world;
  const float t = float(x - cursor.left) / float(cursor.right - cursor.left);
  return (1.0f - t) * cursor.left_world + t * cursor.right_world;
}

// Builds the fragment, runs the shader, and blends (or paints the placeholder checker).
[[gnu::always_inline]] inline void shade_fragment(const RasterContext& context, const TileTarget& target,
                                                  const SetupTriangle& triangle, const DrawState& draw, int x, int y,
                                                  std::size_t index, float depth,
                                                  const vec3& world, vec2 uv, vec2 duv_dx, vec2 duv_dy,
                                                  bool lab_placeholder_hit, TileCounters& counters) {
  Fragment fragment;
  fragment.pixel = ivec2(x, y);
  fragment.depth = depth;
  fragment.barycentric = world;
  fragment.uv = uv;
  fragment.duv_dx = duv_dx;
  fragment.duv_dy = duv_dy;
  fragment.position = world.x * triangle.position[0] + world.y * triangle.position[1] + world.z * triangle.position[2];
  fragment.normal = world.x * triangle.normal[0] + world.y * triangle.normal[1] + world.z * triangle.normal[2];
  if (draw.tangents) {
    fragment.tangent = world.x * triangle.tangent[0] + world.y * triangle.tangent[1] + world.z * triangle.tangent[2];
  }
  fragment.front_facing = triangle.front_facing;

  if (context.labs.any_student) reset_placeholder();
  const vec4 color = draw.shader->shade(fragment, counters.shading);
  ++counters.fragments_shaded;
  vec4& destination = target.color[index];
  if (context.labs.any_student && (lab_placeholder_hit || placeholder_hit())) {
    destination = placeholder_color(x, y);
    return;
  }
  write_color(destination, color, draw.blend);
}

// One fragment per covered pixel, analytic derivatives.
template <InterpolationMode kMode>
void rasterize_pixels(const RasterContext& context, const TileTarget& target, const SetupTriangle& triangle,
                      const DrawState& draw, const TileRect& tile, TileCounters& counters) {
  float* depth_buffer = target.depth;
  const FragmentLabs& labs = context.labs;
  const int span = std::max(1, context.interpolation.span);
  const PerspectivePlanes planes = perspective_planes(triangle);
  const int y_first = std::max(tile.min_y, triangle.min_y);
  const int y_last = std::min(tile.max_y, triangle.max_y);
  for (int y = y_first; y <= y_last; ++y) {
    const RowCoverage coverage = row_coverage(triangle, y);
    const int x_first = std::max(coverage.first, tile.min_x);
    const int x_last = std::min(coverage.last, tile.max_x);
    if (x_first > x_last) continue;
    const RowEdges row = row_edges(triangle, y);
    std::int64_t e0 = row.at_zero[0] + std::int64_t(x_first) * triangle.edge_step_x[0];
    std::int64_t e1 = row.at_zero[1] + std::int64_t(x_first) * triangle.edge_step_x[1];
    std::int64_t e2 = row.at_zero[2] + std::int64_t(x_first) * triangle.edge_step_x[2];
    SpanCursor cursor;
    for (int x = x_first; x <= x_last;
         ++x, e0 += triangle.edge_step_x[0], e1 += triangle.edge_step_x[1], e2 += triangle.edge_step_x[2]) {
      const std::size_t index = target.index(x, y);
      const dvec3 b = dvec3(double(e0), double(e1), double(e2)) * triangle.inv_area;
      const float depth = window_depth(triangle, b);
      if (!depth_pass(depth_buffer, index, depth, draw)) {
        ++counters.fragments_depth_rejected;
        continue;
      }
      vec3 world;
      bool span_placeholder = false;
      if constexpr (kMode == InterpolationMode::AffineSpans) {
        world = span_world(cursor, triangle, row, coverage, x, span, labs);
        span_placeholder = cursor.placeholder;
      }
      if (labs.any_student) reset_placeholder();
      if constexpr (kMode == InterpolationMode::Exact) {
        world = labs.perspective_barycentrics(to_float(b), triangle.inv_w);
      } else if constexpr (kMode == InterpolationMode::Affine) {
        world = labs.affine_barycentrics(to_float(b), triangle.inv_w);
      }
      const vec2 uv = labs.interpolate_uv(world, triangle.uv[0], triangle.uv[1], triangle.uv[2]);
      const bool lab_hit = labs.any_student && (span_placeholder || placeholder_hit());
      vec2 duv_dx, duv_dy;
      analytic_derivatives(planes, b, duv_dx, duv_dy);
      shade_fragment(context, target, triangle, draw, x, y, index, depth, world, uv, duv_dx, duv_dy, lab_hit,
                     counters);
    }
  }
}

// ---- the batched fragment stage (every lab on the reference) ---------------------------------
//
// With no student body selected there is no placeholder to attribute to a fragment, so a row's
// covered pixels go through the stages in runs of up to kRunLength: screen barycentrics and
// depth (SIMD kernels), the depth test (survivors are compacted), lab 02's barycentrics and lab
// 01's uv, the derivatives (SIMD kernels), one shader call for the run, blending. The pixels of
// a run are distinct, so finishing a stage for the whole run before the next changes no
// result: each fragment sees the same operations in the same order as in the per-fragment path
// (rasterize_pixels), and the tests compare the two bit for bit.

// What one thread keeps for its runs; initialized once, as the kernels read whole SIMD groups.
struct RunScratch {
  RunArrays arrays;
  int x[kRunLength]{};
  Fragment fragments[kRunLength];
  vec4 colors[kRunLength]{};
};

// One per thread, kept for all its runs: a pass allocates nothing per tile or triangle.
RunScratch& thread_scratch() {
  thread_local RunScratch scratch;
  return scratch;
}

// The edge functions of a row from pixel x on.
EdgeRun run_edges(const SetupTriangle& triangle, const RowEdges& row, int x) {
  EdgeRun edges;
  for (int i = 0; i < 3; ++i) {
    edges.first[i] = row.at_zero[i] + std::int64_t(x) * triangle.edge_step_x[i];
    edges.step[i] = triangle.edge_step_x[i];
  }
  return edges;
}

// The depth test (and write) of a run's pixels, whose depth row starts at the run's first
// pixel. The survivors are moved to the front of the arrays, in order, with their x. Returns
// their number.
int depth_test_and_compact(const DrawState& draw, float* depth_run, int x_first, int count, RunScratch& scratch) {
  RunArrays& run = scratch.arrays;
  std::uint64_t passed = count == 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << count) - 1;
  static_assert(kRunLength <= 64, "one bit per pixel of a run");
  if (depth_run != nullptr && (draw.depth_test || draw.depth_write)) {
    passed = 0;
    int k = 0;
#if defined(__SSE2__)
    if (draw.depth_test) {
      for (; k + 4 <= count; k += 4) {
        const __m128 z = _mm_load_ps(run.depth + k);
        const __m128 stored = _mm_loadu_ps(depth_run + k);
        const __m128 pass = _mm_cmplt_ps(z, stored);  // z < stored, as depth_pass
        if (draw.depth_write) _mm_storeu_ps(depth_run + k, _mm_or_ps(_mm_and_ps(pass, z), _mm_andnot_ps(pass, stored)));
        passed |= std::uint64_t(_mm_movemask_ps(pass)) << k;
      }
    }
#endif
    for (; k < count; ++k) {
      const float z = run.depth[k];
      const bool pass = !draw.depth_test || z < depth_run[k];
      if (pass && draw.depth_write) depth_run[k] = z;
      passed |= std::uint64_t(pass) << k;
    }
  }
  const int n = std::popcount(passed);
  if (n == count) {
    for (int k = 0; k < count; ++k) scratch.x[k] = x_first + k;
    return n;
  }
  for (int i = 0; passed != 0; ++i, passed &= passed - 1) {
    const int k = std::countr_zero(passed);  // >= i: moving down in place is safe
    scratch.x[i] = x_first + k;
    run.depth[i] = run.depth[k];
    run.b0[i] = run.b0[k];
    run.b1[i] = run.b1[k];
    run.b2[i] = run.b2[k];
  }
  return n;
}

// Blends the run's colors into a row of the tile (write_color, fragment by fragment); the row
// starts at column x_origin. `contiguous`: fragment i is at x[0] + i (no pixel of the run failed
// the depth test).
void write_run(vec4* color_row, int x_origin, const RunScratch& scratch, int n, bool contiguous, BlendMode mode) {
#if defined(__SSE2__)
  if (mode == BlendMode::Opaque) {
    // Store, and note whether any channel is not finite (c * 0 is 0 only for a finite c); such
    // a run is stored again through write_color, which makes its colors finite.
    const __m128 zero = _mm_setzero_ps();
    __m128 not_finite = zero;
    const auto store = [&](vec4& destination, const vec4& color) {
      const __m128 c = _mm_loadu_ps(&color.x);
      not_finite = _mm_or_ps(not_finite, _mm_cmpneq_ps(_mm_mul_ps(c, zero), zero));
      _mm_storeu_ps(&destination.x, c);
    };
    if (contiguous) {
      vec4* destination = color_row + (scratch.x[0] - x_origin);
      for (int i = 0; i < n; ++i) store(destination[i], scratch.colors[i]);
    } else {
      for (int i = 0; i < n; ++i) store(color_row[scratch.x[i] - x_origin], scratch.colors[i]);
    }
    if (_mm_movemask_ps(not_finite) == 0) return;
  }
#else
  (void)contiguous;
#endif
  for (int i = 0; i < n; ++i) write_color(color_row[scratch.x[i] - x_origin], scratch.colors[i], mode);
}

// Depth only (no shader, or a target without color): the run kernels and the depth test.
void rasterize_depth_only(const TileTarget& target, const SetupTriangle& triangle, const DrawState& draw,
                          const TileRect& tile, TileCounters& counters) {
  if (target.depth == nullptr) return;
  const DepthPlane depth = depth_plane(triangle);
  RunScratch& scratch = thread_scratch();
  const int y_first = std::max(tile.min_y, triangle.min_y);
  const int y_last = std::min(tile.max_y, triangle.max_y);
  for (int y = y_first; y <= y_last; ++y) {
    const RowCoverage coverage = row_coverage(triangle, y);
    const int x_first = std::max(coverage.first, tile.min_x);
    const int x_last = std::min(coverage.last, tile.max_x);
    if (x_first > x_last) continue;
    const RowEdges row = row_edges(triangle, y);
    float* depth_row = target.depth + target.index(target.x0, y);
    for (int run_first = x_first; run_first <= x_last; run_first += kRunLength) {
      const int count = std::min(kRunLength, x_last - run_first + 1);
      run_barycentrics_and_depth(run_edges(triangle, row, run_first), triangle.inv_area, depth, count,
                                 scratch.arrays);
      const int n = depth_test_and_compact(draw, depth_row + (run_first - target.x0), run_first, count, scratch);
      counters.fragments_depth_rejected += std::uint64_t(count - n);
    }
  }
}

template <InterpolationMode kMode>
void rasterize_pixels_batched(const RasterContext& context, const TileTarget& target, const SetupTriangle& triangle,
                              const DrawState& draw, const TileRect& tile, TileCounters& counters) {
  const FragmentLabs& labs = context.labs;
  const int span = std::max(1, context.interpolation.span);
  const PerspectivePlanes planes = perspective_planes(triangle);
  const DepthPlane depth = depth_plane(triangle);
  RunScratch& scratch = thread_scratch();
  const RunArrays& run = scratch.arrays;
  Fragment* const fragments = scratch.fragments;
  for (Fragment& f : scratch.fragments) {  // what the stages below do not write stays at its default
    f.position = vec3(0.0f);
    f.normal = vec3(0.0f);
    f.tangent = vec4(0.0f);
    f.front_facing = triangle.front_facing;
  }
  const int y_first = std::max(tile.min_y, triangle.min_y);
  const int y_last = std::min(tile.max_y, triangle.max_y);
  for (int y = y_first; y <= y_last; ++y) {
    const RowCoverage coverage = row_coverage(triangle, y);
    const int x_first = std::max(coverage.first, tile.min_x);
    const int x_last = std::min(coverage.last, tile.max_x);
    if (x_first > x_last) continue;
    const RowEdges row = row_edges(triangle, y);
    float* depth_row = target.depth != nullptr ? target.depth + target.index(target.x0, y) : nullptr;
    vec4* color_row = target.color + target.index(target.x0, y);
    SpanCursor cursor;
    for (int run_first = x_first; run_first <= x_last; run_first += kRunLength) {
      const int count = std::min(kRunLength, x_last - run_first + 1);
      run_barycentrics_and_depth(run_edges(triangle, row, run_first), triangle.inv_area, depth, count,
                                 scratch.arrays);
      const int n =
          depth_test_and_compact(draw, depth_row ? depth_row + (run_first - target.x0) : nullptr, run_first, count,
                                 scratch);
      counters.fragments_depth_rejected += std::uint64_t(count - n);
      if (n == 0) continue;

      // The labs' barycentrics and uv: the reference bodies (in the run kernel for Exact).
      if constexpr (kMode == InterpolationMode::Exact) {
        run_perspective_uv(triangle.inv_w, triangle.uv, run, n, fragments);
      }
      for (int i = 0; i < n; ++i) {
        Fragment& f = fragments[i];
        if constexpr (kMode != InterpolationMode::Exact) {
          vec3 world;
          if constexpr (kMode == InterpolationMode::Affine) {
            const vec3 screen(float(run.b0[i]), float(run.b1[i]), float(run.b2[i]));
            world = perspective::reference::affine_barycentrics(screen, triangle.inv_w);
          } else {
            world = span_world(cursor, triangle, row, coverage, scratch.x[i], span, labs);
          }
          f.barycentric = world;
          f.uv = uv_mapping::reference::interpolate_uv(world, triangle.uv[0], triangle.uv[1], triangle.uv[2]);
        }
        f.pixel = ivec2(scratch.x[i], y);
        f.depth = run.depth[i];
      }
      run_derivatives(planes, run, n, fragments);

      // The world-space attributes the shader reads (shade_fragment's formulas).
      if (draw.inputs.position) {
        for (int i = 0; i < n; ++i) {
          const vec3 w = fragments[i].barycentric;
          fragments[i].position = w.x * triangle.position[0] + w.y * triangle.position[1] + w.z * triangle.position[2];
        }
      }
      if (draw.inputs.normal) {
        for (int i = 0; i < n; ++i) {
          const vec3 w = fragments[i].barycentric;
          fragments[i].normal = w.x * triangle.normal[0] + w.y * triangle.normal[1] + w.z * triangle.normal[2];
        }
      }
      if (draw.tangents) {
        for (int i = 0; i < n; ++i) {
          const vec3 w = fragments[i].barycentric;
          fragments[i].tangent = w.x * triangle.tangent[0] + w.y * triangle.tangent[1] + w.z * triangle.tangent[2];
        }
      }

      draw.shader->shade_batch(fragments, n, scratch.colors, counters.shading);
      counters.fragments_shaded += std::uint64_t(n);
      write_run(color_row, target.x0, scratch, n, n == count, draw.blend);
    }
  }
}

// 2x2 quads aligned at even pixels; every quad with a covered pixel evaluates uv at all four
// centers (helpers outside the triangle too) and takes coarse differences, as GPUs do:
// d/dx from the top pair, d/dy from the left pair, shared by the quad.
template <InterpolationMode kMode>
void rasterize_quads(const RasterContext& context, const TileTarget& target, const SetupTriangle& triangle,
                     const DrawState& draw, const TileRect& tile, TileCounters& counters) {
  float* depth_buffer = target.depth;
  const FragmentLabs& labs = context.labs;
  const int span = std::max(1, context.interpolation.span);
  const int y_first = std::max(tile.min_y, triangle.min_y) & ~1;  // tiles start at even pixels
  const int y_last = std::min(tile.max_y, triangle.max_y);
  for (int y = y_first; y <= y_last; y += 2) {
    const RowCoverage coverage[2] = {row_coverage(triangle, y),
                                     y + 1 <= tile.max_y ? row_coverage(triangle, y + 1) : RowCoverage{}};
    int first = std::numeric_limits<int>::max();
    int last = std::numeric_limits<int>::min();
    for (const RowCoverage& c : coverage) {
      if (c.empty()) continue;
      first = std::min(first, c.first);
      last = std::max(last, c.last);
    }
    const int quad_first = std::max(first, tile.min_x) & ~1;
    const int quad_last = std::min(last, tile.max_x);
    if (quad_first > quad_last) continue;
    const RowEdges rows[2] = {row_edges(triangle, y), row_edges(triangle, y + 1)};
    SpanCursor cursors[2];
    for (int qx = quad_first; qx <= quad_last; qx += 2) {
      bool covered[4];
      bool passed[4];
      bool any_passed = false;
      dvec3 b[4];
      float depth[4] = {0.0f, 0.0f, 0.0f, 0.0f};
      for (int p = 0; p < 4; ++p) {
        const int r = p >> 1;
        const int x = qx + (p & 1);
        b[p] = screen_barycentrics(triangle, rows[r], x);
        covered[p] = !coverage[r].empty() && x >= coverage[r].first && x <= coverage[r].last;
        passed[p] = false;
        if (!covered[p]) continue;
        depth[p] = window_depth(triangle, b[p]);
        passed[p] = depth_pass(depth_buffer, target.index(x, y + r), depth[p], draw);
        if (!passed[p]) ++counters.fragments_depth_rejected;
        any_passed = any_passed || passed[p];
      }
      if (!any_passed) continue;

      vec3 world[4];
      bool span_placeholder = false;
      if constexpr (kMode == InterpolationMode::AffineSpans) {
        for (int p = 0; p < 4; ++p) {
          if (!covered[p]) continue;
          const int r = p >> 1;
          world[p] = span_world(cursors[r], triangle, rows[r], coverage[r], qx + (p & 1), span, labs);
          span_placeholder = span_placeholder || cursors[r].placeholder;
        }
      }
      if (labs.any_student) reset_placeholder();
      vec2 uv[4];
      for (int p = 0; p < 4; ++p) {
        if constexpr (kMode == InterpolationMode::Affine) {
          world[p] = labs.affine_barycentrics(to_float(b[p]), triangle.inv_w);
        } else if constexpr (kMode == InterpolationMode::Exact) {
          world[p] = labs.perspective_barycentrics(to_float(b[p]), triangle.inv_w);
        } else if (!covered[p]) {
          world[p] = labs.perspective_barycentrics(to_float(b[p]), triangle.inv_w);  // helpers: exact
        }
        uv[p] = labs.interpolate_uv(world[p], triangle.uv[0], triangle.uv[1], triangle.uv[2]);
      }
      const bool lab_hit = labs.any_student && (span_placeholder || placeholder_hit());
      const vec2 duv_dx = finite_derivative(dvec2(uv[1]) - dvec2(uv[0]));
      const vec2 duv_dy = finite_derivative(dvec2(uv[2]) - dvec2(uv[0]));
      for (int p = 0; p < 4; ++p) {
        if (!passed[p]) continue;
        const int x = qx + (p & 1);
        const int row_y = y + (p >> 1);
        shade_fragment(context, target, triangle, draw, x, row_y, target.index(x, row_y), depth[p], world[p], uv[p],
                       duv_dx, duv_dy, lab_hit, counters);
      }
    }
  }
}

using RasterizeFunction = void (*)(const RasterContext&, const TileTarget&, const SetupTriangle&, const DrawState&,
                                   const TileRect&, TileCounters&);

RasterizeFunction choose_rasterizer(const RasterContext& context) {
  const bool quads = context.derivatives == DerivativeMode::QuadDifferences;
  // Student bodies may mark placeholders, which are attributed fragment by fragment.
  const bool batched = !context.labs.any_student;
  switch (context.interpolation.mode) {
    case InterpolationMode::Affine:
      return quads     ? &rasterize_quads<InterpolationMode::Affine>
             : batched ? &rasterize_pixels_batched<InterpolationMode::Affine>
                       : &rasterize_pixels<InterpolationMode::Affine>;
    case InterpolationMode::AffineSpans:
      return quads     ? &rasterize_quads<InterpolationMode::AffineSpans>
             : batched ? &rasterize_pixels_batched<InterpolationMode::AffineSpans>
                       : &rasterize_pixels<InterpolationMode::AffineSpans>;
    case InterpolationMode::Exact:
    default:
      return quads     ? &rasterize_quads<InterpolationMode::Exact>
             : batched ? &rasterize_pixels_batched<InterpolationMode::Exact>
                       : &rasterize_pixels<InterpolationMode::Exact>;
  }
}

// ---- the tile's buffers -------------------------------------------------------------------
//
// A tile is drawn into this thread's own color and depth buffers (80 KiB for a 64-pixel tile,
// so they stay in cache), and stored to the target once, when its bin is done. Clearing and
// drawing in place instead costs, per pixel, a read of the line for ownership plus the clear's
// stores, and the frame is near the memory bandwidth (20 bytes a pixel over the whole frame).
// The store bypasses the cache (streaming stores): nothing reads the target again in this pass.
struct TileBuffers {
  std::vector<vec4> color;
  std::vector<float> depth;
};

TileBuffers& thread_tile_buffers() {
  thread_local TileBuffers buffers;
  return buffers;
}

void fill_row(vec4* row, std::size_t length, vec4 value) {
#if defined(__SSE2__)
  // Four pixels an iteration: std::fill of vec4 spends more on the loop than on the stores.
  const __m128 color = _mm_loadu_ps(&value.x);
  std::size_t i = 0;
  for (; i + 4 <= length; i += 4) {
    _mm_storeu_ps(&row[i].x, color);
    _mm_storeu_ps(&row[i + 1].x, color);
    _mm_storeu_ps(&row[i + 2].x, color);
    _mm_storeu_ps(&row[i + 3].x, color);
  }
  for (; i < length; ++i) _mm_storeu_ps(&row[i].x, color);
#else
  std::fill(row, row + length, value);
#endif
}

// Copies `length` pixels to the target, around the cache where the destination allows it.
void stream_color(vec4* destination, const vec4* source, std::size_t length) {
#if defined(__SSE2__)
  if ((reinterpret_cast<std::uintptr_t>(destination) & 15u) == 0) {
    for (std::size_t i = 0; i < length; ++i) _mm_stream_ps(&destination[i].x, _mm_loadu_ps(&source[i].x));
    return;
  }
#endif
  std::copy(source, source + length, destination);
}

void stream_depth(float* destination, const float* source, std::size_t length) {
#if defined(__SSE2__)
  for (std::size_t i = 0; i < length; ++i) _mm_stream_si32(reinterpret_cast<int*>(destination + i), std::bit_cast<int>(source[i]));
#else
  std::copy(source, source + length, destination);
#endif
}

void stream_fill_color(vec4* destination, std::size_t length, vec4 value) {
#if defined(__SSE2__)
  if ((reinterpret_cast<std::uintptr_t>(destination) & 15u) == 0) {
    const __m128 color = _mm_loadu_ps(&value.x);
    for (std::size_t i = 0; i < length; ++i) _mm_stream_ps(&destination[i].x, color);
    return;
  }
#endif
  std::fill(destination, destination + length, value);
}

void stream_fill_depth(float* destination, std::size_t length, float value) {
#if defined(__SSE2__)
  const int bits = std::bit_cast<int>(value);
  for (std::size_t i = 0; i < length; ++i) _mm_stream_si32(reinterpret_cast<int*>(destination + i), bits);
#else
  std::fill(destination, destination + length, value);
#endif
}

// A tile with nothing binned to it: only the clear reaches the target.
void clear_empty_tile(const RasterContext& context, const TileRect& tile) {
  RenderTarget& target = *context.target;
  const std::size_t width = std::size_t(target.width);
  const std::size_t row_length = std::size_t(tile.max_x - tile.min_x + 1);
  for (int y = tile.min_y; y <= tile.max_y; ++y) {
    const std::size_t begin = std::size_t(y) * width + std::size_t(tile.min_x);
    if (target.has_color()) stream_fill_color(target.color.data() + begin, row_length, context.clear_color);
    if (target.has_depth() && context.store_depth) {
      stream_fill_depth(target.depth.data() + begin, row_length, context.clear_depth);
    }
  }
}

// The tile's buffers at the start of its bin: cleared, or loaded from the target.
TileTarget begin_tile(const RasterContext& context, const TileRect& tile, TileBuffers& buffers) {
  const RenderTarget& target = *context.target;
  TileTarget local;
  local.x0 = tile.min_x;
  local.y0 = tile.min_y;
  local.stride = tile.max_x - tile.min_x + 1;
  const std::size_t row_length = std::size_t(local.stride);
  const std::size_t pixels = row_length * std::size_t(tile.max_y - tile.min_y + 1);
  const std::size_t width = std::size_t(target.width);
  if (target.has_color()) {
    if (buffers.color.size() < pixels) buffers.color.resize(pixels);
    local.color = buffers.color.data();
  }
  if (target.has_depth()) {
    if (buffers.depth.size() < pixels) buffers.depth.resize(pixels);
    local.depth = buffers.depth.data();
  }
  for (int y = tile.min_y; y <= tile.max_y; ++y) {
    const std::size_t begin = std::size_t(y) * width + std::size_t(tile.min_x);
    const std::size_t local_begin = local.index(tile.min_x, y);
    if (local.color != nullptr) {
      if (context.clear) {
        fill_row(local.color + local_begin, row_length, context.clear_color);
      } else {
        std::copy_n(target.color.data() + begin, row_length, local.color + local_begin);
      }
    }
    if (local.depth != nullptr) {
      if (context.clear) {
        std::fill_n(local.depth + local_begin, row_length, context.clear_depth);
      } else {
        std::copy_n(target.depth.data() + begin, row_length, local.depth + local_begin);
      }
    }
  }
  return local;
}

void store_tile(const RasterContext& context, const TileRect& tile, const TileTarget& local) {
  RenderTarget& target = *context.target;
  const std::size_t width = std::size_t(target.width);
  const std::size_t row_length = std::size_t(local.stride);
  for (int y = tile.min_y; y <= tile.max_y; ++y) {
    const std::size_t begin = std::size_t(y) * width + std::size_t(tile.min_x);
    const std::size_t local_begin = local.index(tile.min_x, y);
    if (local.color != nullptr) stream_color(target.color.data() + begin, local.color + local_begin, row_length);
    if (local.depth != nullptr && context.store_depth) {
      stream_depth(target.depth.data() + begin, local.depth + local_begin, row_length);
    }
  }
}

}  // namespace

void rasterize_tile(const RasterContext& context, const TileRect& tile, const std::vector<std::uint32_t>& bin,
                    TileCounters& counters) {
  if (bin.empty()) {
    if (context.clear) clear_empty_tile(context, tile);
  } else {
    TileBuffers& buffers = thread_tile_buffers();
    const TileTarget local = begin_tile(context, tile, buffers);
    const RasterizeFunction shade_rasterizer = choose_rasterizer(context);
    for (const std::uint32_t index : bin) {
      const SetupTriangle& triangle = *(*context.triangles)[index];
      const DrawState& draw = (*context.draws)[triangle.draw];
      if (draw.shader != nullptr && local.color != nullptr) {
        shade_rasterizer(context, local, triangle, draw, tile, counters);
      } else {
        rasterize_depth_only(local, triangle, draw, tile, counters);
      }
    }
    store_tile(context, tile, local);
  }
#if defined(__SSE2__)
  // Streaming stores are weakly ordered: make them visible before another thread reads the target.
  _mm_sfence();
#endif
}

}  // namespace texel::pipeline_detail
