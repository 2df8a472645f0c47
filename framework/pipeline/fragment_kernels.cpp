// SIMD kernels of the batched fragment stage. Every SIMD operation is the scalar one per lane
// (IEEE, round to nearest; no FMA, which would round once instead of twice), in the order the
// per-fragment formulas in fragment_kernels.hpp use, and their selects map exactly:
// x < c ? x : c is min(x, c) and x > c ? x : c is max(x, c) (both return c for a NaN x).
// SSE2 is the x86-64 baseline; the AVX2 versions (four doubles a lane group) are compiled for
// that target alone and chosen at run time, so the program still runs on any x86-64.
#include "framework/pipeline/fragment_kernels.hpp"

#include <atomic>
#include <cmath>
#include <cstddef>

#include "labs/01_uv_mapping/uv_mapping.hpp"
#include "labs/02_perspective/perspective.hpp"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define TEXEL_KERNELS_X86 1
#else
#define TEXEL_KERNELS_X86 0
#endif

namespace texel::pipeline_detail {
namespace {

// The derivative kernels store (du/dx, dv/dx, du/dy, dv/dy) of a fragment as one 16-byte value.
static_assert(offsetof(Fragment, duv_dy) == offsetof(Fragment, duv_dx) + sizeof(vec2));

// Below 2^52 in magnitude at both ends of a run, every edge value of the run and every partial
// product k * step is an integer below 2^53, so E_first + k * step computed in double is exact:
// the same value as converting each integer E_i, which is what the per-fragment path does.
constexpr double kExactEdge = 0x1p52;

bool exact_in_double(const EdgeRun& edges, int count) {
  for (int i = 0; i < 3; ++i) {
    const double first = double(edges.first[i]);
    const double last = double(edges.first[i] + std::int64_t(count - 1) * edges.step[i]);
    if (!(std::abs(first) < kExactEdge && std::abs(last) < kExactEdge)) return false;
  }
  return true;
}

void barycentrics_scalar(const EdgeRun& edges, double inv_area, int count, RunArrays& run) {
  for (int k = 0; k < count; ++k) {
    run.b0[k] = double(edges.first[0] + std::int64_t(k) * edges.step[0]) * inv_area;
    run.b1[k] = double(edges.first[1] + std::int64_t(k) * edges.step[1]) * inv_area;
    run.b2[k] = double(edges.first[2] + std::int64_t(k) * edges.step[2]) * inv_area;
  }
}

void depths_scalar(const DepthPlane& plane, int count, RunArrays& run) {
  for (int k = 0; k < count; ++k) run.depth[k] = window_depth(plane, dvec3(run.b0[k], run.b1[k], run.b2[k]));
}

void derivatives_scalar(const PerspectivePlanes& planes, const RunArrays& run, int count, Fragment* fragments) {
  for (int i = 0; i < count; ++i) {
    analytic_derivatives(planes, dvec3(run.b0[i], run.b1[i], run.b2[i]), fragments[i].duv_dx, fragments[i].duv_dy);
  }
}

// The reference bodies, called (the batched stage runs only with every lab on the reference).
void perspective_uv_scalar(vec3 inv_w, const vec2 (&uv)[3], const RunArrays& run, int count, Fragment* fragments) {
  for (int i = 0; i < count; ++i) {
    const vec3 screen(float(run.b0[i]), float(run.b1[i]), float(run.b2[i]));
    const vec3 world = perspective::reference::perspective_barycentrics(screen, inv_w);
    fragments[i].barycentric = world;
    fragments[i].uv = uv_mapping::reference::interpolate_uv(world, uv[0], uv[1], uv[2]);
  }
}

std::atomic<KernelIsa> chosen_isa{KernelIsa::Best};

#if TEXEL_KERNELS_X86

// ---- SSE2: two doubles a group ---------------------------------------------------------------

void barycentrics_and_depth_sse2(const EdgeRun& edges, double inv_area, const DepthPlane& plane, int count,
                                 RunArrays& run) {
  if (exact_in_double(edges, count)) {
    const __m128d scale = _mm_set1_pd(inv_area);
    const __m128d e0 = _mm_set1_pd(double(edges.first[0])), s0 = _mm_set1_pd(double(edges.step[0]));
    const __m128d e1 = _mm_set1_pd(double(edges.first[1])), s1 = _mm_set1_pd(double(edges.step[1]));
    const __m128d e2 = _mm_set1_pd(double(edges.first[2])), s2 = _mm_set1_pd(double(edges.step[2]));
    __m128d k = _mm_set_pd(1.0, 0.0);
    for (int i = 0; i < count; i += 2, k = _mm_add_pd(k, _mm_set1_pd(2.0))) {
      _mm_store_pd(run.b0 + i, _mm_mul_pd(_mm_add_pd(e0, _mm_mul_pd(k, s0)), scale));
      _mm_store_pd(run.b1 + i, _mm_mul_pd(_mm_add_pd(e1, _mm_mul_pd(k, s1)), scale));
      _mm_store_pd(run.b2 + i, _mm_mul_pd(_mm_add_pd(e2, _mm_mul_pd(k, s2)), scale));
    }
  } else {
    barycentrics_scalar(edges, inv_area, count, run);
  }
  const __m128d d0 = _mm_set1_pd(plane.d[0]), d1 = _mm_set1_pd(plane.d[1]), d2 = _mm_set1_pd(plane.d[2]);
  const __m128d offset = _mm_set1_pd(plane.offset), one = _mm_set1_pd(1.0), zero = _mm_setzero_pd();
  for (int i = 0; i < count; i += 2) {
    __m128d z = _mm_add_pd(_mm_mul_pd(_mm_load_pd(run.b0 + i), d0), _mm_mul_pd(_mm_load_pd(run.b1 + i), d1));
    z = _mm_add_pd(_mm_add_pd(z, _mm_mul_pd(_mm_load_pd(run.b2 + i), d2)), offset);
    z = _mm_max_pd(_mm_min_pd(z, one), zero);
    _mm_storel_pi(reinterpret_cast<__m64*>(run.depth + i), _mm_cvtpd_ps(z));
  }
}

void derivatives_sse2(const PerspectivePlanes& planes, const RunArrays& run, int count, Fragment* fragments) {
  const __m128d w0 = _mm_set1_pd(planes.inv_w[0]), w1 = _mm_set1_pd(planes.inv_w[1]);
  const __m128d w2 = _mm_set1_pd(planes.inv_w[2]);
  const __m128d u0 = _mm_set1_pd(planes.uv_over_w[0].x), u1 = _mm_set1_pd(planes.uv_over_w[1].x);
  const __m128d u2 = _mm_set1_pd(planes.uv_over_w[2].x);
  const __m128d v0 = _mm_set1_pd(planes.uv_over_w[0].y), v1 = _mm_set1_pd(planes.uv_over_w[1].y);
  const __m128d v2 = _mm_set1_pd(planes.uv_over_w[2].y);
  const __m128d dq_dx = _mm_set1_pd(planes.dq_dx), dq_dy = _mm_set1_pd(planes.dq_dy);
  const __m128d du_dx = _mm_set1_pd(planes.du_dx.x), dv_dx = _mm_set1_pd(planes.du_dx.y);
  const __m128d du_dy = _mm_set1_pd(planes.du_dy.x), dv_dy = _mm_set1_pd(planes.du_dy.y);
  const __m128d limit = _mm_set1_pd(kMaxDerivative), minus_limit = _mm_set1_pd(-kMaxDerivative);
  for (int i = 0; i < count; i += 2) {
    const __m128d bx = _mm_load_pd(run.b0 + i), by = _mm_load_pd(run.b1 + i), bz = _mm_load_pd(run.b2 + i);
    const __m128d q = _mm_add_pd(_mm_add_pd(_mm_mul_pd(bx, w0), _mm_mul_pd(by, w1)), _mm_mul_pd(bz, w2));
    const __m128d valid = _mm_cmpgt_pd(q, _mm_setzero_pd());  // else both derivatives are 0
    const __m128d inv_q = _mm_div_pd(_mm_set1_pd(1.0), q);
    const __m128d u =
        _mm_mul_pd(_mm_add_pd(_mm_add_pd(_mm_mul_pd(bx, u0), _mm_mul_pd(by, u1)), _mm_mul_pd(bz, u2)), inv_q);
    const __m128d v =
        _mm_mul_pd(_mm_add_pd(_mm_add_pd(_mm_mul_pd(bx, v0), _mm_mul_pd(by, v1)), _mm_mul_pd(bz, v2)), inv_q);
    // finite_derivative((d_plane - uv * dq) * inv_q), or 0 where q is not positive.
    const auto derivative = [&](__m128d d_plane, __m128d uv, __m128d dq) {
      const __m128d d = _mm_mul_pd(_mm_sub_pd(d_plane, _mm_mul_pd(uv, dq)), inv_q);
      return _mm_cvtpd_ps(_mm_and_pd(_mm_max_pd(_mm_min_pd(d, limit), minus_limit), valid));
    };
    const __m128 dx = _mm_unpacklo_ps(derivative(du_dx, u, dq_dx), derivative(dv_dx, v, dq_dx));
    const __m128 dy = _mm_unpacklo_ps(derivative(du_dy, u, dq_dy), derivative(dv_dy, v, dq_dy));
    _mm_storeu_ps(&fragments[i].duv_dx.x, _mm_movelh_ps(dx, dy));
    _mm_storeu_ps(&fragments[i + 1].duv_dx.x, _mm_movehl_ps(dy, dx));
  }
}

// ---- AVX2: four doubles a group --------------------------------------------------------------

[[gnu::target("avx2")]] void barycentrics_and_depth_avx2(const EdgeRun& edges, double inv_area,
                                                         const DepthPlane& plane, int count, RunArrays& run) {
  if (exact_in_double(edges, count)) {
    const __m256d scale = _mm256_set1_pd(inv_area);
    const __m256d e0 = _mm256_set1_pd(double(edges.first[0])), s0 = _mm256_set1_pd(double(edges.step[0]));
    const __m256d e1 = _mm256_set1_pd(double(edges.first[1])), s1 = _mm256_set1_pd(double(edges.step[1]));
    const __m256d e2 = _mm256_set1_pd(double(edges.first[2])), s2 = _mm256_set1_pd(double(edges.step[2]));
    __m256d k = _mm256_set_pd(3.0, 2.0, 1.0, 0.0);
    for (int i = 0; i < count; i += 4, k = _mm256_add_pd(k, _mm256_set1_pd(4.0))) {
      _mm256_store_pd(run.b0 + i, _mm256_mul_pd(_mm256_add_pd(e0, _mm256_mul_pd(k, s0)), scale));
      _mm256_store_pd(run.b1 + i, _mm256_mul_pd(_mm256_add_pd(e1, _mm256_mul_pd(k, s1)), scale));
      _mm256_store_pd(run.b2 + i, _mm256_mul_pd(_mm256_add_pd(e2, _mm256_mul_pd(k, s2)), scale));
    }
  } else {
    barycentrics_scalar(edges, inv_area, count, run);
  }
  const __m256d d0 = _mm256_set1_pd(plane.d[0]), d1 = _mm256_set1_pd(plane.d[1]);
  const __m256d d2 = _mm256_set1_pd(plane.d[2]), offset = _mm256_set1_pd(plane.offset);
  const __m256d one = _mm256_set1_pd(1.0), zero = _mm256_setzero_pd();
  for (int i = 0; i < count; i += 4) {
    __m256d z = _mm256_add_pd(_mm256_mul_pd(_mm256_load_pd(run.b0 + i), d0),
                              _mm256_mul_pd(_mm256_load_pd(run.b1 + i), d1));
    z = _mm256_add_pd(_mm256_add_pd(z, _mm256_mul_pd(_mm256_load_pd(run.b2 + i), d2)), offset);
    z = _mm256_max_pd(_mm256_min_pd(z, one), zero);
    _mm_store_ps(run.depth + i, _mm256_cvtpd_ps(z));
  }
}

// finite_derivative((d_plane - uv * dq) * inv_q), or 0 where q is not positive.
[[gnu::target("avx2"), gnu::always_inline]] inline __m128 derivative_avx2(__m256d d_plane, __m256d uv, __m256d dq,
                                                                         __m256d inv_q, __m256d valid,
                                                                         __m256d limit, __m256d minus_limit) {
  const __m256d d = _mm256_mul_pd(_mm256_sub_pd(d_plane, _mm256_mul_pd(uv, dq)), inv_q);
  return _mm256_cvtpd_ps(_mm256_and_pd(_mm256_max_pd(_mm256_min_pd(d, limit), minus_limit), valid));
}

[[gnu::target("avx2")]] void derivatives_avx2(const PerspectivePlanes& planes, const RunArrays& run, int count,
                                              Fragment* fragments) {
  const __m256d w0 = _mm256_set1_pd(planes.inv_w[0]), w1 = _mm256_set1_pd(planes.inv_w[1]);
  const __m256d w2 = _mm256_set1_pd(planes.inv_w[2]);
  const __m256d u0 = _mm256_set1_pd(planes.uv_over_w[0].x), u1 = _mm256_set1_pd(planes.uv_over_w[1].x);
  const __m256d u2 = _mm256_set1_pd(planes.uv_over_w[2].x);
  const __m256d v0 = _mm256_set1_pd(planes.uv_over_w[0].y), v1 = _mm256_set1_pd(planes.uv_over_w[1].y);
  const __m256d v2 = _mm256_set1_pd(planes.uv_over_w[2].y);
  const __m256d dq_dx = _mm256_set1_pd(planes.dq_dx), dq_dy = _mm256_set1_pd(planes.dq_dy);
  const __m256d du_dx = _mm256_set1_pd(planes.du_dx.x), dv_dx = _mm256_set1_pd(planes.du_dx.y);
  const __m256d du_dy = _mm256_set1_pd(planes.du_dy.x), dv_dy = _mm256_set1_pd(planes.du_dy.y);
  const __m256d limit = _mm256_set1_pd(kMaxDerivative), minus_limit = _mm256_set1_pd(-kMaxDerivative);
  for (int i = 0; i < count; i += 4) {
    const __m256d bx = _mm256_load_pd(run.b0 + i), by = _mm256_load_pd(run.b1 + i);
    const __m256d bz = _mm256_load_pd(run.b2 + i);
    const __m256d q =
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(bx, w0), _mm256_mul_pd(by, w1)), _mm256_mul_pd(bz, w2));
    const __m256d valid = _mm256_cmp_pd(q, _mm256_setzero_pd(), _CMP_GT_OQ);  // else both derivatives are 0
    const __m256d inv_q = _mm256_div_pd(_mm256_set1_pd(1.0), q);
    const __m256d u = _mm256_mul_pd(
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(bx, u0), _mm256_mul_pd(by, u1)), _mm256_mul_pd(bz, u2)), inv_q);
    const __m256d v = _mm256_mul_pd(
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(bx, v0), _mm256_mul_pd(by, v1)), _mm256_mul_pd(bz, v2)), inv_q);
    // Rows du/dx, dv/dx, du/dy, dv/dy of four fragments, transposed to one row per fragment.
    __m128 r0 = derivative_avx2(du_dx, u, dq_dx, inv_q, valid, limit, minus_limit);
    __m128 r1 = derivative_avx2(dv_dx, v, dq_dx, inv_q, valid, limit, minus_limit);
    __m128 r2 = derivative_avx2(du_dy, u, dq_dy, inv_q, valid, limit, minus_limit);
    __m128 r3 = derivative_avx2(dv_dy, v, dq_dy, inv_q, valid, limit, minus_limit);
    _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
    _mm_storeu_ps(&fragments[i].duv_dx.x, r0);
    _mm_storeu_ps(&fragments[i + 1].duv_dx.x, r1);
    _mm_storeu_ps(&fragments[i + 2].duv_dx.x, r2);
    _mm_storeu_ps(&fragments[i + 3].duv_dx.x, r3);
  }
}

