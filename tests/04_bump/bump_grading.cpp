// Lab 04's graded-test toolkit (bump_grading.hpp): the case generators, the independent models,
// the mistake models and the test factories.
#include "tests/04_bump/bump_grading.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include <glm/geometric.hpp>

namespace texel::bump_grading {
namespace {

constexpr double kPi = std::numbers::pi;
using Values = std::vector<double>;

// ---- the judging engine shared by every step -----------------------------------------------

// A wrong answer the judge recognizes: its name (what the report calls the mistake) and what it
// computes for case i. A model returning NaN matches an answer with a component that is not finite.
struct MistakeModel {
  std::string name;
  std::function<Values(std::size_t)> model;
};

struct StepJudge {
  std::string marker;    // "L04.1"
  std::string function;  // "height_gradient"
  std::string hint;      // the formula, for failure messages
  std::size_t count = 0;
  std::size_t width = 0;                                  // numbers per case
  std::function<Values(std::size_t)> expected;            // the independent model
  std::function<double(std::size_t)> tolerance;           // per component
  std::function<std::string(std::size_t)> describe;       // the input, in words
  std::vector<MistakeModel> mistakes;
};

std::string number(double x) {
  if (std::isnan(x)) return "NaN";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.9g", x);
  return buffer;
}

std::string values_text(const double* v, std::size_t n) {
  std::string text = "(";
  for (std::size_t k = 0; k < n; ++k) text += (k ? ", " : "") + number(v[k]);
  return text + ")";
}

// Within `tolerance` in every component. A model with a NaN component stands for "some
// component is not finite" (a NaN mistake model).
bool close(const double* actual, const Values& wanted, double tolerance) {
  if (std::any_of(wanted.begin(), wanted.end(), [](double w) { return std::isnan(w); })) {
    for (std::size_t k = 0; k < wanted.size(); ++k) {
      if (!std::isfinite(actual[k])) return true;
    }
    return false;
  }
  for (std::size_t k = 0; k < wanted.size(); ++k) {
    if (!(std::abs(actual[k] - wanted[k]) <= tolerance)) return false;
  }
  return true;
}

grading::Verdict judge_step(const StepJudge& step, const grading::Outputs& student, const grading::TestSettings& settings) {
  grading::Verdict verdict;
  if (!student.placeholders.empty()) {
    verdict.message = "**" + step.marker + " " + step.function + "** is not done yet: its placeholder ran (`lab_placeholder(\"" +
                      student.placeholders.front() + "\")`).";
    verdict.mistake = "step not done (placeholder)";
    return verdict;
  }
  const auto found = student.numbers.find("result");
  if (found == student.numbers.end() || found->second.size() != step.count * step.width) {
    verdict.message = "**" + step.marker + " " + step.function + "**: the results are missing or of the wrong size.";
    return verdict;
  }
  const std::vector<double>& actual = found->second;
  const double scale = settings.tolerance("tolerance", 1.0);
  std::vector<std::size_t> failing;
  for (std::size_t i = 0; i < step.count; ++i) {
    if (!close(&actual[i * step.width], step.expected(i), scale * step.tolerance(i))) failing.push_back(i);
  }
  if (failing.empty()) {
    verdict.passed = true;
    verdict.fraction = 1.0;
    verdict.message = "all " + std::to_string(step.count) + " cases within the tolerance";
    return verdict;
  }
  // The mistake that explains most failing cases (at least half of them).
  std::size_t best_matches = 0;
  const MistakeModel* best = nullptr;
  for (const MistakeModel& mistake : step.mistakes) {
    std::size_t matches = 0;
    for (std::size_t i : failing) matches += close(&actual[i * step.width], mistake.model(i), 4.0 * scale * step.tolerance(i));
    if (matches > best_matches) {
      best_matches = matches;
      best = &mistake;
    }
  }
  std::ostringstream message;
  message << "**" << step.marker << " " << step.function << "**: " << failing.size() << " of " << step.count
          << " cases are wrong.\n\n| input | expected | yours |\n| --- | --- | --- |\n";
  for (std::size_t r = 0; r < std::min<std::size_t>(6, failing.size()); ++r) {
    const std::size_t i = failing[r];
    const Values wanted = step.expected(i);
    message << "| " << step.describe(i) << " | " << values_text(wanted.data(), wanted.size()) << " | "
            << values_text(&actual[i * step.width], step.width) << " |\n";
  }
  message << "\nTolerance: " << number(scale * step.tolerance(failing.front())) << " per component (first row).\n";
  if (best && 2 * best_matches >= failing.size()) {
    verdict.mistake = best->name;
    message << "\nThis looks like: **" << best->name << "**.\n";
  }
  message << "\nHint: " << step.hint;
  verdict.message = message.str();
  return verdict;
}

grading::Outputs numbers_output(std::vector<double> values) {
  grading::Outputs outputs;
  outputs.numbers["result"] = std::move(values);
  return outputs;
}

void push(std::vector<double>& out, vec2 v) { out.insert(out.end(), {double(v.x), double(v.y)}); }
void push(std::vector<double>& out, vec3 v) { out.insert(out.end(), {double(v.x), double(v.y), double(v.z)}); }

std::string text(vec2 v) { return "(" + number(v.x) + ", " + number(v.y) + ")"; }
std::string text(vec3 v) { return "(" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + ")"; }
std::string text(vec4 v) { return "(" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + ", " + number(v.w) + ")"; }

grading::GradedTest make_test(std::string id, std::string step, std::string title) {
  grading::GradedTest test;
  test.id = std::move(id);
  test.lab = "bump";
  test.step = std::move(step);
  test.title = std::move(title);
  return test;
}

// ---- double-precision helpers of the models --------------------------------------------------

dvec3 unit(dvec3 v) {
  const double length = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  return v / length;
}
double len(dvec3 v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
Values values(dvec3 v) { return {v.x, v.y, v.z}; }
Values values(dvec2 v) { return {v.x, v.y}; }

// ---- L04.1 -----------------------------------------------------------------------------------

// The bilinear red channel written as a sum of tent weights over the two nearest texel columns
// and rows (the contract's blend, in another form), repeat wrapping with 64-bit indices.
double tent_height(const TextureLevel& level, double u, double v) {
  const double x = u * level.width - 0.5;
  const double y = v * level.height - 0.5;
  double sum = 0.0;
  const long long i0 = (long long)std::floor(x);
  const long long j0 = (long long)std::floor(y);
  for (long long j = j0; j <= j0 + 1; ++j) {
    for (long long i = i0; i <= i0 + 1; ++i) {
      const double w = (1.0 - std::abs(x - double(i))) * (1.0 - std::abs(y - double(j)));
      const long long wi = ((i % level.width) + level.width) % level.width;
      const long long wj = ((j % level.height) + level.height) % level.height;
      sum += w * double(level.at(int(wi), int(wj)).r);
    }
  }
  return sum;
}

struct GradientSetup {
  double du, dv;
};
GradientSetup gradient_steps(const TextureLevel& level, const bump::GradientOptions& options) {
  return {options.step.x > 0.0f ? double(options.step.x) : 1.0 / level.width,
          options.step.y > 0.0f ? double(options.step.y) : 1.0 / level.height};
}

// The differences of h at explicitly given sample offsets: forward uses (u + a_plus) and u, central
// (u + a_plus) and (u - a_minus), each divided by the step the student meant.
dvec2 difference_model(const TextureLevel& level, dvec2 uv, bump::Difference difference, dvec2 plus, dvec2 minus,
                       dvec2 step) {
  const double h = tent_height(level, uv.x, uv.y);
  if (difference == bump::Difference::Forward) {
    return {(tent_height(level, uv.x + plus.x, uv.y) - h) / step.x, (tent_height(level, uv.x, uv.y + plus.y) - h) / step.y};
  }
  return {(tent_height(level, uv.x + plus.x, uv.y) - tent_height(level, uv.x - minus.x, uv.y)) / (2.0 * step.x),
          (tent_height(level, uv.x, uv.y + plus.y) - tent_height(level, uv.x, uv.y - minus.y)) / (2.0 * step.y)};
}

dvec2 gradient_model(const TextureLevel& level, const GradientCase& c) {
  const GradientSetup s = gradient_steps(level, c.options);
  return difference_model(level, dvec2(c.uv), c.options.difference, {s.du, s.dv}, {s.du, s.dv}, {s.du, s.dv});
}

double gradient_tolerance(const TextureLevel& level, const GradientCase& c, dvec2 g) {
  const GradientSetup s = gradient_steps(level, c.options);
  const double tu = 0x1p-20 * (level.width + 2) / s.du + 0x1p-20 * std::abs(g.x);
  const double tv = 0x1p-20 * (level.height + 2) / s.dv + 0x1p-20 * std::abs(g.y);
  return 4.0 * std::max(tu, tv);
}

std::vector<MistakeModel> gradient_mistakes(const std::shared_ptr<GradientInputs>& inputs) {
  auto level_of = [inputs](std::size_t i) -> const TextureLevel& { return inputs->levels[std::size_t(inputs->cases[i].level)]; };
  std::vector<MistakeModel> mistakes;
  mistakes.push_back({"(u + 1) / W used for u + 1/W", [inputs, level_of](std::size_t i) {
                        const GradientCase& c = inputs->cases[i];
                        const TextureLevel& level = level_of(i);
                        const GradientSetup s = gradient_steps(level, c.options);
                        const double u = c.uv.x, v = c.uv.y;
                        // Sample positions (u + 1) / W and (u - 1) / W where a one-texel step is meant.
                        const double up = c.options.step.x > 0.0f ? u + s.du : (u + 1.0) / level.width;
                        const double um = c.options.step.x > 0.0f ? u - s.du : (u - 1.0) / level.width;
                        const double vp = c.options.step.y > 0.0f ? v + s.dv : (v + 1.0) / level.height;
                        const double vm = c.options.step.y > 0.0f ? v - s.dv : (v - 1.0) / level.height;
                        return values(difference_model(level, {u, v}, c.options.difference, {up - u, vp - v}, {u - um, v - vm},
                                                       {s.du, s.dv}));
                      }});
  mistakes.push_back({"the difference's sign reversed", [inputs, level_of](std::size_t i) {
                        return values(-gradient_model(level_of(i), inputs->cases[i]));
                      }});
  mistakes.push_back({"central difference not divided by 2 du", [inputs, level_of](std::size_t i) {
                        const GradientCase& c = inputs->cases[i];
                        const dvec2 g = gradient_model(level_of(i), c);
                        return values(c.options.difference == bump::Difference::Central ? 2.0 * g : g);
                      }});
  mistakes.push_back({"forward and central differences swapped", [inputs, level_of](std::size_t i) {
                        GradientCase c = inputs->cases[i];
                        c.options.difference = c.options.difference == bump::Difference::Forward ? bump::Difference::Central
                                                                                                 : bump::Difference::Forward;
                        return values(gradient_model(level_of(i), c));
                      }});
  return mistakes;
}

const char* difference_name(bump::Difference d) { return d == bump::Difference::Forward ? "forward" : "central"; }

std::string describe_gradient(const GradientInputs& inputs, std::size_t i) {
  const GradientCase& c = inputs.cases[i];
  const TextureLevel& level = inputs.levels[std::size_t(c.level)];
  return (c.label.empty() ? std::string() : c.label + ": ") + std::to_string(level.width) + " x " +
         std::to_string(level.height) + " level, uv " + text(c.uv) + ", " + difference_name(c.options.difference) +
         ", step " + text(c.options.step);
}

grading::Outputs produce_gradient(LabImpl impl, const GradientInputs& inputs) {
  const bump::Functions& functions = bump::functions(impl);
  std::vector<double> out;
  for (const GradientCase& c : inputs.cases) {
    push(out, functions.height_gradient(inputs.levels[std::size_t(c.level)], c.uv, c.options));
  }
  return numbers_output(std::move(out));
}

const char* kGradientHint =
    "h is the bilinear red channel with repeat wrapping; du = options.step.x, or 1/W when it is not > 0 "
    "(u + 1/W); forward (h(u + du) - h(u)) / du, central (h(u + du) - h(u - du)) / (2 du); the same in v "
    "(labs/04_bump/bump_steps.def, L04.1).";

// ---- L04.2 -----------------------------------------------------------------------------------

// n' in the expanded form: P_u x P_v = dp_du x dp_dv + k h_v (dp_du x N) + k h_u (N x dp_dv)
// (the k^2 term is N x N = 0).
Values bump_model(const BumpCase& c, bool use_k, bool flip, bool swap, bool normalize) {
  const dvec3 n(c.n);
  if (len(n) == 0.0) return {0.0, 0.0, 1.0};
  const dvec3 N = unit(n);
  const double k = use_k ? double(c.options.scale) : 1.0;
  double hu = c.gradient.x, hv = c.gradient.y;
  if (swap) std::swap(hu, hv);
  const dvec3 pu(c.dp_du), pv(c.dp_dv);
  dvec3 r = glm::cross(pu, pv) + k * hv * glm::cross(pu, N) + k * hu * glm::cross(N, pv);
  if (len(r) == 0.0) return values(N);
  if (normalize) r = unit(r);
  if (flip && glm::dot(r, n) < 0.0) r = -r;
  return values(r);
}

double bump_tolerance(const BumpCase& c) {
  if (c.degenerate) return 0x1p-16;
  const dvec3 n(c.n);
  const dvec3 N = unit(n);
  const double k = c.options.scale;
  const dvec3 pu = dvec3(c.dp_du) + k * double(c.gradient.x) * N;
  const dvec3 pv = dvec3(c.dp_dv) + k * double(c.gradient.y) * N;
  return 0x1p-18 * (1.0 + len(pu) * len(pv) / len(glm::cross(pu, pv)));
}

// ---- L04.3 -----------------------------------------------------------------------------------

struct FrameModel {
  dvec3 t, b;
  double w;
};

// [e1; e2] = M [T; B] with M = [du1 dv1; du2 dv2], solved with M's inverse in long double.
FrameModel tangent_model(const TangentCase& c) {
  using ld = long double;
  const dvec3 e1 = dvec3(c.p[1]) - dvec3(c.p[0]), e2 = dvec3(c.p[2]) - dvec3(c.p[0]);
  const ld du1 = ld(c.uv[1].x) - ld(c.uv[0].x), dv1 = ld(c.uv[1].y) - ld(c.uv[0].y);
  const ld du2 = ld(c.uv[2].x) - ld(c.uv[0].x), dv2 = ld(c.uv[2].y) - ld(c.uv[0].y);
  const ld r = du1 * dv2 - du2 * dv1;
  const ld scale = std::abs(du1 * dv2) + std::abs(du2 * dv1);
  FrameModel frame;
  if (std::abs(r) > ld(1e-9) * scale && scale > 0) {
    dvec3 t, b;
    for (int k = 0; k < 3; ++k) {
      t[k] = double((dv2 * ld(e1[k]) - dv1 * ld(e2[k])) / r);
      b[k] = double((du1 * ld(e2[k]) - du2 * ld(e1[k])) / r);
    }
    if (len(t) > 0.0 && len(b) > 0.0) return {unit(t), unit(b), r > 0 ? 1.0 : -1.0};
  }
  frame.w = 1.0;
  frame.t = len(e1) > 0.0 ? unit(e1) : (len(e2) > 0.0 ? unit(e2) : dvec3(1, 0, 0));
  const dvec3 face = glm::cross(e1, e2);
  frame.b = len(face) > 0.0 ? unit(glm::cross(unit(face), frame.t)) : dvec3(0, 1, 0);
  return frame;
}

Values frame_values(const FrameModel& f) { return {f.t.x, f.t.y, f.t.z, f.b.x, f.b.y, f.b.z, f.w}; }

double tangent_tolerance(const TangentCase& c) {
  const dvec3 e1 = dvec3(c.p[1]) - dvec3(c.p[0]), e2 = dvec3(c.p[2]) - dvec3(c.p[0]);
  const dvec2 d1 = dvec2(c.uv[1]) - dvec2(c.uv[0]), d2 = dvec2(c.uv[2]) - dvec2(c.uv[0]);
  const double t = len(d2.y * e1 - d1.y * e2), b = len(d1.x * e2 - d2.x * e1);
  // Cancellation in the numerators of T and B (their terms against their difference), and the
  // rounding of the uv deltas (relative 2^-24 of the uv, against the deltas).
  double ratio = 1.0;
  if (t > 0.0) ratio = std::max(ratio, (std::abs(d2.y) * len(e1) + std::abs(d1.y) * len(e2)) / t);
  if (b > 0.0) ratio = std::max(ratio, (std::abs(d1.x) * len(e2) + std::abs(d2.x) * len(e1)) / b);
  double uv_size = 0.0, delta = 1e300;
  for (int k = 0; k < 3; ++k) uv_size = std::max({uv_size, std::abs(double(c.uv[k].x)), std::abs(double(c.uv[k].y))});
  for (double d : {std::abs(d1.x), std::abs(d1.y), std::abs(d2.x), std::abs(d2.y)}) {
    if (d > 0.0) delta = std::min(delta, d);
  }
  return 0x1p-18 * ratio + (delta < 1e300 ? 0x1p-20 * uv_size / delta : 0.0) + 0x1p-20;
}

// ---- L04.4 -----------------------------------------------------------------------------------

double srgb_to_linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

struct DecodeVariant {
  bool remap = true, srgb = false, handedness = true, gram_schmidt = true, honor_flag = true, invert_flag = false,
       normalize = true;
};

Values decode_model(const DecodeCase& c, DecodeVariant variant = {}) {
  dvec3 t(c.texel);
  if (variant.srgb) t = {srgb_to_linear(t.x), srgb_to_linear(t.y), srgb_to_linear(t.z)};
  dvec3 m = variant.remap ? 2.0 * t - 1.0 : t;
  bool flip_green = variant.honor_flag && c.options.directx_green;
  if (variant.invert_flag) flip_green = !c.options.directx_green;
  if (flip_green) m.y = -m.y;
  const dvec3 n(c.normal);
  const dvec3 raw(c.tangent);
  const dvec3 projected = variant.gram_schmidt ? raw - n * glm::dot(n, raw) : raw;
  const dvec3 T = len(projected) <= 1e-20 ? dvec3(1, 0, 0) : unit(projected);
  const double w = variant.handedness && c.tangent.w < 0.0f ? -1.0 : 1.0;
  const dvec3 B = w * glm::cross(n, T);
  const dvec3 r = m.x * T + m.y * B + m.z * n;
  if (len(r) <= 1e-20) return values(n);
  return values(variant.normalize ? unit(r) : r);
}

// ---- L04.5 -----------------------------------------------------------------------------------

Values displace_model(const DisplaceCase& c, bool normalize = true, bool midlevel = true, double sign = 1.0) {
  const dvec3 n(c.normal);
  if (len(n) == 0.0) return values(dvec3(c.position));
  const dvec3 N = normalize ? unit(n) : n;
  const double h = double(c.height) - (midlevel ? double(c.options.midlevel) : 0.0);
  return values(dvec3(c.position) + sign * double(c.options.scale) * h * N);
}

}  // namespace

vec3 Random::unit_vector() {
  const double z = uniform(-1.0, 1.0);
  const double phi = uniform(0.0, 2.0 * kPi);
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return vec3(float(r * std::cos(phi)), float(r * std::sin(phi)), float(z));
}

// ---- case generators ---------------------------------------------------------------------------

namespace {

TextureLevel level_of(int w, int h, const std::function<double(int, int)>& value) {
  TextureLevel level(w, h);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) level.at(i, j) = vec4(float(value(i, j)), 0.25f, 0.75f, 1.0f);
  }
  return level;
}

}  // namespace

