// A pass draws each tile in its own buffers and stores them to the target at the end: a pass
// that does not clear must start from what the target holds (load), and a pass whose depth is
// not stored must leave the target's depth alone while still depth-testing inside the pass.
// Sizes that are no multiple of the tile size give partial tiles on the right and bottom.
#include <gtest/gtest.h>

#include <string>

#include "framework/pipeline/pipeline.hpp"
#include "pipeline_test_support.hpp"

namespace texel {
namespace {

constexpr int kWidth = 100;
constexpr int kHeight = 70;

using test::ndc_rectangle;

// A different color per pixel, exact in float, so a pixel taken from the wrong place shows.
vec4 pattern(int x, int y) { return vec4(float(x) / 128.0f, float(y) / 128.0f, float(x + y) / 256.0f, 1.0f); }

RenderTarget patterned_target() {
  RenderTarget target = RenderTarget::color_and_depth(kWidth, kHeight);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const std::size_t i = std::size_t(y) * kWidth + std::size_t(x);
      target.color[i] = pattern(x, y);
      target.depth[i] = x < kWidth / 2 ? 0.25f : 1.0f;  // left half in front of the rectangle
    }
  }
  return target;
}

struct Layout {
  int tile_size;
  int threads;
};

class TileStore : public ::testing::TestWithParam<Layout> {
 protected:
  // The tile size and thread count of this instance.
  static PipelineOptions layout_options() {
    PipelineOptions options;
    options.tile_size = GetParam().tile_size;
    options.threads = GetParam().threads;
    return options;
  }
};

TEST_P(TileStore, PassWithoutClearDrawsOntoWhatTheTargetHolds) {
  // NDC x from -1 to 0.5 covers the pixel centers 0.5 .. 74.5 (columns 0..74), every row. At
  // window depth 0.5 it fails the depth test on the left half (0.25) and passes on the right (1).
  const Mesh mesh = ndc_rectangle(-1.0f, -1.0f, 0.5f, 1.0f, 0.0f);
  const vec4 source(0.5f, 0.25f, 0.125f, 0.0f);
  const test::ConstantShader shader(source);
  PassDesc pass = test::single_draw_pass(mesh, &shader);
  pass.clear = false;
  pass.draws[0].blend = BlendMode::Additive;
  pass.draws[0].depth_write = true;
  const PipelineOptions options = layout_options();
  RenderTarget target = patterned_target();
  run_pass(target, pass, options);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const std::size_t i = std::size_t(y) * kWidth + std::size_t(x);
      const bool drawn = x >= kWidth / 2 && x <= 74;
      // Sums of multiples of 1/256 below 2: exact in float.
      const vec4 expected = drawn ? pattern(x, y) + source : pattern(x, y);
      const float expected_depth = x < kWidth / 2 ? 0.25f : (drawn ? 0.5f : 1.0f);
      ASSERT_EQ(target.color[i], expected) << "pixel " << x << ", " << y;
      ASSERT_EQ(target.depth[i], expected_depth) << "pixel " << x << ", " << y;
    }
  }
}

TEST_P(TileStore, DepthNotStoredStillTestsInsideThePassAndLeavesTheTargetDepth) {
  // A far rectangle over the whole target, then a near one over the left half of it (columns
  // 0..49): whatever the order, the near one wins where they overlap.
  const Mesh far_mesh = ndc_rectangle(-1.0f, -1.0f, 1.0f, 1.0f, 0.5f);   // window depth 0.75
  const Mesh near_mesh = ndc_rectangle(-1.0f, -1.0f, 0.0f, 1.0f, -0.5f);  // window depth 0.25
  const test::ConstantShader red(vec4(1, 0, 0, 1)), blue(vec4(0, 0, 1, 1));
  for (bool near_first : {true, false}) {
    PassDesc pass;
    DrawCall near_draw, far_draw;
    near_draw.mesh = &near_mesh;
    near_draw.shader = &red;
    far_draw.mesh = &far_mesh;
    far_draw.shader = &blue;
    pass.draws = near_first ? std::vector<DrawCall>{near_draw, far_draw} : std::vector<DrawCall>{far_draw, near_draw};
    pass.store_depth = false;
    const PipelineOptions options = layout_options();
    RenderTarget target = patterned_target();  // its depth must come through unchanged
    const RenderTarget before = target;
    run_pass(target, pass, options);
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        const std::size_t i = std::size_t(y) * kWidth + std::size_t(x);
        const vec4 expected = x < kWidth / 2 ? vec4(1, 0, 0, 1) : vec4(0, 0, 1, 1);
        ASSERT_EQ(target.color[i], expected) << "pixel " << x << ", " << y << (near_first ? ", near first" : "");
        ASSERT_EQ(target.depth[i], before.depth[i]) << "pixel " << x << ", " << y;
      }
    }
  }
}

TEST_P(TileStore, ClearReachesEveryTileWhetherOrNotAnythingIsBinnedToIt) {
  // A small rectangle in one corner: most tiles have empty bins and take the clear alone.
  const Mesh mesh = ndc_rectangle(-1.0f, 0.8f, -0.8f, 1.0f, 0.0f);  // columns 0..9, rows 0..6
  const test::ConstantShader shader(vec4(0, 1, 0, 1));
  PassDesc pass = test::single_draw_pass(mesh, &shader);
  pass.clear_color = vec4(0.25f, 0.5f, 0.75f, 1.0f);
  pass.clear_depth = 0.875f;
  const PipelineOptions options = layout_options();
  RenderTarget target = patterned_target();
  run_pass(target, pass, options);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const std::size_t i = std::size_t(y) * kWidth + std::size_t(x);
      const bool drawn = x <= 9 && y <= 6;
      ASSERT_EQ(target.color[i], drawn ? vec4(0, 1, 0, 1) : pass.clear_color) << "pixel " << x << ", " << y;
      ASSERT_EQ(target.depth[i], drawn ? 0.5f : 0.875f) << "pixel " << x << ", " << y;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(TileSizesAndThreads, TileStore,
                         ::testing::Values(Layout{8, 1}, Layout{16, 2}, Layout{64, 2}, Layout{1024, 1}),
                         [](const ::testing::TestParamInfo<Layout>& info) {
                           return "tile" + std::to_string(info.param.tile_size) + "_threads" +
                                  std::to_string(info.param.threads);
                         });

}  // namespace
}  // namespace texel
