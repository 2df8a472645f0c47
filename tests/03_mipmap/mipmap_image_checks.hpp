#pragma once
// Lab 03's image checks: a pyramid built through Texture2D with the student's downsample, and
// small renders (128 x 96) of seeded scenes like the lab's (labs/03_mipmap/scenes/): the
// per-pixel rho and lambda against the specifications' band, and the filtered colors of
// nearest-level, trilinear and anisotropic mipmapping against the reference.
//
// The scenes are built here from the seed (camera, rotation, texture size), not read from
// files, so produce() depends on nothing but (impl, settings).
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "framework/core/error.hpp"
#include "framework/image/color.hpp"
#include "framework/render/renderer.hpp"
#include "framework/scene/scene_loader.hpp"
#include "framework/texture/procedural.hpp"
#include "tests/03_mipmap/mipmap_unit_checks.hpp"

namespace texel::mipmap::grading_support {

// =============================================================================================
// Reporting a stub that only ran on the renderer's worker threads
// =============================================================================================

// The harness sees a placeholder only on the calling thread, and a render runs its fragments
// on worker threads. So image tests call each step they depend on once more here, the last
// step first: if any is still a stub, the harness names the earliest open one.
inline void touch_steps(LabImpl impl, std::vector<int> steps) {
  const Functions& f = functions(impl);
  std::sort(steps.rbegin(), steps.rend());
  for (int step : steps) {
    switch (step) {
      case 1: (void)f.downsample(TextureLevel(2, 2, vec4(0.5f))); break;
      case 2: (void)f.scale_factor(vec2(2.0f, 0.0f), vec2(0.0f, 1.0f)); break;
      case 3: (void)f.level_of_detail(2.0f, LodOptions{}); break;
      case 4: (void)f.nearest_level(1.0f, 4); break;
      case 5: (void)f.trilinear_levels(1.5f, 4); break;
      case 6: (void)f.anisotropic_footprint(vec2(4.0f, 0.0f), vec2(0.0f, 1.0f), 8.0f); break;
      default: break;
    }
  }
}

// =============================================================================================
// L03.1 the pyramid of a texture, through Texture2D::ensure_pyramid
// =============================================================================================

// A checker with cells that do not divide the size, lightly perturbed: structure a student
// can recognize in the failure images, and values that catch wrong weights.
inline TextureLevel pyramid_base(SeededRandom& random, int width, int height) {
  const int cells_x = random.integer(3, 7), cells_y = random.integer(3, 7);
  const TextureLevel checker = make_checker(width, height, cells_x, cells_y, vec4(0.9f, 0.75f, 0.3f, 1.0f),
                                            vec4(0.15f, 0.25f, 0.6f, 1.0f));
  TextureLevel base(width, height);
  for (std::size_t k = 0; k < base.texels.size(); ++k) {
    const vec4 jitter(random.unit_256(), random.unit_256(), random.unit_256(), 0.0f);
    base.texels[k] = 0.75f * checker.texels[k] + 0.25f * jitter;
    base.texels[k].a = 1.0f;
  }
  return base;
}

inline TextureLevel level_from_outputs(const Image& image) { return level_from_image(image); }

inline grading::GradedTest pyramid_test(std::string id, std::string title,
                                        std::function<TextureLevel(SeededRandom&)> base_of) {
  grading::GradedTest test;
  test.id = std::move(id);
  test.lab = "mipmap";
  test.step = "L03.1";
  test.title = std::move(title);
  test.produce = [base_of](LabImpl impl, const TestSettings& settings) {
    SeededRandom random(settings.seed);
    Texture2D texture("pyramid", base_of(random));
    texture.ensure_pyramid(functions(impl).downsample);
    Outputs out;
    out.numbers["levels"] = {double(texture.level_count())};
    for (int k = 1; k < texture.level_count(); ++k) out.images["level." + std::to_string(k)] = image_from_level(texture.level(k));
    return out;
  };
  test.judge = guarded(test.step, [base_of](const Outputs& student, const Outputs& reference, const TestSettings& settings) {
    SeededRandom random(settings.seed);
    const TextureLevel base = base_of(random);
    // Each level's texels are within ~1e-6 of the exact box average (see downsample_test), and
    // a level inherits its parent's error (a convex combination does not grow it): 1e-5.
    const double tolerance = settings.tolerance("texel", 1e-5);
    std::string problem;
    const std::vector<double>* count = read_numbers(reference, "levels", 1, problem);
    if (!count) return malformed("L03.1", "reference: " + problem);
    const int levels = int((*count)[0]);
    TextureLevel parent = base;
    for (int k = 1; k < levels; ++k) {
      const std::string key = "level." + std::to_string(k);
      const Image* want = read_image(reference, key, child_size(parent.width), child_size(parent.height), problem);
      if (!want) return malformed("L03.1", "reference: " + problem);
      const Image* got = read_image(student, key, want->width, want->height, problem);
      if (!got) return malformed("L03.1", problem);
      // Compare in level orientation (row 0 = v = 0), as the texture stores it.
      const TextureLevel got_level = level_from_image(*got), want_level = level_from_image(*want);
      std::size_t wrong = 0, first = 0, magenta = 0;
      for (std::size_t t = 0; t < want_level.texels.size(); ++t) {
        bool ok = true;
        for (int c = 0; c < 4; ++c) ok = ok && close(got_level.texels[t][c], want_level.texels[t][c], tolerance);
        if (!ok && wrong++ == 0) first = t;
        magenta += got_level.texels[t] == vec4(1.0f, 0.0f, 1.0f, 1.0f) ? 1 : 0;
      }
      if (wrong == 0) {
        parent = want_level;
        continue;
      }
      const int i = int(first % std::size_t(want_level.width)), j = int(first / std::size_t(want_level.width));
      std::ostringstream message;
      message << "**L03.1 downsample**: in the pyramid of a " << size_text(base.width, base.height) << " texture, "
              << (k == 1 ? std::string("") : "levels 1.." + std::to_string(k - 1) + " are right, but ") << "level " << k
              << " (" << size_text(want_level.width, want_level.height) << ", built from the "
              << size_text(parent.width, parent.height) << " level " << k - 1 << ") has " << wrong << " of "
              << want_level.texels.size() << " texels wrong.\n\n"
              << "| input | expected | yours |\n|---|---|---|\n"
              << "| level " << k << ", texel (" << i << ", " << j << ") (row 0 = v = 0) | " << rgba_text(want_level.texels[first])
              << " | " << rgba_text(got_level.texels[first]) << " |\n\n";
      std::string mistake;
      if (magenta == want_level.texels.size()) {
        message << "The whole level is magenta: your downsample returned a level of the wrong size (or with a texels "
                   "vector of the wrong length), and the framework replaced it so it could not be read out of bounds. "
                   "The mipmap.downsample tests show the sizes.\n\n";
        mistake = "wrong child size — the child of a W x H level is max(1, ⌊W/2⌋) x max(1, ⌊H/2⌋), with W·H texels.";
      } else {
        for (const auto& [filter, text] : downsample_mistakes()) {
          if (texels_match(got_level.texels, box_filtered(parent, filter), 1e-4)) {
            mistake = text.first + " — " + text.second;
            break;
          }
        }
      }
      message << "The failure images show your level, the reference's and their difference (x16), enlarged.\n\n**Hint:** "
              << kDownsampleHint;
      Verdict verdict = failed_verdict(message.str(), mistake);
      const int factor = std::max(1, 256 / std::max(want->width, want->height));
      verdict.images["student"] = enlarged(displayable(*got), factor);
      verdict.images["reference"] = enlarged(*want, factor);
      verdict.images["difference"] = enlarged(difference_image(*got, *want, 16.0f), factor);
      return verdict;
    }
    return passed_verdict();
  });
  return test;
}

// =============================================================================================
// Seeded scenes
// =============================================================================================

struct SamplerSpec {
  std::string mip_mode = "linear";
  std::string min_filter = "linear";
  std::string mag_filter = "linear";
  float max_anisotropy = 1.0f;
  float lod_bias = 0.0f;
  float min_lod = -1000.0f;
  float max_lod = 1000.0f;
};

// A small scene like labs/03_mipmap/scenes/ground_*.json: a grazing checkered ground plane,
// with the camera height, the plane's turn and the texture's (non-power-of-two) size from
// the seed, so that the texel derivatives are not axis-aligned.
inline std::string ground_plane_scene(SeededRandom& random, const SamplerSpec& s) {
  const double eye_height = random.uniform(0.6, 1.4);
  const int yaw = random.integer(8, 40) * (random.chance(0.5) ? 1 : -1);
  static const int sizes[][2] = {{200, 120}, {192, 160}, {160, 96}, {120, 200}, {180, 180}};
  const auto& size = sizes[random.integer(0, 4)];
  const int cells_x = size[0] / random.integer(8, 20), cells_y = size[1] / random.integer(8, 20);
  std::ostringstream j;
  j << std::setprecision(9);
  j << R"({"width": 128, "height": 96, "color_conversion": false, "background": [0, 0, 0, 1],)"
    << R"("camera": {"eye": [0, )" << eye_height << R"(, 0], "target": [0, )" << 0.4 * eye_height
    << R"(, -30], "fov_y_degrees": 60, "near": 0.1, "far": 300},)"
    << R"("textures": {"checker": {"procedural": "checker", "size": [)" << size[0] << ", " << size[1]
    << R"(], "cells": [)" << std::max(1, cells_x) << ", " << std::max(1, cells_y)
    << R"(], "color_a": [0.95, 0.8, 0.35, 1], "color_b": [0.1, 0.25, 0.55, 1]}},)"
    << R"("samplers": {"s": {"mag_filter": ")" << s.mag_filter << R"(", "min_filter": ")" << s.min_filter
    << R"(", "mip_mode": ")" << s.mip_mode << R"(", "max_anisotropy": )" << s.max_anisotropy << R"(, "lod_bias": )"
    << s.lod_bias << R"(, "min_lod": )" << s.min_lod << R"(, "max_lod": )" << s.max_lod << "}},"
    << R"("materials": {"ground": {"model": "unlit", "base_texture": {"texture": "checker", "sampler": "s"}, "cull": "none"}},)"
    << R"("objects": [{"name": "ground", "mesh": {"primitive": "plane", "half_size": 100, "uv_scale": 12},)"
    << R"("material": "ground", "transform": {"rotate_degrees": [0, )" << yaw << R"(, 0]}}]})";
  return j.str();
}

