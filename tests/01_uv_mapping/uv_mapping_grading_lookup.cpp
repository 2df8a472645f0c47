// L01.4 lookup_nearest and L01.5 lookup_bilinear: the judge's double-precision models of the
// contract's lookups (and of the common wrong ones), the tolerance windows, and the unit and
// image tests.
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

const char* const kNearestStep = "L01.4 lookup_nearest";
const char* const kBilinearStep = "L01.5 lookup_bilinear";
const char* const kNearestHint =
    "i = floor(u * W), j = floor(v * H) (std::floor: a cast to int rounds toward zero), each wrapped with "
    "wrap_index; return level.at(i, j), or wrap.border_color where an index is -1. Texel i covers "
    "[i / W, (i + 1) / W); row j = 0 is v = 0. See L01.4 in labs/01_uv_mapping/uv_mapping_steps.def.";
const char* const kBilinearHint =
    "x = u * W - 1/2, y = v * H - 1/2 (texel centers are at (i + 1/2) / W); i0 = floor(x), j0 = floor(y); "
    "a = x - i0, b = y - j0; (1-a)(1-b) T(i0, j0) + a (1-b) T(i0+1, j0) + (1-a) b T(i0, j0+1) + a b T(i0+1, j0+1), "
    "each of the four indices wrapped with wrap_index (-1: wrap.border_color). See L01.5 in "
    "labs/01_uv_mapping/uv_mapping_steps.def.";
const char* const kWrapNote =
    " Your lookups call your wrap_index: if the L01.3 tests fail too, fix wrap_index first.";

const char* step_title(Filter filter) { return filter == Filter::Nearest ? kNearestStep : kBilinearStep; }
const char* step_hint(Filter filter) { return filter == Filter::Nearest ? kNearestHint : kBilinearHint; }

// ---- models -----------------------------------------------------------------------------------

enum class Variant {
  Correct,
  // nearest
  Round,        // std::round: halves away from zero
  RoundHalfUp,  // floor(x + 1/2)
  HalfTexel,
  ScaleMinusOne,
  // bilinear
  NoHalfTexel,
  HalfTexelAdded,
  WeightsSwapped,
  AxesSwapped,
  NearestInstead,
  // both
  Truncate,
  VFlipped,
};

// Texel coordinates beyond +-2^40 are far past any input here; clamping keeps the conversion defined.
long long to_index(double x) { return (long long)std::clamp(x, -0x1p40, 0x1p40); }

dvec4 fetch(const TextureLevel& level, long long i, long long j, const WrapModes& wrap, bool v_flipped) {
  const long long wi = wrap_exact(i, level.width, wrap.u);
  const long long wj = wrap_exact(j, level.height, wrap.v);
  if (wi < 0 || wj < 0) return dvec4(wrap.border_color);
  const long long row = v_flipped ? level.height - 1 - wj : wj;
  return dvec4(level.at(int(wi), int(row)));
}

// `shift` moves the texel coordinates (u * W, v * H) by a fraction of a texel: the tolerance window.
dvec4 nearest_model(const TextureLevel& level, vec2 uv, const WrapModes& wrap, Variant variant, dvec2 shift) {
  const double w = level.width, h = level.height;
  double x = double(uv.x) * w, y = double(uv.y) * h;
  if (variant == Variant::RoundHalfUp) {
    x += 0.5;
    y += 0.5;
  } else if (variant == Variant::HalfTexel) {
    x -= 0.5;
    y -= 0.5;
  } else if (variant == Variant::ScaleMinusOne) {
    x = double(uv.x) * (w - 1.0);
    y = double(uv.y) * (h - 1.0);
  }
  x += shift.x;
  y += shift.y;
  auto integer = [variant](double t) {
    if (variant == Variant::Truncate) return std::trunc(t);
    if (variant == Variant::Round) return std::round(t);
    return std::floor(t);
  };
  return fetch(level, to_index(integer(x)), to_index(integer(y)), wrap, variant == Variant::VFlipped);
}