// Eight floats from eight doubles (each rounded to nearest, as float(double)).
[[gnu::target("avx2"), gnu::always_inline]] inline __m256 floats_avx2(const double* d) {
  return _mm256_set_m128(_mm256_cvtpd_ps(_mm256_load_pd(d + 4)), _mm256_cvtpd_ps(_mm256_load_pd(d)));
}

// The reference perspective_barycentrics and interpolate_uv on eight lanes, with their operations
// in their order: weighted = screen * inv_w; sum = (x + y) + z; screen where the sum is 0 or not
// finite, else weighted / sum (a division per component); then (b.x uv0 + b.y uv1) + b.z uv2.
[[gnu::target("avx2")]] void perspective_uv_avx2(vec3 inv_w, const vec2 (&uv)[3], const RunArrays& run, int count,
                                                 Fragment* fragments) {
  const __m256 w0 = _mm256_set1_ps(inv_w.x), w1 = _mm256_set1_ps(inv_w.y), w2 = _mm256_set1_ps(inv_w.z);
  const __m256 u0 = _mm256_set1_ps(uv[0].x), u1 = _mm256_set1_ps(uv[1].x), u2 = _mm256_set1_ps(uv[2].x);
  const __m256 v0 = _mm256_set1_ps(uv[0].y), v1 = _mm256_set1_ps(uv[1].y), v2 = _mm256_set1_ps(uv[2].y);
  const __m256 infinity = _mm256_set1_ps(INFINITY);
  const __m256 magnitude = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
  alignas(32) float x[8], y[8], z[8], u[8], v[8];
  for (int i = 0; i < count; i += 8) {
    const __m256 sx = floats_avx2(run.b0 + i), sy = floats_avx2(run.b1 + i), sz = floats_avx2(run.b2 + i);
    const __m256 wx = _mm256_mul_ps(sx, w0), wy = _mm256_mul_ps(sy, w1), wz = _mm256_mul_ps(sz, w2);
    const __m256 sum = _mm256_add_ps(_mm256_add_ps(wx, wy), wz);
    // sum == 0 (either sign) or |sum| not below infinity (Inf or NaN): the screen barycentrics.
    const __m256 keep_screen = _mm256_or_ps(_mm256_cmp_ps(sum, _mm256_setzero_ps(), _CMP_EQ_OQ),
                                            _mm256_cmp_ps(_mm256_and_ps(sum, magnitude), infinity, _CMP_NLT_UQ));
    const __m256 bx = _mm256_blendv_ps(_mm256_div_ps(wx, sum), sx, keep_screen);
    const __m256 by = _mm256_blendv_ps(_mm256_div_ps(wy, sum), sy, keep_screen);
    const __m256 bz = _mm256_blendv_ps(_mm256_div_ps(wz, sum), sz, keep_screen);
    _mm256_store_ps(x, bx);
    _mm256_store_ps(y, by);
    _mm256_store_ps(z, bz);
    _mm256_store_ps(u, _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(bx, u0), _mm256_mul_ps(by, u1)),
                                     _mm256_mul_ps(bz, u2)));
    _mm256_store_ps(v, _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(bx, v0), _mm256_mul_ps(by, v1)),
                                     _mm256_mul_ps(bz, v2)));
    const int lanes = count - i < 8 ? count - i : 8;
    for (int k = 0; k < lanes; ++k) {
      fragments[i + k].barycentric = vec3(x[k], y[k], z[k]);
      fragments[i + k].uv = vec2(u[k], v[k]);
    }
  }
}