// A small scene like labs/03_mipmap/scenes/oblique_quad.json: a checkered quad tilted away
// from the camera, its tilt and turn from the seed.
inline std::string oblique_quad_scene(SeededRandom& random, const SamplerSpec& s) {
  const int tilt = -random.integer(55, 78), turn = random.integer(15, 40) * (random.chance(0.5) ? 1 : -1);
  static const int sizes[][2] = {{256, 256}, {200, 150}, {96, 160}};
  const auto& size = sizes[random.integer(0, 2)];
  std::ostringstream j;
  j << std::setprecision(9);
  j << R"({"width": 128, "height": 96, "color_conversion": false, "background": [0, 0, 0, 1],)"
    << R"("camera": {"eye": [0, 1.8, 3.5], "target": [0, 0, -3.5], "fov_y_degrees": 50, "near": 0.1, "far": 50},)"
    << R"("textures": {"checker": {"procedural": "checker", "size": [)" << size[0] << ", " << size[1]
    << R"(], "cells": 8, "color_a": [0.95, 0.95, 0.95, 1], "color_b": [0.1, 0.2, 0.5, 1]}},)"
    << R"("samplers": {"s": {"mag_filter": ")" << s.mag_filter << R"(", "min_filter": ")" << s.min_filter
    << R"(", "mip_mode": ")" << s.mip_mode << R"(", "max_anisotropy": )" << s.max_anisotropy << R"(, "lod_bias": )"
    << s.lod_bias << R"(, "min_lod": )" << s.min_lod << R"(, "max_lod": )" << s.max_lod << "}},"
    << R"("materials": {"quad": {"model": "unlit", "base_texture": {"texture": "checker", "sampler": "s"}, "cull": "none"}},)"
    << R"("objects": [{"name": "quad", "mesh": {"primitive": "quad", "uv_scale": 4}, "material": "quad",)"
    << R"("transform": {"translate": [0, 0, -4], "rotate_degrees": [)" << tilt << ", " << turn << R"(, 0], "scale": 2.5}}]})";
  return j.str();
}

