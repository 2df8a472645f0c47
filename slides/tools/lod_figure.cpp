// mipmap_lod_figure: lambda (or the mip level, or the anisotropic probe count) of a scene as
// false color, with a legend. Renders the scene with RenderOptions::output = FrameOutput::Lod,
// which gives (rho, lambda, level, probes) per pixel of each object's base texture, and maps
// one of them through a ramp. Lab 03's "lambda as false color" figure, and the way to see
// steps L03.2 and L03.3 before any level is chosen (use a scene whose sampler has
// "mip_mode": "none": then only scale_factor and level_of_detail run).
//
//   mipmap_lod_figure SCENE.json -o OUT.png [--lab mipmap=student] [--quantity lambda|level|probes]
//                     [--width W] [--height H] [--min L] [--max L] [--no-contours]
// Lambda is drawn with dark contour lines where floor(lambda) changes (the level boundaries).
#include <cmath>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "framework/core/error.hpp"
#include "framework/image/image_io.hpp"
#include "framework/labs/placeholder.hpp"
#include "framework/render/renderer.hpp"
#include "framework/scene/scene_loader.hpp"
#include "slides/tools/mipmap_figure_canvas.hpp"

namespace {

using namespace texel;
using figures::Canvas;

// The value a pixel shows, and whether the pixel has a surface (probes >= 1 there).
float quantity_of(const vec4& lod, const std::string& quantity) {
  if (quantity == "level") return lod.z;
  if (quantity == "probes") return lod.w;
  return lod.y;
}

// Probe counts 1, 2, 4, 8, 16 take the ramp's colors of 0+, 2, 4, 6, 8; levels start at 0+ (a
// level is never "magnified").
vec4 color_of(float value, const std::string& quantity, float low) {
  if (quantity == "probes") return figures::lambda_color(std::max(2.0f * std::log2(std::max(value, 1.0f)), 1e-6f));
  if (quantity == "level") return figures::lambda_color(std::max(value, 1e-6f));
  return figures::lambda_color(value, low);
}

// The legend: a bar of the ramp over [low, high] with labelled ticks (for probes, a log2 axis
// with ticks at 1, 2, 4, 8, 16).
void draw_legend(Canvas& canvas, int top, float low, float high, const std::string& quantity) {
  const bool probes = quantity == "probes";
  const float axis_low = probes ? 0.0f : low, axis_high = probes ? 4.0f : high;
  const int margin = 16, bar_height = 14;
  const int width = canvas.image.width - 2 * margin;
  for (int i = 0; i < width; ++i) {
    const float t = axis_low + (axis_high - axis_low) * (float(i) + 0.5f) / float(width);
    canvas.fill(margin + i, top, 1, bar_height, color_of(probes ? std::exp2(t) : t, quantity, low));
  }
  const float step = probes ? 1.0f : std::max(1.0f, std::round((axis_high - axis_low) / 12.0f));
  for (float t = std::ceil(axis_low / step) * step; t <= axis_high + 1e-4f; t += step) {
    const int x = margin + int(std::round((t - axis_low) / (axis_high - axis_low) * float(width)));
    canvas.fill(x, top - 3, 1, bar_height + 6, figures::kInk);
    const std::string label = figures::number_text(probes ? std::exp2(t) : t);
    canvas.text(std::clamp(x - Canvas::text_width(label) / 2, 2, canvas.image.width - Canvas::text_width(label) - 2),
                top + bar_height + 6, label, figures::kInk);
  }
  if (quantity == "lambda") canvas.text(margin, top - 16, "L", figures::kInk);  // the lambda glyph
}

// Darkens the pixels where floor(lambda) changes from the neighbour on the left or above: the
// level boundaries as contour lines.
void draw_contours(Canvas& canvas, const Image& lod) {
  auto level_at = [&](int x, int y) { return std::floor(lod.at(x, y).y); };
  for (int y = 1; y < lod.height; ++y) {
    for (int x = 1; x < lod.width; ++x) {
      if (!(lod.at(x, y).w >= 1.0f && lod.at(x - 1, y).w >= 1.0f && lod.at(x, y - 1).w >= 1.0f)) continue;
      if (level_at(x, y) != level_at(x - 1, y) || level_at(x, y) != level_at(x, y - 1)) {
        vec4& c = canvas.image.at(x, y);
        c = vec4(vec3(c) * 0.55f, 1.0f);
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Lab 03 figure: lambda, the mip level or the probe count of a scene as false color"};
  std::string scene_path, output = "out/lambda.png", quantity = "lambda";
  std::vector<std::string> lab_choices;
  int width = 0, height = 0;
  float low = -3.0f, high = 8.0f;
  bool contours = true;
  app.add_option("scene", scene_path, "Scene file (JSON)")->required();
  app.add_option("-o,--output", output, "Output PNG");
  app.add_option("--lab", lab_choices, "Which body a lab runs: NAME=student|reference (repeatable)");
  app.add_option("--quantity", quantity, "What to show")->check(CLI::IsMember({"lambda", "level", "probes"}));
  app.add_option("--width", width, "Render width (default: the scene's)")->check(CLI::Range(1, 8192));
  app.add_option("--height", height, "Render height (default: the scene's)")->check(CLI::Range(1, 8192));
  app.add_option("--min", low, "Lowest value of the legend");
  app.add_option("--max", high, "Highest value of the legend");
  app.add_flag("!--no-contours", contours, "No contour lines at whole lambdas");
  CLI11_PARSE(app, argc, argv);
  if (quantity == "level") low = 0.0f;
  if (!(high > low)) {
    std::cerr << "mipmap_lod_figure: --max must exceed --min\n";
    return 1;
  }

  try {
    RenderOptions options;
    options.width = width;
    options.height = height;
    options.output = FrameOutput::Lod;
    for (const std::string& choice : lab_choices) apply_lab_choice(options.pipeline.labs, choice);
    const Scene scene = load_scene(scene_path);
    const Image lod = render_scene(scene, options).image;

    const int legend_height = 56;
    Canvas canvas(lod.width, lod.height + legend_height, figures::kPaper);
    std::size_t placeholder_pixels = 0;
    for (int y = 0; y < lod.height; ++y) {
      for (int x = 0; x < lod.width; ++x) {
        const vec4& p = lod.at(x, y);
        // An unfinished step paints its fragments with the magenta checker, whatever the output.
        const vec4 placeholder = placeholder_is_magenta(x, y) ? vec4(1.0f, 0.0f, 1.0f, 1.0f) : vec4(0.0f, 0.0f, 0.0f, 1.0f);
        if (p == placeholder) {
          canvas.image.at(x, y) = placeholder;
          ++placeholder_pixels;
        } else {
          canvas.image.at(x, y) = p.w >= 1.0f ? color_of(quantity_of(p, quantity), quantity, low) : figures::kNoSurface;
        }
      }
    }
    if (quantity == "lambda" && contours) draw_contours(canvas, lod);
    draw_legend(canvas, lod.height + 20, low, high, quantity);

    const std::filesystem::path parent = std::filesystem::path(output).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    write_png(output, canvas.image, ColorEncoding::Linear);  // the canvas already holds display colors
    std::cout << "wrote " << output << "\n";
    if (placeholder_pixels > 0) {
      std::cout << placeholder_pixels << " pixels show the magenta checker: a step they need is still a stub\n";
    }
    return 0;
  } catch (const InputError& error) {
    std::cerr << "mipmap_lod_figure: " << error.what() << "\n";
    return 1;
  }
}
