#pragma once
// Lab 03's graded tests: the machinery every test of the lab shares (visible and hidden).
//   - SeededRandom: inputs from settings.seed, the same with every standard library;
//   - reading a student's Outputs defensively (missing keys, wrong sizes, NaN are failures);
//   - Markdown failure reports (input, expected, actual, step, hint) and the likely mistake,
//     chosen among known-wrong variants computed here, on the judge side.
// Nothing in here calls student code; judges only ever see Outputs.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <functional>
#include <initializer_list>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "framework/image/image.hpp"
#include "grading/graded_test.hpp"

namespace texel::mipmap::grading_support {

using grading::Outputs;
using grading::TestSettings;
using grading::Verdict;

// ---- deterministic inputs ------------------------------------------------------------------

// std::mt19937_64's sequence is fixed by the standard; the std::uniform_*_distribution
// mappings are not, so the mappings to numbers are our own (and exact).
class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed, std::uint64_t stream = 0)
      : engine_(seed * 0x9E3779B97F4A7C15ull + stream * 0xD1B54A32D192ED03ull + 1u) {}

  // In [0, 1), a multiple of 2^-53.
  double uniform() { return double(engine_() >> 11) * 0x1p-53; }
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  // In [low, high], both inclusive (the modulo bias is below 2^-50 for these small ranges).
  int integer(int low, int high) { return low + int(engine_() % std::uint64_t(std::int64_t(high) - low + 1)); }
  bool chance(double probability) { return uniform() < probability; }
  float sign() { return (engine_() >> 63) ? -1.0f : 1.0f; }
  // 2^e * (1 + f) for e in [low_exponent, high_exponent) and f in [0, 1) with 23 bits: a
  // float spread evenly on a log scale, built exactly (no exp2, whose last bit may vary).
  float log_uniform(int low_exponent, int high_exponent) {
    const int exponent = integer(low_exponent, high_exponent - 1);
    const float mantissa = 1.0f + float(engine_() >> 41) * 0x1p-23f;
    return std::ldexp(mantissa, exponent);
  }
  // A multiple of 1/256 in [0, 1]: texel values whose sums stay short in binary.
  float unit_256() { return float(integer(0, 256)) / 256.0f; }

 private:
  std::mt19937_64 engine_;
};

// ---- formatting ----------------------------------------------------------------------------

inline std::string num(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "+inf" : "-inf";
  std::ostringstream out;
  out << std::setprecision(9) << value;
  return out.str();
}

// Built by appending (GCC 12 warns falsely about "(" + std::string temporaries at -O3).
inline std::string tuple_text(std::initializer_list<double> values) {
  std::string text = "(";
  for (double value : values) {
    if (text.size() > 1) text.append(", ");
    text.append(num(value));
  }
  text.append(")");
  return text;
}

inline std::string vec2_text(double x, double y) { return tuple_text({x, y}); }
inline std::string rgba_text(const vec4& c) { return tuple_text({c.r, c.g, c.b, c.a}); }

// One wrong case for the report's table.
struct FailedCase {
  std::string input;
  std::string expected;
  std::string actual;
};

// Collects the failures of one test and turns them into the Markdown message.
// With `spread` (for pixels), the cases shown are spread over all failures instead of being
// the first ones (which would all lie in one row of the image).
class Report {
 public:
  Report(std::string step, std::string function, bool spread = false)
      : step_(std::move(step)), function_(std::move(function)), spread_(spread) {}

  void fail(std::size_t index, FailedCase failure) {
    failing_.push_back(index);
    if (spread_ || shown_.size() < kShownCases) shown_.push_back(std::move(failure));
  }
  bool passed() const { return failing_.empty(); }
  const std::vector<std::size_t>& failing() const { return failing_; }

  std::string message(std::size_t total_cases, const std::string& what, const std::string& hint) const {
    std::ostringstream out;
    out << "**" << step_ << " " << function_ << "**: " << failing_.size() << " of " << total_cases << " " << what
        << " wrong";
    const std::size_t shown = std::min(shown_.size(), kShownCases);
    if (failing_.size() > shown) out << (spread_ ? " (" : " (the first ") << shown << " shown)";
    out << ".\n\n| input | expected | yours |\n|---|---|---|\n";
    for (std::size_t n = 0; n < shown; ++n) {
      const FailedCase& failure = shown_[spread_ ? n * shown_.size() / shown : n];
      out << "| " << failure.input << " | " << failure.expected << " | " << failure.actual << " |\n";
    }
    out << "\n**Hint:** " << hint;
    return out.str();
  }

 private:
  static constexpr std::size_t kShownCases = 6;
  std::string step_;
  std::string function_;
  std::vector<std::size_t> failing_;
  bool spread_ = false;
  std::vector<FailedCase> shown_;
};

// ---- verdicts ------------------------------------------------------------------------------

inline Verdict passed_verdict(const std::string& message = "") {
  Verdict verdict;
  verdict.passed = true;
  verdict.fraction = 1.0;
  verdict.message = message;
  return verdict;
}

inline Verdict failed_verdict(std::string message, std::string mistake = "") {
  Verdict verdict;
  verdict.passed = false;
  verdict.fraction = 0.0;
  verdict.message = std::move(message);
  verdict.mistake = std::move(mistake);
  return verdict;
}

