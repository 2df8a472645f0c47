#pragma once
// Lab 04's graded tests, the shared part: seeded inputs, the judge's independent models of the
// contract (double precision, written from the formulas, not from the reference), the models of
// the common wrong answers (to name a mistake), and one test factory for every step. The visible
// tests (tests/04_bump/bump_tests.cpp) and the hidden ones (tests/hidden/04_bump/) are
// instances of it with their own inputs.
//
// How every test is split (grading/graded_test.hpp): produce(impl, settings) regenerates the
// inputs from settings.seed, runs impl's function on each and returns the raw floats; judge()
// regenerates the same inputs, evaluates the independent model and the mistake models, and
// compares. It never runs student code and treats the student's Outputs as hostile (missing,
// wrong size, NaN: a failed test with a message, never a crash).
//
// Tolerances (rubric name "tolerance" scales every bound; the default 1 is the bound below):
//   L04.1  each height h(u) read in float is off from the exact bilinear value by at most about
//          2^-22 (W + 2) (the rounding of u + du to float moves the sample by up to 2^-24 |u|,
//          times a slope of at most W per uv unit, |u| <= 4; the blend adds a few roundings of
//          values <= 1). A difference divides two such errors by du (or 2 du), so the bound is
//          2^-20 (W + 2) / du + 2^-20 |g| (the final rounding), times 4 for safety.
//   L04.2  a unit vector from float arithmetic on float inputs: 2^-16 per component, plus the
//          loss of a cross product of nearly parallel tangents (the cases keep the angle
//          between P_u and P_v above 5 degrees, so 1 / sin <= 12).
//   L04.3  T and B divide by r, which the cases keep above 1e-3 of the uv products (or at 0 for
//          the fallback): 2^-14 per component of the unit vectors.
//   L04.4  as L04.2: 2^-16 per component (the tangents are kept 10 degrees from the normal).
//   L04.5  2^-20 (|p| + |s (h - m)|) per component: two roundings of each term.
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "framework/core/types.hpp"
#include "framework/texture/texture.hpp"
#include "grading/graded_test.hpp"
#include "labs/04_bump/bump.hpp"

namespace texel::bump_grading {

// Uniform numbers from std::mt19937_64 through a mapping of our own (the standard distributions
// differ between standard libraries; the engine does not).
class Random {
 public:
  Random(std::uint64_t seed, std::uint64_t stream) : engine_(seed * 0x9E3779B97F4A7C15ull + stream) {}
  double uniform() { return double(engine_() >> 11) * 0x1p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int integer(int lo, int hi) { return lo + int(uniform() * double(hi - lo + 1)); }
  bool chance(double p) { return uniform() < p; }
  vec3 unit_vector();

 private:
  std::mt19937_64 engine_;
};

// ---- inputs of each step ------------------------------------------------------------------

struct GradientCase {
  int level = 0;  // index into GradientInputs::levels
  vec2 uv{0.0f};
  bump::GradientOptions options;
  std::string label;
};
struct GradientInputs {
  std::vector<TextureLevel> levels;
  std::vector<GradientCase> cases;
  // The analytic height A sin(2 pi f u) sin(2 pi f v) each level samples, if any (A = 0: none).
  std::vector<std::pair<double, double>> sine;  // (A, f) per level
};

struct BumpCase {
  vec3 n{0.0f, 0.0f, 1.0f};
  vec3 dp_du{1.0f, 0.0f, 0.0f};
  vec3 dp_dv{0.0f, 1.0f, 0.0f};
  vec2 gradient{0.0f};
  bump::BumpOptions options;
  std::string label;
  bool degenerate = false;  // the specification's fallback applies
};

struct TangentCase {
  vec3 p[3];
  vec2 uv[3];
  std::string label;
};

struct DecodeCase {
  vec3 texel{0.5f, 0.5f, 1.0f};
  vec3 normal{0.0f, 0.0f, 1.0f};
  vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};
  bump::NormalMapOptions options;
  std::string label;
};

struct DisplaceCase {
  vec3 position{0.0f};
  vec3 normal{0.0f, 1.0f, 0.0f};
  float height = 0.0f;
  bump::DisplaceOptions options;
  std::string label;
};

// ---- case generators (visible and hidden tests combine them) --------------------------------

// Hand-made levels (a ramp, a single bump, 1 x 1, 2 x 1) at texel centers, edges and outside
// [0, 1], both differences, one-texel and given steps.
GradientInputs gradient_hand_cases();
// Random levels (values in [0, 1)) and random uv in [-2, 3), both differences, random steps.
GradientInputs gradient_random_cases(Random& random, int levels, int max_size, int count);
// h = A sin(2 pi f u) sin(2 pi f v) sampled at texel centers of an N x N level: at texel-center
// uv with a one-texel step the differences read texel centers only, so the central difference
// is exactly A w cos(w u) sin(w v) sin(w du) / (w du) (w = 2 pi f), and it converges to the
// analytic derivative with an error below A w (w du)^2 / 6.
GradientInputs gradient_sine_cases(Random& random, int size, double amplitude, double frequency, int count);

std::vector<BumpCase> bump_hand_cases();
std::vector<BumpCase> bump_random_cases(Random& random, int count, double max_scale);
std::vector<BumpCase> bump_degenerate_cases(Random& random);

std::vector<TangentCase> tangent_hand_cases();
std::vector<TangentCase> tangent_random_cases(Random& random, int count, bool mirrored_half);
std::vector<TangentCase> tangent_degenerate_cases(Random& random);

std::vector<DecodeCase> decode_hand_cases();
std::vector<DecodeCase> decode_random_cases(Random& random, int count);

std::vector<DisplaceCase> displace_hand_cases();
std::vector<DisplaceCase> displace_random_cases(Random& random, int count);

// ---- test factories -----------------------------------------------------------------------

using GradientCases = std::function<GradientInputs(std::uint64_t seed)>;
using BumpCases = std::function<std::vector<BumpCase>(std::uint64_t seed)>;
using TangentCases = std::function<std::vector<TangentCase>(std::uint64_t seed)>;
using DecodeCases = std::function<std::vector<DecodeCase>(std::uint64_t seed)>;
using DisplaceCases = std::function<std::vector<DisplaceCase>(std::uint64_t seed)>;

grading::GradedTest height_gradient_test(std::string id, std::string title, GradientCases cases);
// Against the closed form of gradient_sine_cases (and its bound to the analytic derivative).
grading::GradedTest height_gradient_sine_test(std::string id, std::string title, GradientCases cases);
grading::GradedTest bumped_normal_test(std::string id, std::string title, BumpCases cases);
// The bumped normals of a plane under the sine height field h = A sin(w u) sin(w v), one per
// pixel of a width x height image of uv in [0, 1]^2, the gradient given in closed form; the
// right half of the image is a mirrored chart (dp_du = -x), where the result must be flipped.
// Judged against the closed form normalize(-k h_u, -k h_v, 1) (mirrored: (k h_u, -k h_v, 1));
// a failure shows both as Lambert-shaded images under a grazing light.
struct SineImage {
  int width = 96;
  int height = 64;
  double amplitude = 0.05;
  double frequency = 3.0;
  float k = 2.0f;
};
grading::GradedTest bumped_normal_image_test(std::string id, std::string title, SineImage image);
grading::GradedTest triangle_tangent_test(std::string id, std::string title, TangentCases cases);
grading::GradedTest decode_normal_map_test(std::string id, std::string title, DecodeCases cases);
grading::GradedTest displace_vertex_test(std::string id, std::string title, DisplaceCases cases);

}  // namespace texel::bump_grading
