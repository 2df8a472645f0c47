// sample_texture: the composition of the labs in OpenGL's order, checked on textures whose
// levels are known in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "framework/sampling/sample_texture.hpp"
#include "framework/texture/procedural.hpp"
#include "tests/framework/texture/texture_test_support.hpp"

namespace texel {
namespace {

using testing::level_from;
using testing::near4;

const vec4 kWhite(1.0f), kBlack(0.0f, 0.0f, 0.0f, 1.0f), kGrey(0.5f, 0.5f, 0.5f, 1.0f);

// 8 x 8 with one-texel cells, texel (0, 0) white: every 2 x 2 block has two of each, so every
// level past the base is uniformly grey (0.5, 0.5, 0.5, 1), exactly.
struct CheckerSampling : ::testing::Test {
  Texture2D texture{"checker", make_checker(8, 8, 8, 8, kWhite, kBlack)};
  SamplingLabs labs;
  ShadingCounters counters;
  SampleTrace trace;
  const vec2 white_center{0.5f / 8, 0.5f / 8};

  // Isotropic derivatives of rho texels per pixel.
  vec4 sample(const Sampler& sampler, float rho, vec2 uv) {
    return sample_texture(texture, sampler, uv, {rho / 8, 0.0f}, {0.0f, rho / 8}, labs, counters, &trace);
  }
};

TEST_F(CheckerSampling, MagnificationReadsTheBaseLevel) {
  const Sampler sampler;
  EXPECT_EQ(sample(sampler, 0.5f, white_center), kWhite);
  EXPECT_TRUE(trace.magnified);
  EXPECT_EQ(trace.lambda, -1.0f);
  EXPECT_EQ(trace.rho, 0.5f);
  EXPECT_EQ(trace.level_lower, 0);
  EXPECT_EQ(counters.texels_fetched, 4u);  // one bilinear lookup
  EXPECT_EQ(counters.texture_samples, 1u);
  // rho = 1 is lambda = 0, still magnification.
  EXPECT_EQ(sample(sampler, 1.0f, white_center), kWhite);
  EXPECT_TRUE(trace.magnified);
}

TEST_F(CheckerSampling, MagAndMinFiltersAreChosenByLambda) {
  Sampler sampler;
  sampler.mag_filter = Filter::Nearest;
  sampler.min_filter = Filter::Linear;
  sampler.mip_mode = MipMode::None;
  const vec2 edge{1.0f / 8, 0.5f / 8};  // between white (0, 0) and black (1, 0)
  EXPECT_EQ(sample(sampler, 0.5f, edge), kBlack);  // nearest: the cell on the right
  EXPECT_EQ(counters.texels_fetched, 1u);
  EXPECT_EQ(sample(sampler, 2.0f, edge), kGrey);   // linear on level 0: the average
  EXPECT_FALSE(trace.magnified);
  EXPECT_FALSE(texture.pyramid_built());
}

TEST_F(CheckerSampling, TrilinearBlendsTheTwoLevels) {
  const Sampler sampler;
  // lambda = 1/2: half white (level 0) and half grey (level 1). log2 of the float sqrt(2) is
  // 1/2 within 1e-7, so the result is 0.75 within 1e-6.
  EXPECT_TRUE(near4(sample(sampler, std::sqrt(2.0f), white_center), vec4(0.75f, 0.75f, 0.75f, 1.0f), 1e-6f));
  EXPECT_FALSE(trace.magnified);
  EXPECT_EQ(trace.level_lower, 0);
  EXPECT_EQ(trace.level_upper, 1);
  EXPECT_NEAR(trace.level_weight, 0.5f, 1e-6f);
  EXPECT_EQ(counters.texels_fetched, 8u);  // two bilinear lookups
  EXPECT_EQ(counters.pyramids_built, 1u);
  EXPECT_EQ(counters.mip_levels_built, 3u);  // 4 x 4, 2 x 2, 1 x 1
  // lambda = 1 exactly: level 1 alone (weight 0, the upper level is not read).
  counters = {};
  EXPECT_EQ(sample(sampler, 2.0f, white_center), kGrey);
  EXPECT_EQ(counters.texels_fetched, 4u);
  // Far beyond the last level: level 3, grey.
  EXPECT_EQ(sample(sampler, 1e6f, white_center), kGrey);
  EXPECT_EQ(trace.level_lower, 3);
  EXPECT_EQ(trace.level_upper, 3);
}

TEST_F(CheckerSampling, NearestMipmapPicksALevel) {
  Sampler sampler;
  sampler.mip_mode = MipMode::Nearest;
  EXPECT_EQ(sample(sampler, std::exp2(0.4f), white_center), kWhite);  // lambda 0.4: level 0
  EXPECT_EQ(trace.level_lower, 0);
  EXPECT_EQ(sample(sampler, std::exp2(0.6f), white_center), kGrey);  // lambda 0.6: level 1
  EXPECT_EQ(trace.level_lower, 1);
  EXPECT_EQ(trace.level_upper, 1);
  sampler.min_filter = Filter::Nearest;
  counters = {};
  EXPECT_EQ(sample(sampler, 2.0f, white_center), kGrey);
  EXPECT_EQ(counters.texels_fetched, 1u);
}

TEST_F(CheckerSampling, MinificationWithoutMipmapsUsesTheBaseLevel) {
  Sampler sampler;
  sampler.mip_mode = MipMode::None;
  sampler.min_filter = Filter::Nearest;
  EXPECT_EQ(sample(sampler, 8.0f, white_center), kWhite);
  EXPECT_FALSE(trace.magnified);
  EXPECT_EQ(trace.level_lower, 0);
  EXPECT_FALSE(texture.pyramid_built());
}

TEST_F(CheckerSampling, BiasAndLodClamps) {
  Sampler sampler;
  sampler.lod_bias = 1.0f;  // rho 1 -> lambda 1: minification, level 1
  EXPECT_EQ(sample(sampler, 1.0f, white_center), kGrey);
  EXPECT_EQ(trace.lambda, 1.0f);
  sampler.lod_bias = 0.0f;
  sampler.min_lod = 2.0f;  // rho 1 -> lambda clamped up to 2
  EXPECT_EQ(sample(sampler, 1.0f, white_center), kGrey);
  EXPECT_EQ(trace.lambda, 2.0f);
  sampler.min_lod = -1000.0f;
  sampler.max_lod = 0.25f;  // rho 8 -> lambda 3 clamped to 1/4: 3/4 white + 1/4 grey
  EXPECT_EQ(sample(sampler, 8.0f, white_center), vec4(0.875f, 0.875f, 0.875f, 1.0f));
  EXPECT_EQ(trace.level_weight, 0.25f);
}

// Anisotropic probes: a 16 x 4 base whose columns come in pairs 0 0 1 1 0 0 1 1 ..., so level 1
// (8 x 2) alternates 0 1 0 1 ... column by column, exactly.
// OpenGL 4.6 eq. 8.11: with a linear mag filter and a NEAREST_MIPMAP_* min filter the
// switch-over point is lambda = 0.5, not 0; for every other combination it is 0.
TEST_F(CheckerSampling, SwitchOverPointIsOneHalfForLinearMagWithNearestMipmapMin) {
  Sampler sampler;
  sampler.mag_filter = Filter::Linear;
  sampler.min_filter = Filter::Nearest;
  sampler.mip_mode = MipMode::Nearest;
  const float rho_between = std::exp2(0.25f);  // lambda = 0.25: in (0, 0.5]
  sample(sampler, rho_between, white_center);
  EXPECT_TRUE(trace.magnified) << "lambda 0.25 <= c = 0.5 must magnify";
  EXPECT_EQ(counters.texels_fetched, 4u);  // the linear mag filter: one bilinear lookup
  sample(sampler, std::exp2(0.75f), white_center);
  EXPECT_FALSE(trace.magnified) << "lambda 0.75 > c = 0.5 must minify";
  // Linear min filter: c = 0, so lambda = 0.25 already minifies.
  sampler.min_filter = Filter::Linear;
  sample(sampler, rho_between, white_center);
  EXPECT_FALSE(trace.magnified);
}

TEST(AnisotropicSampling, ProbesAlongTheMajorAxisAreAveraged) {
  Texture2D texture("stripes", level_from(16, 4, [](int i, int) { return vec4(float((i / 2) % 2)); }));
  SamplingLabs labs;
  ShadingCounters counters;
  SampleTrace trace;
  Sampler sampler;
  sampler.max_anisotropy = 4.0f;
  // d/dx = 8 texels along u, d/dy = 2 texels along v: N = 4 probes at rho = 2, lambda = 1, so
  // level 1 alone. The probes sit at i / 5 - 1/2 = -0.3, -0.1, 0.1, 0.3 of the 8-texel axis,
  // i.e. 1.2 and 0.4 level-1 texels either side of the center of level-1 column 4 (value 0).
  // Bilinear at level-1 x = 2.8, 3.6, 4.4, 5.2 (texel-center coordinates) reads
  // 0.8, 0.4, 0.4, 0.8 on the 0 1 0 1 pattern: the mean is 0.6.
  const vec2 uv(4.5f / 8, 0.5f);
  const vec4 color = sample_texture(texture, sampler, uv, {0.5f, 0.0f}, {0.0f, 0.5f}, labs, counters, &trace);
  // The offsets i / 5 are not floats: a few ulp of position on a slope of 1 per texel.
  EXPECT_TRUE(near4(color, vec4(0.6f), 1e-5f));
  EXPECT_EQ(trace.probes, 4);
  EXPECT_EQ(trace.rho, 2.0f);
  EXPECT_EQ(trace.level_lower, 1);
  EXPECT_EQ(trace.level_weight, 0.0f);
  EXPECT_EQ(counters.texels_fetched, 16u);  // 4 probes x 1 bilinear lookup
  EXPECT_EQ(counters.texture_samples, 1u);
  counters = {};

  // The same footprint 2^10 and 2^14 periods away (exact floats: 0.5625 is 288 / 512, and 2^14
  // has an ulp of 2^-9). Adding the probe offsets to such a uv would round them to 2^-9 in uv
  // (up to 0.008 level-1 texel on a slope of 1 per texel); the sampler removes the whole
  // periods first, so the far result is the same computation as the near one.
  for (float periods : {1024.0f, 16384.0f}) {
    const vec4 far = sample_texture(texture, sampler, uv + vec2(periods), {0.5f, 0.0f}, {0.0f, 0.5f}, labs, counters);
    EXPECT_TRUE(near4(far, vec4(0.6f), 1e-5f)) << "uv + " << periods;
  }

  // Isotropic with the same derivatives: rho = 8, lambda = 3, level 3 is uniformly 1/2.
  sampler.max_anisotropy = 1.0f;
  EXPECT_TRUE(near4(sample_texture(texture, sampler, uv, {0.5f, 0.0f}, {0.0f, 0.5f}, labs, counters, &trace),
                    vec4(0.5f), 1e-6f));
  EXPECT_EQ(trace.probes, 1);
  EXPECT_EQ(trace.rho, 8.0f);
}

TEST(AnisotropicSampling, MagnifiedFootprintsTakeOneLookup) {
  Texture2D texture("grey", TextureLevel(64, 64, kGrey));
  SamplingLabs labs;
  ShadingCounters counters;
  SampleTrace trace;
  Sampler sampler;
  sampler.max_anisotropy = 16.0f;
  // 8 x 1 texels: 8 probes at rho 1, lambda 0: magnification, one bilinear lookup.
  EXPECT_EQ(sample_texture(texture, sampler, {0.5f, 0.5f}, {8.0f / 64, 0.0f}, {0.0f, 1.0f / 64}, labs, counters, &trace),
            kGrey);
  EXPECT_TRUE(trace.magnified);
  EXPECT_EQ(trace.probes, 1);
  EXPECT_EQ(counters.texels_fetched, 4u);
  EXPECT_FALSE(texture.pyramid_built());
}

TEST(SamplingLabs, FromSelectsEachLabsTable) {
  LabSelection selection;
  selection.set_lab("mipmap", LabImpl::Student);
  const SamplingLabs labs = SamplingLabs::from(selection);
  EXPECT_EQ(labs.uv_mapping, &uv_mapping::functions(LabImpl::Reference));
  EXPECT_EQ(labs.mipmap, &mipmap::functions(LabImpl::Student));
  const SamplingLabs defaults;
  EXPECT_EQ(defaults.uv_mapping, &uv_mapping::functions(LabImpl::Reference));
  EXPECT_EQ(defaults.mipmap, &mipmap::functions(LabImpl::Reference));
}

}  // namespace
}  // namespace texel
