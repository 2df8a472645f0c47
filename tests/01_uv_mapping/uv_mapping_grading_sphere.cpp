// L01.1 sphere_uv: the judge's model of the lecture's parametrization (and of its common wrong
// versions), the per-input float error bound, and the unit and image tests.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "framework/texture/procedural.hpp"
#include "tests/01_uv_mapping/uv_mapping_grading.hpp"
#include "tests/01_uv_mapping/uv_mapping_grading_detail.hpp"

namespace texel::uv_mapping_grading {
namespace {

using namespace detail;
using grading::GradedTest;
using grading::Outputs;
using grading::TestSettings;
using grading::Verdict;

const char* const kStep = "L01.1 sphere_uv";
const char* const kHint =
    "theta = arccos((z - z_c) / R) with the argument clamped to [-1, 1]; phi = atan2(y - y_c, x - x_c), "
    "plus 2 pi when it is negative (so phi is in [0, 2 pi)); u = phi / (2 pi), v = (pi - theta) / pi. At the poles "
    "(x = x_c and y = y_c, also when they are -0) phi is 0, and a point at the center must not give NaN. "
    "See L01.1 in labs/01_uv_mapping/uv_mapping_steps.def.";

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// ---- the model --------------------------------------------------------------------------------

enum class Variant { Correct, VFlipped, AtanShifted, AtanUnshifted, PhiNotShifted, CenterIgnored, UvSwapped };

struct Uv {
  double u, v;
};

Uv model(const SphereCase& c, Variant variant) {
  const bool centered = variant != Variant::CenterIgnored;
  const double x = double(c.point.x) - (centered ? double(c.center.x) : 0.0);
  const double y = double(c.point.y) - (centered ? double(c.center.y) : 0.0);
  const double z = double(c.point.z) - (centered ? double(c.center.z) : 0.0);
  const double r = std::sqrt(x * x + y * y + z * z);
  const double theta = std::acos(r > 0.0 ? std::clamp(z / r, -1.0, 1.0) : 1.0);
  double phi = 0.0;
  if (!(x == 0.0 && y == 0.0)) {
    phi = (variant == Variant::AtanShifted || variant == Variant::AtanUnshifted) ? std::atan(y / x) : std::atan2(y, x);
  }
  if (phi < 0.0 && variant != Variant::AtanUnshifted && variant != Variant::PhiNotShifted) phi += kTwoPi;
  Uv uv{phi / kTwoPi, (kPi - theta) / kPi};
  if (variant == Variant::VFlipped) uv.v = theta / kPi;
  if (variant == Variant::UvSwapped) std::swap(uv.u, uv.v);
  return uv;
}

// How far a float implementation of the contract may be from the exact value for this input.
// The point and center are exact floats; a float implementation first rounds d = p - c (error
// delta, known exactly here), then spends a few roundings of 2^-24 each:
//   u: atan2 moves by at most |error of (dx, dy)| / rho, with rho the distance from the axis;
//   v: cos theta = dz / R is off by at most e = 2 delta / R + 2^-21 (8 ulp for the length and
//      the division); arccos turns that into |d theta| <= e / sin theta, and never more than
//      sqrt(2 e) (arccos(1 - e) = sqrt(2 e) + ...), which is what the poles cost.
// Each bound is doubled for safety, and `floor` (rubric "uv", default 2^-20) is added.
Uv tolerance(const SphereCase& c, double floor) {
  const double dx = double(c.point.x) - double(c.center.x);
  const double dy = double(c.point.y) - double(c.center.y);
  const double dz = double(c.point.z) - double(c.center.z);
  const double rounded = std::max({std::abs(double(c.point.x - c.center.x) - dx),
                                   std::abs(double(c.point.y - c.center.y) - dy),
                                   std::abs(double(c.point.z - c.center.z) - dz)});
  const double delta = rounded + 0x1p-22 * std::max({std::abs(dx), std::abs(dy), std::abs(dz)});
  const double rho = std::hypot(dx, dy);
  const double radius = std::sqrt(dx * dx + dy * dy + dz * dz);
  Uv tol{floor, floor};
  if (rho > 0.0) tol.u += 2.0 * (2.0 * delta / rho) / kTwoPi;
  if (radius > 0.0) {
    const double e = 2.0 * delta / radius + 0x1p-21;
    const double sin_theta = rho / radius;
    const double by_slope = sin_theta > 0.0 ? e / sin_theta : std::numeric_limits<double>::infinity();
    tol.v += 2.0 * std::min(by_slope, std::sqrt(2.0 * e)) / kPi;
  }
  return tol;
}

bool near(double actual, double expected, double tol) { return std::abs(actual - expected) <= tol; }  // NaN: false

// u is discontinuous at the seam: where the exact u is within the tolerance below 1 (y - y_c a
// tiny negative number), phi + 2 pi may round to exactly 2 pi, and an implementation that
// reduces it modulo 2 pi then returns 0. Both sides of the seam count there. (Not the other
// way: at y - y_c = +0 or -0, phi is 0 and u must be 0, not 1.)
bool near_u(double actual, double expected, double tol) {
  return near(actual, expected, tol) || (expected >= 1.0 - tol && near(actual, 0.0, tol));
}

bool at_pole(const SphereCase& c) { return c.point.x - c.center.x == 0.0f && c.point.y - c.center.y == 0.0f; }

// ---- judging a list of inputs (unit and image tests) -------------------------------------------

struct Judgement {
  std::vector<bool> failed;
  std::size_t failures = 0;
  std::vector<Row> rows;
  std::string mistake;
};

std::string describe(const SphereCase& c) {
  return "point " + vec(c.point.x, c.point.y, c.point.z) + ", center " + vec(c.center.x, c.center.y, c.center.z) +
         " — " + c.label;
}

std::string recognize(const std::vector<SphereCase>& cases, const std::vector<double>& student,
                      const std::vector<bool>& failed, double floor) {
  std::vector<std::string> names;
  bool u_failed = false, v_failed = false, center_failed = false, only_poles_u = true;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    if (!failed[k]) continue;
    if (cases[k].any_finite) {
      center_failed = true;
      continue;
    }
    const Uv want = model(cases[k], Variant::Correct);
    const Uv tol = tolerance(cases[k], floor);
    if (!near_u(student[2 * k], want.u, tol.u)) {
      u_failed = true;
      only_poles_u = only_poles_u && at_pole(cases[k]);
    }
    if (!near(student[2 * k + 1], want.v, tol.v)) v_failed = true;
  }
  // A variant explains a component if it matches the student on every (directed) input.
  auto explains = [&](Variant variant, bool u_component) {
    for (std::size_t k = 0; k < cases.size(); ++k) {
      if (cases[k].any_finite) continue;
      const Uv want = model(cases[k], variant);
      const Uv tol = tolerance(cases[k], floor);
      if (u_component ? !near_u(student[2 * k], want.u, tol.u) : !near(student[2 * k + 1], want.v, tol.v)) return false;
    }
    return true;
  };
  if (u_failed && v_failed && explains(Variant::UvSwapped, true) && explains(Variant::UvSwapped, false)) {
    return "u and v swapped: return (u, v) = (phi / 2 pi, (pi - theta) / pi) in that order";
  }
  if (u_failed && v_failed && explains(Variant::CenterIgnored, true) && explains(Variant::CenterIgnored, false)) {
    return "center ignored: the angles are those of the offsets x - x_c, y - y_c, z - z_c from the sphere's "
           "center, and R is the length of that offset";
  }
  if (u_failed) {
    if (explains(Variant::AtanShifted, true)) {
      names.push_back("atan instead of atan2: atan(y / x) only spans (-pi/2, pi/2), so every point with x - x_c < 0 "
                      "lands half a turn away (u off by 0.5); atan2(y, x) looks at the signs of both");
    } else if (explains(Variant::AtanUnshifted, true)) {
      names.push_back("atan instead of atan2 (and phi not shifted into [0, 2 pi)): atan(y / x) only spans "
                      "(-pi/2, pi/2); use atan2(y - y_c, x - x_c) and add 2 pi to negative angles");
    } else if (explains(Variant::PhiNotShifted, true)) {
      names.push_back("phi not shifted into [0, 2 pi): atan2 returns angles in (-pi, pi]; add 2 pi to a negative "
                      "one, or u comes out negative wherever y - y_c < 0");
    } else if (only_poles_u) {
      names.push_back("phi not 0 at the poles: where x = x_c and y = y_c the angle phi is undefined and the "
                      "contract sets it to 0 (note atan2(-0, -0) is -pi and atan2(+0, -0) is pi: test "
                      "x == x_c && y == y_c before calling atan2)");
    }
  }
  if (v_failed && explains(Variant::VFlipped, false)) {
    names.push_back("v flipped: your v is theta / pi; the lecture's v = (pi - theta) / pi is 0 at the south "
                    "pole (-z) and 1 at the north pole (+z)");
  }
  if (center_failed && !u_failed && !v_failed) {
    names.push_back("NaN at the center: a point at the sphere's center has R = 0, so (z - z_c) / R is 0 / 0 = NaN, "
                    "and clamping does not remove a NaN (every comparison with NaN is false); return a finite uv "
                    "there, e.g. test R > 0 first");
  }
  std::string joined;
  for (const std::string& name : names) joined += (joined.empty() ? "" : "; also ") + name;
  return joined;
}

Judgement judge_cases(const std::vector<SphereCase>& cases, const std::vector<double>& student,
                      const std::vector<double>& reference, double floor) {
  Judgement j;
  j.failed.assign(cases.size(), false);
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const double su = student[2 * k], sv = student[2 * k + 1];
    bool ok;
    std::string expected;
    if (cases[k].any_finite) {
      ok = finite(su) && finite(sv) && su >= 0.0 && su <= 1.0 && sv >= 0.0 && sv <= 1.0;
      expected = "any finite uv in [0, 1]² (the reference gives " + vec(reference[2 * k], reference[2 * k + 1]) + ")";
    } else {
      const Uv tol = tolerance(cases[k], floor);
      ok = near_u(su, reference[2 * k], tol.u) && near(sv, reference[2 * k + 1], tol.v);
      expected = vec(reference[2 * k], reference[2 * k + 1]) + " ± " + vec(tol.u, tol.v);
    }
    if (ok) continue;
    j.failed[k] = true;
    ++j.failures;
    if (j.rows.size() < kRowsShown) j.rows.push_back({describe(cases[k]), expected, vec(su, sv)});
  }
  if (j.failures > 0) j.mistake = recognize(cases, student, j.failed, floor);
  return j;
}