using SceneMaker = std::function<std::string(SeededRandom&)>;

inline Scene test_scene(const SceneMaker& make, std::uint64_t seed, const std::string& id) {
  SeededRandom random(seed, 7);
  return parse_scene(make(random), "<" + id + " test scene>", ".");
}

// The texture and sampler the scene's only object reads.
struct SceneFacts {
  int texture_width = 1, texture_height = 1;
  int max_level = 0;
  Sampler sampler;
};

inline SceneFacts scene_facts(const Scene& scene) {
  SceneFacts facts;
  const Material& material = scene.materials[std::size_t(scene.objects.at(0).material)];
  const Texture2D& texture = *scene.textures[std::size_t(material.base_texture.texture)];
  facts.texture_width = texture.width();
  facts.texture_height = texture.height();
  facts.max_level = texture.full_level_count() - 1;
  facts.sampler = scene.samplers[std::size_t(material.base_texture.sampler)];
  return facts;
}

inline Image render(const Scene& scene, LabImpl impl, FrameOutput output) {
  RenderOptions options;
  options.pipeline.labs.set_lab("mipmap", impl);
  options.output = output;
  return render_scene(scene, options).image;
}

// =============================================================================================
// Per-pixel level of detail
// =============================================================================================

// A false-color ramp for lambda in report images, the same stops as the slides' figures
// (slides/tools/mipmap_figure_canvas.hpp): blues for magnification, then one hue per whole
// level from cyan at 0 to white at 8. Values are display colors (reports are PNGs written with
// sRGB encoding, so they are decoded here to come out as these colors).
inline vec4 lambda_color(float lambda) {
  if (!std::isfinite(lambda)) return vec4(1.0f, 0.0f, 1.0f, 1.0f);
  vec3 c;
  if (lambda <= 0.0f) {
    c = glm::mix(vec3(0.20f, 0.35f, 0.85f), vec3(0.04f, 0.06f, 0.25f), std::clamp(-lambda / 4.0f, 0.0f, 1.0f));
  } else {
    static const vec3 stops[] = {{0.30f, 0.85f, 0.95f}, {0.15f, 0.75f, 0.55f}, {0.35f, 0.80f, 0.20f},
                                 {0.90f, 0.90f, 0.20f}, {0.98f, 0.60f, 0.15f}, {0.90f, 0.20f, 0.15f},
                                 {0.85f, 0.20f, 0.65f}, {0.55f, 0.25f, 0.80f}, {1.00f, 1.00f, 1.00f}};
    const float t = std::min(lambda, 7.999f);
    const int k = int(t);
    c = glm::mix(stops[k], stops[k + 1], t - float(k));
  }
  return srgb_to_linear(vec4(c, 1.0f));
}

