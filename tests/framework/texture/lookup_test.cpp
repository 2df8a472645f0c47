// lookup_nearest and lookup_bilinear: hand-computed cases, then a cross-check against a plain
// double-precision evaluation of the contract's formulas built on wrap_index (whose own
// behaviour wrap_index_test.cpp pins down by hand).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "labs/01_uv_mapping/uv_mapping.hpp"
#include "tests/framework/texture/texture_test_support.hpp"

namespace texel {
namespace {

using testing::level_from;
using testing::near4;
using uv_mapping::reference::lookup_bilinear;
using uv_mapping::reference::lookup_nearest;

WrapModes both(Wrap mode, vec4 border = vec4(0.0f)) { return {mode, mode, border}; }

// Small integers: every average below is exact in float.
vec4 value(int i, int j) { return vec4(float(i), float(j), float(i * j), 1.0f); }

const Wrap kAllWraps[] = {Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::ClampToBorder};

TEST(LookupBilinear, TexelCentersReturnTheTexelExactly) {
  const TextureLevel level = level_from(4, 2, value);
  for (Wrap mode : kAllWraps) {
    for (int j = 0; j < 2; ++j) {
      for (int i = 0; i < 4; ++i) {
        // (i + 1/2) / 4 and (j + 1/2) / 2 are exact floats, so a = b = 0.
        const vec2 uv((float(i) + 0.5f) / 4.0f, (float(j) + 0.5f) / 2.0f);
        EXPECT_EQ(lookup_bilinear(level, uv, both(mode)), value(i, j)) << to_string(mode) << " texel " << i << "," << j;
        EXPECT_EQ(lookup_nearest(level, uv, both(mode)), value(i, j)) << to_string(mode) << " texel " << i << "," << j;
      }
    }
  }
}

TEST(LookupBilinear, EdgesAndCornersAverageTheirNeighbours) {
  const TextureLevel level = level_from(4, 2, value);
  for (Wrap mode : kAllWraps) {
    // The edge between texels (1, 0) and (2, 0): u = 2/4, v at row 0's center.
    EXPECT_EQ(lookup_bilinear(level, {0.5f, 0.25f}, both(mode)), vec4(1.5f, 0.0f, 0.0f, 1.0f)) << to_string(mode);
    // The edge between rows 0 and 1 of column 3: v = 1/2.
    EXPECT_EQ(lookup_bilinear(level, {0.875f, 0.5f}, both(mode)), vec4(3.0f, 0.5f, 1.5f, 1.0f)) << to_string(mode);
    // The corner shared by texels (0..1, 0..1): (0 + 1 + 0 + 1) / 4 etc.
    EXPECT_EQ(lookup_bilinear(level, {0.25f, 0.5f}, both(mode)), vec4(0.5f, 0.5f, 0.25f, 1.0f)) << to_string(mode);
    // A quarter of the way from texel (2, 1)'s center to texel (3, 1)'s: 3/4 * (2,1,2) + 1/4 * (3,1,3).
    EXPECT_EQ(lookup_bilinear(level, {2.75f / 4.0f, 0.75f}, both(mode)), vec4(2.25f, 1.0f, 2.25f, 1.0f))
        << to_string(mode);
  }
}

TEST(LookupBilinear, AtUZeroEachWrapModeReadsItsOwnNeighbour) {
  const TextureLevel level = level_from(4, 2, value);
  const vec4 border(8.0f, 4.0f, 2.0f, 0.0f);
  const vec2 uv(0.0f, 0.25f);  // the left edge of texel (0, 0): x = -1/2, so a = 1/2 between i = -1 and 0
  // repeat: i = -1 is column 3, so the last and first columns blend.
  EXPECT_EQ(lookup_bilinear(level, uv, both(Wrap::Repeat)), 0.5f * (value(3, 0) + value(0, 0)));
  // mirrored repeat: i = -1 mirrors to 0.
  EXPECT_EQ(lookup_bilinear(level, uv, both(Wrap::MirroredRepeat)), value(0, 0));
  EXPECT_EQ(lookup_bilinear(level, uv, both(Wrap::ClampToEdge)), value(0, 0));
  // clamp to border: half border color, half texel (0, 0) = (4, 2, 1, 0.5).
  EXPECT_EQ(lookup_bilinear(level, uv, both(Wrap::ClampToBorder, border)), vec4(4.0f, 2.0f, 1.0f, 0.5f));
  // The right edge, u = 1: texel (3, 0) and i = 4.
  EXPECT_EQ(lookup_bilinear(level, {1.0f, 0.25f}, both(Wrap::Repeat)), 0.5f * (value(3, 0) + value(0, 0)));
  EXPECT_EQ(lookup_bilinear(level, {1.0f, 0.25f}, both(Wrap::ClampToBorder, border)),
            vec4(5.5f, 2.0f, 1.0f, 0.5f));  // (3, 0, 0, 1) / 2 + border / 2
}

TEST(LookupBilinear, ClampToBorderCornerIsThreeQuartersBorder) {
  const TextureLevel level = level_from(4, 2, value);
  const vec4 border(4.0f, 4.0f, 4.0f, 4.0f);
  // uv = (0, 0): texels (-1, -1), (0, -1), (-1, 0) are border, (0, 0) = (0, 0, 0, 1).
  EXPECT_EQ(lookup_bilinear(level, {0.0f, 0.0f}, both(Wrap::ClampToBorder, border)), vec4(3.0f, 3.0f, 3.0f, 3.25f));
  // Border only on u: v clamps to edge, so both rows of the top edge are row 1.
  const WrapModes mixed{Wrap::ClampToBorder, Wrap::ClampToEdge, border};
  EXPECT_EQ(lookup_bilinear(level, {0.0f, 1.0f}, mixed), 0.5f * (border + value(0, 1)));
}

TEST(LookupBilinear, OneByOneTexture) {
  const vec4 texel(0.25f, 0.5f, 1.0f, 1.0f);
  const TextureLevel level(1, 1, texel);
  // Every index wraps (or clamps) to the one texel; the weights sum to 1 in at most 4 roundings,
  // so the result is within 4 ulp of values <= 1.
  const float tolerance = 4.0f * 1.2e-7f;
  for (Wrap mode : {Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge}) {
    for (vec2 uv : {vec2(0.5f), vec2(0.0f), vec2(0.3f, 0.9f), vec2(-2.7f, 5.1f)}) {
      EXPECT_TRUE(near4(lookup_bilinear(level, uv, both(mode)), texel, tolerance)) << to_string(mode);
      EXPECT_EQ(lookup_nearest(level, uv, both(mode)), texel) << to_string(mode);
    }
  }
  const vec4 border(1.0f, 1.0f, 0.0f, 0.0f);
  EXPECT_EQ(lookup_bilinear(level, {0.5f, 0.5f}, both(Wrap::ClampToBorder, border)), texel);
  EXPECT_EQ(lookup_bilinear(level, {0.0f, 0.5f}, both(Wrap::ClampToBorder, border)), 0.5f * (texel + border));
  EXPECT_EQ(lookup_nearest(level, {1.0f, 0.5f}, both(Wrap::ClampToBorder, border)), border);
}

TEST(LookupBilinear, NonPowerOfTwoFiveByThree) {
  const TextureLevel level = level_from(5, 3, value);
  // (i + 1/2) / 5 is not a float: the rounding of uv (<= 2^-25 relative) moves x = u * 5 - 1/2
  // by under 1e-6 texel, so a result may be off by 1e-6 times a neighbour difference (<= 4 here).
  const float tolerance = 1e-5f;
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 5; ++i) {
      const vec2 center((float(i) + 0.5f) / 5.0f, (float(j) + 0.5f) / 3.0f);
      EXPECT_TRUE(near4(lookup_bilinear(level, center, both(Wrap::Repeat)), value(i, j), tolerance)) << i << "," << j;
      EXPECT_EQ(lookup_nearest(level, center, both(Wrap::Repeat)), value(i, j)) << i << "," << j;
    }
  }
  // The edge between columns 3 and 4 on row 2's center: ((3 + 4) / 2, 2, (6 + 8) / 2).
  EXPECT_TRUE(near4(lookup_bilinear(level, {0.8f, 2.5f / 3.0f}, both(Wrap::ClampToEdge)), vec4(3.5f, 2.0f, 7.0f, 1.0f),
                    tolerance));
  // Repeat at the corner uv = (0, 0): texels (4, 2), (0, 2), (4, 0), (0, 0) = mean (2, 1, 2, 1).
  EXPECT_TRUE(near4(lookup_bilinear(level, {0.0f, 0.0f}, both(Wrap::Repeat)), vec4(2.0f, 1.0f, 2.0f, 1.0f), tolerance));
  // Mirrored repeat one period to the left (u = -2 + 0.1 is the same as 0.1 = column 0).
  EXPECT_TRUE(near4(lookup_bilinear(level, {-1.9f, 0.5f}, both(Wrap::MirroredRepeat)), value(0, 1), tolerance));
  // ... and u in (-1, 0) reads the mirrored copy: u = -0.1 is x = -1, i.e. column 0 again.
  EXPECT_TRUE(near4(lookup_bilinear(level, {-0.1f, 0.5f}, both(Wrap::MirroredRepeat)), value(0, 1), tolerance));
  // u = -0.3: x = -2, i.e. index -2, which mirrors to column 1.
  EXPECT_TRUE(near4(lookup_bilinear(level, {-0.3f, 0.5f}, both(Wrap::MirroredRepeat)), value(1, 1), tolerance));
}

