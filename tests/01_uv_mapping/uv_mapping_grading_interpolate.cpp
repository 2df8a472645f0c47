// L01.2 interpolate_uv: the judge's model (and the common wrong weightings), the unit test and
// the image test (the uv buffer of a lab scene).
#include <algorithm>
#include <cmath>

#include "framework/render/renderer.hpp"
#include "framework/scene/scene_loader.hpp"
#include "tests/01_uv_mapping/uv_mapping_grading.hpp"
#include "tests/01_uv_mapping/uv_mapping_grading_detail.hpp"

namespace texel::uv_mapping_grading {
namespace {

using namespace detail;
using grading::GradedTest;
using grading::Outputs;
using grading::TestSettings;
using grading::Verdict;

const char* const kStep = "L01.2 interpolate_uv";
const char* const kHint =
    "uv = b0 * uv0 + b1 * uv1 + b2 * uv2, each weight with its own vertex: barycentric = (b0, b1, b2) = "
    "(1 - beta - gamma, beta, gamma), so b0 belongs to uv0. (The lecture's u0 + beta (u1 - u0) + gamma (u2 - u0) "
    "is the same formula with beta = b1, gamma = b2.) See L01.2 in labs/01_uv_mapping/uv_mapping_steps.def.";

enum class Variant { Correct, Swap12, Swap01, Swap02, Shifted, DropFirst };

dvec2 model(const InterpolationCase& c, Variant variant) {
  const dvec2 p0(c.uv0), p1(c.uv1), p2(c.uv2);
  const double b0 = c.barycentric.x, b1 = c.barycentric.y, b2 = c.barycentric.z;
  switch (variant) {
    case Variant::Correct: return b0 * p0 + b1 * p1 + b2 * p2;
    case Variant::Swap12: return b0 * p0 + b2 * p1 + b1 * p2;
    case Variant::Swap01: return b1 * p0 + b0 * p1 + b2 * p2;
    case Variant::Swap02: return b2 * p0 + b1 * p1 + b0 * p2;
    case Variant::Shifted: return p0 + b0 * (p1 - p0) + b1 * (p2 - p0);
    case Variant::DropFirst: return b1 * p1 + b2 * p2;
  }
  return {};
}

// Either form of the formula, evaluated in float, is within about 13 * 2^-24 * sum |uv_k| of
// the exact value (for weights in [0, 1] that sum to 1 within float rounding): `scale`
// (rubric "uv", default 2^-19) times that sum leaves a margin of 2.5.
double tolerance(const InterpolationCase& c, double scale) {
  const double sum = std::abs(double(c.uv0.x)) + std::abs(double(c.uv0.y)) + std::abs(double(c.uv1.x)) +
                     std::abs(double(c.uv1.y)) + std::abs(double(c.uv2.x)) + std::abs(double(c.uv2.y));
  return scale * sum + 1e-38;
}

bool near(double a, double b, double tol) { return std::abs(a - b) <= tol; }

std::string describe(const InterpolationCase& c) {
  return "b " + vec(c.barycentric.x, c.barycentric.y, c.barycentric.z) + ", uv0 " + vec(c.uv0.x, c.uv0.y) + ", uv1 " +
         vec(c.uv1.x, c.uv1.y) + ", uv2 " + vec(c.uv2.x, c.uv2.y) + " — " + c.label;
}

std::string recognize(const std::vector<InterpolationCase>& cases, const std::vector<double>& student, double scale) {
  struct Candidate {
    Variant variant;
    const char* name;
  };
  const Candidate candidates[] = {
      {Variant::Swap12, "barycentric weights swapped: b1 goes with uv1 and b2 with uv2 (yours pairs b1 with uv2)"},
      {Variant::Swap01, "barycentric weights swapped: b0 goes with uv0 and b1 with uv1 (yours swaps them)"},
      {Variant::Swap02, "barycentric weights swapped: b0 goes with uv0 and b2 with uv2 (yours swaps them)"},
      {Variant::Shifted,
       "barycentric components shifted: in the lecture's uv0 + beta (uv1 - uv0) + gamma (uv2 - uv0), beta and gamma "
       "are barycentric.y and barycentric.z (b1, b2), not .x and .y"},
      {Variant::DropFirst, "uv0's term missing: uv = b0 uv0 + b1 uv1 + b2 uv2 has three terms"},
  };
  for (const Candidate& candidate : candidates) {
    bool all = true;
    for (std::size_t k = 0; k < cases.size() && all; ++k) {
      const dvec2 want = model(cases[k], candidate.variant);
      const double tol = tolerance(cases[k], scale);
      all = near(student[2 * k], want.x, tol) && near(student[2 * k + 1], want.y, tol);
    }
    if (all) return candidate.name;
  }
  return {};
}

}  // namespace

GradedTest interpolate_uv_test(std::string id, std::string title, InterpolationCases cases) {
  GradedTest test;
  test.id = id;
  test.lab = "uv_mapping";
  test.step = "L01.2";
  test.title = std::move(title);
  test.produce = [id, cases](LabImpl impl, const TestSettings& settings) {
    const uv_mapping::Functions& lab = uv_mapping::functions(impl);
    Outputs outputs;
    std::vector<double>& results = outputs.numbers["uv"];
    for (const InterpolationCase& c : cases(mix_seed(settings.seed, id))) {
      const vec2 uv = lab.interpolate_uv(c.barycentric, c.uv0, c.uv1, c.uv2);
      results.push_back(uv.x);
      results.push_back(uv.y);
    }
    return outputs;
  };
  test.judge = [id, cases](const Outputs& student, const Outputs& reference, const TestSettings& settings) {
    const std::vector<InterpolationCase> inputs = cases(mix_seed(settings.seed, id));
    std::string problem;
    const std::vector<double>* ref = find_numbers(reference, "uv", 2 * inputs.size(), problem);
    if (!ref) return unreadable_verdict(kStep, "reference", problem);
    const std::vector<double>* mine = find_numbers(student, "uv", 2 * inputs.size(), problem);
    if (!mine) return unreadable_verdict(kStep, "student", problem);
    const double scale = settings.tolerance("uv", 0x1p-19);
    std::vector<Row> rows;
    std::size_t failures = 0;
    for (std::size_t k = 0; k < inputs.size(); ++k) {
      const double tol = tolerance(inputs[k], scale);
      const double su = (*mine)[2 * k], sv = (*mine)[2 * k + 1];
      if (near(su, (*ref)[2 * k], tol) && near(sv, (*ref)[2 * k + 1], tol)) continue;
      ++failures;
      if (rows.size() < kRowsShown) {
        rows.push_back({describe(inputs[k]), vec((*ref)[2 * k], (*ref)[2 * k + 1]) + " ± " + number(tol), vec(su, sv)});
      }
    }
    if (failures == 0) return passed_verdict(std::to_string(inputs.size()) + " interpolations agree.");
    return failed_verdict(
        failure_message(kStep,
                        std::to_string(failures) + " of " + std::to_string(inputs.size()) +
                            " interpolated uvs differ from the reference.",
                        rows, failures,
                        "2^-19 (rubric \"uv\") times |u0| + |v0| + |u1| + |v1| + |u2| + |v2|: 2.5 times the float "
                        "rounding of either form of the formula.",
                        kHint),
        recognize(inputs, *mine, scale));
  };
  return test;
}

namespace {

// The uv buffer of the scene with `impl`'s interpolate_uv (the other labs: the reference).
Image render_uv(const char* scene_json, int width, int height, LabImpl impl) {
  const Scene scene = parse_scene(scene_json, "labs/01_uv_mapping/scenes (copy in the graded tests)", ".");
  RenderOptions options;
  options.width = width;
  options.height = height;
  options.output = FrameOutput::Uv;
  options.pipeline.labs.set_lab("uv_mapping", impl);
  return render_scene(scene, options).image;
}

// fract(u), fract(v) as red and green, as the viewer's uv view shows them.
Image uv_view(const Image& uv) {
  Image view = uv;
  for (vec4& p : view.pixels) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      p = vec4(1.0f, 0.0f, 1.0f, 1.0f);
      continue;
    }
    p = vec4(p.x - std::floor(p.x), p.y - std::floor(p.y), 0.0f, 1.0f);
  }
  return view;
}

}  // namespace