inline Image lambda_image(const Image& lod) {
  Image out(lod.width, lod.height, vec4(0.0f, 0.0f, 0.0f, 1.0f));
  for (std::size_t p = 0; p < lod.pixels.size(); ++p) {
    if (lod.pixels[p].w >= 1.0f || !std::isfinite(lod.pixels[p].w)) out.pixels[p] = lambda_color(lod.pixels[p].y);
  }
  return out;
}

// A pixel's texel-space derivatives (the Derivatives buffer is in uv units per pixel).
inline DerivativePair pixel_derivatives(const vec4& d, const SceneFacts& facts) {
  const vec2 size(float(facts.texture_width), float(facts.texture_height));
  return {vec2(d.x, d.y) * size, vec2(d.z, d.w) * size};
}

struct LodBand {
  double rho_low = 0.0, rho_high = 0.0;
  double lambda_low = 0.0, lambda_high = 0.0;
};

inline LodBand lod_band(const DerivativePair& d, const LodOptions& options) {
  LodBand band;
  const double m_u = std::max(std::abs(double(d.dx.x)), std::abs(double(d.dy.x)));
  const double m_v = std::max(std::abs(double(d.dx.y)), std::abs(double(d.dy.y)));
  band.rho_low = std::max(m_u, m_v);
  band.rho_high = m_u + m_v;
  band.lambda_low = clamp_lod(log2_or_minus_infinity(band.rho_low) + options.bias, options);
  band.lambda_high = clamp_lod(log2_or_minus_infinity(band.rho_high) + options.bias, options);
  return band;
}

inline LodOptions lod_options(const Sampler& s) { return {s.lod_bias, s.min_lod, s.max_lod}; }

// Source of the slack: the Derivatives buffer is exact per pixel, but the sampler multiplies
// it by the texture size in float (one rounding) before rho is taken; 1e-5 relative on rho and
// 1e-4 on lambda are far inside the band's own width.
constexpr double kPixelRhoSlack = 1e-5;
constexpr double kPixelLambdaSlack = 1e-4;

inline bool lambda_in_band(double lambda, const LodBand& band) {
  return std::isfinite(lambda) && lambda >= band.lambda_low - kPixelLambdaSlack && lambda <= band.lambda_high + kPixelLambdaSlack;
}

inline std::string pixel_text(int x, int y) { return "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ")"; }

