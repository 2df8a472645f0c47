// texel-gl: renders a scene with OpenGL (EGL, no window) for cross-checking texel's renderer.
//
//   texel-gl SCENE.json -o OUT.png --repeat 50 --threads 2
//   texel-gl demo -o demo_gl.png --compare --diff demo_diff.png
//
// Prints the GL renderer, what was drawn differently from texel's renderer, the median frame
// time (GL_TIME_ELAPSED and wall clock around draw + glFinish) and, with --compare, how the
// image differs from texel::render_scene's.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <map>
#include <string>

#include "framework/core/error.hpp"
#include "framework/image/image_io.hpp"
#include "framework/render/renderer.hpp"
#include "framework/scene/scene_loader.hpp"
#include "glcheck/gl_renderer.hpp"
#include "glcheck/image_difference.hpp"

namespace {

struct CommandLine {
  std::string scene_path;
  std::string output_path;
  int repeat = 0;
  int warmup = 3;
  int threads = 0;
  int width = 0;
  int height = 0;
  std::string color_format = "rgba32f";
  std::string depth_format = "32f";
  std::string texture_format = "rgba32f";
  std::string interpolation = "exact";
  std::string pyramids = "ours";
  bool per_pixel_lod = false;
  bool compare = false;
  bool no_shadows = false;
  std::string derivatives = "analytic";
  std::string diff_path;
  float tolerance = 1.0f / 64.0f;
};

texel::Scene load(const std::string& path) {
  return path == "demo" ? texel::make_demo_scene() : texel::load_scene(path);
}

int run(const CommandLine& command) {
  using namespace texel;
  Scene scene = load(command.scene_path);
  // Both renderers draw shadow maps; switching them off compares the lighting alone.
  if (command.no_shadows)
    for (Light& light : scene.lights) light.casts_shadows = false;

  gl::GlContextOptions context;
  context.threads = command.threads;
  context.per_pixel_lod = command.per_pixel_lod;
  std::string why_not;
  auto renderer = gl::try_make_renderer(context, &why_not);
  if (!renderer) {
    std::fprintf(stderr, "texel-gl: %s\n", why_not.c_str());
    return 2;
  }

  gl::GlRenderOptions options;
  options.width = command.width;
  options.height = command.height;
  options.color_format = command.color_format == "rgba8" ? gl::ColorFormat::Rgba8 : gl::ColorFormat::Rgba32F;
  options.depth_format = command.depth_format == "24" ? gl::DepthFormat::Depth24 : gl::DepthFormat::Depth32F;
  options.texture_format = command.texture_format == "rgba8"   ? gl::TextureFormat::Rgba8
                           : command.texture_format == "srgb8" ? gl::TextureFormat::Srgb8Alpha8
                                                               : gl::TextureFormat::Rgba32F;
  const std::map<std::string, perspective::InterpolationMode> modes = {
      {"exact", perspective::InterpolationMode::Exact},
      {"affine", perspective::InterpolationMode::Affine},
      {"affine_spans", perspective::InterpolationMode::AffineSpans}};
  options.interpolation = modes.at(command.interpolation);
  options.pyramids = command.pyramids == "gl" ? gl::PyramidSource::GlGenerated : gl::PyramidSource::Ours;
  options.timed_frames = command.repeat;
  options.warmup_frames = command.warmup;

  const gl::GlFrame frame = renderer->render(scene, options);
  const int width = frame.image.width, height = frame.image.height;
  std::printf("renderer: %s\n", renderer->description().c_str());
  std::printf("llvmpipe threads (LP_NUM_THREADS): %s\n",
              renderer->threads() > 0 ? std::to_string(renderer->threads()).c_str() : "unset (all cores)");
  std::printf("image: %d x %d\n", width, height);
  for (const std::string& note : frame.notes) std::printf("note: %s\n", note.c_str());
  if (command.repeat > 0) {
    std::printf("frames: %d timed after %d warm-up\n", command.repeat, command.warmup);
    std::printf("median GPU time (GL_TIME_ELAPSED): %.3f ms\n", frame.times.median_gpu_milliseconds);
    std::printf("median wall time (draw + glFinish): %.3f ms\n", frame.times.median_wall_milliseconds);
    std::printf("median CPU time, all threads (draw + glFinish): %.3f ms\n", frame.times.median_cpu_milliseconds);
    // On a machine busy with other work the fastest frame is the best guess of an idle one.
    std::printf("fastest wall time: %.3f ms\n",
                *std::min_element(frame.times.wall_milliseconds.begin(), frame.times.wall_milliseconds.end()));
  }
  const ColorEncoding encoding = scene.color_conversion ? ColorEncoding::Srgb : ColorEncoding::Linear;
  if (!command.output_path.empty()) write_png(command.output_path, frame.image, encoding);

  if (command.compare) {
    RenderOptions ours;
    ours.width = width;
    ours.height = height;
    ours.pipeline.interpolation.mode = options.interpolation;
    ours.pipeline.derivatives =
        command.derivatives == "quad" ? DerivativeMode::QuadDifferences : DerivativeMode::Analytic;
    const Frame reference = render_scene(scene, ours);
    const gl::ImageDifference difference = gl::compare_images(frame.image, reference.image, command.tolerance);
    const double pixels = double(width) * double(height);
    std::printf("texel render_scene: %.3f ms (one frame, %s derivatives)\n", reference.stats.milliseconds,
                command.derivatives.c_str());
    std::printf("difference (linear, R G B): mean %.6f, max %.6f at (%d, %d)\n", difference.mean_absolute,
                double(difference.max_absolute), difference.max_x, difference.max_y);
    std::printf("pixels differing at all: %d (%.3f %%); over %.6f: %d (%.3f %%)\n", difference.pixels_differing,
                100.0 * difference.pixels_differing / pixels, double(command.tolerance),
                difference.pixels_over_tolerance, 100.0 * difference.pixels_over_tolerance / pixels);
    if (!command.diff_path.empty())
      write_png(command.diff_path, gl::difference_image(frame.image, reference.image, 16.0f), ColorEncoding::Linear);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CommandLine command;
  CLI::App app{"Renders a texel scene with OpenGL (EGL surfaceless, llvmpipe without a GPU) to cross-check texel"};
  app.add_option("scene", command.scene_path, "scene JSON file, or 'demo' for the built-in scene")->required();
  app.add_option("-o,--output", command.output_path,
                 "PNG to write (sRGB-encoded unless the scene switches conversion off)");
  app.add_option("--repeat", command.repeat, "frames to time (median reported); 0 draws once")
      ->check(CLI::Range(0, 100000));
  app.add_option("--warmup", command.warmup, "untimed frames before the timed ones")->check(CLI::Range(0, 1000));
  app.add_option("--threads", command.threads, "llvmpipe threads (sets LP_NUM_THREADS); 0 leaves it")
      ->check(CLI::Range(0, 64));
  app.add_option("--width", command.width, "image width (0: the scene's)")->check(CLI::Range(0, 16384));
  app.add_option("--height", command.height, "image height (0: the scene's)")->check(CLI::Range(0, 16384));
  app.add_option("--color", command.color_format, "color buffer")->check(CLI::IsMember({"rgba32f", "rgba8"}));
  app.add_option("--depth", command.depth_format, "depth buffer")->check(CLI::IsMember({"24", "32f"}));
  app.add_option("--textures", command.texture_format, "texture storage (rgba8 and srgb8 quantize texel's floats)")
      ->check(CLI::IsMember({"rgba32f", "rgba8", "srgb8"}));
  app.add_option("--interpolation", command.interpolation, "varying interpolation")
      ->check(CLI::IsMember({"exact", "affine", "affine_spans"}));
  app.add_option("--pyramids", command.pyramids,
                 "texture levels: ours (lab 03 reference downsample) or gl (glGenerateMipmap)")
      ->check(CLI::IsMember({"ours", "gl"}));
  app.add_flag("--per-pixel-lod", command.per_pixel_lod, "one level of detail per pixel, not per 2x2 quad (llvmpipe)");
  app.add_flag("--compare", command.compare, "also render with texel::render_scene and print the differences");
  app.add_flag("--no-shadows", command.no_shadows, "switch every light's shadows off, in both renderers");
  app.add_option("--derivatives", command.derivatives, "texel's uv derivatives for --compare")
      ->check(CLI::IsMember({"analytic", "quad"}));
  app.add_option("--diff", command.diff_path, "with --compare: write |GL - texel| x 16 as a PNG");
  app.add_option("--tolerance", command.tolerance, "with --compare: per-channel tolerance to count pixels over")
      ->check(CLI::Range(0.0f, 1.0f));
  CLI11_PARSE(app, argc, argv);
  try {
    return run(command);
  } catch (const texel::InputError& error) {
    std::fprintf(stderr, "texel-gl: %s\n", error.what());
    return 1;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "texel-gl: %s\n", error.what());
    return 3;
  }
}
