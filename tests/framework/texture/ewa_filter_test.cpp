// The EWA filter (framework/sampling/ewa_filter.hpp): its ellipse and axes against values
// computed by hand, and whole lookups on textures whose answer is known without the filter:
// constants, linear ramps, a checker's mean, a black/white edge under each wrap mode.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "framework/sampling/ewa_filter.hpp"
#include "framework/sampling/sample_texture.hpp"
#include "framework/texture/procedural.hpp"
#include "tests/framework/texture/texture_test_support.hpp"

namespace texel {
namespace {

using testing::finite4;
using testing::level_from;
using testing::near4;

Sampler ewa_sampler(Wrap wrap = Wrap::Repeat, float max_anisotropy = 16.0f) {
  Sampler sampler;
  sampler.footprint = FootprintFilter::Ewa;
  sampler.max_anisotropy = max_anisotropy;
  sampler.wrap.u = sampler.wrap.v = wrap;
  return sampler;
}

// Derivatives given in texels of the base level.
vec4 sample_texels(const Texture2D& texture, const Sampler& sampler, vec2 uv, vec2 dx, vec2 dy,
                   ShadingCounters& counters, SampleTrace* trace = nullptr) {
  const vec2 size(float(texture.width()), float(texture.height()));
  return sample_texture(texture, sampler, uv, dx / size, dy / size, SamplingLabs{}, counters, trace);
}

// ---- the ellipse and its axes ---------------------------------------------------------------

TEST(EwaEllipse, AxisAlignedCoefficientsAreTheHandComputedOnes) {
  // Semi-axes 4 along u and 2 along v: u^2/16 + v^2/4 <= 1, times 64: 4 u^2 + 16 v^2 <= 64.
  const EwaEllipse e = ewa_ellipse({4.0, 0.0}, {0.0, 2.0});
  EXPECT_EQ(e.a, 4.0);
  EXPECT_EQ(e.b, 0.0);
  EXPECT_EQ(e.c, 16.0);
  EXPECT_EQ(e.f, 64.0);
  // Perpendicular derivatives of equal length sqrt(2) at 45 degrees: the circle u^2 + v^2 <= 2.
  const EwaEllipse circle = ewa_ellipse({1.0, 1.0}, {-1.0, 1.0});
  EXPECT_EQ(circle.a, 2.0);
  EXPECT_EQ(circle.b, 0.0);
  EXPECT_EQ(circle.c, 2.0);
  EXPECT_EQ(circle.f, 4.0);
}

TEST(EwaEllipse, TheSpanningVectorsEndOnTheEllipse) {
  // first = (2, 1), second = (0, 3): A = 1 + 9, B = -2 (2 + 0), C = 4 + 0, F = (6 - 0)^2.
  const dvec2 first(2.0, 1.0), second(0.0, 3.0);
  const EwaEllipse e = ewa_ellipse(first, second);
  EXPECT_EQ(e.a, 10.0);
  EXPECT_EQ(e.b, -4.0);
  EXPECT_EQ(e.c, 4.0);
  EXPECT_EQ(e.f, 36.0);
  // Every cos(t) first + sin(t) second is on the boundary: Q = F.
  for (double angle : {0.0, 0.5, 1.0, 2.0, 3.0, 4.5}) {
    const dvec2 p = std::cos(angle) * first + std::sin(angle) * second;
    EXPECT_NEAR(e.a * p.x * p.x + e.b * p.x * p.y + e.c * p.y * p.y, e.f, 1e-12) << "angle " << angle;
  }
}

TEST(EwaFootprint, SemiAxesAreTheEllipsesNotTheDerivativesLengths) {
  // dx = (2, 0), dy = (2, 2): J J^T = [[8, 4], [4, 4]], eigenvalues 6 +- 2 sqrt(5) (the
  // derivatives' lengths, 2 and 2 sqrt(2), are not the axes). The major axis's eigenvector
  // solves (8 - l) x + 4 y = 0: y / x = (sqrt(5) - 1) / 2.
  const EwaFootprint f = ewa_footprint({2.0f, 0.0f}, {2.0f, 2.0f}, 16.0f);
  EXPECT_NEAR(f.major * f.major, 6.0 + 2.0 * std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(f.minor * f.minor, 6.0 - 2.0 * std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(f.major_axis.y / f.major_axis.x, (std::sqrt(5.0) - 1.0) / 2.0, 1e-12);
  EXPECT_NEAR(f.major_axis.x * f.minor_axis.x + f.major_axis.y * f.minor_axis.y, 0.0, 1e-12);  // perpendicular
}

TEST(EwaFootprint, EccentricityIsClampedByLengtheningTheMinorAxis) {
  const EwaFootprint f = ewa_footprint({1000.0f, 0.0f}, {0.0f, 0.001f}, 16.0f);
  EXPECT_NEAR(f.major, 1000.0, 1e-9);
  EXPECT_NEAR(f.minor, 1000.0 / 16.0, 1e-9);
  EXPECT_NEAR(ewa_footprint({1000.0f, 0.0f}, {0.0f, 0.001f}, 1.0f).minor, 1000.0, 1e-9);  // isotropic: a circle
  // Out-of-range limits: NaN counts as 1, 64 as 16.
  EXPECT_NEAR(ewa_footprint({1000.0f, 0.0f}, {0.0f, 0.001f}, std::nanf("")).minor, 1000.0, 1e-9);
  EXPECT_NEAR(ewa_footprint({1000.0f, 0.0f}, {0.0f, 0.001f}, 64.0f).minor, 1000.0 / 16.0, 1e-9);
}

TEST(EwaLevelEllipse, GrowsByOneTexelAndIsCappedAtTheMaximumRadius) {
  // Semi-axes 8 and 2 along u and v, at a level of half the size: 4 and 1, then + 1 on A, C.
  const EwaFootprint f = ewa_footprint({8.0f, 0.0f}, {0.0f, 2.0f}, 16.0f);
  const EwaEllipse e = ewa_level_ellipse(f, {0.5f, 0.5f});
  EXPECT_NEAR(e.a, 1.0 + 1.0, 1e-12);
  EXPECT_NEAR(e.c, 16.0 + 1.0, 1e-12);
  EXPECT_NEAR(e.b, 0.0, 1e-12);
  EXPECT_NEAR(e.f, 2.0 * 17.0, 1e-12);
  // A footprint of 1000 x 500 texels read in the base level: shrunk to 32 x 16, then + 1.
  const EwaEllipse capped = ewa_level_ellipse(ewa_footprint({1000.0f, 0.0f}, {0.0f, 500.0f}, 16.0f), {1.0f, 1.0f});
  EXPECT_NEAR(capped.c, 32.0 * 32.0 + 1.0, 1e-9);
  EXPECT_NEAR(capped.a, 16.0 * 16.0 + 1.0, 1e-9);
}

TEST(EwaLod, IsLog2OfTheMinorAxisWithBiasAndClamps) {
  EXPECT_FLOAT_EQ(ewa_lod(8.0, 0.0f, -1000.0f, 1000.0f), 3.0f);
  EXPECT_FLOAT_EQ(ewa_lod(8.0, 0.5f, -1000.0f, 1000.0f), 3.5f);
  EXPECT_FLOAT_EQ(ewa_lod(8.0, 0.0f, -1000.0f, 2.0f), 2.0f);
  EXPECT_EQ(ewa_lod(0.0, 0.0f, -1000.0f, 1000.0f), -1000.0f);  // a zero axis: min_lod, not NaN
}

TEST(EwaWeight, FallsFromNearOneToZeroAtTheEdge) {
  // exp(-2 r^2) - exp(-2) at the table's midpoints: 1 - e^-2 - (a little) at 0, 0 at r^2 >= 1.
  EXPECT_NEAR(ewa_weight(0.0f), float(std::exp(-2.0 * 0.5 / 128) - std::exp(-2.0)), 1e-6);
  EXPECT_GT(ewa_weight(0.999f), 0.0f);
  EXPECT_EQ(ewa_weight(1.0f), 0.0f);
  EXPECT_EQ(ewa_weight(std::nanf("")), 0.0f);
  for (float r2 = 0.0f; r2 < 0.99f; r2 += 0.01f) EXPECT_GE(ewa_weight(r2), ewa_weight(r2 + 0.01f)) << r2;
}

// ---- whole lookups --------------------------------------------------------------------------

// A normalized weighted sum of n copies of c is c up to the rounding of the sums of n products
// in float: relative error at most about 2 n 2^-24 (numerator and denominator), plus the
// blend of two levels (2 ulps).
float constant_bound(std::uint64_t texels, float value) { return float(2 * texels + 4) * 0x1p-24f * value; }

TEST(EwaLookup, AConstantTextureGivesTheConstantForAnyFootprintAndWrap) {
  const vec4 value(0.3f, 0.6f, 0.9f, 0.7f);
  Texture2D texture("constant", TextureLevel(48, 40, value));  // not a power of two
  const vec2 footprints[][2] = {{{3.0f, 0.0f}, {0.0f, 3.0f}},     {{20.0f, 5.0f}, {-1.0f, 2.0f}},
                                {{500.0f, 0.0f}, {0.0f, 0.1f}},  {{1e6f, 1e6f}, {-1e6f, 1e6f}},
                                {{0.9f, 0.2f}, {0.1f, 0.3f}}};
  for (Wrap wrap : {Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::ClampToBorder}) {
    Sampler sampler = ewa_sampler(wrap);
    sampler.wrap.border_color = value;  // the border is part of "constant"
    for (const auto& footprint : footprints) {
      for (vec2 uv : {vec2(0.5f, 0.5f), vec2(0.01f, 0.98f), vec2(-3.7f, 12.2f)}) {
        ShadingCounters counters;
        const vec4 color = sample_texels(texture, sampler, uv, footprint[0], footprint[1], counters);
        EXPECT_TRUE(near4(color, value, constant_bound(counters.texels_fetched, 1.0f)))
            << to_string(wrap) << " uv (" << uv.x << ", " << uv.y << ") dx (" << footprint[0].x << ", "
            << footprint[0].y << ")";
      }
    }
  }
}

TEST(EwaLookup, ALinearRampIsReproducedAtAPointOfSymmetry) {
  // T(i, j) = i / 64 on 64 x 64: value u - 1/128 at u. Box-filtered levels of a linear ramp are
  // the same ramp, so every level holds it. uv on a texel center of level 3 is a texel corner of
  // level 2: the texel centers around it are point-symmetric, the ellipse and its weights are
  // too, so the weighted mean of the ramp is its value there whatever the footprint.
  Texture2D texture("ramp", level_from(64, 64, [](int i, int) { return vec4(float(i) / 64.0f, 0.0f, 0.0f, 1.0f); }));
  const vec2 uv((4.0f + 0.5f) / 8.0f, (3.0f + 0.5f) / 8.0f);
  const vec4 expected(uv.x - 1.0f / 128.0f, 0.0f, 0.0f, 1.0f);
  const Sampler sampler = ewa_sampler(Wrap::ClampToEdge);
  // Minor axes 5 (isotropic), and about 4.6 for a rotated ellipse 3 times longer: lambda in (2, 3).
  // The tall one is walked in columns, the others in rows (ewa_level_average).
  for (const auto& footprint : {std::pair{vec2(5.0f, 0.0f), vec2(0.0f, 5.0f)},
                                std::pair{vec2(12.0f, 6.0f), vec2(-1.8f, 4.4f)},
                                std::pair{vec2(5.0f, 0.0f), vec2(0.0f, 30.0f)}}) {
    ShadingCounters counters;
    SampleTrace trace;
    const vec4 color = sample_texels(texture, sampler, uv, footprint.first, footprint.second, counters, &trace);
    ASSERT_FALSE(trace.magnified);
    ASSERT_EQ(trace.level_lower, 2);
    ASSERT_EQ(trace.level_upper, 3);
    ASSERT_GT(trace.level_weight, 0.0f);
    EXPECT_TRUE(near4(color, expected, 1e-5f)) << "dx (" << footprint.first.x << ", " << footprint.first.y << ")";
  }
}

TEST(EwaLookup, AFineCheckerAveragesToItsMeanGrey) {
  // A one-texel black/white checker, read in the base level only (max_lod 2^-10; level 1, with
  // weight 2^-10, is exactly grey) with a footprint of 1000 texels: capped to a disk of radius
  // 32 (+1). In each row the weights fall monotonically on both sides of the row's closest
  // texel, so the row's alternating sum is at most 2 w_max (w_max < 0.87); over at most 67
  // rows, against a total weight of about pi 1025 * 0.297 ~ 950 (the disk's area times the
  // mean of exp(-2 r^2) - exp(-2) over it), the mean is off 0.5 by at most
  // 0.5 * 67 * 2 * 0.87 / 950 < 0.062.
  Texture2D texture("checker", make_checker(256, 256, 256, 256, vec4(1.0f), vec4(0.0f, 0.0f, 0.0f, 1.0f)));
  Sampler sampler = ewa_sampler(Wrap::Repeat);
  sampler.max_lod = 0x1p-10f;
  for (vec2 uv : {vec2(0.5f, 0.5f), vec2(0.123f, 0.77f), vec2(0.001f, 0.999f)}) {
    ShadingCounters counters;
    const vec4 color = sample_texels(texture, sampler, uv, {1000.0f, 0.0f}, {0.0f, 1000.0f}, counters);
    EXPECT_TRUE(near4(color, vec4(0.5f, 0.5f, 0.5f, 1.0f), 0.062f)) << uv.x << ", " << uv.y;
    // Both levels read a capped disk: about pi * 1025 texels each, never more than the cap.
    EXPECT_GT(counters.texels_fetched, 2u * 3000u);
    EXPECT_LE(counters.texels_fetched, 2u * std::uint64_t(kEwaMaxTexels));
  }
}

TEST(EwaLookup, AVeryEccentricFootprintIsClampedAndStaysUnderTheCap) {
  // 200 x 0.01 texels: unclamped, its minor axis (0.01) would magnify; with at most 16:1 the
  // minor axis is 12.5, lambda = log2(12.5) = 3.64, levels 3 and 4 of 256 x 256. There the
  // ellipses are 25 x 1.56 and 12.5 x 0.78 texels (plus one): about pi (25 * 1.86 + 12.5 * 1.27)
  // ~ 200 texel centers.
  Texture2D texture("checker", make_checker(256, 256, 32, 32, vec4(1.0f), vec4(0.0f, 0.0f, 0.0f, 1.0f)));
  ShadingCounters counters;
  SampleTrace trace;
  const vec4 color =
      sample_texels(texture, ewa_sampler(), {0.3f, 0.6f}, {200.0f, 0.0f}, {0.0f, 0.01f}, counters, &trace);
  EXPECT_TRUE(finite4(color));
  EXPECT_FALSE(trace.magnified);
  EXPECT_EQ(trace.rho, 12.5f);
  EXPECT_EQ(trace.level_lower, 3);
  EXPECT_EQ(trace.level_upper, 4);
  EXPECT_GT(counters.texels_fetched, 150u);
  EXPECT_LT(counters.texels_fetched, 300u);
  // The transposed footprint at the transposed uv (walked in columns, not rows): the same
  // ellipse up to rounding in the direction of its axes, so all but a few boundary texels agree.
  ShadingCounters tall_counters;
  EXPECT_TRUE(finite4(
      sample_texels(texture, ewa_sampler(), {0.6f, 0.3f}, {0.01f, 0.0f}, {0.0f, 200.0f}, tall_counters, &trace)));
  EXPECT_EQ(trace.rho, 12.5f);
  EXPECT_NEAR(double(tall_counters.texels_fetched), double(counters.texels_fetched), 4.0);
}

TEST(EwaLookup, WrapModesDecideWhatLiesAcrossTheEdge) {
  // Left half black, right half white (so in every level down to 2 x 2). At u = 0 the footprint
  // straddles the left edge; v = 1/2 is a corner row of every level, so the texel centers are
  // point-symmetric about uv and the texture depends on u only: the side beyond the edge gets
  // exactly half of the weight. Repeat brings the white right edge there (1/2), mirrored
  // repeat and clamp to edge the black left column (0), the border its color (white: 1/2).
  Texture2D texture("halves", level_from(64, 64, [](int i, int) {
                      return i < 32 ? vec4(0.0f, 0.0f, 0.0f, 1.0f) : vec4(1.0f);
                    }));
  const struct {
    Wrap wrap;
    float expected;
  } cases[] = {{Wrap::Repeat, 0.5f}, {Wrap::MirroredRepeat, 0.0f}, {Wrap::ClampToEdge, 0.0f}, {Wrap::ClampToBorder, 0.5f}};
  for (const auto& c : cases) {
    Sampler sampler = ewa_sampler(c.wrap);
    sampler.wrap.border_color = vec4(1.0f);
    for (const auto& footprint : {std::pair{vec2(5.0f, 0.0f), vec2(0.0f, 5.0f)},
                                  std::pair{vec2(12.0f, 6.0f), vec2(-1.8f, 4.4f)},
                                  std::pair{vec2(5.0f, 0.0f), vec2(0.0f, 30.0f)}}) {
      ShadingCounters counters;
      const vec4 color = sample_texels(texture, sampler, {0.0f, 0.5f}, footprint.first, footprint.second, counters);
      EXPECT_TRUE(near4(color, vec4(c.expected, c.expected, c.expected, 1.0f), 1e-5f)) << to_string(c.wrap);
    }
    // Far outside, a clamped axis reads only its edge (or the border).
    ShadingCounters counters;
    const vec4 far = sample_texels(texture, sampler, {1e30f, 0.5f}, {5.0f, 0.0f}, {0.0f, 5.0f}, counters);
    EXPECT_TRUE(finite4(far)) << to_string(c.wrap);
    if (c.wrap == Wrap::ClampToEdge || c.wrap == Wrap::ClampToBorder) {
      EXPECT_TRUE(near4(far, vec4(1.0f), 1e-5f)) << to_string(c.wrap);
    }
  }
}

TEST(EwaLookup, TheEllipseLiesAlongTheFootprintNotAcrossIt) {
  // Diagonal stripes, white where (i - j) mod 16 < 8, read in the base level (max_lod 2^-10:
  // level 1 has weight 2^-10) by a footprint 14.1 texels long along the stripes, (10, 10), and
  // 1.41 across, (-1, 1). At texel (20, 16), i - j = 4, the middle of a white stripe: the grown
  // ellipse reaches sqrt(1.41^2 + 1) = 1.73 texels across, i - j within 4 +- 2.45, all white.
  // An ellipse mirrored (the sign of B) or turned would cross the stripes and give about 1/2.
  Texture2D texture("stripes", level_from(64, 64, [](int i, int j) {
                      return ((i - j) % 16 + 16) % 16 < 8 ? vec4(1.0f) : vec4(0.0f, 0.0f, 0.0f, 1.0f);
                    }));
  Sampler sampler = ewa_sampler(Wrap::Repeat);
  sampler.max_lod = 0x1p-10f;
  ShadingCounters counters;
  const vec4 color = sample_texels(texture, sampler, {20.5f / 64, 16.5f / 64}, {10.0f, 10.0f}, {-1.0f, 1.0f}, counters);
  EXPECT_TRUE(near4(color, vec4(1.0f), 2e-3f));
  // The same footprint turned by 90 degrees averages across the stripes.
  const vec4 across = sample_texels(texture, sampler, {20.5f / 64, 16.5f / 64}, {10.0f, -10.0f}, {1.0f, 1.0f}, counters);
  EXPECT_TRUE(near4(across, vec4(0.5f, 0.5f, 0.5f, 1.0f), 0.25f));
}

TEST(EwaLookup, MagnificationUsesTheMagFilter) {
  // Both axes 0.5 texel: the sampler's mag filter (nearest here) on the base level, one texel.
  Texture2D texture("checker", make_checker(8, 8, 8, 8, vec4(1.0f), vec4(0.0f, 0.0f, 0.0f, 1.0f)));
  Sampler sampler = ewa_sampler();
  sampler.mag_filter = Filter::Nearest;
  ShadingCounters counters;
  SampleTrace trace;
  const vec4 color = sample_texels(texture, sampler, {0.5f / 8, 0.5f / 8}, {0.5f, 0.0f}, {0.0f, 0.5f}, counters, &trace);
  EXPECT_TRUE(trace.magnified);
  EXPECT_EQ(counters.texels_fetched, 1u);
  EXPECT_EQ(color, vec4(1.0f));
  EXPECT_FALSE(texture.pyramid_built());
}

TEST(EwaLookup, AFootprintLongerThanATexelIsAveragedEvenWhereItIsNarrowerThanOne) {
  // 8 texels along u, half a texel along v: minified along its major axis, so EWA on the base
  // level (Heckbert), not the mag filter, which would take one bilinear tap of a footprint 16
  // texels long. Columns alternate white (even i) and black; uv is the center of texel (32, 32),
  // a white one, where the mag filter gives exactly 1.
  Texture2D texture("columns", level_from(64, 64, [](int i, int) {
                      return i % 2 == 0 ? vec4(1.0f) : vec4(0.0f, 0.0f, 0.0f, 1.0f);
                    }));
  const vec2 uv(32.5f / 64, 32.5f / 64);
  ShadingCounters counters;
  SampleTrace trace;
  const vec4 color = sample_texels(texture, ewa_sampler(), uv, {8.0f, 0.0f}, {0.0f, 0.5f}, counters, &trace);
  EXPECT_FALSE(trace.magnified);
  EXPECT_EQ(trace.level_lower, 0);
  EXPECT_EQ(trace.level_weight, 0.0f);
  EXPECT_FALSE(texture.pyramid_built()) << "a minor axis under a texel reads the base level only";

  // The expected mean, in double with the exact Gaussian: the level's ellipse has A = 0.5^2 + 1,
  // B = 0, C = 8^2 + 1 and F = AC (ewa_level_ellipse), so a texel at offset (e, d) from uv has
  // r^2 = (A e^2 + C d^2) / F and weight exp(-2 r^2) - exp(-2) inside the ellipse.
  const double a = 1.25, c = 65.0, f = a * c;
  double weighted = 0.0, total = 0.0;
  int inside = 0;
  for (int j = 28; j <= 36; ++j) {
    for (int i = 16; i <= 48; ++i) {
      const double e = i - 32.0, d = j - 32.0;
      const double r2 = (a * e * e + c * d * d) / f;
      if (r2 >= 1.0) continue;
      const double w = std::exp(-2.0 * r2) - std::exp(-2.0);
      weighted += w * (i % 2 == 0 ? 1.0 : 0.0);
      total += w;
      ++inside;
    }
  }
  // The filter's table holds each weight at its interval's midpoint: 128 intervals of r^2 and a
  // slope of at most 2 put each weight within 1/128 of the exact one. A mean of values in [0, 1]
  // moves by at most (1/128) * (texels read) / (total weight) when every weight moves that much.
  const double bound = (1.0 / 128.0) * inside / total;
  ASSERT_LT(bound, 0.1) << "the analysis is only useful well below the mag filter's error of 1/2";
  EXPECT_NEAR(color.r, weighted / total, bound) << inside << " texels, total weight " << total;
  EXPECT_EQ(counters.texels_fetched, std::uint64_t(inside));
}

TEST(EwaLookup, NoFiniteOrNonFiniteInputGivesNanOrInf) {
  Texture2D texture("checker", make_checker(32, 16, 4, 4, vec4(1.0f), vec4(0.0f, 0.0f, 0.0f, 1.0f)));
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const vec2 derivatives[] = {{0.0f, 0.0f}, {nan, 1.0f}, {inf, -inf}, {1e30f, 1e30f}, {-3e38f, 2e-38f}, {1e-30f, 0.0f}};
  const vec2 uvs[] = {{0.5f, 0.5f}, {nan, 0.5f}, {inf, -inf}, {1e30f, -1e30f}, {16384.3f, -7.1f}};
  for (Wrap wrap : {Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::ClampToBorder}) {
    for (vec2 dx : derivatives) {
      for (vec2 dy : derivatives) {
        for (vec2 uv : uvs) {
          ShadingCounters counters;
          const vec4 color = sample_texels(texture, ewa_sampler(wrap), uv, dx, dy, counters);
          ASSERT_TRUE(finite4(color)) << to_string(wrap) << " dx (" << dx.x << ", " << dx.y << ") dy (" << dy.x
                                      << ", " << dy.y << ") uv (" << uv.x << ", " << uv.y << ")";
          ASSERT_LE(counters.texels_fetched, 2u * std::uint64_t(kEwaMaxTexels));
        }
      }
    }
  }
  // Level-of-detail knobs no scene file allows, set by a program: still finite.
  Sampler odd = ewa_sampler();
  odd.min_lod = odd.max_lod = 1e30f;
  ShadingCounters counters;
  EXPECT_TRUE(finite4(sample_texels(texture, odd, {0.5f, 0.5f}, {3.0f, 0.0f}, {0.0f, 3.0f}, counters)));
  odd.lod_bias = nan;
  EXPECT_TRUE(finite4(sample_texels(texture, odd, {0.5f, 0.5f}, {3.0f, 0.0f}, {0.0f, 3.0f}, counters)));
}

TEST(EwaLookup, TablesAndFusedPathsAndBatchesAgreeBitForBit) {
  // Copies of the reference tables are not the reference tables, so sample_texture takes the
  // table path with them: the same composition through the other policy.
  static const uv_mapping::Functions lab01 = uv_mapping::functions(LabImpl::Reference);
  static const mipmap::Functions lab03 = mipmap::functions(LabImpl::Reference);
  SamplingLabs tables;
  tables.uv_mapping = &lab01;
  tables.mipmap = &lab03;
  Texture2D texture("checker", make_checker(64, 32, 8, 4, vec4(1.0f, 0.5f, 0.0f, 1.0f), vec4(0.0f, 0.2f, 1.0f, 1.0f)));
  for (Wrap wrap : {Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::ClampToBorder}) {
    const Sampler sampler = ewa_sampler(wrap);
    Fragment fragments[5];
    vec4 batched[5];
    for (int k = 0; k < 5; ++k) {
      fragments[k].uv = vec2(0.1f + 0.23f * float(k), 0.9f - 0.31f * float(k));
      fragments[k].duv_dx = vec2(0.05f * float(k), 0.01f);
      fragments[k].duv_dy = vec2(-0.003f, 0.02f * float(k) + 0.001f);
    }
    ShadingCounters batch_counters;
    sample_texture_batch(texture, sampler, fragments, 5, batched, SamplingLabs{}, batch_counters);
    for (int k = 0; k < 5; ++k) {
      ShadingCounters fused_counters, table_counters;
      const Fragment& f = fragments[k];
      const vec4 fused = sample_texture(texture, sampler, f.uv, f.duv_dx, f.duv_dy, SamplingLabs{}, fused_counters);
      const vec4 table = sample_texture(texture, sampler, f.uv, f.duv_dx, f.duv_dy, tables, table_counters);
      EXPECT_EQ(fused, table) << to_string(wrap) << " fragment " << k;
      EXPECT_EQ(fused, batched[k]) << to_string(wrap) << " fragment " << k;
      EXPECT_EQ(fused_counters.texels_fetched, table_counters.texels_fetched);
    }
  }
}

TEST(EwaSampler, DefaultsLeaveExistingScenesAlone) {
  EXPECT_EQ(Sampler{}.footprint, FootprintFilter::Probes);
  FootprintFilter parsed = FootprintFilter::Probes;
  EXPECT_TRUE(parse_footprint("ewa", parsed));
  EXPECT_EQ(parsed, FootprintFilter::Ewa);
  EXPECT_FALSE(parse_footprint("EWA", parsed));
  EXPECT_STREQ(to_string(FootprintFilter::Probes), "probes");
}

}  // namespace
}  // namespace texel
