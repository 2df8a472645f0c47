#pragma once
// The measuring pieces of `texel bench`: timed renders, the supersampled ground truth, box
// downsampling and the error of an image against the truth.
#include <functional>
#include <string>
#include <vector>

#include "apps/texel/bench_variants.hpp"
#include "framework/image/image.hpp"
#include "framework/metrics/image_error.hpp"
#include "framework/render/renderer.hpp"
#include "framework/scene/scene.hpp"

namespace texel::app {

double median(std::vector<double> values);

// Wall-clock and process-CPU milliseconds of one call.
struct Timing {
  std::vector<double> wall_ms;  // one per timed repeat
  std::vector<double> cpu_ms;   // CPU time of every thread of the process over the same span
  double median_wall_ms() const { return median(wall_ms); }
  double median_cpu_ms() const { return median(cpu_ms); }
  double min_wall_ms() const;
};

// `warmups` untimed calls of `pass`, then `repeat` timed ones.
Timing time_repeated(const std::function<void()>& pass, int repeat, int warmups = 1);

struct TimedImage {
  Image image;  // at the output size (after the box filter when supersampled)
  Timing timing;
};

// One untimed warm-up (it builds pyramids and warms caches), then `repeat` timed frames of
// render_scene followed by the box filter when the variant supersamples. The image is the last
// frame's.
TimedImage render_timed(const Scene& scene, const BenchVariant& variant, int width, int height,
                        const PipelineOptions& pipeline, int repeat);

// Averages each factor x factor block (linear color), on up to `threads` threads (0: all cores)
// for large images. Throws std::invalid_argument unless the size is a multiple of the factor.
Image box_downsample(const Image& image, int factor, int threads = 1);

// The supersampling factor of every ground truth (per axis), and the most pixels one may have.
constexpr int kTruthFactor = 16;
constexpr long long kMaxTruthPixels = 120'000'000;

struct GroundTruth {
  Image image;               // at the output size
  int factor = kTruthFactor;
  int render_width = 0;      // the size rendered before the box filter
  int render_height = 0;
  double milliseconds = 0.0;
  std::string description;   // one line, for the output
};

// Renders the scene at factor x the size with bilinear filtering on the base level only (no
// mipmaps, so no level approximation; no anisotropic probes), perspective-correct
// interpolation and the reference bodies, then box-filters it down: a 16 x 16 supersampled
// box-filtered pixel. Throws InputError (naming `source`) when the truth would be too large.
GroundTruth render_ground_truth(const Scene& scene, int width, int height, int threads, const std::string& source);

// What a viewer sees of a linear frame: encoded as `texel render` writes it (sRGB unless the
// scene switches conversion off), clamped to [0, 1]. FLIP's input.
Image displayed(const Image& linear, bool color_conversion);

struct ImageError {
  metrics::ErrorStats pixels;  // RMSE, PSNR, max on linear values
  double flip_mean = 0.0;      // LDR-FLIP on the displayed images
  double flip_max = 0.0;
};

ImageError image_error(const Image& truth, const Image& test, bool color_conversion);

// uv error against the perspective-correct uv (FrameOutput::Uv buffers), in texels of a
// width x height texture, over pixels both buffers cover (alpha 1).
struct UvError {
  double rms_texels = 0.0;
  double max_texels = 0.0;
  long long pixels = 0;
};
UvError uv_error(const Image& exact_uv, const Image& test_uv, int texture_width, int texture_height);

// The base texture of the first object with one (its size for uv errors); {0, 0} if none.
ivec2 first_base_texture_size(const Scene& scene);

}  // namespace texel::app