dvec4 bilinear_model(const TextureLevel& level, vec2 uv, const WrapModes& wrap, Variant variant, dvec2 shift) {
  if (variant == Variant::NearestInstead) return nearest_model(level, uv, wrap, Variant::Correct, shift);
  const double offset = variant == Variant::NoHalfTexel ? 0.0 : (variant == Variant::HalfTexelAdded ? 0.5 : -0.5);
  const double x = double(uv.x) * level.width + offset + shift.x;
  const double y = double(uv.y) * level.height + offset + shift.y;
  const bool truncate = variant == Variant::Truncate;
  const double fi = truncate ? std::trunc(x) : std::floor(x);
  const double fj = truncate ? std::trunc(y) : std::floor(y);
  double a = x - fi, b = y - fj;
  if (variant == Variant::WeightsSwapped) {
    a = 1.0 - a;
    b = 1.0 - b;
  }
  if (variant == Variant::AxesSwapped) std::swap(a, b);
  const long long i0 = to_index(fi), j0 = to_index(fj);
  const bool flip = variant == Variant::VFlipped;
  return (1.0 - a) * (1.0 - b) * fetch(level, i0, j0, wrap, flip) + a * (1.0 - b) * fetch(level, i0 + 1, j0, wrap, flip) +
         (1.0 - a) * b * fetch(level, i0, j0 + 1, wrap, flip) + a * b * fetch(level, i0 + 1, j0 + 1, wrap, flip);
}

// The largest change of a bilinear result per texel of movement along u plus along v, over the
// 4 x 4 texels around uv: moving the sample point by t texels changes the result by at most
// t times this (the blend is linear between neighbouring texel centers).
double bilinear_slope(const TextureLevel& level, vec2 uv, const WrapModes& wrap) {
  const long long i0 = to_index(std::floor(double(uv.x) * level.width - 0.5));
  const long long j0 = to_index(std::floor(double(uv.y) * level.height - 0.5));
  double along_u = 0.0, along_v = 0.0;
  for (long long j = j0 - 1; j <= j0 + 2; ++j) {
    for (long long i = i0 - 1; i <= i0 + 2; ++i) {
      const dvec4 here = fetch(level, i, j, wrap, false);
      const dvec4 right = fetch(level, i + 1, j, wrap, false);
      const dvec4 up = fetch(level, i, j + 1, wrap, false);
      for (int c = 0; c < 4; ++c) {
        along_u = std::max(along_u, std::abs(right[c] - here[c]));
        along_v = std::max(along_v, std::abs(up[c] - here[c]));
      }
    }
  }
  return along_u + along_v;
}

// The texel coordinate u * W is computed exactly by any float implementation when it is a
// float itself (then no tolerance applies: uv exactly on a texel edge must pick the texel to
// its right); otherwise it may be off by `texel` either way.
std::vector<double> window(float coordinate, int size, double texel) {
  const double x = double(coordinate) * size;
  if (double(float(x)) == x) return {0.0};
  return {0.0, -texel, texel};
}

bool same(const dvec4& a, const double* b) { return a.x == b[0] && a.y == b[1] && a.z == b[2] && a.w == b[3]; }

bool nearest_matches(const LookupInputs& in, const LookupCase& c, Variant variant, const double* result, double texel) {
  const TextureLevel& level = in.levels[std::size_t(c.level)];
  for (const double sx : window(c.uv.x, level.width, texel)) {
    for (const double sy : window(c.uv.y, level.height, texel)) {
      if (same(nearest_model(level, c.uv, c.wrap, variant, {sx, sy}), result)) return true;
    }
  }
  return false;
}

double bilinear_tolerance(const LookupInputs& in, const LookupCase& c, double texel, double color) {
  return color + texel * bilinear_slope(in.levels[std::size_t(c.level)], c.uv, c.wrap);
}

// Whether `result` is `variant`'s answer. The correct blend is continuous in uv, so the
// tolerance covers a texel coordinate off by `texel`; the wrong versions may jump (at texel
// centers, at 0), so they are also evaluated that far to either side.
bool bilinear_matches(const LookupInputs& in, const LookupCase& c, Variant variant, const double* result, double tol,
                      double texel) {
  const TextureLevel& level = in.levels[std::size_t(c.level)];
  for (const double sx : window(c.uv.x, level.width, texel)) {
    for (const double sy : window(c.uv.y, level.height, texel)) {
      const dvec4 want = bilinear_model(level, c.uv, c.wrap, variant, {sx, sy});
      bool all = true;
      for (int k = 0; k < 4; ++k) all = all && std::abs(result[k] - want[k]) <= tol;
      if (all) return true;
    }
  }
  return false;
}

// "= texel (i, j)" when a color is exactly one texel of the level (or the border color).
std::string which_texel(const LookupInputs& in, const LookupCase& c, const double* color) {
  const TextureLevel& level = in.levels[std::size_t(c.level)];
  for (int j = 0; j < level.height; ++j) {
    for (int i = 0; i < level.width; ++i) {
      if (same(dvec4(level.at(i, j)), color)) return " = texel (" + std::to_string(i) + ", " + std::to_string(j) + ")";
    }
  }
  if ((c.wrap.u == Wrap::ClampToBorder || c.wrap.v == Wrap::ClampToBorder) && same(dvec4(c.wrap.border_color), color)) {
    return " = the border color";
  }
  return "";
}