TEST(LookupNearest, CellBoundariesBelongToTheCellOnTheirRight) {
  const TextureLevel level = level_from(4, 2, value);
  const vec4 border(9.0f);
  EXPECT_EQ(lookup_nearest(level, {0.25f, 0.25f}, both(Wrap::Repeat)), value(1, 0));  // floor(1.0) = 1
  EXPECT_EQ(lookup_nearest(level, {std::nextafter(0.25f, 0.0f), 0.25f}, both(Wrap::Repeat)), value(0, 0));
  EXPECT_EQ(lookup_nearest(level, {0.25f, 0.5f}, both(Wrap::Repeat)), value(1, 1));   // v = 1/2 starts row 1
  // Just left of u = 0: column -1.
  const vec2 left(-0.01f, 0.25f);
  EXPECT_EQ(lookup_nearest(level, left, both(Wrap::Repeat)), value(3, 0));
  EXPECT_EQ(lookup_nearest(level, left, both(Wrap::MirroredRepeat)), value(0, 0));
  EXPECT_EQ(lookup_nearest(level, left, both(Wrap::ClampToEdge)), value(0, 0));
  EXPECT_EQ(lookup_nearest(level, left, both(Wrap::ClampToBorder, border)), border);
  // u = 1 exactly: column 4.
  const vec2 right(1.0f, 0.25f);
  EXPECT_EQ(lookup_nearest(level, right, both(Wrap::Repeat)), value(0, 0));
  EXPECT_EQ(lookup_nearest(level, right, both(Wrap::MirroredRepeat)), value(3, 0));
  EXPECT_EQ(lookup_nearest(level, right, both(Wrap::ClampToEdge)), value(3, 0));
  EXPECT_EQ(lookup_nearest(level, right, both(Wrap::ClampToBorder, border)), border);
}

