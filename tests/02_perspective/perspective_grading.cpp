// Lab 02's graded-test toolkit (see perspective_grading.hpp).
#include "tests/02_perspective/perspective_grading.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <utility>

#include "framework/labs/placeholder.hpp"
#include "framework/render/renderer.hpp"
#include "framework/scene/scene_loader.hpp"

namespace texel::perspective_grading {

// ---- steps --------------------------------------------------------------------------------

const char* marker(Step step) { return step == Step::PerspectiveBarycentrics ? "L02.1" : "L02.2"; }

const char* function_name(Step step) {
  return step == Step::PerspectiveBarycentrics ? "perspective_barycentrics" : "affine_barycentrics";
}

std::string hint(Step step) {
  if (step == Step::PerspectiveBarycentrics) {
    return "**Hint (L02.1):** 1/w is linear in screen space, and so is b_i/w_i. With `inv_w` = "
           "(1/w0, 1/w1, 1/w2) already given, weight each screen barycentric by its own vertex's 1/w "
           "and divide by the sum of all three weighted values: world_i = (b_i * inv_w_i) / "
           "(b0 * inv_w0 + b1 * inv_w1 + b2 * inv_w2). Keep the order (component i of the result belongs "
           "to vertex i). See labs/02_perspective/README.md, step L02.1.";
  }
  return "**Hint (L02.2):** the affine (screen-space) version ignores depth: return `screen` unchanged, "
         "without using `inv_w`. See labs/02_perspective/README.md, step L02.2.";
}

// ---- inputs -------------------------------------------------------------------------------

double Random::log_uniform(double low, double high) { return low * std::exp(std::log(high / low) * uniform()); }

namespace {

// A point of the triangle, uniform in area: (a, b - a, 1 - b) for a <= b uniform in [0, 1].
vec3 random_inside(Random& random) {
  double a = random.uniform();
  double b = random.uniform();
  if (a > b) std::swap(a, b);
  const float x = float(a);
  const float y = float(b - a);
  return vec3(x, y, 1.0f - x - y);
}

}  // namespace

std::vector<Case> random_cases(std::uint64_t seed, const RandomCaseOptions& options) {
  Random random(seed);
  std::vector<Case> cases;
  cases.reserve(std::size_t(std::max(options.count, 0)));
  while (int(cases.size()) < options.count) {
    Case c;
    c.inv_w = vec3(float(1.0 / random.log_uniform(options.min_w, options.max_w)),
                   float(1.0 / random.log_uniform(options.min_w, options.max_w)),
                   float(1.0 / random.log_uniform(options.min_w, options.max_w)));
    if (options.outside > 0.0) {
      // A point near the triangle: two barycentrics in [-outside, 1 + outside], the third
      // closing the sum; kept only where the weighted sum is clearly positive (it is 1/w at
      // the point, positive for every point in front of the camera).
      const float x = float(random.uniform(-options.outside, 1.0 + options.outside));
      const float y = float(random.uniform(-options.outside, 1.0 - double(x) + options.outside));
      c.screen = vec3(x, y, 1.0f - x - y);
      const dvec3 s(c.screen), q(c.inv_w);
      const double sum = s.x * q.x + s.y * q.y + s.z * q.z;
      const double magnitude = std::abs(s.x) * q.x + std::abs(s.y) * q.y + std::abs(s.z) * q.z;
      if (!(sum > 0.25 * magnitude)) continue;
    } else {
      c.screen = random_inside(random);
    }
    cases.push_back(c);
  }
  return cases;
}

// ---- right answers ------------------------------------------------------------------------

dvec3 exact_perspective(const Case& c) {
  const dvec3 weighted = dvec3(c.screen) * dvec3(c.inv_w);
  return weighted / (weighted.x + weighted.y + weighted.z);
}

dvec3 exact_affine(const Case& c) { return dvec3(c.screen); }

dvec3 exact_answer(Step step, const Case& c) {
  return step == Step::PerspectiveBarycentrics ? exact_perspective(c) : exact_affine(c);
}

// ---- produce ------------------------------------------------------------------------------

BarycentricFunction lab_function(Step step, LabImpl impl) {
  const perspective::Functions& functions = perspective::functions(impl);
  return step == Step::PerspectiveBarycentrics ? functions.perspective_barycentrics : functions.affine_barycentrics;
}

void evaluate_into(grading::Outputs& outputs, const std::string& key, Step step, LabImpl impl,
                   const std::vector<Case>& cases) {
  const BarycentricFunction function = lab_function(step, impl);
  std::vector<double>& values = outputs.numbers[key];
  values.clear();
  values.reserve(3 * cases.size());
  for (const Case& c : cases) {
    const vec3 world = function(c.screen, c.inv_w);
    values.push_back(double(world.x));
    values.push_back(double(world.y));
    values.push_back(double(world.z));
  }
}

// ---- formatting ---------------------------------------------------------------------------

namespace {

std::string number(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "+Inf" : "-Inf";
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.9g", value);
  return buffer;
}

std::string vector_text(const dvec3& v) { return "(" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + ")"; }

std::string call_text(Step step, const Case& c) {
  return "`" + std::string(function_name(step)) + "(screen = " + vector_text(dvec3(c.screen)) +
         ", inv_w = " + vector_text(dvec3(c.inv_w)) + ")`";
}

bool finite(const dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Largest component difference; Inf when either side is not finite.
double max_difference(const dvec3& a, const dvec3& b) {
  if (!finite(a) || !finite(b)) return HUGE_VAL;
  return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

int worst_component(const dvec3& a, const dvec3& b) {
  int worst = 0;
  double largest = -1.0;
  for (int i = 0; i < 3; ++i) {
    const double d = std::isfinite(a[i]) && std::isfinite(b[i]) ? std::abs(a[i] - b[i]) : HUGE_VAL;
    if (d > largest) {
      largest = d;
      worst = i;
    }
  }
  return worst;
}

const char* component_name(int i) { return i == 0 ? "x (vertex 0)" : i == 1 ? "y (vertex 1)" : "z (vertex 2)"; }

grading::Verdict failure(std::string message) {
  grading::Verdict verdict;
  verdict.passed = false;
  verdict.fraction = 0.0;
  verdict.message = std::move(message);
  return verdict;
}

}  // namespace

// ---- judge: values ------------------------------------------------------------------------

std::vector<dvec3> read_vectors(const grading::Outputs& outputs, const std::string& key, std::size_t expected_count,
                                std::string& problem) {
  problem.clear();
  const auto it = outputs.numbers.find(key);
  if (it == outputs.numbers.end()) {
    problem = "the run returned no values named \"" + key + "\" (did the test run crash or time out?)";
    return {};
  }
  if (it->second.size() != 3 * expected_count) {
    problem = "the run returned " + std::to_string(it->second.size()) + " numbers under \"" + key + "\", expected " +
              std::to_string(3 * expected_count) + " (3 per input)";
    return {};
  }
  std::vector<dvec3> vectors(expected_count);
  for (std::size_t i = 0; i < expected_count; ++i) {
    vectors[i] = dvec3(it->second[3 * i], it->second[3 * i + 1], it->second[3 * i + 2]);
  }
  return vectors;
}

namespace {

// A known wrong answer: a short name (what --expect-mistake matches), what it looks like, and
// the wrong formula in double.
struct WrongAnswer {
  std::string name;
  std::string explanation;
  std::function<dvec3(const dvec3& s, const dvec3& q)> formula;
};

dvec3 normalized(const dvec3& v) { return v / (v.x + v.y + v.z); }

// The five orders other than (0, 1, 2).
constexpr std::array<std::array<int, 3>, 5> kOtherOrders{{{0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};

dvec3 reorder(const dvec3& v, const std::array<int, 3>& order) { return dvec3(v[order[0]], v[order[1]], v[order[2]]); }

std::string order_text(const std::array<int, 3>& order) {
  const char* names = "xyz";
  return std::string("(") + names[order[0]] + ", " + names[order[1]] + ", " + names[order[2]] + ")";
}

std::vector<WrongAnswer> wrong_answers(Step step) {
  std::vector<WrongAnswer> answers;
  const auto w_of = [](const dvec3& q) { return dvec3(1.0 / q.x, 1.0 / q.y, 1.0 / q.z); };
  if (step == Step::PerspectiveBarycentrics) {
    answers.push_back({"affine instead of perspective-correct",
                       "you return the screen-space barycentrics unchanged (that is L02.2's affine version): the "
                       "checker lines bend and break at the triangles' diagonal. Weight each b_i by inv_w_i.",
                       [](const dvec3& s, const dvec3&) { return s; }});
    answers.push_back({"missing normalization",
                       "you return b_i * inv_w_i without dividing by their sum b0/w0 + b1/w1 + b2/w2, so the result "
                       "does not sum to 1 (it is scaled by 1/w at the pixel: textures shrink or grow with depth).",
                       [](const dvec3& s, const dvec3& q) { return s * q; }});
    answers.push_back({"multiplied by w instead of dividing",
                       "you weight b_i by w_i (1 / inv_w_i) instead of by 1/w_i: far vertices get more weight instead "
                       "of less, and the perspective is exaggerated the wrong way. Multiply by inv_w_i.",
                       [w_of](const dvec3& s, const dvec3& q) { return normalized(s * w_of(q)); }});
    answers.push_back({"multiplied by w instead of dividing",
                       "you return b_i * w_i (w_i = 1 / inv_w_i) without normalizing: weight by inv_w_i instead, then "
                       "divide by the sum of the weighted values.",
                       [w_of](const dvec3& s, const dvec3& q) { return s * w_of(q); }});
    for (int k = 0; k < 3; ++k) {
      answers.push_back({"normalized by one vertex's 1/w",
                         std::string("you divide b_i * inv_w_i by inv_w.") + "xyz"[k] +
                             " alone instead of by the sum b0*inv_w0 + b1*inv_w1 + b2*inv_w2, so the result sums to "
                             "1 only where the screen barycentrics happen to make it so.",
                         [k](const dvec3& s, const dvec3& q) { return s * q / q[k]; }});
    }
    answers.push_back({"normalized by the sum of 1/w",
                       "you divide b_i * inv_w_i by inv_w0 + inv_w1 + inv_w2; the normalizer is the sum of the "
                       "weighted barycentrics, b0*inv_w0 + b1*inv_w1 + b2*inv_w2 (which is 1/w at the pixel).",
                       [](const dvec3& s, const dvec3& q) { return s * q / (q.x + q.y + q.z); }});
    for (const auto& order : kOtherOrders) {
      answers.push_back({"barycentrics in the wrong order",
                         "your result is the right one with its components in the order " + order_text(order) +
                             ": component i must belong to vertex i (x to vertex 0, y to 1, z to 2).",
                         [order](const dvec3& s, const dvec3& q) { return reorder(normalized(s * q), order); }});
      answers.push_back({"barycentrics in the wrong order",
                         "you pair the screen barycentrics with the 1/w of other vertices (inv_w in the order " +
                             order_text(order) + "): b_i must be weighted by its own vertex's inv_w_i.",
                         [order](const dvec3& s, const dvec3& q) { return normalized(s * reorder(q, order)); }});
    }
  } else {
    answers.push_back({"perspective correction in the affine step",
                       "affine_barycentrics returns the perspective-correct barycentrics; the affine version is the "
                       "contrast case and must return `screen` unchanged.",
                       [](const dvec3& s, const dvec3& q) { return normalized(s * q); }});
    answers.push_back({"weighted by 1/w in the affine step",
                       "affine_barycentrics returns screen * inv_w; the affine version ignores depth and returns "
                       "`screen` unchanged.",
                       [](const dvec3& s, const dvec3& q) { return s * q; }});
    answers.push_back({"returned inv_w",
                       "affine_barycentrics returns its second argument (the 1/w values) instead of `screen`.",
                       [](const dvec3&, const dvec3& q) { return q; }});
    for (const auto& order : kOtherOrders) {
      answers.push_back({"barycentrics in the wrong order",
                         "you return `screen` with its components in the order " + order_text(order) +
                             ": component i must stay with vertex i.",
                         [order](const dvec3& s, const dvec3&) { return reorder(s, order); }});
    }
  }
  return answers;
}

// Whether a student value reproduces a wrong formula: a float implementation of it is within
// the barycentric tolerance plus float rounding of the value's size (wrong answers need not
// lie in [0, 1]: b_i * w_i can be 1000).
bool reproduces(const dvec3& student, const dvec3& wrong, double tolerance) {
  if (!finite(student) || !finite(wrong)) return false;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(student[i] - wrong[i]) > tolerance + 1e-5 * std::abs(wrong[i])) return false;
  }
  return true;
}

}  // namespace

std::string likely_mistake(Step step, const std::vector<Case>& cases, const std::vector<dvec3>& values,
                           double tolerance) {
  if (values.size() != cases.size()) return "";
  const WrongAnswer* best = nullptr;
  double best_fraction = 0.0;
  std::size_t best_count = 0;
  const std::vector<WrongAnswer> answers = wrong_answers(step);  // `best` points into it
  for (const WrongAnswer& answer : answers) {
    // Only the cases where this wrong formula is clearly wrong tell it apart from the right one.
    std::size_t telling = 0;
    std::size_t matched = 0;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const dvec3 right = exact_answer(step, cases[i]);
      const dvec3 wrong = answer.formula(dvec3(cases[i].screen), dvec3(cases[i].inv_w));
      if (!finite(wrong) || max_difference(right, wrong) <= 10.0 * tolerance) continue;
      ++telling;
      if (reproduces(values[i], wrong, tolerance)) ++matched;
    }
    if (telling == 0) continue;
    const double fraction = double(matched) / double(telling);
    if (fraction >= 0.9 && (fraction > best_fraction || (fraction == best_fraction && matched > best_count))) {
      best = &answer;
      best_fraction = fraction;
      best_count = matched;
    }
  }
  return best == nullptr ? "" : best->name + ": " + best->explanation;
}

grading::Verdict judge_values(Step step, const std::string& test_title, const grading::Outputs& student,
                              const std::string& key, const std::vector<Case>& cases, double tolerance) {
  const std::string heading = "**" + std::string(marker(step)) + " `" + function_name(step) + "`** — " + test_title;
  std::string problem;
  const std::vector<dvec3> values = read_vectors(student, key, cases.size(), problem);
  if (!problem.empty()) return failure(heading + ": " + problem + ".\n\n" + hint(step));

  struct Wrong {
    std::size_t index;
    double difference;
  };
  std::vector<Wrong> wrong;
  std::size_t not_finite = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const double difference = max_difference(values[i], exact_answer(step, cases[i]));
    if (!(difference <= tolerance)) {
      wrong.push_back({i, difference});
      if (!finite(values[i])) ++not_finite;
    }
  }
  grading::Verdict verdict;
  if (wrong.empty()) {
    verdict.passed = true;
    verdict.fraction = 1.0;
    verdict.message = heading + ": all " + std::to_string(cases.size()) + " inputs right.";
    return verdict;
  }