#endif  // TEXEL_KERNELS_X86

KernelIsa best_isa() {
#if TEXEL_KERNELS_X86
  static const KernelIsa best = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") ? KernelIsa::Avx2 : KernelIsa::Sse2;
  }();
  return best;
#else
  return KernelIsa::Scalar;
#endif
}

// The ISA to run: the chosen one if this CPU has it, else the best it has.
KernelIsa active_isa() {
  const KernelIsa chosen = chosen_isa.load(std::memory_order_relaxed);
  const KernelIsa best = best_isa();
  return chosen == KernelIsa::Best || int(chosen) > int(best) ? best : chosen;
}

}  // namespace

void choose_kernel_isa(KernelIsa isa) { chosen_isa.store(isa, std::memory_order_relaxed); }

void run_barycentrics_and_depth(const EdgeRun& edges, double inv_area, const DepthPlane& plane, int count,
                                RunArrays& run) {
  switch (active_isa()) {
#if TEXEL_KERNELS_X86
    case KernelIsa::Avx2:
      barycentrics_and_depth_avx2(edges, inv_area, plane, count, run);
      return;
    case KernelIsa::Sse2:
      barycentrics_and_depth_sse2(edges, inv_area, plane, count, run);
      return;
#endif
    default:
      barycentrics_scalar(edges, inv_area, count, run);
      depths_scalar(plane, count, run);
  }
}

void run_derivatives(const PerspectivePlanes& planes, const RunArrays& run, int count, Fragment* fragments) {
  switch (active_isa()) {
#if TEXEL_KERNELS_X86
    case KernelIsa::Avx2:
      derivatives_avx2(planes, run, count, fragments);
      return;
    case KernelIsa::Sse2:
      derivatives_sse2(planes, run, count, fragments);
      return;
#endif
    default:
      derivatives_scalar(planes, run, count, fragments);
  }
}

void run_perspective_uv(vec3 inv_w, const vec2 (&uv)[3], const RunArrays& run, int count, Fragment* fragments) {
  switch (active_isa()) {
#if TEXEL_KERNELS_X86
    case KernelIsa::Avx2:
      perspective_uv_avx2(inv_w, uv, run, count, fragments);
      return;
#endif
    default:  // SSE2 has no faster way than the calls: four lanes pay for the conversions
      perspective_uv_scalar(inv_w, uv, run, count, fragments);
  }
}

}  // namespace texel::pipeline_detail
