#include "apps/texel/bench_gl.hpp"

#include <iostream>

#ifdef TEXEL_BENCH_HAVE_GL

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "apps/texel/bench_gl_cube.hpp"
#include "apps/texel/bench_gl_row.hpp"
#include "apps/texel/bench_measure.hpp"
#include "apps/texel/bench_progress.hpp"
#include "apps/texel/bench_variants.hpp"
#include "framework/scene/scene_loader.hpp"
#include "glcheck/gl_renderer.hpp"
#include "glcheck/image_difference.hpp"

namespace texel::app {

namespace {

namespace fs = std::filesystem;

struct Headline {
  bool measured = false;
  int width = 0, height = 0;
  double texel_ms = 0.0, texel_cpu_ms = 0.0;
  double gl_float_ms = 0.0, gl_float_cpu_ms = 0.0;  // RGBA32F target and textures (what the rows compare)
  double gl_rgba8_ms = 0.0, gl_rgba8_cpu_ms = 0.0;  // RGBA8 target and textures (GL's usual fast path)
};

std::string fixed(double v, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

gl::GlRenderOptions gl_options(int width, int height, perspective::InterpolationMode mode, LabImpl downsample, int repeat) {
  gl::GlRenderOptions options;
  options.width = width;
  options.height = height;
  options.interpolation = mode;
  options.downsample = downsample;
  options.timed_frames = repeat;
  options.warmup_frames = 3;
  return options;
}

std::string csv_quote(const std::string& text) {
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

int run_vs_gl(const BenchCommandOptions& options) {
  LabSelection selection;
  const std::vector<BenchLab> labs = selected_labs(options, selection);
  const std::vector<std::string> paths = bench_scene_paths(options, true);
  const int repeat = bench_repeat(options);
  const int threads = options.threads > 0 ? options.threads : std::max(1, int(std::thread::hardware_concurrency()));

  gl::GlContextOptions context;
  context.threads = threads;
  context.per_pixel_lod = options.gl_per_pixel_lod;
  std::string why_not;
  const std::unique_ptr<gl::GlRenderer> renderer = gl::try_make_renderer(context, &why_not);
  if (!renderer) {
    std::cerr << "texel bench --vs-gl: no OpenGL here (" << why_not << "); nothing compared\n";
    return 2;
  }
  PipelineOptions pipeline;
  pipeline.threads = threads;
  pipeline.labs = selection;

  int steps = 0;
  for (const BenchLab& lab : labs) steps += int(bench_variants(lab.name).size());
  // The cube panorama (bench_gl_cube.hpp) has no scene file and no lab yet (lab 05 will own
  // it): it is measured when no --lab narrows the run.
  const bool measure_cube = options.labs.empty();
  ProgressLine progress(int(paths.size()) * steps + 1 + (measure_cube ? 1 : 0), options.progress);

  std::vector<GlRow> rows;
  std::vector<std::pair<std::string, std::vector<std::string>>> scene_notes;
  Headline headline;
  for (const std::string& path : paths) {
    Scene scene = load_scene(path);
    const std::string name = fs::path(path).stem().string();
    const ivec2 size = bench_size(options, scene, true);
    // Shadow-casting lights stay on: GL draws the same shadow maps (glcheck's depth pass).
    std::set<std::string> notes;

    if (name == "ground_plane" && !headline.measured) {
      // The foundation's speed target: the bench scene as written (trilinear, perspective-correct).
      progress.step(name + ": speed target (scene as written)");
      BenchVariant as_written;
      as_written.lab = "scene";
      as_written.name = "as written";
      const TimedImage ours = render_timed(scene, as_written, size.x, size.y, pipeline, repeat);
      const gl::GlFrame gl_float = renderer->render(
          scene, gl_options(size.x, size.y, perspective::InterpolationMode::Exact, selection.lab("mipmap"), repeat));
      gl::GlRenderOptions fast = gl_options(size.x, size.y, perspective::InterpolationMode::Exact, selection.lab("mipmap"), repeat);
      fast.color_format = gl::ColorFormat::Rgba8;
      fast.texture_format = gl::TextureFormat::Rgba8;
      const gl::GlFrame gl_rgba8 = renderer->render(scene, fast);
      headline = {true, size.x, size.y, ours.timing.median_wall_ms(), ours.timing.median_cpu_ms(),
                  gl_float.times.median_wall_milliseconds, gl_float.times.median_cpu_milliseconds,
                  gl_rgba8.times.median_wall_milliseconds, gl_rgba8.times.median_cpu_milliseconds};
    }

    for (const BenchLab& lab : labs) {
      for (const BenchVariant& variant : bench_variants(lab.name)) {
        progress.step(name + ": " + lab.name + " " + variant.name);
        GlRow row;
        row.scene = name;
        row.lab = lab.name;
        row.variant = variant.name;
        row.width = size.x;
        row.height = size.y;
        if (!variant.available) {
          row.note = "unavailable: " + variant.unavailable_reason;
          rows.push_back(row);
          continue;
        }
        if (!variant.gl_expressible) {
          row.note = variant.gl_note;
          rows.push_back(row);
          continue;
        }
        const Scene changed = apply_variant(scene, variant);
        const gl::GlFrame gl_frame =
            renderer->render(changed, gl_options(size.x, size.y, variant.interpolation.mode, selection.lab("mipmap"), repeat));
        for (const std::string& note : gl_frame.notes) notes.insert(note);
        const TimedImage ours = render_timed(changed, variant, size.x, size.y, pipeline, repeat);
        row.compared = true;
        row.gl_ms = gl_frame.times.median_wall_milliseconds;
        row.gl_cpu_ms = gl_frame.times.median_cpu_milliseconds;
        row.texel_ms = ours.timing.median_wall_ms();
        row.texel_cpu_ms = ours.timing.median_cpu_ms();
        row.difference = image_error(gl_frame.image, ours.image, scene.color_conversion);
        row.pixels_over_tolerance = gl::compare_images(gl_frame.image, ours.image, kGlColorTolerance).pixels_over_tolerance;
        rows.push_back(row);
      }
    }
    scene_notes.emplace_back(name, std::vector<std::string>(notes.begin(), notes.end()));
  }
  if (measure_cube) {
    progress.step("cube_panorama: environment (nearest, linear; seamless on and off)");
    CubeVsGlOptions cube;
    cube.repeat = repeat;
    cube.threads = threads;
    if (options.quick) {
      cube.width = 256;
      cube.height = 128;
    }
    try {
      for (const CubeVsGlRow& row : measure_cube_vs_gl(cube)) rows.push_back(row);  // the GlRow part
    } catch (const std::exception& error) {
      GlRow row;
      row.scene = "cube_panorama";
      row.lab = "environment";
      row.variant = "all";
      row.note = std::string("not measured: ") + error.what();
      rows.push_back(row);
    }
    scene_notes.emplace_back(
        "cube_panorama",
        std::vector<std::string>{"no scene file: a synthetic cube of six " + std::to_string(cube.face_size) + "x" +
                                 std::to_string(cube.face_size) + " faces drawn as a " + std::to_string(cube.width) +
                                 "x" + std::to_string(cube.height) +
                                 " latitude-longitude panorama; FLIP on the stored values (no sRGB)"});
  }
  progress.finish();

  // ---- the terminal -------------------------------------------------------------------------
  std::ostream& out = std::cout;
  out << "texel bench --vs-gl: " << renderer->description() << "\n";
  out << "threads: " << threads << " (texel) and LP_NUM_THREADS=" << renderer->threads()
      << " (llvmpipe); median of " << repeat << " frames each, measured in this run; level of detail in GL: "
      << (options.gl_per_pixel_lod ? "per pixel" : "per 2x2 quad (GL's default)") << ", in texel: per pixel (analytic)\n";
  out << "time: texel = render_scene (plan + passes); GL = clear + draws + glFinish (wall clock); ratio = texel / GL\n";
  if (headline.measured) {
    out << "\n**** SPEED TARGET: ground_plane as written (trilinear), " << headline.width << "x" << headline.height << ", "
        << threads << " threads ****\n";
    out << "  texel                                 " << fixed(headline.texel_ms, 3) << " ms   (cpu "
        << fixed(headline.texel_cpu_ms, 3) << " ms)\n";
    out << "  GL, RGBA32F target and textures       " << fixed(headline.gl_float_ms, 3) << " ms   (cpu "
        << fixed(headline.gl_float_cpu_ms, 3) << " ms)   ratio texel/GL = " << fixed(headline.texel_ms / headline.gl_float_ms, 2)
        << " (cpu " << fixed(headline.texel_cpu_ms / headline.gl_float_cpu_ms, 2) << ")\n";
    out << "  GL, RGBA8 target and textures         " << fixed(headline.gl_rgba8_ms, 3) << " ms   (cpu "
        << fixed(headline.gl_rgba8_cpu_ms, 3) << " ms)   ratio texel/GL = " << fixed(headline.texel_ms / headline.gl_rgba8_ms, 2)
        << " (cpu " << fixed(headline.texel_cpu_ms / headline.gl_rgba8_cpu_ms, 2) << ")\n";
  }
  for (const auto& [scene_name, notes] : scene_notes) {
    out << "\n== " << scene_name << " ==\n";
    for (const std::string& note : notes) out << "note: " << note << "\n";
    char header[256];
    std::snprintf(header, sizeof header, "%-12s %-20s %9s %9s %7s %7s %8s %7s %8s %7s\n", "lab", "variant", "texel ms",
                  "GL ms", "ratio", "cpu rt", "RMSE", "max", ">1/64 %", "FLIP");
    out << header;
    for (const GlRow& row : rows) {
      if (row.scene != scene_name) continue;
      char line[512];
      if (!row.compared) {
        std::snprintf(line, sizeof line, "%-12s %-20s not compared: %s\n", row.lab.c_str(), row.variant.c_str(),
                      row.note.c_str());
      } else {
        const double percent = 100.0 * double(row.pixels_over_tolerance) / (double(row.width) * row.height);
        std::snprintf(line, sizeof line, "%-12s %-20s %9.3f %9.3f %7.2f %7.2f %8.5f %7.4f %8.3f %7.4f\n", row.lab.c_str(),
                      row.variant.c_str(), row.texel_ms, row.gl_ms, row.ratio(), row.cpu_ratio(),
                      row.difference.pixels.rmse, row.difference.pixels.max_abs, percent, row.difference.flip_mean);
      }
      out << line;
    }
  }

  // ---- the files ----------------------------------------------------------------------------
  std::ostringstream csv;
  csv << "scene,lab,variant,compared,width,height,texel_ms,texel_cpu_ms,gl_ms,gl_cpu_ms,ratio,cpu_ratio,rmse,max_abs,"
         "pixels_over_1_64,flip_mean,note\n";
  nlohmann::ordered_json json;
  json["tool"] = "texel bench --vs-gl";
  json["gl_renderer"] = renderer->description();
  json["threads"] = threads;
  json["repeat"] = repeat;
  json["gl_per_pixel_lod"] = options.gl_per_pixel_lod;
  if (headline.measured) {
    json["speed_target"] = {{"scene", "ground_plane"},
                            {"width", headline.width},
                            {"height", headline.height},
                            {"texel_ms", headline.texel_ms},
                            {"texel_cpu_ms", headline.texel_cpu_ms},
                            {"gl_rgba32f_ms", headline.gl_float_ms},
                            {"gl_rgba8_ms", headline.gl_rgba8_ms},
                            {"ratio_rgba32f", headline.texel_ms / headline.gl_float_ms},
                            {"ratio_rgba8", headline.texel_ms / headline.gl_rgba8_ms}};
  }
  json["notes"] = nlohmann::ordered_json::object();
  for (const auto& [scene_name, notes] : scene_notes) json["notes"][scene_name] = notes;
  json["results"] = nlohmann::ordered_json::array();
  for (const GlRow& row : rows) {
    csv << row.scene << "," << row.lab << "," << csv_quote(row.variant) << "," << (row.compared ? "true" : "false") << ","
        << row.width << "," << row.height << ",";
    nlohmann::ordered_json r = {{"scene", row.scene}, {"lab", row.lab}, {"variant", row.variant}, {"compared", row.compared},
                                {"width", row.width}, {"height", row.height}};
    if (row.compared) {
      csv << row.texel_ms << "," << row.texel_cpu_ms << "," << row.gl_ms << "," << row.gl_cpu_ms << "," << row.ratio() << ","
          << row.cpu_ratio() << "," << row.difference.pixels.rmse << "," << row.difference.pixels.max_abs << ","
          << row.pixels_over_tolerance << "," << row.difference.flip_mean << ",";
      r["texel_ms"] = row.texel_ms;
      r["texel_cpu_ms"] = row.texel_cpu_ms;
      r["gl_ms"] = row.gl_ms;
      r["gl_cpu_ms"] = row.gl_cpu_ms;
      r["ratio"] = row.ratio();
      r["cpu_ratio"] = row.cpu_ratio();
      r["rmse"] = row.difference.pixels.rmse;
      r["max_abs"] = row.difference.pixels.max_abs;
      r["pixels_over_1_64"] = row.pixels_over_tolerance;
      r["flip_mean"] = row.difference.flip_mean;
    } else {
      csv << ",,,,,,,,,,";
      r["note"] = row.note;
    }
    csv << csv_quote(row.note) << "\n";
    json["results"].push_back(r);
  }
  const fs::path dir(options.out_dir);
  write_text_file((dir / "vs_gl.csv").string(), csv.str());
  write_text_file((dir / "vs_gl.json").string(), json.dump(2) + "\n");
  out << "\nwrote " << (dir / "vs_gl.csv").string() << " " << (dir / "vs_gl.json").string() << "\n";
  return 0;
}

}  // namespace texel::app

#else  // no texel_gl target: texel was built without OpenGL

namespace texel::app {

int run_vs_gl(const BenchCommandOptions&) {
  std::cerr << "texel bench --vs-gl: this texel was built without the OpenGL cross-check (the texel_gl target "
               "needs libOpenGL and libEGL: libgl-dev, libegl-dev); nothing compared\n";
  return 2;
}

}  // namespace texel::app

#endif