// The wrong scale factors and levels of detail a pixel's (rho, lambda) can reveal, given the
// pixel's texel derivatives: for the per-pixel judges.
inline std::vector<Variant> pixel_lod_variants(std::function<DerivativePair(std::size_t)> d_at,
                                               std::function<double(std::size_t)> rho_at,
                                               std::function<double(std::size_t)> lambda_at, const LodOptions& options) {
  return {
      {"only d/dx used", "rho was the length of d/dx alone; it is the longer of d/dx and d/dy (on a receding surface "
                         "d/dy is the long one).",
       [=](std::size_t k) { return close(rho_at(k), length_d(d_at(k).dx), 0.0, 1e-4); }},
      {"min instead of max", "rho was the shorter derivative; it is the longer one.",
       [=](std::size_t k) { return close(rho_at(k), std::min(length_d(d_at(k).dx), length_d(d_at(k).dy)), 0.0, 1e-4); }},
      {"squared lengths", "rho was x² + y² without the square root.",
       [=](std::size_t k) {
         const double a = length_d(d_at(k).dx), b = length_d(d_at(k).dy);
         return close(rho_at(k), std::max(a * a, b * b), 0.0, 1e-4);
       }},
      {"no log2", "lambda was rho itself; it is log₂ rho (+ bias, clamped).",
       [=](std::size_t k) { return close(lambda_at(k), clamp_lod(rho_at(k) + options.bias, options), 1e-3, 1e-4); }},
      {"natural logarithm", "lambda used ln rho; it is log₂ rho.",
       [=](std::size_t k) {
         return rho_at(k) > 0 && close(lambda_at(k), clamp_lod(std::log(rho_at(k)) + options.bias, options), 1e-3);
       }},
  };
}

// L03.3 (with L03.2): rho and lambda at every pixel of a scene rendered without mipmapping
// (so no pyramid and no level choice), against the specifications' band.
inline grading::GradedTest lod_band_test(std::string id, std::string title, SceneMaker make) {
  grading::GradedTest test;
  test.id = id;
  test.lab = "mipmap";
  test.step = "L03.3";
  test.title = std::move(title);
  test.produce = [make, id](LabImpl impl, const TestSettings& settings) {
    const Scene scene = test_scene(make, settings.seed, id);
    Outputs out;
    out.images["lod"] = render(scene, impl, FrameOutput::Lod);
    // Both sides record the same names (the graders compare the shapes); the judge reads the
    // reference's derivatives.
    out.images["derivatives"] = render(scene, impl, FrameOutput::Derivatives);
    touch_steps(impl, {2, 3});
    return out;
  };
  test.judge = guarded(test.step, [make, id](const Outputs& student, const Outputs& reference, const TestSettings& settings) {
    const Scene scene = test_scene(make, settings.seed, id);
    const SceneFacts facts = scene_facts(scene);
    const LodOptions options = lod_options(facts.sampler);
    const int w = scene.width, h = scene.height;
    std::string problem;
    const Image* ref_lod = read_image(reference, "lod", w, h, problem);
    const Image* derivatives = ref_lod ? read_image(reference, "derivatives", w, h, problem) : nullptr;
    if (!derivatives) return malformed("L03.3", "reference: " + problem);
    const Image* lod = read_image(student, "lod", w, h, problem);
    if (!lod) return malformed("L03.3", problem);
    Report report("L03.3", "level_of_detail (with L03.2 scale_factor)", /*spread=*/true);
    std::size_t covered = 0;
    std::vector<std::size_t> pixels;  // of the failing cases, for the mistake search
    std::vector<std::size_t> rho_failures, lambda_failures;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const std::size_t p = std::size_t(y) * std::size_t(w) + std::size_t(x);
        if (!(ref_lod->pixels[p].w >= 1.0f)) continue;  // no surface here
        ++covered;
        const DerivativePair d = pixel_derivatives(derivatives->pixels[p], facts);
        const LodBand band = lod_band(d, options);
        const double rho = lod->pixels[p].x, lambda = lod->pixels[p].y;
        const bool rho_ok = std::isfinite(rho) && rho >= band.rho_low * (1.0 - kPixelRhoSlack) &&
                            rho <= band.rho_high * (1.0 + kPixelRhoSlack);
        // lambda must follow the student's own rho (so a wrong rho is not counted twice) and
        // lie in the band.
        const bool lambda_ok = lambda_in_band(lambda, band) &&
                               (!rho_ok || close(lambda, clamp_lod(log2_or_minus_infinity(rho) + options.bias, options),
                                                 kPixelLambdaSlack));
        if (rho_ok && lambda_ok) continue;
        (rho_ok ? lambda_failures : rho_failures).push_back(pixels.size());
        pixels.push_back(p);
        report.fail(pixels.size() - 1,
                    {pixel_text(x, y) + ", " + derivative_text(d),
                     "rho in [" + num(band.rho_low) + ", " + num(band.rho_high) + "], lambda in [" + num(band.lambda_low) +
                         ", " + num(band.lambda_high) + "]",
                     "rho = " + num(rho) + ", lambda = " + num(lambda)});
      }
    }
    if (covered == 0) return malformed("L03.3", "the test scene covers no pixel");
    if (report.passed()) return passed_verdict();

    // The likely mistake, from the failing pixels' rho and lambda.
    const std::vector<Variant> variants = pixel_lod_variants(
        [&](std::size_t k) { return pixel_derivatives(derivatives->pixels[pixels[k]], facts); },
        [&](std::size_t k) { return double(lod->pixels[pixels[k]].x); },
        [&](std::size_t k) { return double(lod->pixels[pixels[k]].y); }, options);
    std::vector<std::size_t> all(pixels.size());
    for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
    const std::string hint = std::string(kScaleFactorHint) + "\n\n" + kLodHint;
    Verdict verdict = failed_verdict(
        report.message(covered, "covered pixels", hint) + "\n\n(" + std::to_string(rho_failures.size()) +
            " pixels with rho outside the band, " + std::to_string(lambda_failures.size()) +
            " with lambda wrong for their rho.) The failure images show lambda in false color, yours and the "
            "reference's, and their difference (white: a level or more).",
        likely_mistake(all, variants));
    verdict.images["student_lambda"] = enlarged(lambda_image(*lod), 2);
    verdict.images["reference_lambda"] = enlarged(lambda_image(*ref_lod), 2);
    // |lambda - reference lambda|, white at a difference of one level or more.
    Image difference(w, h, vec4(0.0f, 0.0f, 0.0f, 1.0f));
    for (std::size_t p = 0; p < difference.pixels.size(); ++p) {
      const float d = std::abs(lod->pixels[p].y - ref_lod->pixels[p].y);
      difference.pixels[p] = vec4(vec3(std::isfinite(d) ? std::min(d, 1.0f) : 1.0f), 1.0f);
    }
    verdict.images["difference_lambda"] = enlarged(difference, 2);
    return verdict;
  });
  return test;
}