std::string describe(const LookupInputs& in, const LookupCase& c) {
  const TextureLevel& level = in.levels[std::size_t(c.level)];
  return std::to_string(level.width) + " x " + std::to_string(level.height) + " level, uv " + vec(c.uv.x, c.uv.y) +
         ", " + wraps(c.wrap) + " — " + c.label;
}

struct Candidate {
  Variant variant;
  const char* name;
};

const Candidate kNearestWrongs[] = {
    {Variant::Round,
     "round instead of floor: the nearest texel is floor(u * W), because texel i covers [i / W, (i + 1) / W); "
     "rounding u * W (or adding 1/2 before floor) picks the next texel for half of every texel"},
    {Variant::RoundHalfUp,
     "round instead of floor: the nearest texel is floor(u * W), because texel i covers [i / W, (i + 1) / W); "
     "adding 1/2 before floor (rounding) picks the next texel for half of every texel"},
    {Variant::Truncate,
     "truncation toward zero: int(x) turns -0.3 into 0, but u * W = -0.3 lies in texel -1 (then wrapped); use "
     "std::floor before converting to int"},
    {Variant::HalfTexel,
     "half-texel offset in nearest: the - 1/2 belongs to bilinear filtering only; nearest takes floor(u * W)"},
    {Variant::VFlipped,
     "v flipped: row j = 0 is v = 0 (the bottom row of the image; TextureLevel already stores it first), so "
     "do not flip j"},
    {Variant::ScaleMinusOne,
     "scaled by W - 1: texel coordinates are u * W (texel centers at (i + 1/2) / W), not u * (W - 1)"},
};

const Candidate kBilinearWrongs[] = {
    {Variant::NoHalfTexel,
     "half-texel offset missing: texel centers are at (i + 1/2) / W, so x = u * W - 1/2, not u * W; without it "
     "the image shifts by half a texel and a texel center returns a blend"},
    {Variant::HalfTexelAdded, "half-texel offset with the wrong sign: x = u * W - 1/2, not u * W + 1/2"},
    {Variant::Truncate,
     "truncation toward zero: for x < 0, int(x) is not floor(x) (int(-0.3) = 0); take i0 = floor(x) with "
     "std::floor so that a = x - i0 stays in [0, 1)"},
    {Variant::WeightsSwapped,
     "bilinear weights swapped: T(i0) gets the weight 1 - a and T(i0 + 1) the weight a (a = x - i0), and "
     "likewise along v"},
    {Variant::AxesSwapped, "u and v weights swapped: a = x - i0 blends along u (i0 to i0 + 1), b = y - j0 along v"},
    {Variant::VFlipped, "v flipped: row j = 0 is v = 0 (the bottom row of the image); do not flip j"},
    {Variant::NearestInstead, "nearest instead of bilinear: lookup_bilinear must blend the four texels around uv"},
};

// ---- running ----------------------------------------------------------------------------------

std::vector<double> run(LabImpl impl, Filter filter, const LookupInputs& in) {
  const uv_mapping::Functions& lab = uv_mapping::functions(impl);
  const auto lookup = filter == Filter::Nearest ? lab.lookup_nearest : lab.lookup_bilinear;
  std::vector<double> results;
  results.reserve(4 * in.cases.size());
  for (const LookupCase& c : in.cases) {
    const vec4 color = lookup(in.levels[std::size_t(c.level)], c.uv, c.wrap);
    for (int k = 0; k < 4; ++k) results.push_back(color[k]);
  }
  return results;
}

}  // namespace