const char* const kToleranceNote =
    "per input, the float rounding a direct implementation of the formula may make (it grows near the poles, "
    "where arccos and atan2 are ill-conditioned), plus 2^-20 (rubric tolerance \"uv\").";

std::vector<double> run(LabImpl impl, const std::vector<SphereCase>& cases) {
  const uv_mapping::Functions& lab = uv_mapping::functions(impl);
  std::vector<double> results;
  results.reserve(2 * cases.size());
  for (const SphereCase& c : cases) {
    const vec2 uv = lab.sphere_uv(c.point, c.center);
    results.push_back(uv.x);
    results.push_back(uv.y);
  }
  return results;
}

// ---- the image test's view ----------------------------------------------------------------------

struct ViewCases {
  std::vector<SphereCase> cases;
  std::vector<std::size_t> pixels;  // y * width + x of each case
};

ViewCases view_cases(const SphereView& view) {
  ViewCases out;
  const dvec3 toward = view.toward_viewer / std::sqrt(dot(view.toward_viewer, view.toward_viewer));
  // Screen up is the pole axis (+z) as seen from the viewer, so the north pole is at the top.
  dvec3 up = dvec3(0.0, 0.0, 1.0) - toward * toward.z;
  up /= std::sqrt(dot(up, up));
  const dvec3 right = cross(up, toward);
  const double aspect = double(view.width) / double(view.height);
  const vec3 center(view.center);
  for (int y = 0; y < view.height; ++y) {
    for (int x = 0; x < view.width; ++x) {
      const double sx = ((x + 0.5) / view.width * 2.0 - 1.0) * view.half_height * aspect;
      const double sy = (1.0 - (y + 0.5) / view.height * 2.0) * view.half_height;
      const double q2 = sx * sx + sy * sy;
      if (q2 >= view.radius * view.radius) continue;
      const dvec3 p = view.center + sx * right + sy * up + toward * std::sqrt(view.radius * view.radius - q2);
      out.cases.push_back({vec3(p), center, "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ")"});
      out.pixels.push_back(std::size_t(y) * std::size_t(view.width) + std::size_t(x));
    }
  }
  return out;
}

// The sphere as the student's uv would texture it: a 15 x 8 checker (odd, so the seam shows).
Image textured(const SphereView& view, const ViewCases& vc, const std::vector<double>& uv) {
  static const TextureLevel checker =
      make_checker(15, 8, 15, 8, vec4(0.9f, 0.55f, 0.1f, 1.0f), vec4(0.08f, 0.12f, 0.4f, 1.0f));
  const WrapModes wrap{Wrap::Repeat, Wrap::ClampToEdge, vec4(0.0f)};
  Image image(view.width, view.height, vec4(0.1f, 0.1f, 0.12f, 1.0f));
  for (std::size_t k = 0; k < vc.pixels.size(); ++k) {
    const double u = uv[2 * k], v = uv[2 * k + 1];
    vec4 color(1.0f, 0.0f, 1.0f, 1.0f);  // magenta: not a finite uv
    if (finite(u) && finite(v) && std::abs(u) < 1e6 && std::abs(v) < 1e6) {
      color = uv_mapping::reference::lookup_nearest(checker, vec2(float(u), float(v)), wrap);
    }
    image.pixels[vc.pixels[k]] = color;
  }
  return image;
}

}  // namespace