// ---- cross-check against the contract evaluated in double precision -------------------------

vec4 texel_or_border(const TextureLevel& level, int i, int j, const WrapModes& wrap) {
  const int wi = uv_mapping::reference::wrap_index(i, level.width, wrap.u);
  const int wj = uv_mapping::reference::wrap_index(j, level.height, wrap.v);
  return (wi < 0 || wj < 0) ? wrap.border_color : level.at(wi, wj);
}

dvec4 bilinear_in_double(const TextureLevel& level, vec2 uv, const WrapModes& wrap) {
  const double x = double(uv.x) * level.width - 0.5, y = double(uv.y) * level.height - 0.5;
  const double fi = std::floor(x), fj = std::floor(y);
  const double a = x - fi, b = y - fj;
  const int i = int(fi), j = int(fj);
  return (1 - a) * (1 - b) * dvec4(texel_or_border(level, i, j, wrap)) +
         a * (1 - b) * dvec4(texel_or_border(level, i + 1, j, wrap)) +
         (1 - a) * b * dvec4(texel_or_border(level, i, j + 1, wrap)) + a * b * dvec4(texel_or_border(level, i + 1, j + 1, wrap));
}

// The lookups compute whole texels at once (SSE on x86-64, plain floats elsewhere); either way
// the result must be the contract's formula in float, term by term in its order:
// ((1-a)(1-b) T00 + a(1-b) T10) + (1-a)b T01) + ab T11. With uv = k / 64 on 8 x 4 levels,
// x = u * 8 - 1/2 and y = v * 4 - 1/2 are exact multiples of 1/8 and 1/16, so are a, b and every
// weight; only the products with the texels and the three sums round, and the order of the
// sums decides the last bit. Each operation is its own statement, so that no compiler may
// fuse a multiply and an add here either.
float formula_in_order(float a, float b, float t00, float t10, float t01, float t11) {
  const float w00 = (1.0f - a) * (1.0f - b), w10 = a * (1.0f - b), w01 = (1.0f - a) * b, w11 = a * b;
  float sum = w00 * t00;
  const float p10 = w10 * t10;
  sum = sum + p10;
  const float p01 = w01 * t01;
  sum = sum + p01;
  const float p11 = w11 * t11;
  sum = sum + p11;
  return sum;
}