// =============================================================================================
// Filtered colors: nearest-level (L03.4), trilinear (L03.5), anisotropic (L03.6)
// =============================================================================================

enum class MipFilterKind { NearestLevel, Trilinear, Anisotropic };

struct FilteredImageSpec {
  std::string step;  // "L03.4", ...
  MipFilterKind kind = MipFilterKind::Trilinear;
  std::vector<int> steps_used;  // the lab steps the render runs
};

inline grading::GradedTest filtered_image_test(std::string id, std::string title, FilteredImageSpec spec, SceneMaker make) {
  grading::GradedTest test;
  test.id = id;
  test.lab = "mipmap";
  test.step = spec.step;
  test.title = std::move(title);
  test.produce = [make, id, spec](LabImpl impl, const TestSettings& settings) {
    Outputs out;
    {
      const Scene scene = test_scene(make, settings.seed, id);  // a fresh pyramid for each side
      out.images["color"] = render(scene, impl, FrameOutput::Color);
      out.images["lod"] = render(scene, impl, FrameOutput::Lod);
      out.images["derivatives"] = render(scene, impl, FrameOutput::Derivatives);  // same names on both sides
    }
    touch_steps(impl, spec.steps_used);
    return out;
  };
  test.judge = guarded(test.step, [make, id, spec](const Outputs& student, const Outputs& reference, const TestSettings& settings) {
    const Scene scene = test_scene(make, settings.seed, id);
    const SceneFacts facts = scene_facts(scene);
    const LodOptions options = lod_options(facts.sampler);
    const int w = scene.width, h = scene.height;
    std::string problem;
    const Image* ref_color = read_image(reference, "color", w, h, problem);
    const Image* ref_lod = ref_color ? read_image(reference, "lod", w, h, problem) : nullptr;
    const Image* derivatives = ref_lod ? read_image(reference, "derivatives", w, h, problem) : nullptr;
    if (!derivatives) return malformed(spec.step, "reference: " + problem);
    const Image* color = read_image(student, "color", w, h, problem);
    const Image* lod = color ? read_image(student, "lod", w, h, problem) : nullptr;
    if (!lod) return malformed(spec.step, problem);

    // 1/64 per channel, the bound the OpenGL/Vulkan conformance tests allow for a filtered
    // RGBA8 color (docs/conventions.md, "Textures").
    const double color_tolerance = settings.tolerance("color", 1.0 / 64.0);
    // Pixels whose lambda lies within rounding of a level boundary (k + 1/2 for nearest, 0
    // for the magnification switch) may pick the other level; at 128 x 96 that is a few
    // pixels at most. 0.2% of the covered pixels allows for them.
    const double allowed_fraction = settings.tolerance("bad_pixels", 0.002);
    const bool anisotropic = spec.kind == MipFilterKind::Anisotropic;

    std::size_t covered = 0, excused = 0;
    std::vector<std::size_t> bad;  // pixel indices
    std::size_t lambda_wrong = 0, rho_wrong = 0, level_wrong = 0, probes_wrong = 0, texel_wrong = 0;
    for (std::size_t p = 0; p < ref_lod->pixels.size(); ++p) {
      if (!(ref_lod->pixels[p].w >= 1.0f)) continue;
      ++covered;
      const vec4 s = color->pixels[p], r = ref_color->pixels[p];
      bool ok = true;
      for (int c = 0; c < 3; ++c) ok = ok && close(s[c], r[c], color_tolerance);
      if (ok) continue;
      const vec4 sl = lod->pixels[p], rl = ref_lod->pixels[p];
      if (!close(sl.y, rl.y, kPixelLambdaSlack)) {
        // A different lambda: fine if it is the student's in-band rho choice (isotropic only:
        // the anisotropic footprint's rho has no such freedom).
        const LodBand band = lod_band(pixel_derivatives(derivatives->pixels[p], facts), options);
        if (!anisotropic && lambda_in_band(sl.y, band) && sl.w == rl.w) {
          ++excused;
          continue;
        }
        ++lambda_wrong;
        rho_wrong += close(sl.x, rl.x, 0.0, 1e-5) ? 0 : 1;
      } else if (sl.w != rl.w) {
        ++probes_wrong;
      } else if (!close(sl.z, rl.z, 1e-5)) {
        ++level_wrong;
      } else {
        ++texel_wrong;
      }
      bad.push_back(p);
    }
    if (covered == 0) return malformed(spec.step, "the test scene covers no pixel");
    if (double(bad.size()) <= allowed_fraction * double(covered)) return passed_verdict();

    std::ostringstream message;
    const char* what = spec.kind == MipFilterKind::NearestLevel ? "nearest-level mipmapping"
                       : spec.kind == MipFilterKind::Trilinear  ? "trilinear mipmapping"
                                                                : "anisotropic mipmapping";
    message << "**" << spec.step << "**: the " << w << " x " << h << " render (" << what << ", a "
            << size_text(facts.texture_width, facts.texture_height) << " checker, levels 0.." << facts.max_level
            << ") differs from the reference by more than " << num(color_tolerance) << " at " << bad.size() << " of "
            << covered << " covered pixels (at most " << std::size_t(allowed_fraction * double(covered))
            << " allowed).\n\n| input | expected (reference) | yours |\n|---|---|---|\n";
    // Up to five of the failing pixels, spread over the image rather than the first row.
    const std::size_t shown = std::min<std::size_t>(bad.size(), 5);
    for (std::size_t n = 0; n < shown; ++n) {
      const std::size_t p = bad[n * bad.size() / shown];
      const vec4 sl = lod->pixels[p], rl = ref_lod->pixels[p];
      auto describe = [&](const vec4& c, const vec4& l) {
        std::string text = "color " + rgba_text(c) + ", rho " + num(l.x) + ", lambda " + num(l.y) + ", level " + num(l.z);
        if (anisotropic) text += ", probes " + num(l.w);
        return text;
      };
      message << "| " << pixel_text(int(p % std::size_t(w)), int(p / std::size_t(w))) << " | "
              << describe(ref_color->pixels[p], rl) << " | " << describe(color->pixels[p], sl) << " |\n";
    }
    message << "\nWhere the difference comes from: " << lambda_wrong << " pixels have another lambda (steps "
            << (anisotropic ? "L03.6, L03.3" : "L03.2, L03.3") << "), " << probes_wrong << " another probe count (L03.6), " << level_wrong
            << " another level or blend for the same lambda ("
            << (spec.kind == MipFilterKind::NearestLevel ? "L03.4" : "L03.5") << "), " << texel_wrong
            << " the same levels but other texels (the pyramid, L03.1)";
    if (excused > 0) message << "; " << excused << " more differ only through your in-band choice of rho and are not counted";
    message << ". The failure images show your render, the reference's and their difference (x4).\n\n**Hint:** ";
    if (level_wrong >= std::max({lambda_wrong, probes_wrong, texel_wrong})) {
      message << (spec.kind == MipFilterKind::NearestLevel ? kNearestHint : kTrilinearHint);
    } else if (probes_wrong + lambda_wrong >= texel_wrong && anisotropic) {
      message << kFootprintHint;
    } else if (lambda_wrong >= texel_wrong) {
      message << (rho_wrong * 2 >= lambda_wrong ? std::string(kScaleFactorHint) + "\n\n" + kLodHint : std::string(kLodHint));
    } else {
      message << kDownsampleHint;
    }

    // The likely mistake, from the Lod buffer of the failing pixels.
    auto level_of = [&](std::size_t k) { return double(lod->pixels[bad[k]].z); };
    auto lambda_of = [&](std::size_t k) { return double(lod->pixels[bad[k]].y); };
    // A variant explains a pixel only where the student's level differs from the reference's.
    auto level_differs = [&](std::size_t k) { return !close(lod->pixels[bad[k]].z, ref_lod->pixels[bad[k]].z, 1e-5); };
    auto level_is = [&](std::function<double(double lambda)> variant) {
      return [&, variant](std::size_t k) {
        return level_differs(k) && lambda_of(k) > 0.0 && close(level_of(k), variant(lambda_of(k)), 1e-4);
      };
    };
    const int max_level = facts.max_level;
    std::vector<Variant> variants;
    if (spec.kind == MipFilterKind::NearestLevel) {
      variants = {
          {"floor instead of nearest", "the level was ⌊λ⌋; nearest-level mipmapping uses ⌈λ + ½⌉ − 1.",
           level_is([=](double l) { return clamp_level(std::floor(l), max_level); })},
          {"exact halves round up", "the level was round(λ); exact halves go down: ⌈λ + ½⌉ − 1.",
           level_is([=](double l) { return clamp_level(std::floor(l + 0.5), max_level); })},
          {"ceil instead of nearest", "the level was ⌈λ⌉; use ⌈λ + ½⌉ − 1.",
           level_is([=](double l) { return clamp_level(std::ceil(l), max_level); })},
      };
    } else {
      variants = {
          {"trilinear weight inverted", "the blend weight went to the wrong level: λ − ⌊λ⌋ is the share of the upper level.",
           level_is([=](double l) {
             if (l >= max_level) return double(max_level);
             const double lower = std::floor(l);
             return lower + (1.0 - (l - lower));
           })},
          {"no blend between levels", "only ⌊λ⌋ was read: trilinear filtering blends ⌊λ⌋ and ⌊λ⌋ + 1.",
           level_is([=](double l) { return clamp_level(std::floor(l), max_level); })},
      };
    }
    if (!anisotropic) {
      // A lambda that is not the reference's, and not in the band either: the scale factor or
      // the level of detail (where the student's rho differs from the reference's).
      auto lambda_differs = [&](std::size_t k) { return !close(lod->pixels[bad[k]].y, ref_lod->pixels[bad[k]].y, kPixelLambdaSlack); };
      for (Variant& v : pixel_lod_variants(
               [&](std::size_t k) { return pixel_derivatives(derivatives->pixels[bad[k]], facts); },
               [&](std::size_t k) { return double(lod->pixels[bad[k]].x); }, [&](std::size_t k) { return lambda_of(k); },
               options)) {
        auto matches = v.matches;
        v.matches = [=](std::size_t k) { return lambda_differs(k) && matches(k); };
        variants.push_back(std::move(v));
      }
    }
    if (anisotropic) {
      auto facts_at = [&](std::size_t k) {
        const DerivativePair d = pixel_derivatives(derivatives->pixels[bad[k]], facts);
        return footprint_facts({d.dx, d.dy, facts.sampler.max_anisotropy});
      };
      variants.insert(variants.begin(), {
          {"probe count not clamped", "more probes than max_anisotropy were taken; N = min(⌈P_max / P_min⌉, max_anisotropy).",
           [&](std::size_t k) { return lod->pixels[bad[k]].w > float(probe_limit(facts.sampler.max_anisotropy)); }},
          {"rho not divided by N", "each probe's rho was P_max (the whole footprint) instead of P_max / N.",
           // facts_at by copy: this block ends before likely_mistake calls the closure.
           [&, facts_at](std::size_t k) {
             return !close(lod->pixels[bad[k]].x, ref_lod->pixels[bad[k]].x, 0.0, 1e-4) &&
                    close(lod->pixels[bad[k]].x, facts_at(k).p_max, 0.0, 1e-4);
           }},
      });
    }
    std::vector<std::size_t> all(bad.size());
    for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
    Verdict verdict = failed_verdict(message.str(), likely_mistake(all, variants));
    verdict.images["student"] = enlarged(displayable(*color), 2);
    verdict.images["reference"] = enlarged(*ref_color, 2);
    verdict.images["difference"] = enlarged(difference_image(*color, *ref_color, 4.0f), 2);
    return verdict;
  });
  return test;
}

}  // namespace texel::mipmap::grading_support