GradedTest lookup_test(std::string id, Filter filter, std::string title, LookupCases cases) {
  GradedTest test;
  test.id = id;
  test.lab = "uv_mapping";
  test.step = filter == Filter::Nearest ? "L01.4" : "L01.5";
  test.title = std::move(title);
  test.produce = [id, filter, cases](LabImpl impl, const TestSettings& settings) {
    Outputs outputs;
    outputs.numbers["color"] = run(impl, filter, cases(mix_seed(settings.seed, id)));
    return outputs;
  };
  test.judge = [id, filter, cases](const Outputs& student, const Outputs& reference, const TestSettings& settings) {
    const LookupInputs in = cases(mix_seed(settings.seed, id));
    const char* step = step_title(filter);
    std::string problem;
    const std::vector<double>* ref = find_numbers(reference, "color", 4 * in.cases.size(), problem);
    if (!ref) return unreadable_verdict(step, "reference", problem);
    const std::vector<double>* mine = find_numbers(student, "color", 4 * in.cases.size(), problem);
    if (!mine) return unreadable_verdict(step, "student", problem);
    const double texel = settings.tolerance("texel", 1.0 / 128.0);
    const double color = settings.tolerance("color", 0x1p-16);
    const bool nearest = filter == Filter::Nearest;

    std::vector<bool> failed(in.cases.size(), false);
    std::vector<Row> rows;
    std::size_t failures = 0;
    for (std::size_t k = 0; k < in.cases.size(); ++k) {
      const LookupCase& c = in.cases[k];
      const double* s = mine->data() + 4 * k;
      const double* r = ref->data() + 4 * k;
      bool ok;
      std::string expected;
      if (nearest) {
        ok = same(dvec4(r[0], r[1], r[2], r[3]), s) || nearest_matches(in, c, Variant::Correct, s, texel);
        expected = vec(r[0], r[1], r[2], r[3]) + which_texel(in, c, r);
      } else {
        const double tol = bilinear_tolerance(in, c, texel, color);
        ok = true;
        for (int q = 0; q < 4; ++q) ok = ok && std::abs(s[q] - r[q]) <= tol;
        expected = vec(r[0], r[1], r[2], r[3]) + " ± " + number(tol);
      }
      if (ok) continue;
      failed[k] = true;
      ++failures;
      if (rows.size() < kRowsShown) {
        rows.push_back({describe(in, c), expected, vec(s[0], s[1], s[2], s[3]) + (nearest ? which_texel(in, c, s) : "")});
      }
    }
    if (failures == 0) return passed_verdict(std::to_string(in.cases.size()) + " lookups agree with the reference.");

    // The likely mistake: a wrong version that gives every one of the student's results.
    std::string mistake;
    for (const Candidate& candidate : nearest ? std::vector<Candidate>(std::begin(kNearestWrongs), std::end(kNearestWrongs))
                                              : std::vector<Candidate>(std::begin(kBilinearWrongs), std::end(kBilinearWrongs))) {
      bool all = true;
      for (std::size_t k = 0; k < in.cases.size() && all; ++k) {
        const double* s = mine->data() + 4 * k;
        all = nearest ? nearest_matches(in, in.cases[k], candidate.variant, s, texel)
                      : bilinear_matches(in, in.cases[k], candidate.variant, s,
                                         bilinear_tolerance(in, in.cases[k], texel, color), texel);
      }
      if (all) {
        mistake = candidate.name;
        break;
      }
    }
    const std::string tolerance =
        nearest ? "exact texels; where u * W is not a float and within 1/128 texel (rubric \"texel\") of a texel edge, "
                  "either neighbour counts."
                : "2^-16 (rubric \"color\") plus 1/128 texel (rubric \"texel\") times the largest color change per "
                  "texel around the lookup.";
    return failed_verdict(failure_message(step,
                                          std::to_string(failures) + " of " + std::to_string(in.cases.size()) +
                                              " lookups differ from the reference.",
                                          rows, failures, tolerance, std::string(step_hint(filter)) + kWrapNote),
                          mistake);
  };
  return test;
}

namespace {

Scene parse_lab_scene(const char* scene_json, bool force, Filter filter) {
  Scene scene = parse_scene(scene_json, "labs/01_uv_mapping/scenes (copy in the graded tests)", ".");
  if (force) {
    for (Sampler& sampler : scene.samplers) sampler.mag_filter = sampler.min_filter = filter;
  }
  return scene;
}

Image render(const Scene& scene, int width, int height, LabImpl impl, FrameOutput output) {
  RenderOptions options;
  options.width = width;
  options.height = height;
  options.output = output;
  options.pipeline.labs.set_lab("uv_mapping", impl);
  return render_scene(scene, options).image;
}

// Distance of t from the nearest integer.
double off_integer(double t) { return std::abs(t - std::round(t)); }

}  // namespace