  // Hand-written cases first (they say why they are there), then the largest differences.
  std::stable_sort(wrong.begin(), wrong.end(), [&](const Wrong& a, const Wrong& b) {
    const bool a_named = !cases[a.index].why.empty();
    const bool b_named = !cases[b.index].why.empty();
    if (a_named != b_named) return a_named;
    return a.difference > b.difference;
  });
  std::string message = heading + ": " + std::to_string(wrong.size()) + " of " + std::to_string(cases.size()) +
                        " inputs give a wrong result (tolerance " + number(tolerance) + " per component)";
  if (not_finite > 0) message += ", " + std::to_string(not_finite) + " of them NaN or Inf";
  message += ".\n";
  const std::size_t shown = std::min<std::size_t>(wrong.size(), 3);
  for (std::size_t k = 0; k < shown; ++k) {
    const Case& c = cases[wrong[k].index];
    const dvec3 expected = exact_answer(step, c);
    const dvec3& actual = values[wrong[k].index];
    message += "\n- " + call_text(step, c);
    if (!c.why.empty()) message += " — " + c.why;
    message += "\n  - expected " + vector_text(expected) + "\n  - yours    " + vector_text(actual);
    const int component = worst_component(actual, expected);
    if (std::isfinite(actual[component])) {
      message += "\n  - off by " + number(std::abs(actual[component] - expected[component])) + " in " +
                 component_name(component);
    } else {
      message += "\n  - " + std::string(component_name(component)) + " is " + number(actual[component]) +
                 " (no finite input may give NaN or Inf)";
    }
    const double sum = actual.x + actual.y + actual.z;
    if (step == Step::PerspectiveBarycentrics && finite(actual) && std::abs(sum - 1.0) > tolerance) {
      message += "; your components sum to " + number(sum) + ", they must sum to 1";
    }
  }
  message += "\n\n" + hint(step);
  verdict = failure(message);
  verdict.mistake = likely_mistake(step, cases, values, tolerance);
  return verdict;
}

// ---- images -------------------------------------------------------------------------------

std::string render_command(const ImageCase& image, const char* lab_choice) {
  std::string command = "texel render labs/02_perspective/scenes/" + image.scene + ".json --width " +
                        std::to_string(image.width) + " --height " + std::to_string(image.height);
  switch (image.interpolation.mode) {
    case perspective::InterpolationMode::Exact:
      command += " --interpolation exact";
      break;
    case perspective::InterpolationMode::Affine:
      command += " --interpolation affine";
      break;
    case perspective::InterpolationMode::AffineSpans:
      command += " --interpolation spans --span " + std::to_string(image.interpolation.span);
      break;
  }
  if (image.derivatives == DerivativeMode::QuadDifferences) command += " --derivatives quad";
  command += " --lab perspective=" + std::string(lab_choice) + " -o out/" + image.scene + "_" + lab_choice + ".png";
  return command;
}

std::vector<Case> probe_cases() {
  // Asymmetric points and depths (every wrong formula of likely_mistake differs here), plus
  // random ones from a fixed seed.
  std::vector<Case> cases = {
      {vec3(0.5f, 0.25f, 0.25f), vec3(1.0f, 0.5f, 0.25f), ""},
      {vec3(0.2f, 0.3f, 0.5f), vec3(1.0f, 2.0f, 4.0f), ""},
      {vec3(0.125f, 0.625f, 0.25f), vec3(0.05f, 2.0f, 0.5f), ""},
  };
  RandomCaseOptions options;
  options.count = 29;
  for (const Case& c : random_cases(20240205, options)) cases.push_back(c);
  return cases;
}

grading::Outputs render_case(Step step, LabImpl impl, const ImageCase& image) {
  grading::Outputs outputs;
  // A function that returns NaN on plain inputs would hand NaN texture coordinates to the
  // sampler (which does not survive them in every build); such a run draws nothing and the
  // judge explains why from the probes.
  evaluate_into(outputs, "probe", step, impl, probe_cases());
  bool probes_finite = true;
  for (const double value : outputs.numbers["probe"]) probes_finite = probes_finite && std::isfinite(value);
  if (!probes_finite) {
    outputs.images["color"] = Image(image.width, image.height, vec4(0.0f, 0.0f, 0.0f, 1.0f));
    evaluate_into(outputs, "probe", step, impl, probe_cases());  // leaves a placeholder mark for the harness
    return outputs;
  }

  const Scene scene = parse_scene(scene_text(image.scene), "labs/02_perspective/scenes/" + image.scene + ".json", "");
  RenderOptions options;
  options.width = image.width;
  options.height = image.height;
  options.pipeline.interpolation = image.interpolation;
  options.pipeline.derivatives = image.derivatives;
  options.pipeline.labs.set_lab("perspective", impl);  // every other lab runs its reference
  outputs.images["color"] = render_scene(scene, options).image;
  // The probes last, on this thread: the pipeline resets the placeholder mark of every thread
  // it draws on (this one included), so only a call after rendering leaves a stub's mark for
  // the harness to see.
  evaluate_into(outputs, "probe", step, impl, probe_cases());
  return outputs;
}

namespace {

bool is_placeholder_magenta(const vec4& c) { return c.r == 1.0f && c.g == 0.0f && c.b == 1.0f; }

// |student - reference| per channel, scaled by 8 so a 1/64 difference shows as 1/8 gray.
Image difference_image(const Image& student, const Image& reference) {
  Image difference(reference.width, reference.height, vec4(0.0f, 0.0f, 0.0f, 1.0f));
  for (std::size_t i = 0; i < reference.pixels.size(); ++i) {
    const vec4 d = glm::abs(student.pixels[i] - reference.pixels[i]) * 8.0f;
    difference.pixels[i] = vec4(std::isfinite(d.r) ? std::min(d.r, 1.0f) : 1.0f,
                                std::isfinite(d.g) ? std::min(d.g, 1.0f) : 1.0f,
                                std::isfinite(d.b) ? std::min(d.b, 1.0f) : 1.0f, 1.0f);
  }
  return difference;
}

std::string color_text(const vec4& c) {
  return "(" + number(c.r) + ", " + number(c.g) + ", " + number(c.b) + ")";
}

}  // namespace

grading::Verdict judge_image(Step step, const ImageCase& image, const grading::Outputs& student,
                             const grading::Outputs& reference, const grading::TestSettings& settings) {
  const double color_tolerance = settings.tolerance("color", 1.0 / 64.0);
  const double bad_pixels_allowed = settings.tolerance("bad_pixels", 0.0);
  const std::string heading = "**" + std::string(marker(step)) + " `" + function_name(step) + "`** — image `" +
                              image.scene + "` (" + std::to_string(image.width) + "×" +
                              std::to_string(image.height) + ")";
  const std::string reproduce = "\n\nSee it: `" + render_command(image, "student") +
                                "` (and `" + render_command(image, "reference") +
                                "`), or side by side with the difference: `texel-view labs/02_perspective/scenes/" +
                                image.scene + ".json --lab perspective=student`.";

  const auto reference_it = reference.images.find("color");
  if (reference_it == reference.images.end()) return failure(heading + ": the reference rendered no image (a bug of the test).");
  const Image& expected = reference_it->second;
  const auto student_it = student.images.find("color");
  if (student_it == student.images.end()) {
    return failure(heading + ": the run returned no image (did rendering crash or time out?)." + reproduce);
  }
  const Image& actual = student_it->second;
  if (actual.width != expected.width || actual.height != expected.height ||
      actual.pixels.size() != expected.pixels.size()) {
    return failure(heading + ": the run returned a " + std::to_string(actual.width) + "×" +
                   std::to_string(actual.height) + " image, expected " + std::to_string(expected.width) + "×" +
                   std::to_string(expected.height) + "." + reproduce);
  }

  // The probes say which formula the function follows.
  std::string problem;
  const std::vector<Case> probes = probe_cases();
  const std::vector<dvec3> probe_values = read_vectors(student, "probe", probes.size(), problem);
  std::size_t probes_not_finite = 0;
  for (const dvec3& value : probe_values) probes_not_finite += finite(value) ? 0 : 1;
  if (problem.empty() && probes_not_finite > 0) {
    grading::Verdict verdict = failure(
        heading + ": not rendered. Called directly on " + std::to_string(probes.size()) + " plain inputs, `" +
        function_name(step) + "` returned NaN or Inf on " + std::to_string(probes_not_finite) +
        " of them (no finite input may give NaN or Inf; the texture lookup would receive NaN coordinates). The unit "
        "tests of " + marker(step) + " show which inputs.\n\n" + hint(step));
    verdict.mistake = likely_mistake(step, probes, probe_values, kBarycentricTolerance);
    return verdict;
  }

  std::size_t bad = 0;
  std::size_t magenta = 0;
  std::size_t worst_index = 0;
  double worst = -1.0;
  for (std::size_t i = 0; i < expected.pixels.size(); ++i) {
    const vec4& a = actual.pixels[i];
    const vec4& e = expected.pixels[i];
    double difference = 0.0;
    for (int channel = 0; channel < 4; ++channel) {
      const double d = std::isfinite(a[channel]) ? std::abs(double(a[channel]) - double(e[channel])) : HUGE_VAL;
      difference = std::max(difference, d);
    }
    if (difference > color_tolerance) {
      ++bad;
      if (is_placeholder_magenta(a) && !is_placeholder_magenta(e)) ++magenta;
    }
    if (difference > worst) {
      worst = difference;
      worst_index = i;
    }
  }
  grading::Verdict verdict;
  if (double(bad) <= bad_pixels_allowed) {
    verdict.passed = true;
    verdict.fraction = 1.0;
    verdict.message = heading + ": matches the reference (largest channel difference " + number(worst) + ").";
    return verdict;
  }

  const int x = int(worst_index % std::size_t(expected.width));
  const int y = int(worst_index / std::size_t(expected.width));
  std::string message = heading + ", rendered with the student's lab 02 and every other lab's reference: " +
                        std::to_string(bad) + " of " + std::to_string(expected.pixels.size()) +
                        " pixels differ from the reference by more than " + number(color_tolerance) +
                        " in a linear color channel (allowed: " + number(bad_pixels_allowed) + ").\n\n" +
                        "- largest difference at pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                        ") from the top left: expected " + color_text(expected.pixels[worst_index]) + ", yours " +
                        color_text(actual.pixels[worst_index]);
  if (magenta > 0) {
    message += "\n- " + std::to_string(magenta) +
               " of the wrong pixels are the magenta placeholder checker: a `lab_placeholder(\"" + marker(step) +
               "\")` call still runs in the pipeline for some inputs. Remove it from `" + function_name(step) + "`.";
  }

