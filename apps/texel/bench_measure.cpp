#include "apps/texel/bench_measure.hpp"

#include <omp.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "framework/core/error.hpp"
#include "framework/image/color.hpp"
#include "framework/metrics/flip.hpp"

namespace texel::app {

namespace {

double process_cpu_ms() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return double(now.tv_sec) * 1e3 + double(now.tv_nsec) * 1e-6;
}

}  // namespace

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double Timing::min_wall_ms() const {
  return wall_ms.empty() ? 0.0 : *std::min_element(wall_ms.begin(), wall_ms.end());
}

Timing time_repeated(const std::function<void()>& pass, int repeat, int warmups) {
  for (int i = 0; i < warmups; ++i) pass();
  Timing timing;
  for (int i = 0; i < repeat; ++i) {
    const double cpu_start = process_cpu_ms();
    const auto wall_start = std::chrono::steady_clock::now();
    pass();
    const auto wall_end = std::chrono::steady_clock::now();
    const double cpu_end = process_cpu_ms();
    timing.wall_ms.push_back(std::chrono::duration<double, std::milli>(wall_end - wall_start).count());
    timing.cpu_ms.push_back(cpu_end - cpu_start);
  }
  return timing;
}

TimedImage render_timed(const Scene& scene, const BenchVariant& variant, int width, int height,
                        const PipelineOptions& pipeline, int repeat) {
  const RenderOptions options = variant_render_options(variant, width, height, pipeline);
  TimedImage result;
  // `frame` carries the color buffer from one frame to the next, as a GL application keeps its
  // framebuffer, so that no frame pays for allocating it. The box filter is part of what a
  // supersampled variant costs, and is timed; copying the image out is not (a 1280x720 float
  // image is 15 MB, and its fresh pages cost more than a frame).
  Frame frame;
  Image filtered;
  const auto render_once = [&] {
    frame = render_scene(scene, options, std::move(frame));
    if (variant.supersample > 1) filtered = box_downsample(frame.image, variant.supersample, options.pipeline.threads);
  };
  result.timing = time_repeated(render_once, repeat);
  result.image = variant.supersample > 1 ? std::move(filtered) : std::move(frame.image);
  return result;
}

Image box_downsample(const Image& image, int factor, int threads) {
  if (factor < 1 || image.width % factor != 0 || image.height % factor != 0) {
    throw std::invalid_argument("box_downsample: " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " is not a multiple of " + std::to_string(factor));
  }
  Image out(image.width / factor, image.height / factor);
  const double weight = 1.0 / (double(factor) * double(factor));
  // A parallel region costs more than a small image's whole filter on a busy machine.
  const bool parallel = image.pixels.size() > (std::size_t(1) << 22);
  const int team = threads > 0 ? threads : std::max(1, omp_get_max_threads());
#pragma omp parallel for schedule(static) num_threads(team) if (parallel)
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      dvec4 sum(0.0);
      for (int j = 0; j < factor; ++j)
        for (int i = 0; i < factor; ++i) sum += dvec4(image.at(x * factor + i, y * factor + j));
      out.at(x, y) = vec4(sum * weight);
    }
  }
  return out;
}

GroundTruth render_ground_truth(const Scene& scene, int width, int height, int threads, const std::string& source) {
  GroundTruth truth;
  truth.render_width = width * truth.factor;
  truth.render_height = height * truth.factor;
  const long long pixels = (long long)truth.render_width * truth.render_height;
  if (pixels > kMaxTruthPixels) {
    throw InputError(source + ": the ground truth at " + std::to_string(width) + "x" + std::to_string(height) +
                     " would be " + std::to_string(truth.render_width) + "x" + std::to_string(truth.render_height) +
                     " pixels (16 x 16 supersampling), more than " + std::to_string(kMaxTruthPixels) +
                     "; choose a smaller --size");
  }
  BenchVariant exact_base;
  exact_base.lab = "truth";
  exact_base.name = "truth";
  exact_base.filter = Filter::Linear;
  exact_base.mip_mode = MipMode::None;
  exact_base.max_anisotropy = 1.0f;
  exact_base.footprint = FootprintFilter::Probes;
  exact_base.supersample = truth.factor;
  PipelineOptions pipeline;
  pipeline.threads = threads;  // reference bodies, analytic derivatives (unused without mipmaps)
  const Scene base_only = apply_variant(scene, exact_base);
  const auto start = std::chrono::steady_clock::now();
  const Frame frame = render_scene(base_only, variant_render_options(exact_base, width, height, pipeline));
  truth.image = box_downsample(frame.image, truth.factor, threads);
  truth.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  truth.description = "16x16 supersampling (" + std::to_string(truth.render_width) + "x" +
                      std::to_string(truth.render_height) +
                      ") of bilinear filtering on the base level (no mipmaps, no level approximation), "
                      "perspective-correct, reference bodies, box-filtered to " +
                      std::to_string(width) + "x" + std::to_string(height);
  return truth;
}

Image displayed(const Image& linear, bool color_conversion) {
  Image out(linear.width, linear.height);
  for (std::size_t i = 0; i < linear.pixels.size(); ++i) {
    const vec4& p = linear.pixels[i];
    vec4 q(1.0f);
    for (int c = 0; c < 3; ++c) {
      const float v = p[c] >= 0.0f ? (p[c] <= 1.0f ? p[c] : 1.0f) : 0.0f;  // NaN -> 0
      q[c] = color_conversion ? linear_to_srgb(v) : v;
    }
    out.pixels[i] = q;
  }
  return out;
}

ImageError image_error(const Image& truth, const Image& test, bool color_conversion) {
  ImageError error;
  error.pixels = metrics::compare_images(truth, test);
  const metrics::FlipResult flip = metrics::flip(displayed(truth, color_conversion), displayed(test, color_conversion));
  error.flip_mean = flip.mean;
  error.flip_max = flip.max;
  return error;
}

UvError uv_error(const Image& exact_uv, const Image& test_uv, int texture_width, int texture_height) {
  UvError error;
  if (exact_uv.width != test_uv.width || exact_uv.height != test_uv.height) {
    throw std::invalid_argument("uv_error: sizes differ");
  }
  double sum_squared = 0.0;
  for (std::size_t i = 0; i < exact_uv.pixels.size(); ++i) {
    const vec4& e = exact_uv.pixels[i];
    const vec4& t = test_uv.pixels[i];
    if (e.a != 1.0f || t.a != 1.0f) continue;  // background in either
    const double du = (double(t.x) - double(e.x)) * texture_width;
    const double dv = (double(t.y) - double(e.y)) * texture_height;
    double distance = std::sqrt(du * du + dv * dv);
    if (!std::isfinite(distance)) distance = 1e30;  // never NaN in the report; shows as huge
    sum_squared += distance * distance;
    error.max_texels = std::max(error.max_texels, distance);
    ++error.pixels;
  }
  if (error.pixels > 0) error.rms_texels = std::sqrt(sum_squared / double(error.pixels));
  return error;
}

ivec2 first_base_texture_size(const Scene& scene) {
  for (const Object& object : scene.objects) {
    const Material& material = scene.materials[std::size_t(object.material)];
    if (material.base_texture.bound()) {
      const Texture2D& texture = *scene.textures[std::size_t(material.base_texture.texture)];
      return ivec2(texture.width(), texture.height());
    }
  }
  return ivec2(0);
}

}  // namespace texel::app