GradedTest lookup_image_test(std::string id, Filter filter, std::string title, const char* scene_json, int width,
                             int height, bool force_filter) {
  GradedTest test;
  test.id = std::move(id);
  test.lab = "uv_mapping";
  test.step = filter == Filter::Nearest ? "L01.4" : "L01.5";
  test.title = std::move(title);
  test.produce = [=](LabImpl impl, const TestSettings&) {
    const Scene scene = parse_lab_scene(scene_json, force_filter, filter);
    Outputs outputs;
    outputs.images["color"] = render(scene, width, height, impl, FrameOutput::Color);
    // The judge needs the reference's uv of each pixel to know where a texel edge is; both sides
    // return the same names and shapes (the harness insists), so the student side renders its own.
    outputs.images["uv"] = render(scene, width, height, impl, FrameOutput::Uv);
    // The render ran on worker threads; calling the functions it used on the test's thread lets
    // the harness report a step that is still a stub (the last one called is reported).
    const uv_mapping::Functions& lab = uv_mapping::functions(impl);
    lab.interpolate_uv(vec3(1.0f, 0.0f, 0.0f), vec2(0.0f), vec2(1.0f), vec2(0.0f, 1.0f));
    const TextureLevel one(1, 1, vec4(0.5f));
    (filter == Filter::Nearest ? lab.lookup_nearest : lab.lookup_bilinear)(one, vec2(0.5f), WrapModes{});
    return outputs;
  };
  test.judge = [=](const Outputs& student, const Outputs& reference, const TestSettings& settings) {
    const char* step = step_title(filter);
    std::string problem;
    const Image* ref = find_image(reference, "color", width, height, problem);
    const Image* ref_uv = ref ? find_image(reference, "uv", width, height, problem) : nullptr;
    if (!ref || !ref_uv) return unreadable_verdict(step, "reference", problem);
    const Image* mine = find_image(student, "color", width, height, problem);
    if (!mine) return unreadable_verdict(step, "student", problem);

    // The scene's one texture tells where texel edges are.
    const Scene scene = parse_lab_scene(scene_json, force_filter, filter);
    const int texture_width = scene.textures.empty() ? 1 : scene.textures[0]->width();
    const int texture_height = scene.textures.empty() ? 1 : scene.textures[0]->height();
    const double color = settings.tolerance("color", 1.0 / 64.0);
    const double texel = settings.tolerance("texel", 1.0 / 128.0);

    std::vector<Row> rows;
    std::size_t failures = 0, placeholders = 0;
    Image wrong = *ref;
    for (vec4& pixel : wrong.pixels) pixel = vec4(vec3(pixel) * 0.3f, 1.0f);
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const vec4& s = mine->at(x, y);
        const vec4& r = ref->at(x, y);
        bool ok = true;
        for (int c = 0; c < 4; ++c) ok = ok && std::abs(double(s[c]) - double(r[c])) <= color;
        const vec4& uv = ref_uv->at(x, y);
        if (!ok && filter == Filter::Nearest) {
          // Next to a texel edge either texel is right (the "texel" tolerance).
          ok = off_integer(double(uv.x) * texture_width) < texel || off_integer(double(uv.y) * texture_height) < texel;
        }
        if (ok) continue;
        ++failures;
        if (is_placeholder_pixel(s, x, y)) ++placeholders;
        wrong.at(x, y) = vec4(1.0f, 0.0f, 0.0f, 1.0f);
        if (rows.size() < kRowsShown) {
          rows.push_back({"pixel (" + std::to_string(x) + ", " + std::to_string(y) + "), uv " + vec(uv.x, uv.y),
                          vec(r.x, r.y, r.z, r.w), vec(s.x, s.y, s.z, s.w)});
        }
      }
    }
    if (failures == 0) return passed_verdict("Every pixel agrees with the reference image.");
    std::string what = std::to_string(failures) + " of " + std::to_string(width * height) + " pixels differ (" +
                       std::to_string(width) + " x " + std::to_string(height) + ", " + std::to_string(texture_width) +
                       " x " + std::to_string(texture_height) + " texture" +
                       (force_filter ? std::string(", every sampler switched to ") +
                                           (filter == Filter::Nearest ? "nearest" : "linear")
                                     : std::string()) +
                       "). The image uses your interpolate_uv, wrap_index and " +
                       (filter == Filter::Nearest ? "lookup_nearest" : "lookup_bilinear") +
                       "; see the images \"student\", \"reference\", \"difference\" (x 4) and \"wrong\" (red).";
    if (placeholders * 2 > failures) {
      what += " Most of them show the magenta placeholder checker: a function your lookup calls (wrap_index?) is "
              "still a stub.";
    }
    Verdict verdict = failed_verdict(
        failure_message(step, what, rows, failures,
                        "1/64 per channel (rubric \"color\", the filtered RGBA8 bound)" +
                            std::string(filter == Filter::Nearest
                                            ? "; pixels within 1/128 texel of a texel edge accept either texel."
                                            : "."),
                        std::string(step_hint(filter)) + kWrapNote + " The unit tests of this step name the likely mistake."));
    verdict.images["student"] = *mine;
    verdict.images["reference"] = *ref;
    verdict.images["difference"] = difference_image(*mine, *ref, 4.0f);
    verdict.images["wrong"] = wrong;
    return verdict;
  };
  return test;
}

}  // namespace texel::uv_mapping_grading
