#pragma once
// Lab 03's unit checks: one factory per lab function. A factory takes a test id, a title and
// the cases (a function of the seeded generator, so that produce and judge see the same
// inputs), and returns the GradedTest. The visible tests (tests/03_mipmap/*_tests.cpp) and the
// hidden ones (tests/hidden/03_mipmap/) differ only in their cases and seeds.
//
// Expected values are the reference's outputs; each judge also knows the common wrong
// answers (computed here, in double precision, from the regenerated inputs) and names the
// one that explains the failing cases.
#include <cfloat>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "labs/03_mipmap/mipmap.hpp"
#include "tests/03_mipmap/mipmap_grading.hpp"

namespace texel::mipmap::grading_support {

// =============================================================================================
// L03.1 downsample
// =============================================================================================

// A level of w x h texels with every channel a multiple of 1/256 in [0, 1].
inline TextureLevel random_level(SeededRandom& random, int width, int height) {
  TextureLevel level(width, height);
  for (vec4& texel : level.texels) texel = vec4(random.unit_256(), random.unit_256(), random.unit_256(), random.unit_256());
  return level;
}

inline int child_size(int parent) { return std::max(1, parent / 2); }

// The box filters the judge knows: the correct one and the usual wrong ones.
enum class BoxFilter {
  Exact,          // area weights (the contract)
  DropRemainder,  // the 2 x 2 block only: an odd axis loses its last row/column
  EqualWeights,   // odd axis: the three touched texels, 1/3 each
  PointSample,    // texel (2i, 2j), no averaging
  ShiftedBlock,   // the block (2i + 1, 2i + 2), clamped: off by one
};

// The parent texels (and weights) child i of an axis averages, per filter, in double.
inline std::vector<std::pair<int, double>> axis_weights(int parent, int i, BoxFilter filter) {
  const int child = child_size(parent);
  std::vector<std::pair<int, double>> taps;
  if (parent == 1) return {{0, 1.0}};
  switch (filter) {
    case BoxFilter::Exact: {
      // Child i covers [i n / n', (i + 1) n / n'); in units of 1/n' all ends are integers.
      const long lo = long(i) * parent, hi = long(i + 1) * parent;
      for (int k = int(lo / child); k <= int((hi - 1) / child); ++k) {
        const long overlap = std::min(hi, long(k + 1) * child) - std::max(lo, long(k) * child);
        if (overlap > 0) taps.push_back({k, double(overlap) / double(parent)});
      }
      return taps;
    }
    case BoxFilter::DropRemainder: return {{2 * i, 0.5}, {2 * i + 1, 0.5}};
    case BoxFilter::EqualWeights:
      if (parent % 2 == 0) return {{2 * i, 0.5}, {2 * i + 1, 0.5}};
      return {{2 * i, 1.0 / 3.0}, {2 * i + 1, 1.0 / 3.0}, {2 * i + 2, 1.0 / 3.0}};
    case BoxFilter::PointSample: return {{2 * i, 1.0}};
    case BoxFilter::ShiftedBlock: return {{std::min(2 * i + 1, parent - 1), 0.5}, {std::min(2 * i + 2, parent - 1), 0.5}};
  }
  return taps;
}

// The child `filter` makes of `parent`, texels in row order (double precision).
inline std::vector<dvec4> box_filtered(const TextureLevel& parent, BoxFilter filter) {
  const int width = child_size(parent.width), height = child_size(parent.height);
  std::vector<dvec4> child(std::size_t(width) * std::size_t(height), dvec4(0.0));
  for (int j = 0; j < height; ++j) {
    const auto wy = axis_weights(parent.height, j, filter);
    for (int i = 0; i < width; ++i) {
      const auto wx = axis_weights(parent.width, i, filter);
      dvec4 sum(0.0);
      for (const auto& [y, weight_y] : wy) {
        for (const auto& [x, weight_x] : wx) sum += weight_x * weight_y * dvec4(parent.at(x, y));
      }
      child[std::size_t(j) * std::size_t(width) + std::size_t(i)] = sum;
    }
  }
  return child;
}

// A child as outputs of a fixed shape (the graders check that both sides' outputs have the
// same names and lengths): "<key>.size" = [width, height, texel count] as returned, and
// "<key>.texels" = the r, g, b, a of the max(1, W/2) x max(1, H/2) texels the child should
// have (zeros when the child has another shape).
inline void record_child(Outputs& out, const std::string& key, const TextureLevel& parent, const TextureLevel& child) {
  out.numbers[key + ".size"] = {double(child.width), double(child.height), double(child.texels.size())};
  const std::size_t count = std::size_t(child_size(parent.width)) * std::size_t(child_size(parent.height));
  std::vector<double>& texels = out.numbers[key + ".texels"];
  texels.assign(4 * count, 0.0);
  const bool expected_shape = child.width == child_size(parent.width) && child.height == child_size(parent.height) &&
                              child.texels.size() == count;
  if (!expected_shape) return;
  for (std::size_t k = 0; k < count; ++k) {
    for (int c = 0; c < 4; ++c) texels[4 * k + std::size_t(c)] = child.texels[k][c];
  }
}

struct ParsedChild {
  int width = 0, height = 0;
  std::vector<vec4> texels;
  std::string problem;  // non-empty: not comparable
};

inline ParsedChild parse_child(const Outputs& outputs, const std::string& key, const TextureLevel& parent) {
  ParsedChild child;
  std::string problem;
  const std::vector<double>* size = read_numbers(outputs, key + ".size", 3, problem);
  if (!size) {
    child.problem = problem;
    return child;
  }
  const std::vector<double>& v = *size;
  if (!is_int(v[0]) || !is_int(v[1]) || !is_int(v[2]) || v[0] < 0 || v[1] < 0) {
    child.problem = "the size " + num(v[0]) + " x " + num(v[1]) + " is not a size";
    return child;
  }
  child.width = int(v[0]);
  child.height = int(v[1]);
  if (v[2] != double(child.width) * double(child.height)) {
    child.problem = "the level is " + num(v[0]) + " x " + num(v[1]) + " but its texels vector holds " + num(v[2]) +
                    " texels";
    return child;
  }
  if (child.width != child_size(parent.width) || child.height != child_size(parent.height)) return child;
  const std::size_t count = std::size_t(child.width) * std::size_t(child.height);
  const std::vector<double>* texels = read_numbers(outputs, key + ".texels", 4 * count, problem);
  if (!texels) {
    child.problem = problem;
    return child;
  }
  for (std::size_t k = 0; k < count; ++k) {
    const double* t = &(*texels)[4 * k];
    child.texels.push_back(vec4(float(t[0]), float(t[1]), float(t[2]), float(t[3])));
  }
  return child;
}

inline std::string size_text(int width, int height) { return std::to_string(width) + " x " + std::to_string(height); }

inline bool texels_match(const std::vector<vec4>& actual, const std::vector<dvec4>& expected, double tolerance) {
  if (actual.size() != expected.size()) return false;
  for (std::size_t k = 0; k < actual.size(); ++k) {
    for (int c = 0; c < 4; ++c) {
      if (!close(actual[k][c], expected[k][c], tolerance)) return false;
    }
  }
  return true;
}

inline const char* kDownsampleHint =
    "the child is max(1, ⌊W/2⌋) × max(1, ⌊H/2⌋). Child texel i of an axis averages the parent interval "
    "[i·W/W′, (i+1)·W/W′), each parent texel weighted by the length it overlaps divided by W/W′ (the weights of a "
    "row sum to 1). Even sizes: two texels, ½ each. Odd sizes (W = 2W′ + 1): three texels, e.g. W = 5, child 0 covers "
    "[0, 2.5): weights 2/5, 2/5, 1/5. Do x and y the same way (the 2D weight is the product). See "
    "labs/03_mipmap/README.md, step L03.1.";

// The known wrong filters, as mistakes the judge can name.
inline std::vector<std::pair<BoxFilter, std::pair<std::string, std::string>>> downsample_mistakes() {
  return {
      {BoxFilter::DropRemainder,
       {"odd size: last row or column dropped",
        "each child texel averaged only its own 2 x 2 block, so on an odd axis the last parent row/column never reaches "
        "the child. An odd axis of W = 2W′ + 1 texels gives each child 2 + 1/W′ parent texels: the middle ones "
        "overlap two children and must be shared by area."}},
      {BoxFilter::EqualWeights,
       {"odd size: equal weights",
        "on an odd axis the three parent texels were averaged with weight 1/3 each. Their weights are their overlaps "
        "with the child's interval [i·W/W′, (i+1)·W/W′) divided by W/W′, e.g. 2/5, 2/5, 1/5 for W = 5."}},
      {BoxFilter::PointSample,
       {"point sampling instead of a box filter",
        "the child copies parent texel (2i, 2j) instead of averaging the parent area it covers; the pyramid then "
        "aliases exactly like the unfiltered texture."}},
      {BoxFilter::ShiftedBlock,
       {"block off by one",
        "the 2 x 2 block starts one texel late (2i + 1 instead of 2i), so the level is shifted by half a texel and "
        "loses its first row/column."}},
  };
}

inline grading::GradedTest downsample_test(std::string id, std::string title,
                                           std::function<std::vector<TextureLevel>(SeededRandom&)> cases) {
  grading::GradedTest test;
  test.id = std::move(id);
  test.lab = "mipmap";
  test.step = "L03.1";
  test.title = std::move(title);
  test.produce = [cases](LabImpl impl, const TestSettings& settings) {
    SeededRandom random(settings.seed);
    const std::vector<TextureLevel> parents = cases(random);
    Outputs out;
    for (std::size_t c = 0; c < parents.size(); ++c) {
      record_child(out, "case." + std::to_string(c), parents[c], functions(impl).downsample(parents[c]));
    }
    return out;
  };
  test.judge = guarded(test.step, [cases](const Outputs& student, const Outputs& reference, const TestSettings& settings) {
    SeededRandom random(settings.seed);
    const std::vector<TextureLevel> parents = cases(random);
    // Source of the tolerance: a child texel is a sum of at most 9 products of a weight and a
    // texel in [0, 1]; in float that is within ~12 ulp of 1, about 1e-6. 1e-5 leaves room for
    // any order of summation and weights computed as quotients.
    const double tolerance = settings.tolerance("texel", 1e-5);
    Report report("L03.1", "downsample");
    std::vector<std::string> size_mistakes(parents.size());
    std::vector<ParsedChild> children(parents.size());
    for (std::size_t c = 0; c < parents.size(); ++c) {
      const TextureLevel& parent = parents[c];
      const std::string key = "case." + std::to_string(c);
      const ParsedChild expected = parse_child(reference, key, parent);
      if (!expected.problem.empty()) return malformed("L03.1", "reference " + key + ": " + expected.problem);
      ParsedChild& got = children[c];
      got = parse_child(student, key, parent);
      const std::string input = "parent " + size_text(parent.width, parent.height);
      if (got.width != expected.width || got.height != expected.height) {
        report.fail(c, {input, "child " + size_text(expected.width, expected.height),
                        "child " + size_text(got.width, got.height) + (got.problem.empty() ? "" : " (" + got.problem + ")")});
        if (!got.problem.empty()) {
          // Not a size at all: nothing to name.
        } else if (got.width == (parent.width + 1) / 2 && got.height == (parent.height + 1) / 2) {
          size_mistakes[c] = "child size rounds up — the child is ⌊W/2⌋ × ⌊H/2⌋ (a 5 x 3 parent has a 2 x 1 child), "
                             "never less than 1.";
        } else if (got.width == 0 || got.height == 0) {
          size_mistakes[c] = "child size 0 — a 1-texel axis must stay 1 texel: max(1, ⌊W/2⌋).";
        }
        continue;
      }
      if (!got.problem.empty()) {
        report.fail(c, {input, "child " + size_text(expected.width, expected.height), got.problem});
        continue;
      }
      for (std::size_t k = 0; k < expected.texels.size(); ++k) {
        bool ok = true;
        for (int ch = 0; ch < 4; ++ch) ok = ok && close(got.texels[k][ch], expected.texels[k][ch], tolerance);
        if (!ok) {
          const int i = int(k % std::size_t(expected.width)), j = int(k / std::size_t(expected.width));
          report.fail(c, {input + ", child texel (" + std::to_string(i) + ", " + std::to_string(j) + ")",
                          rgba_text(expected.texels[k]), rgba_text(got.texels[k])});
          break;
        }
      }
    }
    if (report.passed()) return passed_verdict();

    // A wrong size is named by itself (no filter can be compared on it).
    std::size_t wrong_sizes = 0;
    std::string size_mistake;
    for (std::size_t c : report.failing()) {
      if (size_mistakes[c].empty()) continue;
      ++wrong_sizes;
      if (size_mistake.empty()) size_mistake = size_mistakes[c];
    }
    const std::string message = report.message(parents.size(), "levels", kDownsampleHint);
    if (5 * wrong_sizes >= 4 * report.failing().size()) return failed_verdict(message, size_mistake);
    std::vector<Variant> variants;
    for (const auto& [filter, text] : downsample_mistakes()) {
      const BoxFilter f = filter;
      variants.push_back({text.first, text.second, [&, f](std::size_t c) {
                            return children[c].problem.empty() && children[c].width == child_size(parents[c].width) &&
                                   children[c].height == child_size(parents[c].height) &&
                                   texels_match(children[c].texels, box_filtered(parents[c], f), 1e-4);
                          }});
    }
    return failed_verdict(message, likely_mistake(report.failing(), variants));
  });
  return test;
}

// =============================================================================================
// L03.2 scale_factor
// =============================================================================================

struct DerivativePair {
  vec2 dx{0.0f};  // d(u W, v H) / dx, texels per pixel
  vec2 dy{0.0f};
};

inline std::string derivative_text(const DerivativePair& d) {
  return "d/dx = " + vec2_text(d.dx.x, d.dx.y) + ", d/dy = " + vec2_text(d.dy.x, d.dy.y);
}

inline double length_d(vec2 v) { return std::hypot(double(v.x), double(v.y)); }

// A random derivative component: either sign, magnitudes 2^-8 .. 2^12 texels per pixel,
// sometimes exactly 0 (axis-aligned footprints are common on screen-aligned quads).
inline float random_component(SeededRandom& random, double zero_chance = 0.15) {
  if (random.chance(zero_chance)) return 0.0f;
  return random.sign() * random.log_uniform(-8, 12);
}

inline DerivativePair random_derivatives(SeededRandom& random) {
  return {vec2(random_component(random), random_component(random)), vec2(random_component(random), random_component(random))};
}

inline const char* kScaleFactorHint =
    "ρ = max(‖∂(uW, vH)/∂x‖, ‖∂(uW, vH)/∂y‖): the longer of the two derivative vectors, each the Euclidean "
    "length sqrt(x² + y²) of its texel-space components (the arguments are already in texels of the base level; do "
    "not scale them again). OpenGL and Vulkan accept any ρ in [max(m_u, m_v), m_u + m_v] with m_u = max(|∂u/∂x|, "
    "|∂u/∂y|), m_v = max(|∂v/∂x|, |∂v/∂y|); values outside fail. See labs/03_mipmap/README.md, step L03.2.";

inline grading::GradedTest scale_factor_test(std::string id, std::string title,
                                             std::function<std::vector<DerivativePair>(SeededRandom&)> cases) {
  grading::GradedTest test;
  test.id = std::move(id);
  test.lab = "mipmap";
  test.step = "L03.2";
  test.title = std::move(title);
  test.produce = [cases](LabImpl impl, const TestSettings& settings) {
    SeededRandom random(settings.seed);
    Outputs out;
    std::vector<double>& rho = out.numbers["rho"];
    for (const DerivativePair& d : cases(random)) rho.push_back(functions(impl).scale_factor(d.dx, d.dy));
    return out;
  };
  test.judge = guarded(test.step, [cases](const Outputs& student, const Outputs&, const TestSettings& settings) {
    SeededRandom random(settings.seed);
    const std::vector<DerivativePair> inputs = cases(random);
    std::string problem;
    const std::vector<double>* rho = read_numbers(student, "rho", inputs.size(), problem);
    if (!rho) return malformed("L03.2", problem);
    // The band is the specifications' (OpenGL 4.6 eq. 8.7, Vulkan "Scale Factor Operation").
    // Relative slack: a float length (two products, a sum, a square root) is within 3 ulp of
    // the exact one, 3.6e-7; 1e-6 covers that and an evaluation in double.
    const double slack = settings.tolerance("band_relative", 1e-6);
    Report report("L03.2", "scale_factor");
    for (std::size_t c = 0; c < inputs.size(); ++c) {
      const DerivativePair& d = inputs[c];
      const double m_u = std::max(std::abs(double(d.dx.x)), std::abs(double(d.dy.x)));
      const double m_v = std::max(std::abs(double(d.dx.y)), std::abs(double(d.dy.y)));
      const double low = std::max(m_u, m_v) * (1.0 - slack), high = (m_u + m_v) * (1.0 + slack);
      const double got = (*rho)[c];
      if (!(std::isfinite(got) && got >= low && got <= high)) {
        const double exact = std::max(length_d(d.dx), length_d(d.dy));
        report.fail(c, {derivative_text(d),
                        num(exact) + " (any value in [" + num(std::max(m_u, m_v)) + ", " + num(m_u + m_v) + "])", num(got)});
      }
    }
    if (report.passed()) return passed_verdict();
    auto matching = [&](std::function<double(const DerivativePair&)> variant) {
      return [&, variant](std::size_t c) { return close((*rho)[c], variant(inputs[c]), 0.0, 1e-5); };
    };
    const std::vector<Variant> variants{
        {"only d/dx used", "ρ was the length of d/dx alone; it is the longer of d/dx and d/dy (a surface seen at a grazing "
                           "angle is stretched along screen y, which d/dx never sees).",
         matching([](const DerivativePair& d) { return length_d(d.dx); })},
        {"only d/dy used", "ρ was the length of d/dy alone; it is the longer of d/dx and d/dy.",
         matching([](const DerivativePair& d) { return length_d(d.dy); })},
        {"min instead of max", "ρ was the shorter derivative; the level must follow the longer one, or the far end "
                               "of a receding surface aliases.",
         matching([](const DerivativePair& d) { return std::min(length_d(d.dx), length_d(d.dy)); })},
        {"squared lengths", "ρ was x² + y² without the square root: λ comes out twice as large.",
         matching([](const DerivativePair& d) {
           return std::max(length_d(d.dx) * length_d(d.dx), length_d(d.dy) * length_d(d.dy));
         })},
        {"length of d/dx + d/dy", "ρ was the length of the vector sum of the two derivatives; take the two lengths "
                                  "separately and keep the larger.",
         matching([](const DerivativePair& d) { return length_d(d.dx + d.dy); })},
        {"sum of the two lengths", "ρ was ‖d/dx‖ + ‖d/dy‖, which leaves the allowed band when the derivatives are "
                                   "(nearly) parallel; use the larger of the two lengths.",
         matching([](const DerivativePair& d) { return length_d(d.dx) + length_d(d.dy); })},
        {"mean of the two lengths", "ρ was the mean of the two lengths, which falls below the band for stretched "
                                    "footprints; use the larger one.",
         matching([](const DerivativePair& d) { return 0.5 * (length_d(d.dx) + length_d(d.dy)); })},
    };
    return failed_verdict(report.message(inputs.size(), "scale factors", kScaleFactorHint),
                          likely_mistake(report.failing(), variants));
  });
  return test;
}

// =============================================================================================
// L03.3 level_of_detail
// =============================================================================================

struct LodCase {
  float rho = 1.0f;
  LodOptions options;
};

inline std::string lod_case_text(const LodCase& c) {
  std::string text = "rho = " + num(c.rho);
  if (c.options.bias != 0.0f) text += ", bias = " + num(c.options.bias);
  if (c.options.min_lod != -1000.0f) text += ", min_lod = " + num(c.options.min_lod);
  if (c.options.max_lod != 1000.0f) text += ", max_lod = " + num(c.options.max_lod);
  return text;
}

inline double clamp_lod(double lambda, const LodOptions& o) {
  if (std::isnan(lambda)) return lambda;
  return std::min(std::max(lambda, double(o.min_lod)), double(o.max_lod));
}

inline double log2_or_minus_infinity(double x) { return x > 0.0 ? std::log2(x) : -HUGE_VAL; }

inline const char* kLodHint =
    "λ = clamp(log₂ ρ + bias, min_lod, max_lod): the base-2 logarithm (each level halves the size, so one level per "
    "doubling of ρ), then the bias, then the clamp. ρ = 0 has log₂ ρ = −∞, so λ = min_lod; check for it rather than "
    "letting −∞ or NaN through. See labs/03_mipmap/README.md, step L03.3.";

inline grading::GradedTest level_of_detail_test(std::string id, std::string title,
                                                std::function<std::vector<LodCase>(SeededRandom&)> cases) {
  grading::GradedTest test;
  test.id = std::move(id);
  test.lab = "mipmap";
  test.step = "L03.3";
  test.title = std::move(title);
  test.produce = [cases](LabImpl impl, const TestSettings& settings) {
    SeededRandom random(settings.seed);
    Outputs out;
    std::vector<double>& lambda = out.numbers["lambda"];
    for (const LodCase& c : cases(random)) lambda.push_back(functions(impl).level_of_detail(c.rho, c.options));
    return out;
  };
  test.judge = guarded(test.step, [cases](const Outputs& student, const Outputs& reference, const TestSettings& settings) {
    SeededRandom random(settings.seed);
    const std::vector<LodCase> inputs = cases(random);
    std::string problem;
    const std::vector<double>* expected = read_numbers(reference, "lambda", inputs.size(), problem);
    if (!expected) return malformed("L03.3", "reference: " + problem);
    const std::vector<double>* got = read_numbers(student, "lambda", inputs.size(), problem);
    if (!got) return malformed("L03.3", problem);
    // log2 in float is within 1 ulp (glibc), and log(x)/log(2) within a few; 1e-5 plus 1e-6
    // relative is far inside the 1/16 of a level that Vulkan's minimum mipmapPrecisionBits
    // (4) resolves, and far outside any correct evaluation's rounding.
    const double absolute = settings.tolerance("lambda", 1e-5);
    Report report("L03.3", "level_of_detail");
    for (std::size_t c = 0; c < inputs.size(); ++c) {
      if (!close((*got)[c], (*expected)[c], absolute, 1e-6)) {
        report.fail(c, {lod_case_text(inputs[c]), num((*expected)[c]), num((*got)[c])});
      }
    }
    if (report.passed()) return passed_verdict();
    auto matching = [&](std::function<double(const LodCase&)> variant) {
      return [&, variant](std::size_t c) {
        const double v = variant(inputs[c]);
        if (std::isnan(v)) return std::isnan((*got)[c]);
        if (std::isinf(v)) return (*got)[c] == v;
        return close((*got)[c], v, 1e-4, 1e-5);
      };
    };
    const std::vector<Variant> variants{
        {"no log2", "λ was ρ itself (plus bias, clamped). The level of detail is log₂ ρ: ρ = 4 texels per pixel is "
                    "level 2, not level 4.",
         matching([](const LodCase& c) { return clamp_lod(double(c.rho) + c.options.bias, c.options); })},
        {"natural logarithm", "λ used ln ρ; it must be log₂ ρ (one level per doubling). Use std::log2.",
         matching([](const LodCase& c) {
           return clamp_lod((c.rho > 0 ? std::log(double(c.rho)) : -HUGE_VAL) + c.options.bias, c.options);
         })},
        {"log10", "λ used log₁₀ ρ; it must be log₂ ρ. Use std::log2.",
         matching([](const LodCase& c) {
           return clamp_lod((c.rho > 0 ? std::log10(double(c.rho)) : -HUGE_VAL) + c.options.bias, c.options);
         })},
        {"bias added after the clamp", "the bias was added after clamping, so λ can leave [min_lod, max_lod]; add "
                                       "the bias first, then clamp.",
         matching([](const LodCase& c) { return clamp_lod(log2_or_minus_infinity(c.rho), c.options) + c.options.bias; })},
        {"bias ignored", "λ did not include the bias; λ = log₂ ρ + bias before the clamp.",
         matching([](const LodCase& c) { return clamp_lod(log2_or_minus_infinity(c.rho), c.options); })},
        {"bias subtracted", "the bias was subtracted; a positive bias makes λ larger (blurrier).",
         matching([](const LodCase& c) { return clamp_lod(log2_or_minus_infinity(c.rho) - c.options.bias, c.options); })},
        {"log2 of (rho + bias)", "the bias went inside the logarithm; it is added to log₂ ρ.",
         matching([](const LodCase& c) { return clamp_lod(log2_or_minus_infinity(double(c.rho) + c.options.bias), c.options); })},
        {"no clamp", "λ was not clamped to [min_lod, max_lod].",
         matching([](const LodCase& c) { return log2_or_minus_infinity(c.rho) + c.options.bias; })},
        {"rho = 0 not handled", "for ρ = 0 the result was not min_lod (it was NaN, ±inf or a made-up value); "
                                "log₂ 0 = −∞, and the clamp must turn that into min_lod.",
         [&](std::size_t c) { return inputs[c].rho == 0.0f; }},
    };
    return failed_verdict(report.message(inputs.size(), "levels of detail", kLodHint),
                          likely_mistake(report.failing(), variants));
  });
  return test;
}

// =============================================================================================
// L03.4 nearest_level
// =============================================================================================

struct LevelCase {
  float lambda = 0.0f;
  int max_level = 8;
};

inline std::string level_case_text(const LevelCase& c) {
  return "lambda = " + num(c.lambda) + ", max_level = " + std::to_string(c.max_level);
}

// d = 0 for λ ≤ ½, else ⌈λ + ½⌉ − 1 = ⌈λ − ½⌉, at most max_level (exact in double).
inline double expected_nearest(double lambda, int max_level) {
  if (!(lambda > 0.5)) return 0.0;
  return std::min(std::ceil(lambda - 0.5), double(std::max(max_level, 0)));
}

// Within a few ulp of k + ½ (but not on it) either neighbour is a fair answer: the formula
// evaluated in float as ⌈λ + ½⌉ − 1 rounds λ + ½ before the ceiling.
inline bool near_half_integer(float lambda) {
  const double fraction = double(lambda) - std::floor(double(lambda));
  const double distance = std::abs(fraction - 0.5);
  return distance > 0.0 && distance <= 4.0 * double(FLT_EPSILON) * std::max(1.0, std::abs(double(lambda)));
}

inline double clamp_level(double level, int max_level) { return std::min(std::max(level, 0.0), double(max_level)); }

inline const char* kNearestHint =
    "d = 0 for λ ≤ ½, otherwise ⌈λ + ½⌉ − 1, and never more than max_level. This rounds to the nearest level but "
    "rounds exact halves *down*: λ = 1.5 → level 1, λ = 1.5001 → level 2, λ = 0.5 → level 0. Neither floor(λ) nor "
    "round(λ) does that. See labs/03_mipmap/README.md, step L03.4.";

inline grading::GradedTest nearest_level_test(std::string id, std::string title,
                                              std::function<std::vector<LevelCase>(SeededRandom&)> cases) {
  grading::GradedTest test;
  test.id = std::move(id);
  test.lab = "mipmap";
  test.step = "L03.4";
  test.title = std::move(title);
  test.produce = [cases](LabImpl impl, const TestSettings& settings) {
    SeededRandom random(settings.seed);
    Outputs out;
    std::vector<double>& level = out.numbers["level"];
    for (const LevelCase& c : cases(random)) level.push_back(functions(impl).nearest_level(c.lambda, c.max_level));
    return out;
  };
  test.judge = guarded(test.step, [cases](const Outputs& student, const Outputs& reference, const TestSettings& settings) {
    SeededRandom random(settings.seed);
    const std::vector<LevelCase> inputs = cases(random);
    std::string problem;
    const std::vector<double>* expected = read_numbers(reference, "level", inputs.size(), problem);
    if (!expected) return malformed("L03.4", "reference: " + problem);
    const std::vector<double>* got = read_numbers(student, "level", inputs.size(), problem);
    if (!got) return malformed("L03.4", problem);
    Report report("L03.4", "nearest_level");
    for (std::size_t c = 0; c < inputs.size(); ++c) {
      const double want = (*expected)[c], have = (*got)[c];
      bool ok = have == want;
      if (!ok && near_half_integer(inputs[c].lambda)) {
        const double k = clamp_level(std::floor(double(inputs[c].lambda)), inputs[c].max_level);
        ok = have == k || have == clamp_level(k + 1.0, inputs[c].max_level);
      }
      if (!ok) report.fail(c, {level_case_text(inputs[c]), num(want), num(have)});
    }
    if (report.passed()) return passed_verdict();
    auto matching = [&](std::function<double(const LevelCase&)> variant) {
      return [&, variant](std::size_t c) { return (*got)[c] == variant(inputs[c]); };
    };
    const std::vector<Variant> variants{
        {"floor instead of nearest", "the level was ⌊λ⌋; nearest-level mipmapping picks the level *nearest* to λ: "
                                     "⌈λ + ½⌉ − 1, so λ = 1.9 is level 2, not 1.",
         matching([](const LevelCase& c) { return clamp_level(std::floor(double(c.lambda)), c.max_level); })},
        {"exact halves round up", "the level was round(λ) (or ⌊λ + ½⌋), which sends λ = 1.5 to level 2; the "
                                  "specification's ⌈λ + ½⌉ − 1 sends exact halves down, to level 1.",
         matching([](const LevelCase& c) { return clamp_level(std::floor(double(c.lambda) + 0.5), c.max_level); })},
        {"ceil instead of nearest", "the level was ⌈λ⌉; use ⌈λ + ½⌉ − 1 (λ = 1.2 is level 1, not 2).",
         matching([](const LevelCase& c) { return clamp_level(std::ceil(double(c.lambda)), c.max_level); })},
        {"no clamp to max_level", "levels above max_level were returned; a texture has no level past its 1 x 1 one, "
                                  "so clamp to max_level.",
         matching([](const LevelCase& c) { return c.lambda > 0.5f ? std::ceil(double(c.lambda) - 0.5) : 0.0; })},
        {"negative levels", "for λ < −½ the formula gave a negative level; λ ≤ ½ is level 0.",
         matching([](const LevelCase& c) {
           return std::min(std::ceil(double(c.lambda) + 0.5) - 1.0, double(c.max_level));
         })},
    };
    return failed_verdict(report.message(inputs.size(), "levels", kNearestHint), likely_mistake(report.failing(), variants));
  });
  return test;
}

// =============================================================================================
// L03.5 trilinear_levels
// =============================================================================================

// What a blend does: the weight of each level it reads (levels with no weight left out).
using Contributions = std::map<int, double>;

inline Contributions contributions(double lower, double upper, double weight, double tolerance) {
  Contributions out;
  if (1.0 - weight > tolerance) out[int(lower)] += 1.0 - weight;
  if (weight > tolerance) out[int(upper)] += weight;
  return out;
}

inline bool same_contributions(const Contributions& a, const Contributions& b, double tolerance) {
  std::map<int, double> all = a;
  for (const auto& [level, w] : b) all[level] += 0.0;
  for (const auto& [level, unused] : all) {
    const auto ia = a.find(level), ib = b.find(level);
    const double wa = ia == a.end() ? 0.0 : ia->second, wb = ib == b.end() ? 0.0 : ib->second;
    if (std::abs(wa - wb) > tolerance) return false;
  }
  return true;
}

inline std::string blend_text(double lower, double upper, double weight) {
  return "lower " + num(lower) + ", upper " + num(upper) + ", weight " + num(weight);
}

inline const char* kTrilinearHint =
    "lower = ⌊λ⌋, upper = lower + 1, weight = λ − ⌊λ⌋ (the share of the *upper*, coarser level: result = (1 − "
    "weight)·lower + weight·upper). For λ < 0: level 0 only; for λ ≥ max_level: max_level only (weight 0). Any "
    "(lower, upper, weight) that reads the same levels with the same shares is accepted. See "
    "labs/03_mipmap/README.md, step L03.5.";

inline grading::GradedTest trilinear_levels_test(std::string id, std::string title,
                                                 std::function<std::vector<LevelCase>(SeededRandom&)> cases) {
  grading::GradedTest test;
  test.id = std::move(id);
  test.lab = "mipmap";
  test.step = "L03.5";
  test.title = std::move(title);
  test.produce = [cases](LabImpl impl, const TestSettings& settings) {
    SeededRandom random(settings.seed);
    Outputs out;
    std::vector<double>& blend = out.numbers["blend"];
    for (const LevelCase& c : cases(random)) {
      const LevelBlend b = functions(impl).trilinear_levels(c.lambda, c.max_level);
      blend.insert(blend.end(), {double(b.lower), double(b.upper), double(b.weight)});
    }
    return out;
  };
  test.judge = guarded(test.step, [cases](const Outputs& student, const Outputs& reference, const TestSettings& settings) {
    SeededRandom random(settings.seed);
    const std::vector<LevelCase> inputs = cases(random);
    std::string problem;
    const std::vector<double>* expected = read_numbers(reference, "blend", 3 * inputs.size(), problem);
    if (!expected) return malformed("L03.5", "reference: " + problem);
    const std::vector<double>* got = read_numbers(student, "blend", 3 * inputs.size(), problem);
    if (!got) return malformed("L03.5", problem);
    // λ − ⌊λ⌋ of a float is exact in float and in double; 1e-6 only absorbs other formulas
    // (fmod, λ − int(λ) in mixed precision).
    const double tolerance = settings.tolerance("weight", 1e-6);
    Report report("L03.5", "trilinear_levels");
    std::vector<Contributions> student_blends(inputs.size());
    for (std::size_t c = 0; c < inputs.size(); ++c) {
      const double* e = &(*expected)[3 * c];
      const double* g = &(*got)[3 * c];
      const Contributions want = contributions(e[0], e[1], e[2], tolerance);
      bool ok = is_int(g[0]) && is_int(g[1]) && std::isfinite(g[2]) && g[2] >= -tolerance && g[2] <= 1.0 + tolerance;
      if (ok) {
        student_blends[c] = contributions(g[0], g[1], g[2], tolerance);
        for (const auto& [level, w] : student_blends[c]) ok = ok && level >= 0 && level <= inputs[c].max_level;
        ok = ok && same_contributions(student_blends[c], want, tolerance);
      }
      if (!ok) report.fail(c, {level_case_text(inputs[c]), blend_text(e[0], e[1], e[2]), blend_text(g[0], g[1], g[2])});
    }
    if (report.passed()) return passed_verdict();
    auto matching = [&](std::function<void(const LevelCase&, double&, double&, double&)> variant) {
      return [&, variant](std::size_t c) {
        const double* g = &(*got)[3 * c];
        if (!(is_int(g[0]) && is_int(g[1]) && std::isfinite(g[2]))) return false;
        double lower, upper, weight;
        variant(inputs[c], lower, upper, weight);
        return same_contributions(contributions(g[0], g[1], g[2], tolerance), contributions(lower, upper, weight, tolerance),
                                  1e-5);
      };
    };
    auto correct = [](const LevelCase& c, double& lower, double& upper, double& weight) {
      const double lambda = c.lambda;
      if (lambda < 0.0) {
        lower = upper = 0.0, weight = 0.0;
      } else if (lambda >= c.max_level) {
        lower = upper = c.max_level, weight = 0.0;
      } else {
        lower = std::floor(lambda), upper = lower + 1.0, weight = lambda - lower;
      }
    };
    const std::vector<Variant> variants{
        {"trilinear weight inverted", "the weight went to the wrong level: weight = λ − ⌊λ⌋ is the share of the "
                                      "*upper* (coarser) level, so λ = 2.25 is 75% level 2 and 25% level 3.",
         matching([&](const LevelCase& c, double& lower, double& upper, double& weight) {
           correct(c, lower, upper, weight);
           if (lower != upper) weight = 1.0 - weight;
         })},
        {"no clamp at max_level", "for λ ≥ max_level the blend still reached level max_level + 1, which does not "
                                  "exist; clamp: lower = upper = max_level, weight 0.",
         matching([](const LevelCase& c, double& lower, double& upper, double& weight) {
           const double lambda = std::max(double(c.lambda), 0.0);
           lower = std::floor(lambda), upper = lower + 1.0, weight = lambda - lower;
         })},
        {"negative lambda not clamped", "for λ < 0 the levels came out negative; below 0 the blend is level 0 only.",
         matching([&](const LevelCase& c, double& lower, double& upper, double& weight) {
           correct(c, lower, upper, weight);
           if (c.lambda < 0.0f) lower = std::floor(double(c.lambda)), upper = lower + 1.0, weight = c.lambda - lower;
         })},
        {"no blend between levels", "only ⌊λ⌋ was read (weight 0): that is nearest-level filtering rounded down. "
                                    "Trilinear filtering blends ⌊λ⌋ and ⌊λ⌋ + 1 with weight λ − ⌊λ⌋.",
         matching([&](const LevelCase& c, double& lower, double& upper, double& weight) {
           correct(c, lower, upper, weight);
           upper = lower, weight = 0.0;
         })},
        {"weight is lambda, not its fraction", "the weight was λ itself; it is the fraction λ − ⌊λ⌋ in [0, 1).",
         matching([&](const LevelCase& c, double& lower, double& upper, double& weight) {
           correct(c, lower, upper, weight);
           if (lower != upper) weight = c.lambda;
         })},
        {"round instead of floor", "the lower level was round(λ); it is ⌊λ⌋ (λ = 2.75 blends levels 2 and 3).",
         matching([&](const LevelCase& c, double& lower, double& upper, double& weight) {
           correct(c, lower, upper, weight);
           if (lower != upper) {
             lower = std::floor(double(c.lambda) + 0.5), upper = lower + 1.0, weight = c.lambda - lower;
           }
         })},
    };
    return failed_verdict(report.message(inputs.size(), "blends", kTrilinearHint),
                          likely_mistake(report.failing(), variants));
  });
  return test;
}

// =============================================================================================
// L03.6 anisotropic_footprint
// =============================================================================================

struct FootprintCase {
  vec2 dx{0.0f};
  vec2 dy{0.0f};
  float max_anisotropy = 16.0f;
};

inline std::string footprint_case_text(const FootprintCase& c) {
  return "d/dx = " + vec2_text(c.dx.x, c.dx.y) + ", d/dy = " + vec2_text(c.dy.x, c.dy.y) +
         ", max_anisotropy = " + num(c.max_anisotropy);
}

inline std::string footprint_text(double probes, double axis_x, double axis_y, double rho) {
  return "N = " + num(probes) + ", major axis " + vec2_text(axis_x, axis_y) + ", rho = " + num(rho);
}

// The probe limit: a whole number of probes, at most 16; max_anisotropy < 2 is isotropic.
inline int probe_limit(float max_anisotropy) {
  return max_anisotropy >= 2.0f ? int(std::min(max_anisotropy, 16.0f)) : 1;
}

// What the judge derives from a case, in double.
struct FootprintFacts {
  double p_max = 0.0, p_min = 0.0, ratio = 0.0;
  vec2 major{0.0f}, minor{0.0f};
  bool tie = false;  // both lengths equal (to rounding): either may be the major axis
  int limit = 1;
  std::vector<int> accepted_probes;  // any of these is right
};

inline FootprintFacts footprint_facts(const FootprintCase& c) {
  FootprintFacts f;
  const double px = length_d(c.dx), py = length_d(c.dy);
  const bool x_major = px >= py;
  f.p_max = std::max(px, py);
  f.p_min = std::min(px, py);
  f.major = x_major ? c.dx : c.dy;
  f.minor = x_major ? c.dy : c.dx;
  f.tie = std::abs(px - py) <= 1e-6 * f.p_max;
  f.limit = probe_limit(c.max_anisotropy);
  if (f.limit == 1) {
    f.accepted_probes = {1};
  } else if (f.p_max == 0.0) {
    for (int n = 1; n <= f.limit; ++n) f.accepted_probes.push_back(n);  // rho = 0 magnifies: no probe is taken
  } else if (f.p_min == 0.0) {
    f.ratio = HUGE_VAL;
    f.accepted_probes = {f.limit};
  } else {
    // A ratio within float rounding of a whole number may round either way.
    f.ratio = f.p_max / f.p_min;
    for (double r : {f.ratio * (1.0 - 1e-6), f.ratio, f.ratio * (1.0 + 1e-6)}) {
      const int n = int(std::min(std::ceil(r), double(f.limit)));
      if (std::find(f.accepted_probes.begin(), f.accepted_probes.end(), n) == f.accepted_probes.end()) {
        f.accepted_probes.push_back(n);
      }
    }
  }
  return f;
}

inline bool same_axis(double x, double y, vec2 axis) {
  const double tolerance = 1e-6 * std::max(1.0, length_d(axis));
  return (std::abs(x - axis.x) <= tolerance && std::abs(y - axis.y) <= tolerance) ||
         (std::abs(x + axis.x) <= tolerance && std::abs(y + axis.y) <= tolerance);
}

inline const char* kFootprintHint =
    "P_x = ‖d/dx‖, P_y = ‖d/dy‖, P_max = max, P_min = min; N = min(⌈P_max / P_min⌉, max_anisotropy) as a whole "
    "number (P_min = 0: N = max_anisotropy; max_anisotropy < 2: N = 1); rho = P_max / N, the footprint each probe "
    "covers; major_axis = the longer derivative (its sign does not matter: probes are symmetric about the center). "
    "See labs/03_mipmap/README.md, step L03.6.";

inline grading::GradedTest anisotropic_footprint_test(std::string id, std::string title,
                                                      std::function<std::vector<FootprintCase>(SeededRandom&)> cases) {
  grading::GradedTest test;
  test.id = std::move(id);
  test.lab = "mipmap";
  test.step = "L03.6";
  test.title = std::move(title);
  test.produce = [cases](LabImpl impl, const TestSettings& settings) {
    SeededRandom random(settings.seed);
    Outputs out;
    std::vector<double>& footprint = out.numbers["footprint"];
    for (const FootprintCase& c : cases(random)) {
      const AnisotropicFootprint f = functions(impl).anisotropic_footprint(c.dx, c.dy, c.max_anisotropy);
      footprint.insert(footprint.end(), {double(f.probe_count), double(f.major_axis.x), double(f.major_axis.y), double(f.rho)});
    }
    return out;
  };
  test.judge = guarded(test.step, [cases](const Outputs& student, const Outputs& reference, const TestSettings& settings) {
    SeededRandom random(settings.seed);
    const std::vector<FootprintCase> inputs = cases(random);
    std::string problem;
    const std::vector<double>* expected = read_numbers(reference, "footprint", 4 * inputs.size(), problem);
    if (!expected) return malformed("L03.6", "reference: " + problem);
    const std::vector<double>* got = read_numbers(student, "footprint", 4 * inputs.size(), problem);
    if (!got) return malformed("L03.6", problem);
    // rho = P_max / N: a float length and one division, within 4 ulp; 1e-6 relative.
    const double relative = settings.tolerance("rho_relative", 1e-6);
    Report report("L03.6", "anisotropic_footprint");
    std::vector<FootprintFacts> facts;
    for (std::size_t c = 0; c < inputs.size(); ++c) {
      const FootprintFacts f = footprint_facts(inputs[c]);
      facts.push_back(f);
      const double* g = &(*got)[4 * c];
      const double* e = &(*expected)[4 * c];
      bool ok = is_int(g[0]) && std::find(f.accepted_probes.begin(), f.accepted_probes.end(), int(g[0])) != f.accepted_probes.end();
      ok = ok && close(g[3], f.p_max / std::max(g[0], 1.0), 1e-30, relative);
      if (ok && g[0] > 1.0 && f.p_max > 0.0) ok = same_axis(g[1], g[2], f.major) || (f.tie && same_axis(g[1], g[2], f.minor));
      if (!ok) report.fail(c, {footprint_case_text(inputs[c]), footprint_text(e[0], e[1], e[2], e[3]), footprint_text(g[0], g[1], g[2], g[3])});
    }
    if (report.passed()) return passed_verdict();
    auto probes_of = [&](std::size_t c) { return (*got)[4 * c]; };
    auto rho_of = [&](std::size_t c) { return (*got)[4 * c + 3]; };
    auto probes_right = [&](std::size_t c) {
      return is_int(probes_of(c)) &&
             std::find(facts[c].accepted_probes.begin(), facts[c].accepted_probes.end(), int(probes_of(c))) !=
                 facts[c].accepted_probes.end();
    };
    const std::vector<Variant> variants{
        {"probe count not clamped", "N was ⌈P_max / P_min⌉ even above max_anisotropy; the sampler allows at most "
                                    "max_anisotropy probes, so N = min(⌈P_max / P_min⌉, max_anisotropy).",
         [&](std::size_t c) {
           return std::isfinite(facts[c].ratio) && facts[c].ratio > 0.0 && probes_of(c) == std::ceil(facts[c].ratio) &&
                  probes_of(c) > facts[c].limit;
         }},
        {"rho not divided by N", "rho was P_max, the whole footprint; each of the N probes covers only P_max / N "
                                 "texels, which is what its level must follow (else the probes blur as much as one "
                                 "isotropic lookup).",
         [&](std::size_t c) { return probes_right(c) && probes_of(c) > 1 && close(rho_of(c), facts[c].p_max, 0.0, 1e-5); }},
        {"rho is P_min", "rho was P_min; the contract (EXT_texture_filter_anisotropic) uses P_max / N, which equals "
                         "P_min only when the ratio is a whole number under the limit.",
         [&](std::size_t c) { return probes_right(c) && close(rho_of(c), facts[c].p_min, 0.0, 1e-5); }},
        {"floor instead of ceil", "N was ⌊P_max / P_min⌋; round the ratio *up*, so every probe covers at most a "
                                  "P_min-sized piece (a 2.5 : 1 footprint needs 3 probes).",
         [&](std::size_t c) {
           return std::isfinite(facts[c].ratio) && facts[c].ratio > 0.0 &&
                  probes_of(c) == std::min(std::floor(facts[c].ratio), double(facts[c].limit)) &&
                  std::floor(facts[c].ratio) != std::ceil(facts[c].ratio);
         }},
        {"major axis is the shorter derivative", "the probes were spread along the shorter derivative; they go along "
                                                 "the longer one, the direction the footprint is stretched.",
         [&](std::size_t c) {
           return probes_of(c) > 1 && !facts[c].tie && same_axis((*got)[4 * c + 1], (*got)[4 * c + 2], facts[c].minor);
         }},
        {"P_min = 0 not handled", "a footprint with P_min = 0 (a derivative of zero length) gave a wrong or "
                                  "non-finite result; P_max / 0 is infinite and the limit applies: N = max_anisotropy.",
         [&](std::size_t c) { return facts[c].p_min == 0.0; }},
        {"max_anisotropy <= 1 not isotropic", "with max_anisotropy below 2 there must be exactly one probe with "
                                              "rho = P_max.",
         [&](std::size_t c) { return facts[c].limit == 1; }},
        {"fractional max_anisotropy rounded up", "N exceeded a fractional max_anisotropy (e.g. 5 probes for 4.5); "
                                                 "N is a whole number not above it: ⌊max_anisotropy⌋.",
         [&](std::size_t c) {
           return inputs[c].max_anisotropy != std::floor(inputs[c].max_anisotropy) &&
                  probes_of(c) == std::ceil(double(inputs[c].max_anisotropy)) && facts[c].ratio > inputs[c].max_anisotropy;
         }},
    };
    return failed_verdict(report.message(inputs.size(), "footprints", kFootprintHint),
                          likely_mistake(report.failing(), variants));
  });
  return test;
}

}  // namespace texel::mipmap::grading_support