TEST(LookupBilinear, IsTheFormulaInFloatInItsOrderBitForBit) {
  std::mt19937 random(4242u);
  std::uniform_real_distribution<float> channel(0.0f, 1.0f);
  const TextureLevel level = level_from(8, 4, [&](int, int) {
    return vec4(channel(random), channel(random), channel(random), channel(random));
  });
  int compared = 0, inexact = 0;
  for (Wrap mode : kAllWraps) {
    const WrapModes wrap = both(mode, vec4(0.125f, 0.25f, 0.5f, 1.0f));
    for (int ku = -70; ku <= 134; ++ku) {
      for (int kv = -66; kv <= 130; kv += 3) {
        const vec2 uv(float(ku) / 64.0f, float(kv) / 64.0f);
        const double x = double(uv.x) * 8.0 - 0.5, y = double(uv.y) * 4.0 - 0.5;
        // Beyond the clamped modes' last half texel (x < -1 or x > 8 for clamp to edge) the
        // lookup first clamps x, which moves the weight between two taps that read the same
        // texel: the same value within rounding, but not the formula's own rounding.
        const double reach = mode == Wrap::ClampToEdge ? 1.0 : 2.0;
        const bool clamped = mode == Wrap::ClampToEdge || mode == Wrap::ClampToBorder;
        if (clamped && (x < -reach || x > 8.0 - 1.0 + reach || y < -reach || y > 4.0 - 1.0 + reach)) continue;
        const int i = int(std::floor(x)), j = int(std::floor(y));
        const float a = float(x - std::floor(x)), b = float(y - std::floor(y));
        const vec4 t00 = texel_or_border(level, i, j, wrap), t10 = texel_or_border(level, i + 1, j, wrap);
        const vec4 t01 = texel_or_border(level, i, j + 1, wrap), t11 = texel_or_border(level, i + 1, j + 1, wrap);
        const vec4 got = lookup_bilinear(level, uv, wrap);
        for (int c = 0; c < 4; ++c) {
          const float expected = formula_in_order(a, b, t00[c], t10[c], t01[c], t11[c]);
          ASSERT_EQ(got[c], expected) << to_string(mode) << " uv (" << uv.x << ", " << uv.y << ") channel " << c;
          // A sum in another order would differ somewhere: count where the order matters.
          const float reordered = formula_in_order(1.0f - a, 1.0f - b, t11[c], t01[c], t10[c], t00[c]);
          if (reordered != expected) ++inexact;
        }
        ++compared;
      }
    }
  }
  EXPECT_GT(inexact, compared / 20);  // the check above can tell an order from another
}

TEST(LookupCrossCheck, AgreesWithTheFormulasInDoubleForRandomUvSizesAndModes) {
  std::mt19937 random(20240601u);
  std::uniform_real_distribution<float> coordinate(-3.0f, 3.0f);
  std::uniform_real_distribution<float> channel(0.0f, 1.0f);
  const WrapModes pairs[] = {
      {Wrap::Repeat, Wrap::MirroredRepeat, vec4(0.2f, 0.4f, 0.6f, 0.8f)},
      {Wrap::MirroredRepeat, Wrap::ClampToEdge, vec4(0.2f, 0.4f, 0.6f, 0.8f)},
      {Wrap::ClampToEdge, Wrap::ClampToBorder, vec4(0.2f, 0.4f, 0.6f, 0.8f)},
      {Wrap::ClampToBorder, Wrap::Repeat, vec4(0.2f, 0.4f, 0.6f, 0.8f)},
      {Wrap::Repeat, Wrap::Repeat, vec4(0.0f)},
      {Wrap::ClampToBorder, Wrap::ClampToBorder, vec4(1.0f)},
  };
  for (ivec2 size : {ivec2(1, 1), ivec2(3, 5), ivec2(4, 4), ivec2(8, 2), ivec2(7, 1), ivec2(64, 32)}) {
    const TextureLevel level = level_from(size.x, size.y, [&](int, int) {
      return vec4(channel(random), channel(random), channel(random), channel(random));
    });
    for (const WrapModes& wrap : pairs) {
      for (int n = 0; n < 2000; ++n) {
        const vec2 uv(coordinate(random), coordinate(random));
        // Bilinear filtering is continuous, so float rounding of x = u * W - 1/2 (|x| < 200,
        // error < 200 * 2^-23 < 3e-5 texel) moves the result by at most that much times the
        // largest texel difference (1): 1e-4 covers it with margin.
        const dvec4 expected = bilinear_in_double(level, uv, wrap);
        EXPECT_TRUE(near4(lookup_bilinear(level, uv, wrap), vec4(expected), 1e-4f))
            << "bilinear " << size.x << "x" << size.y << " uv (" << uv.x << ", " << uv.y << ") wraps "
            << to_string(wrap.u) << "/" << to_string(wrap.v);
        // Nearest is discontinuous at cell boundaries: compare away from them (1e-4 texel).
        const double x = double(uv.x) * size.x, y = double(uv.y) * size.y;
        if (std::abs(x - std::round(x)) < 1e-4 || std::abs(y - std::round(y)) < 1e-4) continue;
        const vec4 nearest = texel_or_border(level, int(std::floor(x)), int(std::floor(y)), wrap);
        EXPECT_EQ(lookup_nearest(level, uv, wrap), nearest)
            << "nearest " << size.x << "x" << size.y << " uv (" << uv.x << ", " << uv.y << ")";
      }
    }
  }
}

}  // namespace
}  // namespace texel
