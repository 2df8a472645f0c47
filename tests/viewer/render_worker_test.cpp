// The render worker and the app state on real renders of the built-in demo (small, so fast):
// identical student and reference renders give a black difference; the cache skips what did
// not change; buffers come only when asked; the student never shares a pyramid the
// reference reads.
#include <gtest/gtest.h>

#include <algorithm>

#include <glm/geometric.hpp>

#include "apps/texel-view/app_state.hpp"
#include "apps/texel-view/inspector_data.hpp"
#include "apps/texel-view/render_worker.hpp"
#include "framework/image/color.hpp"
#include "framework/image/image_io.hpp"

namespace texel::view {
namespace {

// AppState owns a worker thread handle, so it is filled in place rather than returned.
void load_small_demo(AppState& state) {
  ASSERT_TRUE(load_scene_into(state, ""));
  state.render_size = ivec2(96, 72);
}

TEST(RenderWorker, AllReferenceStudentMatchesTheReferenceExactly) {
  AppState state;
  load_small_demo(state);
  const RenderResult result = run_render_job(state.make_request());
  ASSERT_TRUE(result.student && result.reference);
  ASSERT_TRUE(result.student->color && result.reference->color) << result.student->error << result.reference->error;
  EXPECT_TRUE(result.rendered_student && result.rendered_reference);
  ASSERT_EQ(result.student_image.width, 96);
  ASSERT_EQ(result.student_image.height, 72);
  EXPECT_EQ(result.student_image.pixels, result.reference_image.pixels);
  EXPECT_EQ(result.difference_stats.pixels_different, 0);
  for (const Rgba8& p : result.difference_image.pixels) ASSERT_EQ(p, (Rgba8{0, 0, 0, 255}));
}

TEST(RenderWorker, PaneImagesAreTheBytesWritePngStores) {
  AppState state;
  load_small_demo(state);
  const RenderResult result = run_render_job(state.make_request());
  ASSERT_TRUE(result.reference->color);
  const Image& linear = result.reference->color->image;
  // write_png's quantization, applied by hand to a few pixels.
  for (int i = 0; i < 96 * 72; i += 517) {
    const vec4 encoded = linear_to_srgb(linear.pixels[std::size_t(i)]);
    const Rgba8 shown = result.reference_image.pixels[std::size_t(i)];
    EXPECT_EQ(shown.r, quantize_unorm8(encoded.r));
    EXPECT_EQ(shown.g, quantize_unorm8(encoded.g));
    EXPECT_EQ(shown.b, quantize_unorm8(encoded.b));
  }
}

TEST(RenderWorker, TheCacheSkipsSidesWhoseInputsDidNotChange) {
  AppState state;
  load_small_demo(state);
  state.result = run_render_job(state.make_request());
  EXPECT_TRUE(state.result_is_current());

  // A display change: nothing is rendered again.
  state.display.difference.mode = DifferenceMode::Heatmap;
  EXPECT_FALSE(state.result_is_current());
  state.result = run_render_job(state.make_request());
  EXPECT_FALSE(state.result->rendered_student);
  EXPECT_FALSE(state.result->rendered_reference);
  EXPECT_TRUE(state.result_is_current());

  // A lab choice: only the student side.
  set_lab(state, 0, LabImpl::Student);
  state.result = run_render_job(state.make_request());
  EXPECT_TRUE(state.result->rendered_student);
  EXPECT_FALSE(state.result->rendered_reference);

  // A sampler edit: both.
  state.scene.working.samplers[0].lod_bias = 1.0f;
  state.scene_changed();
  state.result = run_render_job(state.make_request());
  EXPECT_TRUE(state.result->rendered_student);
  EXPECT_TRUE(state.result->rendered_reference);
}

TEST(RenderWorker, IntermediateBuffersOnlyWhenAsked) {
  AppState state;
  load_small_demo(state);
  RenderResult plain = run_render_job(state.make_request());
  EXPECT_TRUE(plain.student->buffers.empty());
  EXPECT_EQ(plain.buffers_wall_ms, 0.0);

  state.show.inspector = true;
  state.result = std::move(plain);
  const RenderResult inspected = run_render_job(state.make_request());
  EXPECT_FALSE(inspected.rendered_student);  // the color frames came from the cache
  for (FrameOutput output : {FrameOutput::Uv, FrameOutput::Derivatives, FrameOutput::Lod, FrameOutput::Normal,
                             FrameOutput::Depth}) {
    ASSERT_TRUE(inspected.student->buffers.count(output));
    ASSERT_TRUE(inspected.reference->buffers.count(output));
    EXPECT_EQ(inspected.student->buffers.at(output)->width, 96);
  }
  // The inspector at the image center (the sphere): a surface, unit normal, depth in (0, 1).
  const InspectorTable table = inspect_pixel(inspected, ivec2(48, 30), state.display.difference, true);
  bool saw_lambda = false, saw_lab07 = false;
  for (const InspectorRow& row : table.rows) {
    EXPECT_NE(row.student, "no surface") << row.quantity;
    if (row.quantity == "lambda") saw_lambda = true;
    if (row.quantity == "shadow test depths d1, d2") saw_lab07 = row.student == "n/a (lab 07)";
    if (row.quantity.rfind("color", 0) == 0) {
      EXPECT_FALSE(row.differs) << row.quantity;
    }
  }
  EXPECT_TRUE(saw_lambda);
  EXPECT_TRUE(saw_lab07);
  const vec4 normal = inspected.reference->buffers.at(FrameOutput::Normal)->at(48, 30);
  EXPECT_NEAR(glm::length(vec3(normal)), 1.0f, 1e-5f);
  const vec4 depth = inspected.reference->buffers.at(FrameOutput::Depth)->at(48, 30);
  EXPECT_GT(depth.x, 0.0f);
  EXPECT_LT(depth.x, 1.0f);
}

TEST(RenderWorker, StudentMipmapGetsItsOwnTextures) {
  AppState state;
  load_small_demo(state);
  const RenderRequest reference_only = state.make_request();
  EXPECT_EQ(reference_only.student_scene->textures[0], reference_only.reference_scene->textures[0]);
  const std::size_t mipmap = std::size_t(std::find(lab_names().begin(), lab_names().end(), "mipmap") - lab_names().begin());
  ASSERT_LT(mipmap, lab_names().size());
  set_lab(state, mipmap, LabImpl::Student);
  EXPECT_EQ(state.pipeline.labs.lab("mipmap"), LabImpl::Student);
  EXPECT_EQ(state.pipeline.labs.lab("uv_mapping"), LabImpl::Reference);
  const RenderRequest request = state.make_request();
  for (std::size_t i = 0; i < request.student_scene->textures.size(); ++i) {
    EXPECT_NE(request.student_scene->textures[i], request.reference_scene->textures[i]);
    EXPECT_EQ(request.student_scene->textures[i]->base().texels, request.reference_scene->textures[i]->base().texels);
  }
  EXPECT_EQ(request.reference_options.pipeline.labs.lab("mipmap"), LabImpl::Reference);
}

TEST(RenderWorker, ARenderErrorIsReportedNotThrown) {
  AppState state;
  load_small_demo(state);
  RenderRequest request = state.make_request();
  request.reference_scene = nullptr;  // as if the scene were gone
  const RenderResult result = run_render_job(request);
  EXPECT_FALSE(result.reference->error.empty());
  EXPECT_TRUE(result.student->color);
  EXPECT_TRUE(result.difference_image.empty());
}

TEST(AppState, ABadSceneKeepsThePreviousOneAndSaysWhy) {
  AppState state;
  load_small_demo(state);
  EXPECT_FALSE(load_scene_into(state, "/nonexistent/scene.json"));
  EXPECT_TRUE(state.scene_loaded);
  EXPECT_TRUE(state.scene.path.empty());  // still the demo
  EXPECT_NE(state.messages.scene_error.find("/nonexistent/scene.json"), std::string::npos);
}

TEST(AppState, SamplerEditsFromTheCommandLine) {
  AppState state;
  load_small_demo(state);
  const std::uint64_t before = state.reference_version;
  EXPECT_EQ(apply_sampler_edit(state, "0:mip_mode=nearest"), "");
  EXPECT_EQ(state.scene.working.samplers[0].mip_mode, MipMode::Nearest);
  EXPECT_EQ(apply_sampler_edit(state, "0:lod_bias=1.5"), "");
  EXPECT_EQ(state.scene.working.samplers[0].lod_bias, 1.5f);
  EXPECT_GT(state.reference_version, before);
  EXPECT_NE(apply_sampler_edit(state, "0:lod_bias=99"), "");
  EXPECT_NE(apply_sampler_edit(state, "7:lod_bias=1"), "");
  EXPECT_NE(apply_sampler_edit(state, "0:colour=red"), "");
  EXPECT_EQ(apply_sampler_edit(state, "0:max_lod=2"), "");
  EXPECT_NE(apply_sampler_edit(state, "0:min_lod=5"), "");  // above max_lod
  EXPECT_EQ(state.scene.working.samplers[0].min_lod, -1000.0f);
  EXPECT_EQ(state.scene.working.samplers[0].lod_bias, 1.5f);
  EXPECT_EQ(apply_sampler_edit(state, "0:footprint=ewa"), "");
  EXPECT_EQ(state.scene.working.samplers[0].footprint, FootprintFilter::Ewa);
  EXPECT_NE(apply_sampler_edit(state, "0:footprint=gaussian"), "");
  EXPECT_EQ(state.scene.working.samplers[0].footprint, FootprintFilter::Ewa);
}

}  // namespace
}  // namespace texel::view
