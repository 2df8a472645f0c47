// sample_texture_batch samples a run of fragments at once; with every lab on the reference it
// runs the batched reference sampler (its coordinate arithmetic on eight lanes where the CPU has
// AVX2). It must give exactly what sample_texture gives fragment by fragment, both on its
// inlined all-reference path and through the lab tables (copies of the reference tables, as a
// lab switched to student code would run them): the same bits of every color and the same
// counters, for every filter, mip mode and wrap pair, and for every instruction set choice.
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "framework/sampling/sample_composition.hpp"
#include "framework/sampling/sample_texture.hpp"
#include "framework/texture/procedural.hpp"
#include "tests/framework/texture/texture_test_support.hpp"

namespace texel {
namespace {

bool same_bits(vec4 a, vec4 b) { return std::memcmp(&a, &b, sizeof a) == 0; }

SamplingLabs table_labs() {
  static const uv_mapping::Functions copy01 = uv_mapping::functions(LabImpl::Reference);
  static const mipmap::Functions copy03 = mipmap::functions(LabImpl::Reference);
  SamplingLabs labs;
  labs.uv_mapping = &copy01;
  labs.mipmap = &copy03;
  return labs;
}

void expect_same_counters(const ShadingCounters& a, const ShadingCounters& b, const std::string& what) {
  EXPECT_EQ(a.texture_samples, b.texture_samples) << what;
  EXPECT_EQ(a.texels_fetched, b.texels_fetched) << what;
  EXPECT_EQ(a.pyramids_built, b.pyramids_built) << what;
  EXPECT_EQ(a.mip_levels_built, b.mip_levels_built) << what;
}

std::string describe(const Sampler& s, const Texture2D& texture, int count) {
  return std::string(to_string(s.wrap.u)) + "/" + to_string(s.wrap.v) + " mag " + to_string(s.mag_filter) +
         " min " + to_string(s.min_filter) + " mip " + to_string(s.mip_mode) + " aniso " +
         std::to_string(s.max_anisotropy) + " bias " + std::to_string(s.lod_bias) + " lod [" +
         std::to_string(s.min_lod) + ", " + std::to_string(s.max_lod) + "] " + texture.name() + " run of " +
         std::to_string(count);
}

// A derivative of `texels` base-level texels along a random direction (uv per pixel).
vec2 derivative_of(float texels, float angle, vec2 size) {
  return vec2(texels * std::cos(angle) / size.x, texels * std::sin(angle) / size.y);
}

// Random fragments of one run. Footprints from 1/4096 texel (magnification) to 2^20 texels,
// axis-aligned ones whose rho is 2^(k/2) exactly or one float step away (lambda on and beside
// whole levels and the switch-over point 0.5), and a few at the derivatives' extremes (rho
// beyond 1e18: the sums of squares overflow float and take the double-precision lengths).
std::vector<Fragment> random_run(std::mt19937& random, int count, vec2 size) {
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), exponent(-12.0f, 20.0f);
  std::vector<Fragment> run(static_cast<std::size_t>(count));
  for (Fragment& f : run) {
    const int kind = int(random() % 8);
    f.uv = kind == 0 ? vec2(unit(random) * 4000.0f - 2000.0f, unit(random) * 2.0f - 1.0f)
                     : vec2(unit(random) * 6.0f - 3.0f, unit(random) * 6.0f - 3.0f);
    if (kind == 1 || kind == 2) {
      // rho = 2^(k/2) texels: lambda = k/2 with bias 0, so 0, 0.5, 1, 1.5, ... and beside them.
      const int k = int(random() % 24) - 4;
      float texels = std::exp2(0.5f * float(k));
      if (kind == 2) texels = std::nextafter(texels, random() % 2 ? 0.0f : 1e30f);
      f.duv_dx = vec2(texels / size.x, 0.0f);
      f.duv_dy = vec2(0.0f, (random() % 2 ? texels : texels * 0.5f) / size.y);
    } else if (kind == 3) {
      const float huge[] = {1e18f, 3e19f, 1e30f, FLT_MAX / 2.0f, FLT_MAX};
      f.duv_dx = vec2(huge[random() % 5], -huge[random() % 5]);
      f.duv_dy = vec2(unit(random), huge[random() % 5]);
    } else {
      f.duv_dx = derivative_of(std::exp2(exponent(random)), unit(random) * 6.2831853f, size);
      f.duv_dy = derivative_of(std::exp2(exponent(random)), unit(random) * 6.2831853f, size);
    }
  }
  return run;
}

Texture2D fresh_texture(int which) {
  if (which == 0) return Texture2D("square", make_noise(64, 64, 4, 3, 11u, vec4(0.0f), vec4(1.0f, 0.5f, 0.25f, 1.0f)));
  return Texture2D("odd", make_noise(37, 21, 3, 2, 5u, vec4(1.0f, 0.0f, 0.0f, 1.0f), vec4(0.0f, 1.0f, 1.0f, 0.5f)));
}

// Every sampler state the batch may see, runs of 1 to 70 fragments (whole groups of eight and
// tails), each path on its own fresh texture so that the pyramid is built on first need in
// each (and counted once).
TEST(BatchSampler, MatchesThePerFragmentPathsBitForBit) {
  std::mt19937 random(2024u);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const Wrap wraps[] = {Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::ClampToBorder};
  const Filter filters[] = {Filter::Nearest, Filter::Linear};
  const MipMode mips[] = {MipMode::None, MipMode::Nearest, MipMode::Linear};
  const SamplerBatchIsa isas[] = {SamplerBatchIsa::Best, SamplerBatchIsa::Portable, SamplerBatchIsa::Avx2};
  const SamplingLabs reference;  // the reference tables themselves: the inlined paths
  const SamplingLabs tables = table_labs();

  int compared = 0;
  for (int n = 0; n < 1500; ++n) {
    Sampler sampler;
    // Half the cases the hot configuration (linear filters, repeat), with any mip mode.
    const bool hot = n % 2 == 0;
    sampler.wrap = {hot ? Wrap::Repeat : wraps[random() % 4], hot ? Wrap::Repeat : wraps[random() % 4],
                    vec4(unit(random), unit(random), 0.5f, 1.0f)};
    sampler.mag_filter = hot ? Filter::Linear : filters[random() % 2];
    sampler.min_filter = hot ? Filter::Linear : filters[random() % 2];
    sampler.mip_mode = mips[random() % 3];
    sampler.max_anisotropy = n % 10 == 9 ? 4.0f : 1.0f;
    if (random() % 4 == 0) sampler.lod_bias = float(int(random() % 9) - 4) * 0.25f;
    if (random() % 5 == 0) sampler.min_lod = unit(random) * 2.0f;
    if (random() % 5 == 0) sampler.max_lod = unit(random) * 6.0f;
    const int which = n % 3 == 0 ? 1 : 0;
    const int count = 1 + int(random() % 70);
    const vec2 size = which == 0 ? vec2(64.0f) : vec2(37.0f, 21.0f);
    const std::vector<Fragment> run = random_run(random, count, size);

    // The per-fragment answers: the inlined reference path and the table path.
    Texture2D texture_inline = fresh_texture(which), texture_tables = fresh_texture(which);
    ShadingCounters counters_inline, counters_tables;
    std::vector<vec4> expected(run.size()), through_tables(run.size());
    for (std::size_t i = 0; i < run.size(); ++i) {
      const Fragment& f = run[i];
      expected[i] = sample_texture(texture_inline, sampler, f.uv, f.duv_dx, f.duv_dy, reference, counters_inline);
      through_tables[i] = sample_texture(texture_tables, sampler, f.uv, f.duv_dx, f.duv_dy, tables, counters_tables);
      ASSERT_TRUE(same_bits(expected[i], through_tables[i])) << describe(sampler, texture_inline, count);
      ASSERT_TRUE(testing::finite4(expected[i])) << describe(sampler, texture_inline, count);
    }
    expect_same_counters(counters_tables, counters_inline, "tables: " + describe(sampler, texture_inline, count));

    const auto check = [&](const std::vector<vec4>& colors, const ShadingCounters& counters, const std::string& how) {
      for (std::size_t i = 0; i < run.size(); ++i) {
        ASSERT_TRUE(same_bits(colors[i], expected[i]))
            << how << ": fragment " << i << " " << testing::describe(colors[i]) << " vs "
            << testing::describe(expected[i]) << " uv " << run[i].uv.x << ", " << run[i].uv.y << " dx "
            << run[i].duv_dx.x << ", " << run[i].duv_dx.y << " dy " << run[i].duv_dy.x << ", " << run[i].duv_dy.y
            << ": " << describe(sampler, texture_inline, count);
      }
      expect_same_counters(counters, counters_inline, how + ": " + describe(sampler, texture_inline, count));
    };
    for (const SamplerBatchIsa isa : isas) {
      Texture2D texture = fresh_texture(which);
      ShadingCounters counters;
      std::vector<vec4> colors(run.size(), vec4(-1.0f));
      sample_texture_all_reference(texture, sampler, run.data(), count, colors.data(), counters, isa);
      check(colors, counters, "isa " + std::to_string(int(isa)));
    }
    for (const SamplingLabs& labs : {reference, tables}) {  // the public entry, both ways
      Texture2D texture = fresh_texture(which);
      ShadingCounters counters;
      std::vector<vec4> colors(run.size(), vec4(-1.0f));
      sample_texture_batch(texture, sampler, run.data(), count, colors.data(), labs, counters);
      check(colors, counters, labs.mipmap == reference.mipmap ? "batch, reference" : "batch, tables");
    }
    ++compared;
  }
  EXPECT_EQ(compared, 1500);
}

// The hot configuration (trilinear, repeat) with uv on and next to the wrap seams, whole
// periods away and far from the origin, on a level of odd size, in one long run: the eight-lane
// taps wrap from the last texel to the first exactly where the per-fragment ones do.
TEST(BatchSampler, RepeatSeamsMatchThePerFragmentPath) {
  Texture2D texture("odd", make_noise(37, 21, 3, 2, 9u, vec4(0.0f), vec4(1.0f, 0.75f, 0.5f, 1.0f)));
  const Sampler sampler;  // linear, linear, linear mipmaps, repeat
  std::vector<Fragment> run;
  for (float period : {0.0f, 1.0f, -1.0f, 1024.0f, -65536.0f}) {
    for (float offset : {0.0f, 0.5f / 37.0f, 1.0f / 37.0f, 0.5f, 1.0f - 0.5f / 37.0f, 1.0f}) {
      const float u = period + offset;
      for (float uu : {u, std::nextafter(u, -2e9f), std::nextafter(u, 2e9f)}) {
        for (int step = -4; step <= 48; step += 3) {  // lambda = step / 8
          Fragment f;
          f.uv = vec2(uu, 1.0f - uu);
          const float texels = std::exp2(float(step) / 8.0f);
          f.duv_dx = vec2(texels / 37.0f, 0.0f);
          f.duv_dy = vec2(0.0f, texels / 21.0f);
          run.push_back(f);
        }
      }
    }
  }
  ShadingCounters expected_counters, counters;
  std::vector<vec4> expected(run.size()), colors(run.size());
  for (std::size_t i = 0; i < run.size(); ++i) {
    expected[i] =
        sample_texture(texture, sampler, run[i].uv, run[i].duv_dx, run[i].duv_dy, SamplingLabs{}, expected_counters);
  }
  for (std::size_t first = 0; first < run.size(); first += 61) {  // runs of 61: groups and a tail
    const int count = int(std::min<std::size_t>(61, run.size() - first));
    sample_texture_batch(texture, sampler, run.data() + first, count, colors.data() + first, SamplingLabs{}, counters);
  }
  for (std::size_t i = 0; i < run.size(); ++i) {
    ASSERT_TRUE(same_bits(colors[i], expected[i])) << "fragment " << i << " uv " << run[i].uv.x;
  }
  EXPECT_EQ(counters.texels_fetched, expected_counters.texels_fetched);
  EXPECT_EQ(counters.texture_samples, expected_counters.texture_samples);
}

// Hand-computed values on a 2 x 2 texture whose texel (i, j) holds i + 2 j: at uv (0.5, 0.25)
// the bilinear taps are texels 0 and 1 of row 0 with weights 1/2 (x = 0.5 * 2 - 1/2 = 1/2,
// y = 0.25 * 2 - 1/2 = 0), so a magnified lookup gives 0.5 exactly. With one texel per pixel
// and a bias of 1/2, lambda = 1/2: trilinear blends that with level 1 (the box filter's
// average 1.5) half and half, 1.0 exactly, reading 8 texels and building one level.
TEST(BatchSampler, HandComputedBilinearAndTrilinear) {
  const TextureLevel level = testing::level_from(2, 2, [](int i, int j) { return vec4(float(i + 2 * j)); });
  Texture2D texture("ramp", level);
  Sampler sampler;
  sampler.lod_bias = 0.5f;
  Fragment run[9];
  for (int k = 0; k < 9; ++k) {  // a whole group of eight and a tail of one
    run[k].uv = vec2(0.5f + float(k % 3 - 1), 0.25f);  // whole periods apart: the same texels
    const bool magnified = k % 2 == 0;
    run[k].duv_dx = magnified ? vec2(1.0f / 4096.0f, 0.0f) : vec2(0.5f, 0.0f);  // 1/2048 or 1 texel
    run[k].duv_dy = vec2(0.0f, magnified ? 1.0f / 4096.0f : 0.5f);
  }
  vec4 colors[9];
  ShadingCounters counters;
  sample_texture_batch(texture, sampler, run, 9, colors, SamplingLabs{}, counters);
  for (int k = 0; k < 9; ++k) {
    const float expected = k % 2 == 0 ? 0.5f : 1.0f;
    EXPECT_EQ(colors[k], vec4(expected)) << "fragment " << k << ": " << testing::describe(colors[k]);
  }
  EXPECT_EQ(counters.texture_samples, 9u);
  EXPECT_EQ(counters.texels_fetched, 5u * 4u + 4u * 8u);  // 5 magnified, 4 trilinear
  EXPECT_EQ(counters.pyramids_built, 1u);
  EXPECT_EQ(counters.mip_levels_built, 1u);
}

TEST(BatchSampler, AnEmptyRunDoesNothing) {
  Texture2D texture = fresh_texture(0);
  ShadingCounters counters;
  sample_texture_batch(texture, Sampler{}, nullptr, 0, nullptr, SamplingLabs{}, counters);
  EXPECT_EQ(counters.texture_samples, 0u);
  EXPECT_FALSE(texture.pyramid_built());
}

}  // namespace
}  // namespace texel
