#pragma once
// The arithmetic of the batched fragment stage over runs of pixels of one row (internal to the
// pipeline): screen barycentrics and window depth, and the analytic uv derivatives. SIMD (SSE2,
// the x86-64 baseline, and AVX2 where the CPU has it, chosen at run time) with the very same
// IEEE operations, in the same order, as the per-fragment formulas in rasterizer.cpp
// (window_depth, analytic_derivatives), so both paths give the same bits.
#include <cstdint>

#include "framework/core/types.hpp"
#include "framework/pipeline/fragment.hpp"

namespace texel::pipeline_detail {

// The most pixels of a run.
inline constexpr int kRunLength = 64;

// uv derivatives beyond 2^20 per pixel select the coarsest level of any texture anyway; the
// clamp keeps helper pixels beyond a triangle's horizon (where the perspective-correct uv has
// a pole) from handing Inf or NaN to the shader.
inline constexpr double kMaxDerivative = 0x1p20;

// Per pixel of a run (then, after the depth test compacts them, per surviving fragment). Every
// element starts initialized: the kernels read and write whole SIMD groups, past the run's end
// too (those lanes are never used).
struct alignas(64) RunArrays {
  double b0[kRunLength]{}, b1[kRunLength]{}, b2[kRunLength]{};  // screen barycentrics, E_i / A
  float depth[kRunLength]{};
};

// The three edge functions along the run: E_i at its first pixel and their step per pixel.
struct EdgeRun {
  std::int64_t first[3];
  std::int64_t step[3];
};

// Window depth = b0 d0 + b1 d1 + b2 d2 + offset, clamped to [0, 1].
struct DepthPlane {
  double d[3];
  double offset;
};

// Perspective-correct uv = U / Q with Q = sum b_i / w_i and U = sum uv_i b_i / w_i, both
// affine in screen space; their per-pixel gradients are constant over the triangle.
struct PerspectivePlanes {
  double inv_w[3];
  dvec2 uv_over_w[3];
  double dq_dx = 0.0, dq_dy = 0.0;
  dvec2 du_dx{0.0}, du_dy{0.0};
};

// Which instruction set the kernels use. Best (the default) is the widest this CPU has; the
// others are for tests, which check that every one gives the same bits (a choice the CPU
// lacks falls back to the best it has). Scalar: the per-fragment formulas below, in a loop.
enum class KernelIsa { Best, Scalar, Sse2, Avx2 };
void choose_kernel_isa(KernelIsa isa);

// b_i = E_i / A (as double(E_i) * inv_area) and the window depth of `count` pixels.
void run_barycentrics_and_depth(const EdgeRun& edges, double inv_area, const DepthPlane& plane, int count,
                                RunArrays& run);

// duv_dx and duv_dy of fragments[i] from the barycentrics of element i, for i < count.
// fragments must have room for a whole SIMD group past count (kRunLength elements do).
void run_derivatives(const PerspectivePlanes& planes, const RunArrays& run, int count, Fragment* fragments);

// The world-space barycentrics (lab 02's reference perspective_barycentrics of the screen
// barycentrics rounded to float) and uv (lab 01's reference interpolate_uv) of fragments[i]
// from element i, for i < count; fragments must have room for a whole SIMD group past count.
void run_perspective_uv(vec3 inv_w, const vec2 (&uv)[3], const RunArrays& run, int count, Fragment* fragments);

// ---- the per-fragment formulas (the kernels compute exactly these) ----------------------------

// Window depth is affine in screen space: interpolate it with the screen barycentrics.
inline float window_depth(const DepthPlane& plane, const dvec3& b) {
  double z = b.x * plane.d[0] + b.y * plane.d[1] + b.z * plane.d[2] + plane.offset;
  z = z < 1.0 ? z : 1.0;
  z = z > 0.0 ? z : 0.0;
  return float(z);
}

// A NaN fails the first comparison and becomes the limit (the coarsest footprint), so it never
// reaches the shader.
inline float finite_derivative(double d) {
  d = d < kMaxDerivative ? d : kMaxDerivative;
  d = d > -kMaxDerivative ? d : -kMaxDerivative;
  return float(d);
}
inline vec2 finite_derivative(dvec2 d) { return vec2(finite_derivative(d.x), finite_derivative(d.y)); }

// Exact d uv / dx and d uv / dy of the perspective-correct uv = U / Q at the sample:
// d(U / Q) = (dU - (U / Q) dQ) / Q.
inline void analytic_derivatives(const PerspectivePlanes& planes, const dvec3& b, vec2& duv_dx, vec2& duv_dy) {
  const double q = b.x * planes.inv_w[0] + b.y * planes.inv_w[1] + b.z * planes.inv_w[2];
  if (!(q > 0.0)) {
    duv_dx = duv_dy = vec2(0.0f);
    return;
  }
  const dvec2 u = b.x * planes.uv_over_w[0] + b.y * planes.uv_over_w[1] + b.z * planes.uv_over_w[2];
  const double inv_q = 1.0 / q;
  const dvec2 uv = u * inv_q;
  duv_dx = finite_derivative((planes.du_dx - uv * planes.dq_dx) * inv_q);
  duv_dy = finite_derivative((planes.du_dy - uv * planes.dq_dy) * inv_q);
}

}  // namespace texel::pipeline_detail
