// sample_texture takes an inlined path when every lab is the reference. It must give the same
// bits, counters and traces as the path through the lab tables, which is reached here with
// copies of the reference tables (same functions, different table addresses).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "framework/sampling/sample_composition.hpp"
#include "framework/sampling/sample_texture.hpp"
#include "framework/texture/procedural.hpp"
#include "tests/framework/texture/texture_test_support.hpp"

namespace texel {
namespace {

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(vec4 a, vec4 b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(ReferencePath, MatchesTheTablePathBitForBit) {
  static const uv_mapping::Functions copy01 = uv_mapping::functions(LabImpl::Reference);
  static const mipmap::Functions copy03 = mipmap::functions(LabImpl::Reference);
  SamplingLabs through_tables;
  through_tables.uv_mapping = &copy01;
  through_tables.mipmap = &copy03;
  const SamplingLabs reference;  // the defaults: the reference tables themselves

  Texture2D square("square", make_noise(64, 64, 4, 3, 11u, vec4(0.0f), vec4(1.0f, 0.5f, 0.25f, 1.0f)));
  Texture2D odd("odd", make_noise(37, 21, 3, 2, 5u, vec4(1.0f, 0.0f, 0.0f, 1.0f), vec4(0.0f, 1.0f, 1.0f, 0.5f)));
  std::mt19937 random(777u);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::uniform_real_distribution<float> exponent(-12.0f, 4.0f);
  const Wrap wraps[] = {Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::ClampToBorder};
  const Filter filters[] = {Filter::Nearest, Filter::Linear};
  const MipMode mips[] = {MipMode::None, MipMode::Nearest, MipMode::Linear};
  const float anisotropies[] = {1.0f, 2.0f, 8.0f, 16.0f};

  int compared = 0;
  for (int n = 0; n < 20000; ++n) {
    Texture2D& texture = (n % 2 == 0) ? square : odd;
    Sampler sampler;
    sampler.wrap = {wraps[random() % 4], wraps[random() % 4], vec4(unit(random), unit(random), 0.5f, 1.0f)};
    sampler.mag_filter = filters[random() % 2];
    sampler.min_filter = filters[random() % 2];
    sampler.mip_mode = mips[random() % 3];
    sampler.max_anisotropy = anisotropies[random() % 4];
    sampler.lod_bias = (random() % 4 == 0) ? unit(random) * 4.0f - 2.0f : 0.0f;
    if (random() % 5 == 0) sampler.min_lod = unit(random) * 2.0f;
    if (random() % 5 == 0) sampler.max_lod = unit(random) * 6.0f;
    const vec2 uv(unit(random) * 6.0f - 3.0f, unit(random) * 6.0f - 3.0f);
    // Derivatives from 1/4096 to 16 uv per pixel, in random directions.
    auto derivative = [&] {
      const float length = std::exp2(exponent(random));
      const float angle = unit(random) * 6.2831853f;
      return vec2(length * std::cos(angle), length * std::sin(angle));
    };
    const vec2 dx = derivative(), dy = derivative();

    ShadingCounters counters_tables, counters_reference;
    SampleTrace trace_tables, trace_reference;
    const vec4 a = sample_texture(texture, sampler, uv, dx, dy, through_tables, counters_tables, &trace_tables);
    const vec4 b = sample_texture(texture, sampler, uv, dx, dy, reference, counters_reference, &trace_reference);
    const auto describe = [&] {
      return std::string(to_string(sampler.wrap.u)) + "/" + to_string(sampler.wrap.v) + " mag " +
             to_string(sampler.mag_filter) + " min " + to_string(sampler.min_filter) + " mip " +
             to_string(sampler.mip_mode) + " aniso " + std::to_string(sampler.max_anisotropy) + " uv " +
             std::to_string(uv.x) + "," + std::to_string(uv.y) + " sample " + std::to_string(n);
    };
    ASSERT_TRUE(same_bits(a, b)) << testing::describe(a) << " vs " << testing::describe(b) << ": " << describe();
    ASSERT_EQ(counters_tables.texels_fetched, counters_reference.texels_fetched) << describe();
    ASSERT_EQ(counters_tables.texture_samples, counters_reference.texture_samples) << describe();
    ASSERT_TRUE(same_bits(trace_tables.rho, trace_reference.rho)) << describe();
    ASSERT_TRUE(same_bits(trace_tables.lambda, trace_reference.lambda)) << describe();
    ASSERT_EQ(trace_tables.magnified, trace_reference.magnified) << describe();
    ASSERT_EQ(trace_tables.level_lower, trace_reference.level_lower) << describe();
    ASSERT_EQ(trace_tables.level_upper, trace_reference.level_upper) << describe();
    ASSERT_TRUE(same_bits(trace_tables.level_weight, trace_reference.level_weight)) << describe();
    ASSERT_EQ(trace_tables.probes, trace_reference.probes) << describe();
    ++compared;
  }
  EXPECT_EQ(compared, 20000);
}

// The default sampler (isotropic trilinear, repeat on both axes) has its own lookup in the
// inlined path: the taps and weights of both levels in one pass. Here it is driven through the
// cases that path treats specially: uv on and next to the wrap seams and texel edges (where
// the taps wrap from the last texel to the first), whole periods away, levels of odd sizes
// (37 x 21 halves to 18 x 10, 9 x 5, 4 x 2, 2 x 1, 1 x 1), and lambda from magnification
// through every level to beyond the last, at and between whole numbers.
TEST(ReferencePath, TrilinearRepeatMatchesTheTablePathAtSeamsAndOnEveryLevel) {
  static const uv_mapping::Functions copy01 = uv_mapping::functions(LabImpl::Reference);
  static const mipmap::Functions copy03 = mipmap::functions(LabImpl::Reference);
  SamplingLabs through_tables;
  through_tables.uv_mapping = &copy01;
  through_tables.mipmap = &copy03;
  const SamplingLabs reference;
  const Sampler sampler;  // the defaults: linear, linear, linear mipmaps, repeat, isotropic
  ASSERT_EQ(sampler.wrap.u, Wrap::Repeat);
  ASSERT_EQ(sampler.mip_mode, MipMode::Linear);

  const std::unique_ptr<Texture2D> textures[] = {
      std::make_unique<Texture2D>("odd", make_noise(37, 21, 3, 2, 9u, vec4(0.0f), vec4(1.0f, 0.75f, 0.5f, 1.0f))),
      std::make_unique<Texture2D>("square", make_noise(64, 64, 4, 3, 3u, vec4(0.25f), vec4(1.0f)))};
  for (const std::unique_ptr<Texture2D>& texture : textures) {
    const float width = float(texture->width()), height = float(texture->height());
    std::vector<float> us;  // on and next to the seams and the base level's texel edges and centers
    for (float period : {0.0f, 1.0f, -1.0f, 1024.0f}) {
      for (float offset : {0.0f, 0.5f / width, 1.0f / width, 0.5f, 1.0f - 0.5f / width, 1.0f}) {
        const float u = period + offset;
        us.insert(us.end(), {u, std::nextafter(u, -2e9f), std::nextafter(u, 2e9f)});
      }
    }
    const float vs[] = {0.0f, std::nextafter(0.0f, -1.0f), 1.0f - 0.5f / height, 0.37f, 1025.0f};
    int two_level_samples = 0, compared = 0;
    for (int step = -8; step <= 64; ++step) {  // lambda = step / 8 for a square footprint of 2^lambda texels
      const float texels = std::exp2(float(step) / 8.0f);
      const vec2 dx(texels / width, 0.0f), dy(0.0f, texels / height);
      for (float u : us) {
        for (float v : vs) {
          ShadingCounters counters_tables, counters_reference;
          SampleTrace trace_tables, trace_reference;
          const vec2 uv(u, v);
          const vec4 a = sample_texture(*texture, sampler, uv, dx, dy, through_tables, counters_tables, &trace_tables);
          const vec4 b = sample_texture(*texture, sampler, uv, dx, dy, reference, counters_reference, &trace_reference);
          ASSERT_TRUE(same_bits(a, b)) << testing::describe(a) << " vs " << testing::describe(b) << ": "
                                       << texture->name() << " uv " << u << ", " << v << " lambda " << step / 8.0f;
          ASSERT_EQ(counters_tables.texels_fetched, counters_reference.texels_fetched);
          ASSERT_TRUE(same_bits(trace_tables.lambda, trace_reference.lambda));
          ASSERT_EQ(trace_tables.level_lower, trace_reference.level_lower);
          if (trace_reference.level_upper != trace_reference.level_lower && trace_reference.level_weight > 0.0f) {
            ++two_level_samples;
          }
          ++compared;
        }
      }
    }
    // Most lambdas between 0 and the last level are fractional: the two-level lookup ran.
    EXPECT_GT(two_level_samples, compared / 4) << texture->name();
  }
}

// Unfinished lab code upstream (interpolation, derivatives) can hand the sampler NaN or
// infinite values. Both paths must then still read inside the texture (the sanitizer builds
// would report a stray read) and agree bit for bit, in every mode.
TEST(ReferencePath, NonFiniteInputsReadInsideTheTextureAndMatchTheTablePath) {
  static const uv_mapping::Functions copy01 = uv_mapping::functions(LabImpl::Reference);
  static const mipmap::Functions copy03 = mipmap::functions(LabImpl::Reference);
  SamplingLabs through_tables;
  through_tables.uv_mapping = &copy01;
  through_tables.mipmap = &copy03;
  const SamplingLabs reference;
  Texture2D texture("odd", make_noise(37, 21, 3, 2, 5u, vec4(0.0f), vec4(1.0f)));
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const float values[] = {nan, inf, -inf, 0.3f};
  const float derivatives[] = {nan, inf, 0.0f, 0.01f, 2.0f};
  const Wrap wraps[] = {Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::ClampToBorder};
  int compared = 0;
  for (Wrap wrap : wraps) {
    for (MipMode mip : {MipMode::None, MipMode::Nearest, MipMode::Linear}) {
      for (Filter filter : {Filter::Nearest, Filter::Linear}) {
        for (float anisotropy : {1.0f, 8.0f}) {
          Sampler sampler;
          sampler.wrap = {wrap, wrap, vec4(0.5f)};
          sampler.mip_mode = mip;
          sampler.mag_filter = sampler.min_filter = filter;
          sampler.max_anisotropy = anisotropy;
          for (float u : values) {
            for (float v : values) {
              for (float d : derivatives) {
                ShadingCounters counters_tables, counters_reference;
                const vec2 dx(d, 0.0f), dy(0.0f, 0.5f * d);
                const vec4 a = sample_texture(texture, sampler, {u, v}, dx, dy, through_tables, counters_tables);
                const vec4 b = sample_texture(texture, sampler, {u, v}, dx, dy, reference, counters_reference);
                ASSERT_TRUE(same_bits(a, b)) << testing::describe(a) << " vs " << testing::describe(b) << ": "
                                             << to_string(wrap) << " " << to_string(mip) << " " << to_string(filter)
                                             << " aniso " << anisotropy << " uv " << u << ", " << v << " d " << d;
                ASSERT_EQ(counters_tables.texels_fetched, counters_reference.texels_fetched);
                ++compared;
              }
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(compared, 4 * 3 * 2 * 2 * 4 * 4 * 5);
}

TEST(ReferencePath, BuildsThePyramidWithTheReferenceBoxFilter) {
  Texture2D texture("t", testing::level_from(4, 4, [](int i, int j) { return vec4(float(i + 4 * j)); }));
  ShadingCounters counters;
  sample_texture(texture, Sampler{}, {0.5f, 0.5f}, {1.0f, 0.0f}, {0.0f, 1.0f}, SamplingLabs{}, counters);
  ASSERT_TRUE(texture.pyramid_built());
  EXPECT_EQ(counters.pyramids_built, 1u);
  EXPECT_EQ(counters.mip_levels_built, 2u);
  EXPECT_EQ(texture.level(1).at(1, 1), vec4(12.5f));  // (10 + 11 + 14 + 15) / 4
}

}  // namespace
}  // namespace texel