  if (problem.empty()) {
    std::size_t probes_wrong = 0;
    for (std::size_t i = 0; i < probes.size(); ++i) {
      if (!(max_difference(probe_values[i], exact_answer(step, probes[i])) <= kBarycentricTolerance)) ++probes_wrong;
    }
    if (probes_wrong > 0) {
      message += "\n- called directly on " + std::to_string(probes.size()) + " test inputs, `" + function_name(step) +
                 "` is wrong on " + std::to_string(probes_wrong) + ": the unit tests of " + marker(step) +
                 " show which inputs and what they should give.";
      verdict.mistake = likely_mistake(step, probes, probe_values, kBarycentricTolerance);
    } else {
      message += "\n- called directly on " + std::to_string(probes.size()) + " test inputs, `" + function_name(step) +
                 "` is right: look for inputs the unit tests do not cover (state kept between calls, special "
                 "cases for some values).";
    }
  } else {
    message += "\n- " + problem;
  }
  message += reproduce + "\n\n" + hint(step);
  verdict.passed = false;
  verdict.fraction = 0.0;
  verdict.message = message;
  verdict.images["student"] = actual;
  verdict.images["reference"] = expected;
  verdict.images["difference"] = difference_image(actual, expected);
  return verdict;
}

// ---- test builders ------------------------------------------------------------------------

