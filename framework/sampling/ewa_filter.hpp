#pragma once
// Elliptical weighted average (EWA) texture filtering: Greene and Heckbert 1986, Heckbert 1989.
// The pixel's footprint in the texture is the ellipse spanned by the two texel-space
// derivatives; EWA averages the texels whose centers lie inside it, each weighted by a
// Gaussian of its distance from the center measured in the ellipse's own metric. A reference
// filter of the framework (Sampler::footprint = FootprintFilter::Ewa), not a lab step.
//
// The steps, each a pure function so that the tests can check them one by one:
//   ewa_ellipse      the implicit quadratic of the ellipse two vectors span
//   ewa_footprint    its true semi-axes, the minor one lengthened to meet max_anisotropy
//   ewa_lod          lambda from the minor axis (the level where it is one or two texels)
//   ewa_level_ellipse  the footprint in one level's texels, capped, at least one texel wide
//   ewa_level_average  the Gaussian-weighted sum over that ellipse, with the sampler's wraps
#include <cstdint>

#include "framework/core/types.hpp"
#include "framework/texture/sampler.hpp"
#include "framework/texture/texture.hpp"

namespace texel {

// A wrap function of lab 01's contract (uv_mapping::*::wrap_index): -1 means the border.
using WrapIndexFunction = int (*)(int index, int size, Wrap mode);

// A u^2 + B u v + C v^2 <= F: the ellipse around a lookup's center, u and v in texels.
struct EwaEllipse {
  double a = 0.0;
  double b = 0.0;
  double c = 0.0;
  double f = 0.0;
};

// The ellipse {s * first + t * second : s^2 + t^2 <= 1}, with first = (du/dx, dv/dx) and
// second = (du/dy, dv/dy): A = dv_x^2 + dv_y^2, B = -2 (du_x dv_x + du_y dv_y),
// C = du_x^2 + du_y^2, F = (du_x dv_y - du_y dv_x)^2. (F = AC - B^2/4: it is the inverse of the
// matrix J J^T, J = [first second], scaled by its determinant.)
EwaEllipse ewa_ellipse(dvec2 first, dvec2 second);

// The footprint's semi-axes in texels of the base level, perpendicular to each other.
struct EwaFootprint {
  dvec2 major_axis{0.0};  // the longer semi-axis (a vector)
  dvec2 minor_axis{0.0};  // the shorter one, after the anisotropy clamp
  double major = 0.0;     // their lengths
  double minor = 0.0;
};

// The true semi-axes of the ellipse the derivatives span (the square roots of the eigenvalues
// of J J^T, not the derivatives' lengths, which differ when the derivatives are not
// perpendicular); the minor axis is lengthened to major / max_anisotropy where it is shorter,
// so that major / minor <= max_anisotropy (clamped to [1, 16]; NaN counts as 1). NaN
// derivative components count as 0, and every component is clamped to +-2^60 first.
EwaFootprint ewa_footprint(vec2 dtexel_dx, vec2 dtexel_dy, float max_anisotropy);

// lambda = clamp(log2(minor) + bias, min_lod, max_lod): at level floor(lambda) the minor axis
// is one to two texels long. -infinity bounded by min_lod for a zero minor axis (never NaN).
float ewa_lod(double minor, float bias, float min_lod, float max_lod);

// The ellipse of a level: the footprint's axes scaled by `level_scale` (the level's size over
// the base level's, per axis); if its major semi-axis is then longer than kEwaMaxRadius
// texels (which needs lambda clamped, by max_lod or the top of the pyramid, or a non-square
// texture whose short side has stopped halving; else it is < 16 * 2 texels), the ellipse is
// shrunk about its center to that length; last, 1 is added to A and C (Heckbert: the
// ellipse grows by one texel of reconstruction filter, which also makes it non-degenerate),
// and F = AC - B^2/4.
constexpr double kEwaMaxRadius = 32.0;
EwaEllipse ewa_level_ellipse(const EwaFootprint& footprint, vec2 level_scale);

// The Gaussian's falloff: weight(r^2) = exp(-alpha r^2) - exp(-alpha) for r^2 = Q / F < 1,
// which is 0 at the ellipse's edge, so a texel crossing the edge changes nothing abruptly.
constexpr float kEwaAlpha = 2.0f;
// The weight of a texel center at normalized squared radius r2 (0 outside the ellipse):
// a table of 128 entries over [0, 1), each the weight at its interval's midpoint.
float ewa_weight(float r2);

// The most texels one level's average reads: the ellipse's bounding box is at most
// 2 sqrt(C) + 1 columns by 2 sqrt(A) + 1 rows, and A, C <= kEwaMaxRadius^2 + 1.
constexpr int kEwaMaxSpan = 2 * 33 + 1;
constexpr int kEwaMaxTexels = kEwaMaxSpan * kEwaMaxSpan;

// The weighted average over the texel centers of `level` inside `ellipse` (centered on uv),
// each texel index wrapped by `wrap_index` with the sampler's modes (a border index reads the
// border color). Adds the number of texels read to `texels` (at most kEwaMaxTexels).
vec4 ewa_level_average(const TextureLevel& level, vec2 uv, const EwaEllipse& ellipse, const WrapModes& wrap,
                       WrapIndexFunction wrap_index, std::uint64_t& texels);

}  // namespace texel
