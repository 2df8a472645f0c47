#include "apps/texel/bench_command.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "apps/texel/bench_chart.hpp"
#include "apps/texel/bench_gl.hpp"
#include "apps/texel/bench_measure.hpp"
#include "apps/texel/bench_progress.hpp"
#include "apps/texel/bench_report.hpp"
#include "apps/texel/bench_variants.hpp"
#include "framework/core/error.hpp"
#include "framework/scene/scene_loader.hpp"
#include "texel_build_paths.hpp"  // this build tree's paths (cmake/build_paths.cmake)

namespace texel::app {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kBenchScenes = {"scenes/bench/ground_plane.json", "scenes/sphere_checker.json"};
// The cross-check adds the wrap modes and a scene with shadows (the depth compare).
const std::vector<std::string> kGlScenes = {"scenes/bench/ground_plane.json", "scenes/sphere_checker.json",
                                            "scenes/wrap_modes.json", "scenes/lit_shadow.json"};

// A default scene path relative to the working folder, else to the source tree.
std::string resolve_default(const std::string& path) {
  if (fs::exists(path)) return path;
#ifdef TEXEL_BENCH_SOURCE_DIR
  const fs::path in_source = fs::path(TEXEL_BENCH_SOURCE_DIR) / path;
  if (fs::exists(in_source)) return in_source.string();
#endif
  return path;  // load_scene names it in its error
}

std::string lab_truth_line(const std::string& lab, const GroundTruth& truth) {
  if (lab == "perspective") {
    return truth.description +
           "; uv error: against the perspective-correct uv (closed form: u/w, v/w and 1/w are affine in screen "
           "space), in texels of the base texture";
  }
  return truth.description;
}

std::string scene_stem(const std::string& path) { return fs::path(path).stem().string(); }

}  // namespace

void add_bench_command(CLI::App& app, BenchCommandOptions& options) {
  CLI::App* bench = app.add_subcommand("bench", "Time against error for each lab's variants (docs/bench.md)");
  bench->add_option("--lab", options.labs, "Bench only this lab; NAME=student benches the student's bodies (repeatable)")
      ->type_name("NAME[=IMPL]");
  bench->add_option("--scene", options.scenes,
                    "Scene file (repeatable; default: scenes/bench/ground_plane.json and scenes/sphere_checker.json)");
  bench->add_option("--out", options.out_dir, "Folder for bench.csv, bench.json and the SVG charts")
      ->capture_default_str();
  bench->add_option("--repeat", options.repeat, "Timed frames per variant, after one warm-up (default 7; 3 with --quick)")
      ->check(CLI::Range(1, 100000));
  bench->add_option("--size", options.size,
                    "Output size WxH for every scene (default: the scene's, scaled to 320 wide; --vs-gl: the scene's)");
  bench->add_option("--threads", options.threads, "Worker threads, also llvmpipe's with --vs-gl (0: all cores)")
      ->check(CLI::Range(0, 1024));
  bench->add_flag("--quick", options.quick, "Small images (128 wide) and 3 repeats: a fast check of the instrument");
  bench->add_flag("--vs-gl", options.vs_gl, "Cross-check with OpenGL (EGL, llvmpipe): time ratio and image difference");
  bench->add_flag("--gl-per-pixel-lod", options.gl_per_pixel_lod,
                  "With --vs-gl: llvmpipe computes the level of detail per pixel (default: per 2x2 quad, as GL does)");
  bench->add_option("--chart-metric", options.chart_metric, "Error on the chart and the Pareto front")
      ->check(CLI::IsMember({"flip", "rmse"}))
      ->capture_default_str();
  bench->add_flag("!--no-progress", options.progress, "No progress display on stderr");
}

std::vector<BenchLab> selected_labs(const BenchCommandOptions& options, LabSelection& selection) {
  std::vector<std::string> wanted;
  for (const std::string& choice : options.labs) {
    const auto equals = choice.find('=');
    const std::string name = choice.substr(0, equals);
    if (equals != std::string::npos) apply_lab_choice(selection, choice);  // throws on a bad name or impl
    if (name == "all" && equals != std::string::npos) continue;            // every lab, with that body
    const auto& names = lab_names();
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      throw InputError("--lab " + choice + ": unknown lab '" + name + "' (labs: " + known + ")");
    }
    if (bench_variants(name).empty()) throw InputError("--lab " + choice + ": lab '" + name + "' has no bench variants");
    wanted.push_back(name);
  }
  std::vector<BenchLab> labs;
  for (const std::string& name : lab_names()) {
    if (bench_variants(name).empty()) continue;
    if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), name) == wanted.end()) continue;
    labs.push_back({name, selection.lab(name)});
  }
  return labs;
}

std::vector<std::string> bench_scene_paths(const BenchCommandOptions& options, bool vs_gl) {
  if (!options.scenes.empty()) return options.scenes;
  std::vector<std::string> paths;
  for (const std::string& path : vs_gl ? kGlScenes : kBenchScenes) paths.push_back(resolve_default(path));
  return paths;
}

ivec2 bench_size(const BenchCommandOptions& options, const Scene& scene, bool vs_gl) {
  if (!options.size.empty()) {
    const auto x = options.size.find('x');
    int w = 0, h = 0;
    bool ok = x != std::string::npos && x > 0 && x + 1 < options.size.size();
    if (ok) {
      try {
        std::size_t used_w = 0, used_h = 0;
        w = std::stoi(options.size.substr(0, x), &used_w);
        h = std::stoi(options.size.substr(x + 1), &used_h);
        ok = used_w == x && used_h == options.size.size() - x - 1;
      } catch (const std::exception&) {
        ok = false;
      }
    }
    if (!ok || w < 1 || h < 1 || w > 16384 || h > 16384) {
      throw InputError("--size " + options.size + ": expected WxH with 1..16384 each, e.g. 320x180");
    }
    return ivec2(w, h);
  }
  if (vs_gl) return ivec2(scene.width, scene.height);
  const int width = options.quick ? 128 : 320;
  const int height = std::max(1, int(std::lround(double(scene.height) * width / scene.width)));
  return ivec2(width, height);
}