GradientInputs gradient_hand_cases() {
  GradientInputs in;
  in.levels.push_back(level_of(8, 4, [](int i, int j) { return 0.1 * i + 0.05 * j; }));   // a ramp (with a wrap step)
  in.levels.push_back(level_of(5, 5, [](int i, int j) { return i == 2 && j == 2 ? 1.0 : 0.0; }));  // one bump
  in.levels.push_back(level_of(1, 1, [](int, int) { return 0.5; }));                      // 1 x 1: constant
  in.levels.push_back(level_of(2, 1, [](int i, int) { return i == 0 ? 0.0 : 1.0; }));     // 2 x 1
  const bump::Difference both[] = {bump::Difference::Forward, bump::Difference::Central};
  for (bump::Difference d : both) {
    for (int level = 0; level < 4; ++level) {
      const float w = float(in.levels[std::size_t(level)].width), h = float(in.levels[std::size_t(level)].height);
      const vec2 uvs[] = {{0.5f / w, 0.5f / h}, {1.5f / w, 0.5f / h}, {2.0f / w, 2.0f / h}, {0.3f, 0.6f}, {0.0f, 0.0f},
                          {1.0f, 1.0f},         {-0.7f, 1.3f},       {2.25f, -1.5f}};
      for (vec2 uv : uvs) {
        bump::GradientOptions options;
        options.difference = d;
        in.cases.push_back({level, uv, options, "one-texel step"});
        options.step = vec2(0.25f / w, 0.5f / h);
        in.cases.push_back({level, uv, options, "given step"});
      }
    }
  }
  return in;
}