grading::GradedTest make_value_test(std::string id, Step step, std::string title,
                                    std::vector<Case> (*cases)(std::uint64_t seed)) {
  grading::GradedTest test;
  test.id = std::move(id);
  test.lab = "perspective";
  test.step = marker(step);
  test.title = title;
  test.produce = [step, cases](LabImpl impl, const grading::TestSettings& settings) {
    grading::Outputs outputs;
    evaluate_into(outputs, "world", step, impl, cases(settings.seed));
    return outputs;
  };
  test.judge = [step, cases, title](const grading::Outputs& student, const grading::Outputs& /*reference*/,
                                    const grading::TestSettings& settings) {
    // The closed form in double is the expected value; the reference's own output is not
    // needed (the self-check "reference_scores_full" holds the reference to the same bound).
    return judge_values(step, title, student, "world", cases(settings.seed),
                        settings.tolerance("barycentric", kBarycentricTolerance));
  };
  return test;
}

grading::GradedTest make_image_test(std::string id, Step step, std::string title, ImageCase image) {
  grading::GradedTest test;
  test.id = std::move(id);
  test.lab = "perspective";
  test.step = marker(step);
  test.title = std::move(title);
  test.produce = [step, image](LabImpl impl, const grading::TestSettings&) { return render_case(step, impl, image); };
  test.judge = [step, image](const grading::Outputs& student, const grading::Outputs& reference,
                             const grading::TestSettings& settings) {
    return judge_image(step, image, student, reference, settings);
  };
  return test;
}

}  // namespace texel::perspective_grading