GradedTest sphere_uv_test(std::string id, std::string title, SphereCases cases) {
  GradedTest test;
  test.id = id;
  test.lab = "uv_mapping";
  test.step = "L01.1";
  test.title = std::move(title);
  test.produce = [id, cases](LabImpl impl, const TestSettings& settings) {
    Outputs outputs;
    outputs.numbers["uv"] = run(impl, cases(mix_seed(settings.seed, id)));
    return outputs;
  };
  test.judge = [id, cases](const Outputs& student, const Outputs& reference, const TestSettings& settings) {
    const std::vector<SphereCase> inputs = cases(mix_seed(settings.seed, id));
    std::string problem;
    const std::vector<double>* ref = find_numbers(reference, "uv", 2 * inputs.size(), problem);
    if (!ref) return unreadable_verdict(kStep, "reference", problem);
    const std::vector<double>* mine = find_numbers(student, "uv", 2 * inputs.size(), problem);
    if (!mine) return unreadable_verdict(kStep, "student", problem);
    const Judgement j = judge_cases(inputs, *mine, *ref, settings.tolerance("uv", 0x1p-20));
    if (j.failures == 0) return passed_verdict(std::to_string(inputs.size()) + " points agree with the reference.");
    return failed_verdict(failure_message(kStep,
                                          std::to_string(j.failures) + " of " + std::to_string(inputs.size()) +
                                              " points get a different uv than the reference.",
                                          j.rows, j.failures, kToleranceNote, kHint),
                          j.mistake);
  };
  return test;
}

