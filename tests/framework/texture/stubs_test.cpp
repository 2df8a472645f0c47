// The student stand-ins: each marks its step with lab_placeholder, returns something harmless
// (magenta for lookups, a correctly sized level for downsample, 0 for the numbers) and never
// NaN; the dispatch tables hand out the right namespace.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "framework/labs/placeholder.hpp"
#include "framework/sampling/sample_texture.hpp"
#include "tests/framework/texture/texture_test_support.hpp"

namespace texel {
namespace {

using testing::finite4;

const vec4 kMagenta(1.0f, 0.0f, 1.0f, 1.0f);

// Runs `call` and expects it to have marked exactly `step`.
template <typename Call>
void expect_placeholder(const char* step, Call call) {
  reset_placeholder();
  call();
  EXPECT_TRUE(placeholder_hit()) << step;
  ASSERT_NE(placeholder_step(), nullptr) << step;
  EXPECT_EQ(std::string(placeholder_step()), step);
  reset_placeholder();
}

TEST(Lab01Stubs, MarkTheirStepsAndStayFinite) {
  namespace s = uv_mapping::student;
  const TextureLevel level(4, 4, vec4(0.25f));
  const WrapModes wrap;
  expect_placeholder("L01.1", [] {
    const vec2 uv = s::sphere_uv({1.0f, 2.0f, 3.0f}, {0.0f, 0.0f, 0.0f});
    EXPECT_TRUE(std::isfinite(uv.x) && std::isfinite(uv.y));
  });
  expect_placeholder("L01.2", [] {
    const vec2 uv = s::interpolate_uv({0.2f, 0.3f, 0.5f}, {0.0f, 0.0f}, {1.0f, 0.0f}, {0.0f, 1.0f});
    EXPECT_TRUE(std::isfinite(uv.x) && std::isfinite(uv.y));
  });
  expect_placeholder("L01.3", [] {
    const int i = s::wrap_index(-7, 4, Wrap::Repeat);
    EXPECT_TRUE(i >= 0 && i < 4);  // any in-range stand-in keeps a caller from reading out of bounds
  });
  expect_placeholder("L01.4", [&] { EXPECT_EQ(s::lookup_nearest(level, {0.3f, 0.3f}, wrap), kMagenta); });
  expect_placeholder("L01.5", [&] { EXPECT_EQ(s::lookup_bilinear(level, {0.3f, 0.3f}, wrap), kMagenta); });
}

TEST(Lab03Stubs, MarkTheirStepsAndStayFinite) {
  namespace s = mipmap::student;
  expect_placeholder("L03.1", [] {
    const TextureLevel child = s::downsample(TextureLevel(5, 3, vec4(0.5f)));
    EXPECT_EQ(child.width, 2);
    EXPECT_EQ(child.height, 1);
    ASSERT_EQ(child.texels.size(), 2u);
    EXPECT_EQ(child.at(1, 0), kMagenta);
  });
  expect_placeholder("L03.2", [] { EXPECT_EQ(s::scale_factor({3.0f, 4.0f}, {0.0f, 1.0f}), 0.0f); });
  expect_placeholder("L03.3", [] { EXPECT_EQ(s::level_of_detail(0.0f, {}), 0.0f); });
  expect_placeholder("L03.4", [] { EXPECT_EQ(s::nearest_level(2.7f, 5), 0); });
  expect_placeholder("L03.5", [] {
    const mipmap::LevelBlend blend = s::trilinear_levels(2.5f, 5);
    EXPECT_EQ(blend.lower, 0);
    EXPECT_EQ(blend.upper, 0);
    EXPECT_EQ(blend.weight, 0.0f);
  });
  expect_placeholder("L03.6", [] {
    const mipmap::AnisotropicFootprint fp = s::anisotropic_footprint({8.0f, 0.0f}, {0.0f, 1.0f}, 16.0f);
    EXPECT_GE(fp.probe_count, 1);
    EXPECT_TRUE(std::isfinite(fp.rho));
  });
}

TEST(LabDispatch, TablesPointAtTheirNamespaces) {
  const uv_mapping::Functions& s01 = uv_mapping::functions(LabImpl::Student);
  const uv_mapping::Functions& r01 = uv_mapping::functions(LabImpl::Reference);
  EXPECT_EQ(s01.sphere_uv, &uv_mapping::student::sphere_uv);
  EXPECT_EQ(s01.interpolate_uv, &uv_mapping::student::interpolate_uv);
  EXPECT_EQ(s01.wrap_index, &uv_mapping::student::wrap_index);
  EXPECT_EQ(s01.lookup_nearest, &uv_mapping::student::lookup_nearest);
  EXPECT_EQ(s01.lookup_bilinear, &uv_mapping::student::lookup_bilinear);
  EXPECT_EQ(r01.sphere_uv, &uv_mapping::reference::sphere_uv);
  EXPECT_EQ(r01.interpolate_uv, &uv_mapping::reference::interpolate_uv);
  EXPECT_EQ(r01.wrap_index, &uv_mapping::reference::wrap_index);
  EXPECT_EQ(r01.lookup_nearest, &uv_mapping::reference::lookup_nearest);
  EXPECT_EQ(r01.lookup_bilinear, &uv_mapping::reference::lookup_bilinear);
  const mipmap::Functions& s03 = mipmap::functions(LabImpl::Student);
  const mipmap::Functions& r03 = mipmap::functions(LabImpl::Reference);
  EXPECT_EQ(s03.downsample, &mipmap::student::downsample);
  EXPECT_EQ(s03.scale_factor, &mipmap::student::scale_factor);
  EXPECT_EQ(s03.level_of_detail, &mipmap::student::level_of_detail);
  EXPECT_EQ(s03.nearest_level, &mipmap::student::nearest_level);
  EXPECT_EQ(s03.trilinear_levels, &mipmap::student::trilinear_levels);
  EXPECT_EQ(s03.anisotropic_footprint, &mipmap::student::anisotropic_footprint);
  EXPECT_EQ(r03.downsample, &mipmap::reference::downsample);
  EXPECT_EQ(r03.scale_factor, &mipmap::reference::scale_factor);
  EXPECT_EQ(r03.level_of_detail, &mipmap::reference::level_of_detail);
  EXPECT_EQ(r03.nearest_level, &mipmap::reference::nearest_level);
  EXPECT_EQ(r03.trilinear_levels, &mipmap::reference::trilinear_levels);
  EXPECT_EQ(r03.anisotropic_footprint, &mipmap::reference::anisotropic_footprint);
}

TEST(LabDispatch, ReferenceBodiesNeverMarkAPlaceholder) {
  reset_placeholder();
  const TextureLevel level(4, 4, vec4(0.25f));
  uv_mapping::reference::lookup_bilinear(level, {0.3f, 0.3f}, {});
  uv_mapping::reference::sphere_uv({1.0f, 0.0f, 0.0f}, {});
  mipmap::reference::downsample(level);
  mipmap::reference::anisotropic_footprint({4.0f, 0.0f}, {0.0f, 1.0f}, 8.0f);
  EXPECT_FALSE(placeholder_hit());
}

TEST(StudentSampling, AllStubsTogetherGiveMagentaAndNoNaN) {
  LabSelection all_student;
  all_student.set_lab("uv_mapping", LabImpl::Student);
  all_student.set_lab("mipmap", LabImpl::Student);
  const SamplingLabs labs = SamplingLabs::from(all_student);
  Texture2D texture("t", TextureLevel(8, 8, vec4(0.25f)));
  for (float anisotropy : {1.0f, 8.0f}) {
    for (MipMode mip : {MipMode::None, MipMode::Nearest, MipMode::Linear}) {
      Sampler sampler;
      sampler.mip_mode = mip;
      sampler.max_anisotropy = anisotropy;
      sampler.lod_bias = 3.0f;  // the stubs' lambda is 0 regardless
      ShadingCounters counters;
      reset_placeholder();
      const vec4 c = sample_texture(texture, sampler, {0.3f, 0.7f}, {1.0f, 0.0f}, {0.0f, 1.0f}, labs, counters);
      EXPECT_TRUE(finite4(c));
      EXPECT_EQ(c, kMagenta);
      EXPECT_TRUE(placeholder_hit());
    }
  }
  // Only the mipmap lab on the student side: the stub's lambda (0) means magnification, so
  // the reference lookup returns the real texel, and the placeholder still shows the open step.
  LabSelection mipmap_student;
  mipmap_student.set_lab("mipmap", LabImpl::Student);
  ShadingCounters counters;
  reset_placeholder();
  EXPECT_EQ(sample_texture(texture, Sampler{}, {0.3f, 0.7f}, {1.0f, 0.0f}, {0.0f, 1.0f},
                           SamplingLabs::from(mipmap_student), counters),
            vec4(0.25f));
  EXPECT_TRUE(placeholder_hit());
  reset_placeholder();
}

}  // namespace
}  // namespace texel
