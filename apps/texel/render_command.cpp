#include "apps/texel/render_command.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "framework/core/error.hpp"
#include "framework/image/image_io.hpp"
#include "framework/render/renderer.hpp"
#include "framework/scene/scene_loader.hpp"

namespace texel::app {

namespace {

PipelineOptions pipeline_options(const RenderCommandOptions& options) {
  PipelineOptions pipeline;
  pipeline.threads = options.threads;
  for (const std::string& choice : options.lab_choices) apply_lab_choice(pipeline.labs, choice);
  pipeline.derivatives =
      options.derivatives == "quad" ? DerivativeMode::QuadDifferences : DerivativeMode::Analytic;
  if (options.interpolation == "affine") {
    pipeline.interpolation.mode = perspective::InterpolationMode::Affine;
  } else if (options.interpolation == "spans") {
    pipeline.interpolation.mode = perspective::InterpolationMode::AffineSpans;
  }
  pipeline.interpolation.span = options.span;
  return pipeline;
}

std::string default_output_path(const RenderCommandOptions& options) {
  const std::string stem =
      options.scene_path.empty() ? "demo" : std::filesystem::path(options.scene_path).stem().string();
  return (std::filesystem::path("out") / (stem + ".png")).string();
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace

void add_render_command(CLI::App& app, RenderCommandOptions& options) {
  CLI::App* render = app.add_subcommand("render", "Render a scene (or the built-in demo) to a PNG");
  render->add_option("scene", options.scene_path, "Scene file (JSON, docs/scene-format.md); none: the built-in demo");
  render->add_option("-o,--output", options.output_path, "Output PNG (default: out/<scene name>.png)");
  render->add_option("--width", options.width, "Output width in pixels (default: the scene's)")
      ->check(CLI::Range(1, 16384));
  render->add_option("--height", options.height, "Output height in pixels (default: the scene's)")
      ->check(CLI::Range(1, 16384));
  render->add_option("--lab", options.lab_choices, "Which body runs: NAME=student|reference, NAME a lab, a step (L01.1) or all (repeatable)")
      ->type_name("NAME=IMPL");
  render->add_option("--threads", options.threads, "Worker threads (0: all cores)")->check(CLI::Range(0, 1024));
  render->add_option("--repeat", options.repeat, "Render N times and print the median frame time in ms")
      ->check(CLI::Range(1, 100000));
  render->add_flag("--stats", options.stats, "Print the frame statistics as JSON on stdout");
  render->add_option("--derivatives", options.derivatives, "uv derivatives for level of detail")
      ->check(CLI::IsMember({"analytic", "quad"}));
  render->add_option("--interpolation", options.interpolation, "Attribute interpolation (lab 02's knob)")
      ->check(CLI::IsMember({"exact", "affine", "spans"}));
  render->add_option("--span", options.span, "Pixels per span with --interpolation spans")->check(CLI::Range(1, 4096));
}

int run_render_command(const RenderCommandOptions& options) {
  RenderOptions render_options;
  render_options.width = options.width;
  render_options.height = options.height;
  render_options.pipeline = pipeline_options(options);

  const Scene scene = options.scene_path.empty() ? make_demo_scene() : load_scene(options.scene_path);
  const std::string output = options.output_path.empty() ? default_output_path(options) : options.output_path;

  std::vector<double> frame_ms;
  Frame frame;
  for (int i = 0; i < options.repeat; ++i) {
    frame = render_scene(scene, render_options, std::move(frame));
    frame_ms.push_back(frame.stats.milliseconds);
  }

  const std::filesystem::path parent = std::filesystem::path(output).parent_path();
  if (!parent.empty()) {
    std::error_code error;
    std::filesystem::create_directories(parent, error);
    if (error) throw InputError(output + ": cannot create the folder " + parent.string() + ": " + error.message());
  }
  write_png(output, frame.image, scene.color_conversion ? ColorEncoding::Srgb : ColorEncoding::Linear);

  // Machine-readable output goes to stdout; with --stats the human lines go to stderr.
  std::ostream& human = options.stats ? std::cerr : std::cout;
  if (options.stats) std::cout << frame_stats_json(frame.stats, scene, render_options) << "\n";
  if (options.repeat > 1) {
    human << "median frame time: " << median(frame_ms) << " ms over " << options.repeat << " frames\n";
  }
  human << "wrote " << output << "\n";
  return 0;
}

}  // namespace texel::app