GradedTest sphere_uv_image_test(std::string id, std::string title, SphereView view) {
  GradedTest test;
  test.id = std::move(id);
  test.lab = "uv_mapping";
  test.step = "L01.1";
  test.title = std::move(title);
  test.produce = [view](LabImpl impl, const TestSettings&) {
    Outputs outputs;
    outputs.numbers["uv"] = run(impl, view_cases(view).cases);
    return outputs;
  };
  test.judge = [view](const Outputs& student, const Outputs& reference, const TestSettings& settings) {
    const ViewCases vc = view_cases(view);
    std::string problem;
    const std::vector<double>* ref = find_numbers(reference, "uv", 2 * vc.cases.size(), problem);
    if (!ref) return unreadable_verdict(kStep, "reference", problem);
    const std::vector<double>* mine = find_numbers(student, "uv", 2 * vc.cases.size(), problem);
    if (!mine) return unreadable_verdict(kStep, "student", problem);
    const Judgement j = judge_cases(vc.cases, *mine, *ref, settings.tolerance("uv", 0x1p-20));
    if (j.failures == 0) {
      return passed_verdict("All " + std::to_string(vc.cases.size()) + " visible points of the sphere agree.");
    }
    Verdict verdict = failed_verdict(
        failure_message(kStep,
                        std::to_string(j.failures) + " of the " + std::to_string(vc.cases.size()) +
                            " visible points of a sphere (seen from above its +x side, the north pole at the top, "
                            "the seam running down from it) get a different uv. The images show the sphere "
                            "textured with a 15 x 8 checker through your uv and the reference's; \"wrong\" marks "
                            "the pixels in red.",
                        j.rows, j.failures, kToleranceNote, kHint),
        j.mistake);
    verdict.images["student"] = textured(view, vc, *mine);
    verdict.images["reference"] = textured(view, vc, *ref);
    Image wrong = verdict.images["reference"];
    for (vec4& pixel : wrong.pixels) pixel = vec4(vec3(pixel) * 0.3f, 1.0f);
    for (std::size_t k = 0; k < vc.pixels.size(); ++k) {
      if (j.failed[k]) wrong.pixels[vc.pixels[k]] = vec4(1.0f, 0.0f, 0.0f, 1.0f);
    }
    verdict.images["wrong"] = wrong;
    return verdict;
  };
  return test;
}

}  // namespace texel::uv_mapping_grading