int bench_repeat(const BenchCommandOptions& options) {
  if (options.repeat > 0) return options.repeat;
  return options.quick ? 3 : 7;
}

void write_text_file(const std::string& path, const std::string& text) {
  const fs::path parent = fs::path(path).parent_path();
  std::error_code error;
  if (!parent.empty()) fs::create_directories(parent, error);
  if (error) throw InputError(path + ": cannot create the folder " + parent.string() + ": " + error.message());
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw InputError(path + ": cannot write the file");
}

int run_bench_command(const BenchCommandOptions& options) {
  if (options.vs_gl) return run_vs_gl(options);

  LabSelection selection;
  const std::vector<BenchLab> labs = selected_labs(options, selection);
  const std::vector<std::string> paths = bench_scene_paths(options, false);
  const int repeat = bench_repeat(options);
  PipelineOptions pipeline;
  pipeline.threads = options.threads;
  pipeline.labs = selection;

  BenchReport report;
  report.threads = options.threads;
  report.hardware_threads = int(std::thread::hardware_concurrency());
  report.repeat = repeat;
  report.chart_metric = options.chart_metric == "rmse" ? ChartMetric::Rmse : ChartMetric::Flip;

  int steps = 0;
  for (const BenchLab& lab : labs) steps += int(bench_variants(lab.name).size()) + (lab.name == "perspective" ? 1 : 0);
  ProgressLine progress(int(paths.size()) * (steps + 1), options.progress);

  for (const std::string& path : paths) {
    const Scene scene = load_scene(path);
    const ivec2 size = bench_size(options, scene, false);
    BenchScene bench_scene;
    bench_scene.name = scene_stem(path);
    bench_scene.path = path;
    bench_scene.width = size.x;
    bench_scene.height = size.y;

    progress.step(bench_scene.name + ": ground truth (" + std::to_string(size.x * kTruthFactor) + "x" +
                  std::to_string(size.y * kTruthFactor) + ")");
    GroundTruth truth = render_ground_truth(scene, size.x, size.y, options.threads, path);
    for (const BenchLab& lab : labs) bench_scene.truth_per_lab.emplace_back(lab.name, lab_truth_line(lab.name, truth));

    for (const BenchLab& lab : labs) {
      Image exact_uv;
      const ivec2 texture_size = first_base_texture_size(scene);
      if (lab.name == "perspective") {
        progress.step(bench_scene.name + ": perspective-correct uv (the closed form)");
        RenderOptions uv_options;
        uv_options.width = size.x;
        uv_options.height = size.y;
        uv_options.pipeline.threads = options.threads;
        uv_options.output = FrameOutput::Uv;  // exact interpolation, reference bodies
        exact_uv = render_scene(scene, uv_options).image;
      }
      for (const BenchVariant& variant : bench_variants(lab.name)) {
        progress.step(bench_scene.name + ": " + lab.name + " " + variant.name);
        BenchRow row;
        row.scene = bench_scene.name;
        row.lab = lab.name;
        row.impl = to_string(lab.impl);
        row.variant = variant.name;
        row.description = variant.description;
        row.available = variant.available;
        row.width = size.x;
        row.height = size.y;
        row.supersample = variant.supersample;
        if (!variant.available) {
          row.note = variant.unavailable_reason;
          report.rows.push_back(row);
          continue;
        }
        const Scene changed = apply_variant(scene, variant);
        const TimedImage timed = render_timed(changed, variant, size.x, size.y, pipeline, repeat);
        row.median_ms = timed.timing.median_wall_ms();
        row.min_ms = timed.timing.min_wall_ms();
        row.median_cpu_ms = timed.timing.median_cpu_ms();
        row.error = image_error(truth.image, timed.image, scene.color_conversion);
        if (lab.name == "perspective") {
          RenderOptions uv_options = variant_render_options(variant, size.x, size.y, pipeline);
          uv_options.output = FrameOutput::Uv;
          const Image uv = render_scene(changed, uv_options).image;
          row.uv = uv_error(exact_uv, uv, std::max(texture_size.x, 1), std::max(texture_size.y, 1));
          row.has_uv_error = true;
        }
        report.rows.push_back(row);
      }
    }
    truth.image = Image();  // keep only the description
    bench_scene.truth = std::move(truth);
    report.scenes.push_back(std::move(bench_scene));
  }
  progress.finish();

  mark_pareto_front(report.rows, report.chart_metric);
  print_table(std::cout, report);

  const fs::path out(options.out_dir);
  write_text_file((out / "bench.csv").string(), bench_csv(report));
  write_text_file((out / "bench.json").string(), bench_json(report));
  std::vector<std::string> written = {(out / "bench.csv").string(), (out / "bench.json").string()};
  for (const BenchScene& scene : report.scenes) {
    for (const BenchLab& lab : labs) {
      const std::string chart = (out / ("bench_" + scene.name + "_" + lab.name + ".svg")).string();
      write_text_file(chart, error_time_chart_svg(report, scene.name, lab.name));
      written.push_back(chart);
    }
  }
  std::cout << "\nwrote";
  for (const std::string& file : written) std::cout << " " << file;
  std::cout << "\n";
  return 0;
}

}  // namespace texel::app