GradedTest interpolate_uv_image_test(std::string id, std::string title, const char* scene_json, int width,
                                     int height) {
  GradedTest test;
  test.id = std::move(id);
  test.lab = "uv_mapping";
  test.step = "L01.2";
  test.title = std::move(title);
  test.produce = [scene_json, width, height](LabImpl impl, const TestSettings&) {
    Outputs outputs;
    outputs.images["uv"] = render_uv(scene_json, width, height, impl);
    // The render ran on worker threads; this call on the test's thread lets the harness see
    // an unfinished interpolate_uv (it marks its placeholder here too).
    uv_mapping::functions(impl).interpolate_uv(vec3(1.0f, 0.0f, 0.0f), vec2(0.0f), vec2(1.0f), vec2(0.0f, 1.0f));
    return outputs;
  };
  test.judge = [width, height](const Outputs& student, const Outputs& reference, const TestSettings& settings) {
    std::string problem;
    const Image* ref = find_image(reference, "uv", width, height, problem);
    if (!ref) return unreadable_verdict(kStep, "reference", problem);
    const Image* mine = find_image(student, "uv", width, height, problem);
    if (!mine) return unreadable_verdict(kStep, "student", problem);
    const double tol = settings.tolerance("uv", 0x1p-14);
    std::vector<Row> rows;
    std::size_t failures = 0, placeholders = 0;
    Image wrong(width, height, vec4(0.0f, 0.0f, 0.0f, 1.0f));
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const vec4& s = mine->at(x, y);
        const vec4& r = ref->at(x, y);
        bool ok = true;
        for (int c = 0; c < 4; ++c) ok = ok && near(s[c], r[c], tol * (1.0 + std::abs(double(r[c]))));
        if (ok) continue;
        ++failures;
        if (is_placeholder_pixel(s, x, y)) ++placeholders;
        wrong.at(x, y) = vec4(1.0f, 0.0f, 0.0f, 1.0f);
        if (rows.size() < kRowsShown) {
          rows.push_back({"pixel (" + std::to_string(x) + ", " + std::to_string(y) + ")", "uv " + vec(r.x, r.y),
                          "uv " + vec(s.x, s.y)});
        }
      }
    }
    if (failures == 0) return passed_verdict("The interpolated uv of every pixel agrees.");
    std::string what = std::to_string(failures) + " of " + std::to_string(width * height) +
                       " pixels of labs/01_uv_mapping/scenes/interpolate_uv.json (rendered at " +
                       std::to_string(width) + " x " + std::to_string(height) +
                       ", the uv buffer) have a different interpolated uv. The images show fract(u) as red and "
                       "fract(v) as green (the viewer's uv view: `texel-view labs/01_uv_mapping/scenes/"
                       "interpolate_uv.json --lab uv_mapping=student --view uv`).";
    if (placeholders * 2 > failures) what += " Most of them show the magenta placeholder checker: a stub still runs.";
    Verdict verdict = failed_verdict(
        failure_message(kStep, what, rows, failures,
                        "2^-14 (rubric \"uv\") times 1 + |uv| per component: 1/128 texel of a 128-texel texture.",
                        kHint + std::string(" The unit tests of L01.2 name the likely mistake.")));
    verdict.images["student"] = uv_view(*mine);
    verdict.images["reference"] = uv_view(*ref);
    verdict.images["wrong"] = wrong;
    return verdict;
  };
  return test;
}

}  // namespace texel::uv_mapping_grading
