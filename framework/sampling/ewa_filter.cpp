#include "framework/sampling/ewa_filter.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "framework/sampling/sample_composition.hpp"

namespace texel {
namespace {

// A derivative component made safe for the ellipse arithmetic: NaN -> 0, then +-2^60 at most
// (squares and products of two of them stay far inside double's range).
double bounded_component(float d) {
  if (std::isnan(d)) return 0.0;
  return double(std::min(std::max(d, -sampling_detail::kMaxTexelDerivative), sampling_detail::kMaxTexelDerivative));
}

// The larger eigenvalue of J J^T = [[C, -B/2], [-B/2, A]]: the squared major semi-axis.
double major_squared(const EwaEllipse& e) { return 0.5 * ((e.a + e.c) + std::hypot(e.a - e.c, e.b)); }

constexpr int kWeightEntries = 128;

struct WeightTable {
  std::array<float, kWeightEntries> weight{};
  WeightTable() {
    const double edge = std::exp(-double(kEwaAlpha));
    for (int k = 0; k < kWeightEntries; ++k) {
      const double r2 = (k + 0.5) / kWeightEntries;  // the midpoint: every entry is > 0
      weight[std::size_t(k)] = float(std::exp(-double(kEwaAlpha) * r2) - edge);
    }
  }
};

const WeightTable kWeights;

// The center's coordinate in a level's texels (texel centers at the integers). Periodic
// wraps first drop whole periods (exact), so the offsets keep their precision far from the
// origin. NaN becomes `lo`; beyond [lo, hi] on a clamped axis every texel the ellipse covers
// wraps to the same edge texel (or the border), as it still does at lo or hi, so clamping the
// center there changes no texel read and keeps the indices within int.
float center_coordinate(float u, Wrap mode, int size, float extent) {
  const float x = sampling_detail::rebase(u, mode) * float(size) - 0.5f;
  const float lo = -extent - 2.0f;
  const float hi = 2.0f * float(size) + extent + 1.0f;
  return std::min(std::max(lo, x), hi);  // lo first: max(lo, NaN) is lo
}

// floor and ceil to int of |x| < 2^31 without a libm call (the box's lines are within it).
int floor_to_int(float x) {
  const int truncated = int(x);
  return truncated - int(x < float(truncated));
}
int ceil_to_int(float x) {
  const int truncated = int(x);
  return truncated + int(x > float(truncated));
}

// An index from lab code, made safe to read with: -1 (the border) or a texel of the axis.
int safe_index(int index, int size) { return std::clamp(index, -1, size - 1); }

}  // namespace

EwaEllipse ewa_ellipse(dvec2 first, dvec2 second) {
  const double cross = first.x * second.y - second.x * first.y;
  return {first.y * first.y + second.y * second.y, -2.0 * (first.x * first.y + second.x * second.y),
          first.x * first.x + second.x * second.x, cross * cross};
}

EwaFootprint ewa_footprint(vec2 dtexel_dx, vec2 dtexel_dy, float max_anisotropy) {
  const dvec2 dx(bounded_component(dtexel_dx.x), bounded_component(dtexel_dx.y));
  const dvec2 dy(bounded_component(dtexel_dy.x), bounded_component(dtexel_dy.y));
  const EwaEllipse e = ewa_ellipse(dx, dy);
  // The eigenvalues of J J^T are the squared semi-axes; their product is F, which gives the
  // smaller one without the cancellation of (A + C - root) / 2.
  const double major2 = major_squared(e);
  const double minor2 = major2 > 0.0 ? std::clamp(e.f / major2, 0.0, major2) : 0.0;
  // The major axis's direction: the eigenvector for major2, at angle atan2(-B, C - A) / 2.
  const double angle = 0.5 * std::atan2(-e.b, e.c - e.a);
  const dvec2 along(std::cos(angle), std::sin(angle));
  const double limit = std::isnan(max_anisotropy) ? 1.0 : std::clamp(double(max_anisotropy), 1.0, 16.0);
  EwaFootprint footprint;
  footprint.major = std::sqrt(major2);
  footprint.minor = std::max(std::sqrt(minor2), footprint.major / limit);
  footprint.major_axis = footprint.major * along;
  footprint.minor_axis = footprint.minor * dvec2(-along.y, along.x);
  return footprint;
}

float ewa_lod(double minor, float bias, float min_lod, float max_lod) {
  const float lambda = float(std::log2(minor)) + bias;  // log2(0) = -inf; minor is never NaN
  return std::min(std::max(lambda, min_lod), max_lod);
}

EwaEllipse ewa_level_ellipse(const EwaFootprint& footprint, vec2 level_scale) {
  const dvec2 scale(level_scale);
  EwaEllipse e = ewa_ellipse(scale * footprint.major_axis, scale * footprint.minor_axis);
  // The cap: coefficients are squared lengths, so shrinking the axes by k scales them by k^2.
  const double major2 = major_squared(e);
  if (major2 > kEwaMaxRadius * kEwaMaxRadius) {
    const double shrink = kEwaMaxRadius * kEwaMaxRadius / major2;
    e.a *= shrink;
    e.b *= shrink;
    e.c *= shrink;
  }
  e.a += 1.0;
  e.c += 1.0;
  e.f = e.a * e.c - 0.25 * e.b * e.b;  // >= 1: both eigenvalues of the grown matrix are >= 1
  return e;
}

float ewa_weight(float r2) {
  if (!(r2 < 1.0f)) return 0.0f;
  const int k = std::max(int(r2 * float(kWeightEntries)), 0);  // a rounding-negative r2 -> 0
  return kWeights.weight[std::size_t(std::min(k, kWeightEntries - 1))];
}

vec4 ewa_level_average(const TextureLevel& level, vec2 uv, const EwaEllipse& ellipse, const WrapModes& wrap,
                       WrapIndexFunction wrap_index, std::uint64_t& texels) {
  const float a = float(ellipse.a), b = float(ellipse.b), c = float(ellipse.c);
  const float inverse_f = float(1.0 / ellipse.f);
  // The bounding box's half-sizes: sqrt(C F / (AC - B^2/4)) = sqrt(C) across u, sqrt(A) across v.
  const float u_extent = std::sqrt(c), v_extent = std::sqrt(a);
  const float s = center_coordinate(uv.x, wrap.u, level.width, u_extent);
  const float t = center_coordinate(uv.y, wrap.v, level.height, v_extent);
  const int i0 = int(std::ceil(s - u_extent));
  const int i1 = std::min(int(std::floor(s + u_extent)), i0 + kEwaMaxSpan - 1);
  const int j0 = int(std::ceil(t - v_extent));
  const int j1 = std::min(int(std::floor(t + v_extent)), j0 + kEwaMaxSpan - 1);

  // Every column and row is wrapped once.
  std::array<int, kEwaMaxSpan> columns, rows;
  for (int i = i0; i <= i1; ++i) columns[std::size_t(i - i0)] = safe_index(wrap_index(i, level.width, wrap.u), level.width);
  for (int j = j0; j <= j1; ++j) rows[std::size_t(j - j0)] = safe_index(wrap_index(j, level.height, wrap.v), level.height);

  // The ellipse is walked in lines along its longer side of the box (rows when it is wider
  // than tall, else columns): a footprint seen at a grazing angle is tall and one or two texels
  // wide, and each line costs a square root. With e the offset along the line and d the line's:
  // Q = P e^2 + B e d + R d^2, where (P, R) is (A, C) for rows and (C, A) for columns.
  const bool by_rows = a <= c;
  const float p = by_rows ? a : c, r = by_rows ? c : a;
  const float inverse_p = 1.0f / p;  // P >= 1
  const float line_center = by_rows ? s : t, across_center = by_rows ? t : s;
  const int line_lo = by_rows ? i0 : j0, line_hi = by_rows ? i1 : j1;
  const int across_lo = by_rows ? j0 : i0, across_hi = by_rows ? j1 : i1;
  const int* along_index = by_rows ? columns.data() : rows.data();
  const int* across_index = by_rows ? rows.data() : columns.data();

  vec4 sum(0.0f);
  float weight_sum = 0.0f;
  std::uint64_t read = 0;
  for (int k = across_lo; k <= across_hi; ++k) {
    const float d = float(k) - across_center;
    // The line's span inside the ellipse: P e^2 + (B d) e + (R d^2 - F) <= 0.
    const float half_b = 0.5f * b * d;
    const float discriminant = half_b * half_b - p * (r * d * d - float(ellipse.f));
    if (!(discriminant >= 0.0f)) continue;
    const float root = std::sqrt(discriminant);
    const int first = std::max(line_lo, ceil_to_int(line_center + (-half_b - root) * inverse_p));
    const int last = std::min(line_hi, floor_to_int(line_center + (-half_b + root) * inverse_p));
    const int across_texel = across_index[k - across_lo];
    for (int m = first; m <= last; ++m) {
      const float e = float(m) - line_center;
      const float weight = ewa_weight((p * e * e + b * e * d + r * d * d) * inverse_f);
      if (weight == 0.0f) continue;
      const int along_texel = along_index[m - line_lo];
      const int column = by_rows ? along_texel : across_texel;
      const int row = by_rows ? across_texel : along_texel;
      const vec4& texel = column >= 0 && row >= 0 ? level.at(column, row) : wrap.border_color;
      sum += weight * texel;
      weight_sum += weight;
      ++read;
    }
  }
  texels += read;
  // The ellipse holds a disk of radius 1 (its semi-axes are >= 1), hence a texel center within
  // sqrt(2)/2 of its center, whose weight is > 0; the test is only a guard.
  return weight_sum > 0.0f ? sum / weight_sum : vec4(0.0f);
}

}  // namespace texel