// A known wrong answer: `matches(i)` says whether the student's output for case i is what
// this mistake gives (evaluated by the judge on the regenerated inputs).
struct Variant {
  std::string name;         // short: what --expect-mistake looks for
  std::string explanation;  // one or two sentences: what it looks like and what to change
  std::function<bool(std::size_t)> matches;
};

// The variant that explains the failing cases best: it must match at least 80% of them (and
// at least one); ties go to the variant listed first. "" if none does.
inline std::string likely_mistake(const std::vector<std::size_t>& failing, const std::vector<Variant>& variants) {
  if (failing.empty()) return "";
  std::size_t best_count = 0;
  const Variant* best = nullptr;
  for (const Variant& variant : variants) {
    std::size_t count = 0;
    for (std::size_t index : failing) count += variant.matches(index) ? 1 : 0;
    if (count > best_count) {
      best_count = count;
      best = &variant;
    }
  }
  if (best == nullptr || 5 * best_count < 4 * failing.size()) return "";
  return best->name + " — " + best->explanation;
}

// ---- reading hostile outputs ---------------------------------------------------------------

// The array `key` of `outputs` if it exists and has exactly `size` entries; otherwise null,
// with `problem` saying what is wrong. (Values may still be NaN: callers check each one.)
inline const std::vector<double>* read_numbers(const Outputs& outputs, const std::string& key, std::size_t size,
                                               std::string& problem) {
  const auto it = outputs.numbers.find(key);
  if (it == outputs.numbers.end()) {
    problem = "the output has no array \"" + key + "\"";
    return nullptr;
  }
  if (it->second.size() != size) {
    problem = "the array \"" + key + "\" has " + std::to_string(it->second.size()) + " numbers, expected " +
              std::to_string(size);
    return nullptr;
  }
  return &it->second;
}

inline const Image* read_image(const Outputs& outputs, const std::string& key, int width, int height,
                               std::string& problem) {
  const auto it = outputs.images.find(key);
  if (it == outputs.images.end()) {
    problem = "the output has no image \"" + key + "\"";
    return nullptr;
  }
  const Image& image = it->second;
  if (image.width != width || image.height != height ||
      image.pixels.size() != std::size_t(std::max(width, 0)) * std::size_t(std::max(height, 0))) {
    problem = "the image \"" + key + "\" is " + std::to_string(image.width) + " x " + std::to_string(image.height) +
              " with " + std::to_string(image.pixels.size()) + " pixels, expected " + std::to_string(width) + " x " +
              std::to_string(height);
    return nullptr;
  }
  return &image;
}

// A test whose outputs could not even be compared (the harness's fault or a hostile result).
inline Verdict malformed(const std::string& step, const std::string& problem) {
  return failed_verdict("**" + step + "**: the results could not be compared: " + problem +
                        ". This usually means the code crashed or returned early; run the test again locally.");
}

// A judge that cannot throw: anything unexpected in the outputs becomes a failed test.
using Judge = std::function<Verdict(const Outputs&, const Outputs&, const TestSettings&)>;
inline Judge guarded(std::string step, Judge judge) {
  return [step, judge](const Outputs& student, const Outputs& reference, const TestSettings& settings) {
    try {
      return judge(student, reference, settings);
    } catch (const std::exception& error) {
      return malformed(step, std::string("the judge could not read them (") + error.what() + ")");
    }
  };
}

// Whole numbers that fit an int (a student's level index or probe count, as a double).
inline bool is_int(double value) {
  return std::isfinite(value) && value == std::floor(value) && std::abs(value) < 2147483648.0;
}

inline bool close(double actual, double expected, double absolute, double relative = 0.0) {
  if (!std::isfinite(actual)) return false;
  return std::abs(actual - expected) <= absolute + relative * std::abs(expected);
}

// ---- images for failure reports ------------------------------------------------------------

// |a - b| per channel times `gain`, alpha 1 (the report's "difference" image).
inline Image difference_image(const Image& a, const Image& b, float gain) {
  Image out(a.width, a.height, vec4(0.0f, 0.0f, 0.0f, 1.0f));
  if (a.width != b.width || a.height != b.height) return out;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    vec4 d = glm::abs(a.pixels[i] - b.pixels[i]) * gain;
    for (int c = 0; c < 3; ++c) d[c] = std::isfinite(d[c]) ? std::min(d[c], 1.0f) : 1.0f;
    out.pixels[i] = vec4(d.r, d.g, d.b, 1.0f);
  }
  return out;
}

// Nearest-neighbour enlargement, so a 5 x 3 level is visible in a report.
inline Image enlarged(const Image& image, int factor) {
  Image out(image.width * factor, image.height * factor);
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) out.at(x, y) = image.at(x / factor, y / factor);
  }
  return out;
}

// Non-finite values (a hostile result) shown as magenta rather than written as garbage.
inline Image displayable(const Image& image) {
  Image out = image;
  for (vec4& p : out.pixels) {
    if (!(std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b) && std::isfinite(p.a))) {
      p = vec4(1.0f, 0.0f, 1.0f, 1.0f);
    }
  }
  return out;
}

}  // namespace texel::mipmap::grading_support