GradientInputs gradient_random_cases(Random& random, int levels, int max_size, int count) {
  GradientInputs in;
  for (int l = 0; l < levels; ++l) {
    const int w = random.integer(1, max_size), h = random.integer(1, max_size);
    in.levels.push_back(level_of(w, h, [&](int, int) { return random.uniform(); }));
  }
  for (int k = 0; k < count; ++k) {
    GradientCase c;
    c.level = random.integer(0, levels - 1);
    const TextureLevel& level = in.levels[std::size_t(c.level)];
    c.uv = vec2(float(random.uniform(-2.0, 3.0)), float(random.uniform(-2.0, 3.0)));
    c.options.difference = random.chance(0.5) ? bump::Difference::Forward : bump::Difference::Central;
    if (random.chance(0.5)) {
      c.options.step = vec2(float(random.uniform(0.1, 2.0) / level.width), float(random.uniform(0.1, 2.0) / level.height));
    }
    in.cases.push_back(c);
  }
  return in;
}

GradientInputs gradient_sine_cases(Random& random, int size, double amplitude, double frequency, int count) {
  GradientInputs in;
  const double w = 2.0 * kPi * frequency;
  in.levels.push_back(level_of(size, size, [&](int i, int j) {
    return amplitude * std::sin(w * (i + 0.5) / size) * std::sin(w * (j + 0.5) / size);
  }));
  in.sine.push_back({amplitude, frequency});
  for (int k = 0; k < count; ++k) {
    GradientCase c;
    const int i = random.integer(0, size - 1), j = random.integer(0, size - 1);
    c.uv = vec2(float((i + 0.5) / size), float((j + 0.5) / size));
    c.options.difference = bump::Difference::Central;
    in.cases.push_back(c);
  }
  return in;
}

