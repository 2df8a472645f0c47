// One step of a lab on the student's body (`--lab L01.1=student`): the selection, the mixed
// tables, and lab 01's sphere_uv reaching the renderer through the lecture spheres.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "framework/core/error.hpp"
#include "framework/labs/lab_registry.hpp"
#include "framework/mesh/primitives.hpp"
#include "framework/render/lab_sphere_uvs.hpp"
#include "framework/render/renderer.hpp"
#include "framework/scene/scene.hpp"
#include "framework/scene/scene_loader.hpp"
#include "labs/01_uv_mapping/uv_mapping.hpp"
#include "labs/02_perspective/perspective.hpp"
#include "labs/03_mipmap/mipmap.hpp"

namespace texel {
namespace {

LabSelection selection_of(std::initializer_list<const char*> assignments) {
  LabSelection selection;
  for (const char* assignment : assignments) apply_lab_choice(selection, assignment);
  return selection;
}

TEST(LabSteps, AStepChoiceOverridesOnlyThatStep) {
  const LabSelection selection = selection_of({"L01.3=student"});
  EXPECT_EQ(selection.step("L01.3"), LabImpl::Student);
  EXPECT_EQ(selection.step("L01.2"), LabImpl::Reference);
  EXPECT_EQ(selection.lab("uv_mapping"), LabImpl::Reference);
  EXPECT_TRUE(selection.any_student());
  EXPECT_FALSE(LabSelection{}.any_student());
}

TEST(LabSteps, TheLaterChoiceWins) {
  // A lab set after one of its steps replaces the step's choice; a step after its lab refines it.
  EXPECT_EQ(selection_of({"L01.3=student", "uv_mapping=reference"}).step("L01.3"), LabImpl::Reference);
  EXPECT_EQ(selection_of({"L01.3=student", "all=reference"}).step("L01.3"), LabImpl::Reference);
  const LabSelection refined = selection_of({"mipmap=student", "L03.2=reference"});
  EXPECT_EQ(refined.step("L03.2"), LabImpl::Reference);
  EXPECT_EQ(refined.step("L03.3"), LabImpl::Student);
  // Steps of other labs are untouched by a lab choice.
  EXPECT_EQ(selection_of({"L02.1=student", "uv_mapping=reference"}).step("L02.1"), LabImpl::Student);
}

TEST(LabSteps, UnknownStepsAreErrorsThatNameThem) {
  LabSelection selection;
  // From the registry, so that no later lab or step makes one of them known: the step after
  // each lab's last, the first step of the lab after the last, and a marker in lower case.
  std::vector<std::string> bad_markers{"l01.1"};
  for (const LabInfo& lab : lab_registry()) {
    bad_markers.push_back("L" + lab.number + "." + std::to_string(lab.steps.size() + 1));
  }
  const int next_lab = std::stoi(lab_registry().back().number) + 1;
  bad_markers.push_back(std::string("L") + (next_lab < 10 ? "0" : "") + std::to_string(next_lab) + ".1");
  for (const std::string& marker : bad_markers) {
    const std::string bad = marker + "=student";
    try {
      apply_lab_choice(selection, bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(marker), std::string::npos) << error.what();
    }
  }
  EXPECT_THROW(apply_lab_choice(selection, "L01.1=maybe"), InputError);
}

TEST(LabSteps, EachLabsStepsAreItsFunctionsInOrder) {
  EXPECT_EQ(lab_steps("uv_mapping").size(), 5u);
  EXPECT_EQ(lab_steps("perspective").size(), 2u);
  EXPECT_EQ(lab_steps("mipmap").size(), 6u);
  EXPECT_TRUE(lab_steps("nothing").empty());
}

TEST(LabSteps, TheMixedTableTakesEachFunctionFromItsStepsBody) {
  const uv_mapping::Functions& student = uv_mapping::functions(LabImpl::Student);
  const uv_mapping::Functions& reference = uv_mapping::functions(LabImpl::Reference);
  const uv_mapping::Functions& mixed = uv_mapping::functions(selection_of({"L01.3=student"}));
  EXPECT_EQ(mixed.wrap_index, student.wrap_index);
  EXPECT_EQ(mixed.sphere_uv, reference.sphere_uv);
  EXPECT_EQ(mixed.interpolate_uv, reference.interpolate_uv);
  EXPECT_EQ(mixed.lookup_nearest, reference.lookup_nearest);
  EXPECT_EQ(mixed.lookup_bilinear, reference.lookup_bilinear);

  // All on the reference is the reference table itself (the renderer's fast path tests its address).
  EXPECT_EQ(&uv_mapping::functions(LabSelection{}), &reference);
  EXPECT_EQ(&mipmap::functions(LabSelection{}), &mipmap::functions(LabImpl::Reference));
  EXPECT_EQ(&uv_mapping::functions(selection_of({"uv_mapping=student"})), &student);

  const mipmap::Functions& lab03 = mipmap::functions(selection_of({"mipmap=student", "L03.5=reference"}));
  EXPECT_EQ(lab03.trilinear_levels, mipmap::functions(LabImpl::Reference).trilinear_levels);
  EXPECT_EQ(lab03.level_of_detail, mipmap::functions(LabImpl::Student).level_of_detail);
  EXPECT_EQ(lab03.downsample, mipmap::functions(LabImpl::Student).downsample);

  const perspective::Functions& lab02 = perspective::functions(selection_of({"L02.2=student"}));
  EXPECT_EQ(lab02.affine_barycentrics, perspective::functions(LabImpl::Student).affine_barycentrics);
  EXPECT_EQ(lab02.perspective_barycentrics, perspective::functions(LabImpl::Reference).perspective_barycentrics);
}

TEST(LabSphereUvs, TheReferenceBodyGivesTheMeshsOwnUvs) {
  // The mesh's uvs come from the lecture's formula in double precision; the reference body
  // works in float on float positions. Position rounding (2^-24 relative) moves theta by up to
  // 2^-24 / sin(theta), largest on the first ring (theta = pi / 16: 5x), and acos/atan2 add a
  // few float ulps: well under 4e-6 in uv.
  const Mesh sphere = make_uv_sphere(2.5f, 32, 16);
  ASSERT_TRUE(sphere.lecture_sphere);
  const std::vector<vec2> uvs = lab_sphere_uvs(sphere, &uv_mapping::reference::sphere_uv);
  ASSERT_EQ(uvs.size(), sphere.uvs.size());
  for (std::size_t i = 0; i < uvs.size(); ++i) {
    EXPECT_NEAR(uvs[i].x, sphere.uvs[i].x, 4e-6) << "vertex " << i;
    EXPECT_NEAR(uvs[i].y, sphere.uvs[i].y, 4e-6) << "vertex " << i;
  }
}

vec2 flipped_v(vec3 point, vec3 center) {
  const vec2 uv = uv_mapping::reference::sphere_uv(point, center);
  return {uv.x, 1.0f - uv.y};
}

vec2 phi_not_shifted(vec3 point, vec3 center) {
  const vec3 d = point - center;
  return {std::atan2(d.y, d.x) / 6.2831853f, uv_mapping::reference::sphere_uv(point, center).y};
}

TEST(LabSphereUvs, AWrongBodyShowsInTheUvs) {
  const Mesh sphere = make_uv_sphere(1.0f, 16, 8);
  const std::vector<vec2> flipped = lab_sphere_uvs(sphere, &flipped_v);
  const std::vector<vec2> unshifted = lab_sphere_uvs(sphere, &phi_not_shifted);
  int flipped_count = 0, negative_count = 0;
  for (std::size_t i = 0; i < sphere.uvs.size(); ++i) {
    if (std::abs(flipped[i].y - (1.0f - sphere.uvs[i].y)) < 1e-5f && std::abs(sphere.uvs[i].y - 0.5f) > 0.01f) {
      ++flipped_count;
    }
    if (unshifted[i].x < 0.0f) ++negative_count;
  }
  // Every vertex off the equator shows the flip; the lower half turn keeps u below 0 (no
  // repair hides a missing + 2 pi).
  EXPECT_EQ(flipped_count, int(std::count_if(sphere.uvs.begin(), sphere.uvs.end(),
                                               [](vec2 uv) { return std::abs(uv.y - 0.5f) > 0.01f; })));
  EXPECT_GT(negative_count, 0);
}

TEST(LabSphereUvs, ASphereWithAUvTransformKeepsItsOwnUvs) {
  // uv_scale and uv_offset change the uvs away from the parametrization, so such a sphere is
  // not recomputed by sphere_uv (which would silently drop the transform).
  const auto sphere_scene = [](const std::string& mesh) {
    return parse_scene(R"({"width": 8, "height": 8, "objects": [{"name": "s", "mesh": )" + mesh + "}]}", "inline.json",
                       ".");
  };
  EXPECT_TRUE(sphere_scene(R"({"primitive": "sphere"})").objects.at(0).mesh->lecture_sphere);
  EXPECT_FALSE(sphere_scene(R"({"primitive": "sphere", "uv_scale": [2, 1]})").objects.at(0).mesh->lecture_sphere);
}

bool is_placeholder_color(vec4 c) {
  return c == vec4(1.0f, 0.0f, 1.0f, 1.0f) || c == vec4(0.0f, 0.0f, 0.0f, 1.0f);
}

TEST(LabSphereUvs, AnUnfinishedSphereUvPaintsOnlyTheSpheres) {
  // The demo: a textured sphere above a ground plane. With L01.1 on the untouched stub the
  // sphere's pixels are the placeholder checker and every other pixel is the reference's.
  const Scene scene = make_demo_scene();
  RenderOptions reference_options;
  reference_options.width = 160;
  reference_options.height = 90;
  RenderOptions step_options = reference_options;
  apply_lab_choice(step_options.pipeline.labs, "L01.1=student");

  const Frame reference = render_scene(scene, reference_options);
  const Frame step = render_scene(scene, step_options);
  int changed = 0, magenta = 0;
  for (std::size_t i = 0; i < step.image.pixels.size(); ++i) {
    if (step.image.pixels[i] == reference.image.pixels[i]) continue;
    ++changed;
    EXPECT_TRUE(is_placeholder_color(step.image.pixels[i])) << "pixel " << i;
    if (step.image.pixels[i].g == 0.0f && step.image.pixels[i].r == 1.0f) ++magenta;
  }
  EXPECT_GT(magenta, 100);  // the sphere covers several hundred pixels of this view
  EXPECT_GT(changed, magenta);
  const auto& built = step.stats.resources_built;
  EXPECT_TRUE(std::any_of(built.begin(), built.end(),
                          [](const std::string& line) { return line.find("sphere_uv (L01.1)") != std::string::npos; }));
}

}  // namespace
}  // namespace texel
