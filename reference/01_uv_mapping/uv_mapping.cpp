// Lab 01 — reference bodies. The lookups are the renderer's hot path; their pieces live in
// lookup_kernels.hpp, shared with the fused reference sampler.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "labs/01_uv_mapping/uv_mapping.hpp"
#include "reference/01_uv_mapping/lookup_kernels.hpp"

namespace texel::uv_mapping::reference {

vec2 sphere_uv(vec3 point, vec3 center) {
  // In double, and theta as atan2(distance from the axis, z - z_c): the same angle as
  // arccos((z - z_c) / R), but well conditioned at the poles, where arccos loses half the digits.
  const double x = double(point.x) - double(center.x);
  const double y = double(point.y) - double(center.y);
  const double z = double(point.z) - double(center.z);
  const double theta = std::atan2(std::hypot(x, y), z);  // in [0, pi]; a point at the center gets 0
  double phi = (x == 0.0 && y == 0.0) ? 0.0 : std::atan2(y, x);
  if (phi < 0.0) phi += 2.0 * std::numbers::pi;
  const float u = float(phi / (2.0 * std::numbers::pi));
  const float v = float((std::numbers::pi - theta) / std::numbers::pi);
  // phi just below 2 pi can round to u = 1; the contract says phi < 2 pi, so stay below 1.
  return {std::min(u, 1.0f - 0x1p-24f), v};
}

vec2 interpolate_uv(vec3 barycentric, vec2 uv0, vec2 uv1, vec2 uv2) {
  return barycentric.x * uv0 + barycentric.y * uv1 + barycentric.z * uv2;
}

int wrap_index(int index, int size, Wrap mode) {
  if (size < 1) return 0;  // no level has zero texels; any answer is as good as another
  switch (mode) {
    case Wrap::Repeat: {
      const int r = index % size;
      return r < 0 ? r + size : r;
    }
    case Wrap::MirroredRepeat: {
      const long long period = 2LL * size;  // 2n overflows int for n >= 2^30
      long long m = index % period;
      if (m < 0) m += period;
      const long long a = m - size;
      const long long mirrored = a >= 0 ? a : -1 - a;
      return int((size - 1) - mirrored);
    }
    case Wrap::ClampToEdge:
      return std::clamp(index, 0, size - 1);
    case Wrap::ClampToBorder:
      return (index >= 0 && index < size) ? index : -1;
  }
  return 0;
}

vec4 lookup_nearest(const TextureLevel& level, vec2 uv, const WrapModes& wrap) {
  return kernels::with_wrap_pair(wrap.u, wrap.v, [&]<Wrap U, Wrap V>() TEXEL_KERNEL_LAMBDA {
    return kernels::nearest<U, V>(level, kernels::prepare<U, V>(uv), wrap);
  });
}

vec4 lookup_bilinear(const TextureLevel& level, vec2 uv, const WrapModes& wrap) {
  if (wrap.u == Wrap::Repeat && wrap.v == Wrap::Repeat) return simd::to_vec4(kernels::bilinear_repeat_at(level, uv));
  return kernels::with_wrap_pair(wrap.u, wrap.v, [&]<Wrap U, Wrap V>() TEXEL_KERNEL_LAMBDA {
    return kernels::bilinear<U, V>(level, kernels::prepare<U, V>(uv), wrap);
  });
}

}  // namespace texel::uv_mapping::reference