std::vector<BumpCase> bump_hand_cases() {
  std::vector<BumpCase> cases;
  auto add = [&](vec3 n, vec3 pu, vec3 pv, vec2 g, float k, std::string label) {
    BumpCase c;
    c.n = n, c.dp_du = pu, c.dp_dv = pv, c.gradient = g, c.options.scale = k, c.label = std::move(label);
    cases.push_back(c);
  };
  // The plane z = 0 with uv = (x, y): n' = normalize(-k h_u, -k h_v, 1).
  add({0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {0, 0}, 1, "flat");
  add({0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {1, 0}, 1, "slope in u");
  add({0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {0, 2}, 0.5f, "slope in v, k = 1/2");
  add({0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {3, -4}, 0.25f, "both, k = 1/4");
  add({0, 0, 1}, {2, 0, 0}, {0, 0.5f, 0}, {1, 1}, 2, "stretched uv, k = 2");
  add({0, 0, 2}, {1, 0, 0}, {0, 1, 0}, {1, 0}, 1, "n not unit");
  // The geometric normal on the other side (a mirrored chart, a back face): the result flips.
  add({0, 0, -1}, {1, 0, 0}, {0, 1, 0}, {0.5f, 0}, 1, "n opposite to dp_du x dp_dv");
  add({0, 0, -1}, {0, 1, 0}, {1, 0, 0}, {0, 0.75f}, 3, "mirrored chart");
  add({0, 1, 0}, {1, 0, 0}, {0, 0, -1}, {2, -1}, 1, "the plane y = 0");
  add({0.6f, 0, 0.8f}, {1, 0, 0}, {0, 1, 0}, {0.5f, 0.5f}, -2, "tilted n, k < 0");
  return cases;
}

std::vector<BumpCase> bump_random_cases(Random& random, int count, double max_scale) {
  std::vector<BumpCase> cases;
  while (int(cases.size()) < count) {
    BumpCase c;
    const vec3 a = random.unit_vector(), b = random.unit_vector();
    if (std::abs(glm::dot(a, b)) > 0.9f) continue;  // keep the tangents 25 degrees apart
    c.dp_du = a * float(std::exp(random.uniform(-2.0, 2.0)));
    c.dp_dv = b * float(std::exp(random.uniform(-2.0, 2.0)));
    // The geometric normal: the tangents' cross product tilted (an interpolated normal), on
    // either side.
    const vec3 face = glm::normalize(glm::cross(c.dp_du, c.dp_dv));
    vec3 n = glm::normalize(face + 0.3f * random.unit_vector());
    if (glm::dot(n, face) < 0.3f) continue;
    if (random.chance(0.3)) n = -n;
    c.n = n * float(std::exp(random.uniform(-1.0, 1.0)));
    c.gradient = vec2(float(random.uniform(-5.0, 5.0)), float(random.uniform(-5.0, 5.0)));
    c.options.scale = float(random.uniform(-max_scale, max_scale));
    cases.push_back(c);
  }
  return cases;
}

std::vector<BumpCase> bump_degenerate_cases(Random& random) {
  std::vector<BumpCase> cases;
  for (int k = 0; k < 6; ++k) {
    const vec3 a = random.unit_vector();
    BumpCase c;
    c.degenerate = true;
    c.n = vec3(0.0f), c.dp_du = a, c.dp_dv = random.unit_vector(), c.gradient = vec2(1, 2), c.label = "n = 0";
    cases.push_back(c);
    c.n = random.unit_vector() * 3.0f, c.dp_du = vec3(0.0f), c.dp_dv = vec3(0.0f), c.gradient = vec2(0.0f);
    c.label = "no tangents, no gradient";
    cases.push_back(c);
    c.dp_du = 2.0f * a, c.dp_dv = a, c.label = "parallel tangents, no gradient";
    cases.push_back(c);
    c.dp_du = vec3(0.0f), c.dp_dv = a, c.gradient = vec2(0.0f, 1.0f), c.options.scale = 4.0f;
    c.label = "dp_du = 0, gradient in v only";
    cases.push_back(c);
  }
  // Finite but huge or tiny inputs: still finite, unit results.
  BumpCase big;
  big.dp_du = vec3(1, 0, 0), big.dp_dv = vec3(0, 1, 0), big.gradient = vec2(1e4f, -1e4f);
  big.options.scale = 1e4f, big.label = "very large k and gradient";
  cases.push_back(big);
  return cases;
}

std::vector<TangentCase> tangent_hand_cases() {
  std::vector<TangentCase> cases;
  auto add = [&](vec3 p0, vec3 p1, vec3 p2, vec2 a, vec2 b, vec2 c, std::string label) {
    cases.push_back({{p0, p1, p2}, {a, b, c}, std::move(label)});
  };
  add({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0}, {1, 0}, {0, 1}, "uv = (x, y)");
  add({0, 0, 0}, {2, 0, 0}, {0, 3, 0}, {0, 0}, {1, 0}, {0, 1}, "stretched");
  add({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0}, {0, 0}, {1, 1}, "u mirrored (uv = (1 - x, y))");
  add({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 1}, {1, 1}, {0, 0}, "v mirrored");
  add({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0}, {0, 1}, {1, 0}, "u and v exchanged (mirrored)");
  add({1, 2, 3}, {1, 2, 5}, {1, 4, 3}, {0.5f, 0.5f}, {0.5f, 1.5f}, {1.5f, 0.5f}, "in the plane x = 1");
  add({0, 0, 0}, {1, 0, 1}, {0, 1, 0}, {0, 0}, {1, 0.5f}, {0.25f, 1}, "sheared uv");
  add({-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}, {0, 0}, {-1, 0}, {0, -1}, "uv rotated by 180 degrees");
  return cases;
}

std::vector<TangentCase> tangent_random_cases(Random& random, int count, bool mirrored_half) {
  std::vector<TangentCase> cases;
  while (int(cases.size()) < count) {
    TangentCase c;
    for (int k = 0; k < 3; ++k) {
      c.p[k] = vec3(float(random.uniform(-5, 5)), float(random.uniform(-5, 5)), float(random.uniform(-5, 5)));
      c.uv[k] = vec2(float(random.uniform(-2, 3)), float(random.uniform(-2, 3)));
    }
    const vec2 d1 = c.uv[1] - c.uv[0], d2 = c.uv[2] - c.uv[0];
    const double r = double(d1.x) * d2.y - double(d2.x) * d1.y;
    const double scale = std::abs(double(d1.x) * d2.y) + std::abs(double(d2.x) * d1.y);
    if (!(std::abs(r) > 0.05 * scale)) continue;
    const vec3 e1 = c.p[1] - c.p[0], e2 = c.p[2] - c.p[0];
    if (glm::length(glm::cross(e1, e2)) < 0.1f * glm::length(e1) * glm::length(e2)) continue;
    if (mirrored_half && (cases.size() % 2 == 1) != (r < 0.0)) std::swap(c.uv[1], c.uv[2]);  // alternate the sign
    if (tangent_tolerance(c) > 1e-3) continue;
    cases.push_back(c);
  }
  return cases;
}

std::vector<TangentCase> tangent_degenerate_cases(Random& random) {
  std::vector<TangentCase> cases;
  for (int k = 0; k < 4; ++k) {
    TangentCase c;
    for (int q = 0; q < 3; ++q) c.p[q] = vec3(float(random.uniform(-2, 2)), float(random.uniform(-2, 2)), float(random.uniform(-2, 2)));
    // Multiples of 1/64: the uv deltas below are exact in float, so r is exactly 0.
    const vec2 uv(float(random.integer(0, 63)) / 64.0f, float(random.integer(0, 63)) / 64.0f);
    c.uv[0] = c.uv[1] = c.uv[2] = uv;
    c.label = "all uv equal";
    cases.push_back(c);
    c.uv[1] = uv + vec2(0.25f, 0.5f), c.uv[2] = uv + vec2(0.5f, 1.0f);
    c.label = "uv on a line";
    cases.push_back(c);
    c.uv[2] = c.uv[1], c.label = "two uv equal";
    cases.push_back(c);
  }
  TangentCase point{{vec3(1, 2, 3), vec3(1, 2, 3), vec3(1, 2, 3)}, {vec2(0), vec2(0), vec2(0)}, "a point, all uv equal"};
  cases.push_back(point);
  TangentCase line{{vec3(0), vec3(0), vec3(0, 0, 2)}, {vec2(0.5f), vec2(0.5f), vec2(0.5f)}, "p0 = p1, all uv equal"};
  cases.push_back(line);
  return cases;
}

std::vector<DecodeCase> decode_hand_cases() {
  std::vector<DecodeCase> cases;
  auto add = [&](vec3 texel, vec3 n, vec4 t, bool dx, std::string label) {
    DecodeCase c;
    c.texel = texel, c.normal = n, c.tangent = t, c.options.directx_green = dx, c.label = std::move(label);
    cases.push_back(c);
  };
  const vec3 z(0, 0, 1);
  add({0.5f, 0.5f, 1}, z, {1, 0, 0, 1}, false, "flat texel");
  add({1, 0.5f, 0.5f}, z, {1, 0, 0, 1}, false, "+T texel");
  add({0.5f, 1, 0.5f}, z, {1, 0, 0, 1}, false, "+B texel, OpenGL");
  add({0.5f, 1, 0.5f}, z, {1, 0, 0, 1}, true, "+B texel, DirectX green");
  add({0.5f, 1, 0.5f}, z, {1, 0, 0, -1}, false, "+B texel, handedness -1");
  add({0.5f, 0.75f, 0.933f}, z, {1, 0, 0, 1}, false, "tilted toward +v");
  add({0.5f, 0.75f, 0.933f}, z, {1, 0, 0, 1}, true, "tilted toward +v, DirectX");
  add({0.75f, 0.5f, 0.933f}, z, {0.8f, 0, 0.6f, 1}, false, "tangent not perpendicular to n");
  add({0.75f, 0.25f, 0.9f}, {0, 1, 0}, {0, 0.5f, 2, -1}, false, "n = +y, mirrored, long tangent");
  add({0.2f, 0.7f, 0.8f}, {0.6f, 0, 0.8f}, {0, 1, 0, 1}, true, "tilted n, DirectX");
  add({0.5f, 0.5f, 0.5f}, z, {1, 0, 0, 1}, false, "texel (0.5, 0.5, 0.5): m = 0, the normal");
  add({0.75f, 0.5f, 0.933f}, z, {0, 0, 1, 1}, false, "tangent along n: T = (1, 0, 0)");
  return cases;
}

std::vector<DecodeCase> decode_random_cases(Random& random, int count) {
  std::vector<DecodeCase> cases;
  while (int(cases.size()) < count) {
    DecodeCase c;
    c.normal = random.unit_vector();
    const vec3 t = random.unit_vector();
    const float cosine = std::abs(glm::dot(t, c.normal));
    if (cosine > 0.98f || cosine < 0.2f) continue;  // 10 to 78 degrees: Gram-Schmidt matters
    c.tangent = vec4(t * float(std::exp(random.uniform(-1.5, 1.5))), random.chance(0.5) ? 1.0f : -1.0f);
    c.texel = vec3(float(random.uniform(0.05, 0.95)), float(random.uniform(0.05, 0.95)), float(random.uniform(0.55, 1.0)));
    c.options.directx_green = random.chance(0.5);
    cases.push_back(c);
  }
  return cases;
}

std::vector<DisplaceCase> displace_hand_cases() {
  std::vector<DisplaceCase> cases;
  auto add = [&](vec3 p, vec3 n, float h, float s, float m, std::string label) {
    DisplaceCase c;
    c.position = p, c.normal = n, c.height = h, c.options.scale = s, c.options.midlevel = m, c.label = std::move(label);
    cases.push_back(c);
  };
  add({0, 0, 0}, {0, 1, 0}, 1, 1, 0, "up by 1");
  add({1, 2, 3}, {0, 2, 0}, 0.5f, 0.5f, 0, "n not unit");
  add({1, 2, 3}, {0, 0, -4}, 0.75f, 2, 0.5f, "midlevel 1/2");
  add({-1, 0, 1}, {3, 0, 4}, 0.25f, 1, 0.5f, "below the midlevel: inward");
  add({0, 0, 0}, {1, 1, 1}, 0.5f, 1, 0.5f, "at the midlevel: unchanged");
  add({2, 2, 2}, {0, 0, 0}, 1, 1, 0, "n = 0: unchanged");
  add({0.5f, 0, 0}, {1, 0, 0}, 1, -0.25f, 0, "negative scale");
  return cases;
}

std::vector<DisplaceCase> displace_random_cases(Random& random, int count) {
  std::vector<DisplaceCase> cases;
  for (int k = 0; k < count; ++k) {
    DisplaceCase c;
    c.position = vec3(float(random.uniform(-10, 10)), float(random.uniform(-10, 10)), float(random.uniform(-10, 10)));
    c.normal = random.unit_vector() * float(std::exp(random.uniform(-2.0, 2.0)));
    c.height = float(random.uniform(0, 1));
    c.options.scale = float(random.uniform(-2, 2));
    c.options.midlevel = random.chance(0.5) ? 0.0f : float(random.uniform(0, 1));
    cases.push_back(c);
  }
  return cases;
}

// ---- test factories ----------------------------------------------------------------------------

grading::GradedTest height_gradient_test(std::string id, std::string title, GradientCases cases) {
  grading::GradedTest test = make_test(std::move(id), "L04.1", std::move(title));
  test.produce = [cases](LabImpl impl, const grading::TestSettings& settings) {
    return produce_gradient(impl, cases(settings.seed));
  };
  test.judge = [cases](const grading::Outputs& student, const grading::Outputs&, const grading::TestSettings& settings) {
    auto inputs = std::make_shared<GradientInputs>(cases(settings.seed));
    StepJudge step;
    step.marker = "L04.1", step.function = "height_gradient", step.hint = kGradientHint;
    step.count = inputs->cases.size(), step.width = 2;
    auto level = [inputs](std::size_t i) -> const TextureLevel& { return inputs->levels[std::size_t(inputs->cases[i].level)]; };
    step.expected = [inputs, level](std::size_t i) { return values(gradient_model(level(i), inputs->cases[i])); };
    step.tolerance = [inputs, level](std::size_t i) {
      return gradient_tolerance(level(i), inputs->cases[i], gradient_model(level(i), inputs->cases[i]));
    };
    step.describe = [inputs](std::size_t i) { return describe_gradient(*inputs, i); };
    step.mistakes = gradient_mistakes(inputs);
    return judge_step(step, student, settings);
  };
  return test;
}

grading::GradedTest height_gradient_sine_test(std::string id, std::string title, GradientCases cases) {
  grading::GradedTest test = make_test(std::move(id), "L04.1", std::move(title));
  test.produce = [cases](LabImpl impl, const grading::TestSettings& settings) {
    return produce_gradient(impl, cases(settings.seed));
  };
  test.judge = [cases](const grading::Outputs& student, const grading::Outputs&, const grading::TestSettings& settings) {
    auto inputs = std::make_shared<GradientInputs>(cases(settings.seed));
    StepJudge step;
    step.marker = "L04.1", step.function = "height_gradient", step.hint = kGradientHint;
    step.count = inputs->cases.size(), step.width = 2;
    const auto [amplitude, frequency] = inputs->sine.at(0);
    const int size = inputs->levels.at(0).width;
    const double w = 2.0 * kPi * frequency, du = 1.0 / size;
    // The exact gradient of h and the central difference of the sampled sine in closed form:
    // (sin(w (u + du)) - sin(w (u - du))) / (2 du) = cos(w u) sin(w du) / du.
    auto exact = [=](vec2 uv) {
      return dvec2(amplitude * w * std::cos(w * uv.x) * std::sin(w * uv.y), amplitude * w * std::sin(w * uv.x) * std::cos(w * uv.y));
    };
    auto closed_form = [=](vec2 uv) { return exact(uv) * (std::sin(w * du) / (w * du)); };
    // The closed form is the central difference of the sine at exact texel centers; the case's
    // uv is a float, off by 2^-24 at most, which moves h by A w 2^-24.
    step.expected = [inputs, closed_form](std::size_t i) { return values(closed_form(inputs->cases[i].uv)); };
    step.tolerance = [inputs, size, amplitude, w](std::size_t i) {
      return gradient_tolerance(inputs->levels[0], inputs->cases[i], dvec2(amplitude * w)) + amplitude * w * 0x1p-20 * size;
    };
    step.describe = [inputs, exact](std::size_t i) {
      const dvec2 g = exact(inputs->cases[i].uv);
      return describe_gradient(*inputs, i) + "; the analytic gradient is " + text(vec2(g));
    };
    step.mistakes = gradient_mistakes(inputs);
    grading::Verdict verdict = judge_step(step, student, settings);
    if (verdict.passed) {
      // Then it also converges: within A w (w du)^2 / 6 (1 - cos(w du) <= (w du)^2 / 2 bounds
      // |1 - sin(x)/x| <= x^2 / 6) of the analytic derivative, plus the tolerance.
      const double bound = amplitude * w * (w * du) * (w * du) / 6.0;
      const std::vector<double>& actual = student.numbers.at("result");
      double worst = 0.0;
      for (std::size_t i = 0; i < inputs->cases.size(); ++i) {
        const dvec2 g = exact(inputs->cases[i].uv);
        const double allowed = bound + settings.tolerance("tolerance", 1.0) * step.tolerance(i);
        worst = std::max({worst, std::abs(actual[2 * i] - g.x) / allowed, std::abs(actual[2 * i + 1] - g.y) / allowed});
      }
      if (!(worst <= 1.0)) {
        verdict.passed = false;
        verdict.fraction = 0.0;
        verdict.message = "**L04.1 height_gradient**: the central difference is not within A w (w du)^2 / 6 = " +
                          number(bound) + " of the analytic gradient.\n\nHint: " + std::string(kGradientHint);
        return verdict;
      }
      verdict.message += "; within " + number(bound) + " of the analytic gradient (central difference, error O(du^2))";
    }
    return verdict;
  };
  return test;
}

grading::GradedTest bumped_normal_test(std::string id, std::string title, BumpCases cases) {
  grading::GradedTest test = make_test(std::move(id), "L04.2", std::move(title));
  test.produce = [cases](LabImpl impl, const grading::TestSettings& settings) {
    const bump::Functions& functions = bump::functions(impl);
    std::vector<double> out;
    for (const BumpCase& c : cases(settings.seed)) push(out, functions.bumped_normal(c.n, c.dp_du, c.dp_dv, c.gradient, c.options));
    return numbers_output(std::move(out));
  };
  test.judge = [cases](const grading::Outputs& student, const grading::Outputs&, const grading::TestSettings& settings) {
    auto in = std::make_shared<std::vector<BumpCase>>(cases(settings.seed));
    StepJudge step;
    step.marker = "L04.2", step.function = "bumped_normal";
    step.hint = "N = normalize(n); P_u = dp_du + k h_u N, P_v = dp_dv + k h_v N; n' = normalize(P_u x P_v), negated "
                "when dot(n', n) < 0 (labs/04_bump/bump_steps.def, L04.2).";
    step.count = in->size(), step.width = 3;
    step.expected = [in](std::size_t i) { return bump_model((*in)[i], true, true, false, true); };
    step.tolerance = [in](std::size_t i) { return bump_tolerance((*in)[i]); };
    step.describe = [in](std::size_t i) {
      const BumpCase& c = (*in)[i];
      return (c.label.empty() ? std::string() : c.label + ": ") + "n " + text(c.n) + ", dp_du " + text(c.dp_du) + ", dp_dv " +
             text(c.dp_dv) + ", gradient " + text(c.gradient) + ", k " + number(c.options.scale);
    };
    step.mistakes = {
        {"k ignored", [in](std::size_t i) { return bump_model((*in)[i], false, true, false, true); }},
        {"bumped normal not flipped to the geometric normal's side",
         [in](std::size_t i) { return bump_model((*in)[i], true, false, false, true); }},
        {"h_u and h_v swapped", [in](std::size_t i) { return bump_model((*in)[i], true, true, true, true); }},
        {"bumped normal not normalized", [in](std::size_t i) { return bump_model((*in)[i], true, true, false, false); }},
    };
    return judge_step(step, student, settings);
  };
  return test;
}

namespace {

std::vector<BumpCase> sine_image_cases(const SineImage& image) {
  std::vector<BumpCase> cases;
  const double w = 2.0 * kPi * image.frequency;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const double u = (x + 0.5) / image.width, v = (y + 0.5) / image.height;
      BumpCase c;
      c.dp_du = x < image.width / 2 ? vec3(1, 0, 0) : vec3(-1, 0, 0);
      c.gradient = vec2(float(image.amplitude * w * std::cos(w * u) * std::sin(w * v)),
                        float(image.amplitude * w * std::sin(w * u) * std::cos(w * v)));
      c.options.scale = image.k;
      cases.push_back(c);
    }
  }
  return cases;
}

// Lambert shading of unit normals (three numbers each) under a light 20 degrees above +x.
Image shaded(const std::vector<double>& normals, int width, int height) {
  Image out(width, height, vec4(0.0f, 0.0f, 0.0f, 1.0f));
  const dvec3 light = unit(dvec3(std::cos(0.35), 0.0, std::sin(0.35)));
  for (std::size_t i = 0; i < out.pixels.size() && 3 * i + 2 < normals.size(); ++i) {
    const double d = normals[3 * i] * light.x + normals[3 * i + 1] * light.y + normals[3 * i + 2] * light.z;
    const float g = std::isfinite(d) ? float(std::clamp(d, 0.0, 1.0)) : 1.0f;
    // Image rows are top first; uv row 0 (v near 0) is the bottom.
    const std::size_t x = i % std::size_t(width), y = i / std::size_t(width);
    out.pixels[(std::size_t(height) - 1 - y) * std::size_t(width) + x] = vec4(g, g, g, 1.0f);
  }
  return out;
}

}  // namespace

grading::GradedTest bumped_normal_image_test(std::string id, std::string title, SineImage image) {
  grading::GradedTest test = make_test(std::move(id), "L04.2", std::move(title));
  test.produce = [image](LabImpl impl, const grading::TestSettings&) {
    const bump::Functions& functions = bump::functions(impl);
    std::vector<double> out;
    for (const BumpCase& c : sine_image_cases(image)) push(out, functions.bumped_normal(c.n, c.dp_du, c.dp_dv, c.gradient, c.options));
    return numbers_output(std::move(out));
  };
  test.judge = [image](const grading::Outputs& student, const grading::Outputs&, const grading::TestSettings& settings) {
    auto in = std::make_shared<std::vector<BumpCase>>(sine_image_cases(image));
    StepJudge step;
    step.marker = "L04.2", step.function = "bumped_normal";
    step.hint = "on the plane, n' = normalize(-k h_u, -k h_v, 1); on the mirrored half (dp_du = -x) P_u x P_v points "
                "down and must be flipped to n's side (labs/04_bump/bump_steps.def, L04.2).";
    step.count = in->size(), step.width = 3;
    step.expected = [in](std::size_t i) {
      const BumpCase& c = (*in)[i];
      const double k = c.options.scale, hu = c.gradient.x, hv = c.gradient.y;
      return values(unit(c.dp_du.x > 0.0f ? dvec3(-k * hu, -k * hv, 1.0) : dvec3(k * hu, -k * hv, 1.0)));
    };
    step.tolerance = [](std::size_t) { return 0x1p-16; };
    step.describe = [in, image](std::size_t i) {
      const BumpCase& c = (*in)[i];
      return "pixel (" + std::to_string(i % std::size_t(image.width)) + ", " + std::to_string(i / std::size_t(image.width)) +
             ")" + (c.dp_du.x < 0.0f ? ", mirrored half" : "") + ": gradient " + text(c.gradient) + ", k " +
             number(c.options.scale);
    };
    step.mistakes = {
        {"k ignored", [in](std::size_t i) { return bump_model((*in)[i], false, true, false, true); }},
        {"bumped normal not flipped to the geometric normal's side",
         [in](std::size_t i) { return bump_model((*in)[i], true, false, false, true); }},
        {"h_u and h_v swapped", [in](std::size_t i) { return bump_model((*in)[i], true, true, true, true); }},
        {"bumped normal not normalized", [in](std::size_t i) { return bump_model((*in)[i], true, true, false, false); }},
    };
    grading::Verdict verdict = judge_step(step, student, settings);
    if (!verdict.passed) {
      std::vector<double> expected;
      for (std::size_t i = 0; i < in->size(); ++i) {
        const Values e = step.expected(i);
        expected.insert(expected.end(), e.begin(), e.end());
      }
      verdict.images["expected"] = shaded(expected, image.width, image.height);
      const auto found = student.numbers.find("result");
      if (found != student.numbers.end()) verdict.images["student"] = shaded(found->second, image.width, image.height);
    }
    return verdict;
  };
  return test;
}

grading::GradedTest triangle_tangent_test(std::string id, std::string title, TangentCases cases) {
  grading::GradedTest test = make_test(std::move(id), "L04.3", std::move(title));
  test.produce = [cases](LabImpl impl, const grading::TestSettings& settings) {
    const bump::Functions& functions = bump::functions(impl);
    std::vector<double> out;
    for (const TangentCase& c : cases(settings.seed)) {
      const bump::TangentFrame f = functions.triangle_tangent(c.p[0], c.p[1], c.p[2], c.uv[0], c.uv[1], c.uv[2]);
      push(out, f.tangent);
      push(out, f.bitangent);
      out.push_back(double(f.handedness));
    }
    return numbers_output(std::move(out));
  };
  test.judge = [cases](const grading::Outputs& student, const grading::Outputs&, const grading::TestSettings& settings) {
    auto in = std::make_shared<std::vector<TangentCase>>(cases(settings.seed));
    StepJudge step;
    step.marker = "L04.3", step.function = "triangle_tangent";
    step.hint = "r = du1 dv2 - du2 dv1, T = (dv2 e1 - dv1 e2) / r, B = (du1 e2 - du2 e1) / r, both normalized, "
                "handedness = sign(r); degenerate uv: the fallback frame (labs/04_bump/bump_steps.def, L04.3).";
    step.count = in->size(), step.width = 7;
    step.expected = [in](std::size_t i) { return frame_values(tangent_model((*in)[i])); };
    step.tolerance = [in](std::size_t i) { return tangent_tolerance((*in)[i]); };
    step.describe = [in](std::size_t i) {
      const TangentCase& c = (*in)[i];
      return (c.label.empty() ? std::string() : c.label + ": ") + "p " + text(c.p[0]) + " " + text(c.p[1]) + " " + text(c.p[2]) +
             ", uv " + text(c.uv[0]) + " " + text(c.uv[1]) + " " + text(c.uv[2]) + " (tangent, bitangent, handedness)";
    };
    step.mistakes = {
        {"handedness ignored on a mirrored chart",
         [in](std::size_t i) {
           FrameModel f = tangent_model((*in)[i]);
           f.w = 1.0;
           return frame_values(f);
         }},
        {"divided by |r|: the frame's sign lost on a mirrored chart",
         [in](std::size_t i) {
           FrameModel f = tangent_model((*in)[i]);
           if (f.w < 0.0) f.t = -f.t, f.b = -f.b;
           return frame_values(f);
         }},
        {"tangent and bitangent swapped",
         [in](std::size_t i) {
           FrameModel f = tangent_model((*in)[i]);
           std::swap(f.t, f.b);
           return frame_values(f);
         }},
        {"NaN for degenerate uv",
         [in](std::size_t) { return Values(7, std::nan("")); }},
    };
    return judge_step(step, student, settings);
  };
  return test;
}

grading::GradedTest decode_normal_map_test(std::string id, std::string title, DecodeCases cases) {
  grading::GradedTest test = make_test(std::move(id), "L04.4", std::move(title));
  test.produce = [cases](LabImpl impl, const grading::TestSettings& settings) {
    const bump::Functions& functions = bump::functions(impl);
    std::vector<double> out;
    for (const DecodeCase& c : cases(settings.seed)) push(out, functions.decode_normal_map(c.texel, c.normal, c.tangent, c.options));
    return numbers_output(std::move(out));
  };
  test.judge = [cases](const grading::Outputs& student, const grading::Outputs&, const grading::TestSettings& settings) {
    auto in = std::make_shared<std::vector<DecodeCase>>(cases(settings.seed));
    StepJudge step;
    step.marker = "L04.4", step.function = "decode_normal_map";
    step.hint = "m = 2 texel - 1 (m.y negated for DirectX green); T = normalize(t - n (n . t)); B = sign(w) (n x T); "
                "normalize(m.x T + m.y B + m.z n) (labs/04_bump/bump_steps.def, L04.4).";
    step.count = in->size(), step.width = 3;
    step.expected = [in](std::size_t i) { return decode_model((*in)[i]); };
    step.tolerance = [](std::size_t) { return 0x1p-16; };
    step.describe = [in](std::size_t i) {
      const DecodeCase& c = (*in)[i];
      return (c.label.empty() ? std::string() : c.label + ": ") + "texel " + text(c.texel) + ", normal " + text(c.normal) +
             ", tangent " + text(c.tangent) + (c.options.directx_green ? ", DirectX green" : ", OpenGL green");
    };
    auto variant = [in](DecodeVariant v) { return [in, v](std::size_t i) { return decode_model((*in)[i], v); }; };
    DecodeVariant no_remap, srgb, no_handedness, no_gram_schmidt, flag_ignored, flag_inverted, unnormalized;
    no_remap.remap = false;
    srgb.srgb = true;
    no_handedness.handedness = false;
    no_gram_schmidt.gram_schmidt = false;
    flag_ignored.honor_flag = false;
    flag_inverted.invert_flag = true;
    unnormalized.normalize = false;
    step.mistakes = {
        {"normal map read without the [0, 1] -> [-1, 1] remap", variant(no_remap)},
        {"normal map read as sRGB", variant(srgb)},
        {"handedness ignored", variant(no_handedness)},
        {"no Gram-Schmidt: the tangent not made perpendicular to the normal", variant(no_gram_schmidt)},
        {"DirectX green used as OpenGL", variant(flag_ignored)},
        {"green channel flipped the wrong way round", variant(flag_inverted)},
        {"decoded normal not normalized", variant(unnormalized)},
    };
    return judge_step(step, student, settings);
  };
  return test;
}

grading::GradedTest displace_vertex_test(std::string id, std::string title, DisplaceCases cases) {
  grading::GradedTest test = make_test(std::move(id), "L04.5", std::move(title));
  test.produce = [cases](LabImpl impl, const grading::TestSettings& settings) {
    const bump::Functions& functions = bump::functions(impl);
    std::vector<double> out;
    for (const DisplaceCase& c : cases(settings.seed)) push(out, functions.displace_vertex(c.position, c.normal, c.height, c.options));
    return numbers_output(std::move(out));
  };
  test.judge = [cases](const grading::Outputs& student, const grading::Outputs&, const grading::TestSettings& settings) {
    auto in = std::make_shared<std::vector<DisplaceCase>>(cases(settings.seed));
    StepJudge step;
    step.marker = "L04.5", step.function = "displace_vertex";
    step.hint = "p' = p + s (h - m) normalize(n); n = 0 leaves p (labs/04_bump/bump_steps.def, L04.5).";
    step.count = in->size(), step.width = 3;
    step.expected = [in](std::size_t i) { return displace_model((*in)[i]); };
    step.tolerance = [in](std::size_t i) {
      const DisplaceCase& c = (*in)[i];
      return 0x1p-20 * (glm::length(c.position) + std::abs(c.options.scale * (c.height - c.options.midlevel))) + 1e-30;
    };
    step.describe = [in](std::size_t i) {
      const DisplaceCase& c = (*in)[i];
      return (c.label.empty() ? std::string() : c.label + ": ") + "p " + text(c.position) + ", n " + text(c.normal) + ", h " +
             number(c.height) + ", s " + number(c.options.scale) + ", m " + number(c.options.midlevel);
    };
    step.mistakes = {
        {"normal not normalized before displacing", [in](std::size_t i) { return displace_model((*in)[i], false); }},
        {"midlevel ignored", [in](std::size_t i) { return displace_model((*in)[i], true, false); }},
        {"displaced against the normal", [in](std::size_t i) { return displace_model((*in)[i], true, true, -1.0); }},
    };
    return judge_step(step, student, settings);
  };
  return test;
}

}  // namespace texel::bump_grading
