// Texture sampling micro-benchmarks: the lookups, the full sample_texture (trilinear and
// anisotropic) and the pyramid build, on a 512 x 512 checker seen as a grazing ground plane.
//
// Run with medians:  texel_bench_micro --benchmark_filter=Sampling --benchmark_repetitions=5
//                    --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "framework/sampling/sample_texture.hpp"
#include "framework/texture/procedural.hpp"
#include "labs/01_uv_mapping/uv_mapping.hpp"
#include "labs/03_mipmap/mipmap.hpp"

namespace texel {
namespace {

struct PlaneSample {
  vec2 uv, duv_dx, duv_dy;
};

constexpr int kFrameWidth = 1280, kFrameHeight = 720;

// A camera 1 unit above the plane y = 0, looking at the horizon (60 degree vertical field of
// view), the texture repeating every 2 units: every pixel below the horizon, row by row, with
// the uv derivatives from differences to the neighbouring pixel centers. Near the horizon the
// footprint is long and thin, as on any grazing plane.
const std::vector<PlaneSample>& ground_plane() {
  static const std::vector<PlaneSample> samples = [] {
    const double tan_half = std::tan(30.0 * 3.14159265358979 / 180.0);
    const double aspect = double(kFrameWidth) / kFrameHeight;
    auto uv_at = [&](double px, double py) {
      const double x_ndc = 2.0 * px / kFrameWidth - 1.0;
      const double y_ndc = 2.0 * py / kFrameHeight - 1.0;  // > 0 below the horizon
      const double distance = 1.0 / (y_ndc * tan_half);
      const double x = x_ndc * tan_half * aspect * distance;
      return dvec2(x, distance) / 2.0;
    };
    std::vector<PlaneSample> out;
    out.reserve(std::size_t(kFrameWidth) * (kFrameHeight / 2));
    for (int py = kFrameHeight / 2; py < kFrameHeight; ++py) {
      for (int px = 0; px < kFrameWidth; ++px) {
        const dvec2 uv = uv_at(px + 0.5, py + 0.5);
        const dvec2 dx = uv_at(px + 1.5, py + 0.5) - uv;
        const dvec2 dy = uv_at(px + 0.5, py + 1.5) - uv;
        out.push_back({vec2(uv), vec2(dx), vec2(dy)});
      }
    }
    return out;
  }();
  return samples;
}

// Every 7th pixel of the frame: 65,829 samples, spread over all distances.
const std::vector<PlaneSample>& plane_subset() {
  static const std::vector<PlaneSample> subset = [] {
    std::vector<PlaneSample> out;
    const std::vector<PlaneSample>& all = ground_plane();
    for (std::size_t i = 0; i < all.size(); i += 7) out.push_back(all[i]);
    return out;
  }();
  return subset;
}

TextureLevel checker_level() { return make_checker(512, 512, 16, 16, vec4(0.9f, 0.9f, 0.9f, 1.0f), vec4(0.1f, 0.1f, 0.1f, 1.0f)); }

Texture2D& checker_texture() {
  static Texture2D texture("checker", checker_level());
  static const bool built = texture.ensure_pyramid(&mipmap::reference::downsample);  // outside the timed loops
  (void)built;
  return texture;
}

template <typename Lookup>
void run_lookups(benchmark::State& state, Lookup lookup) {
  const TextureLevel& level = checker_texture().base();
  const WrapModes wrap;  // repeat
  const std::vector<PlaneSample>& samples = plane_subset();
  for (auto _ : state) {
    vec4 sum(0.0f);
    for (const PlaneSample& s : samples) sum += lookup(level, s.uv, wrap);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(samples.size()));
}

void Sampling_LookupBilinear(benchmark::State& state) { run_lookups(state, &uv_mapping::reference::lookup_bilinear); }
void Sampling_LookupNearest(benchmark::State& state) { run_lookups(state, &uv_mapping::reference::lookup_nearest); }

void run_samples(benchmark::State& state, const Sampler& sampler, const std::vector<PlaneSample>& samples,
                 const SamplingLabs& labs = SamplingLabs{}) {
  const Texture2D& texture = checker_texture();
  ShadingCounters counters;
  for (auto _ : state) {
    vec4 sum(0.0f);
    for (const PlaneSample& s : samples) {
      sum += sample_texture(texture, sampler, s.uv, s.duv_dx, s.duv_dy, labs, counters);
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(samples.size()));
  state.counters["texels/sample"] = double(counters.texels_fetched) / double(counters.texture_samples);
}

void Sampling_Trilinear(benchmark::State& state) { run_samples(state, Sampler{}, plane_subset()); }

// The same through the lab tables (copies of the reference tables, so sample_texture cannot
// take its all-reference inlined path): what a lab switched to the student's code pays per
// sample for the run-time choice, with reference-speed bodies.
void Sampling_TrilinearThroughTables(benchmark::State& state) {
  static const uv_mapping::Functions lab01 = uv_mapping::functions(LabImpl::Reference);
  static const mipmap::Functions lab03 = mipmap::functions(LabImpl::Reference);
  SamplingLabs labs;
  labs.uv_mapping = &lab01;
  labs.mipmap = &lab03;
  run_samples(state, Sampler{}, plane_subset(), labs);
}

// The same plane with clamp to edge: the inlined path's general lookups (every wrap pair and
// filter), beside the repeat-only four-lane lookup that Sampling_Trilinear takes.
void Sampling_TrilinearClampToEdge(benchmark::State& state) {
  Sampler sampler;
  sampler.wrap = {Wrap::ClampToEdge, Wrap::ClampToEdge, vec4(0.0f)};
  run_samples(state, sampler, plane_subset());
}

// Every sample magnified (uv derivatives of a tenth of a texel): one bilinear lookup in the
// base level after the level of detail, as near the camera.
void Sampling_Magnified(benchmark::State& state) {
  static const std::vector<PlaneSample> close = [] {
    std::vector<PlaneSample> out = plane_subset();
    for (PlaneSample& s : out) {
      s.duv_dx = vec2(0.1f / 512.0f, 0.0f);
      s.duv_dy = vec2(0.0f, 0.1f / 512.0f);
    }
    return out;
  }();
  run_samples(state, Sampler{}, close);
}

void Sampling_Anisotropic8x(benchmark::State& state) {
  Sampler sampler;
  sampler.max_anisotropy = 8.0f;
  run_samples(state, sampler, plane_subset());
}

// The sampling work of one 1280 x 720 frame of the plane (every pixel below the horizon,
// 460,800 samples), split between the benchmark's threads by rows; real time per frame.
void Sampling_GroundPlaneFrameTrilinear(benchmark::State& state) {
  const Texture2D& texture = checker_texture();
  const std::vector<PlaneSample>& all = ground_plane();
  const std::size_t begin = all.size() * std::size_t(state.thread_index()) / std::size_t(state.threads());
  const std::size_t end = all.size() * std::size_t(state.thread_index() + 1) / std::size_t(state.threads());
  const Sampler sampler;
  const SamplingLabs labs;
  ShadingCounters counters;
  for (auto _ : state) {
    vec4 sum(0.0f);
    for (std::size_t i = begin; i < end; ++i) {
      sum += sample_texture(texture, sampler, all[i].uv, all[i].duv_dx, all[i].duv_dy, labs, counters);
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(end - begin));
}

// The plane's samples as fragments, for the batch entry point.
std::vector<Fragment> as_fragments(const std::vector<PlaneSample>& samples) {
  std::vector<Fragment> out(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    out[i].uv = samples[i].uv;
    out[i].duv_dx = samples[i].duv_dx;
    out[i].duv_dy = samples[i].duv_dy;
  }
  return out;
}

// sample_texture_batch over runs of 64 fragments (the rasterizer's longest run), the batched
// reference sampler, on the samples of Sampling_Trilinear (or every sample of the frame).
void run_batches(benchmark::State& state, const Sampler& sampler, const std::vector<Fragment>& fragments,
                 const SamplingLabs& labs = SamplingLabs{}) {
  constexpr int kRun = 64;
  const Texture2D& texture = checker_texture();
  ShadingCounters counters;
  std::vector<vec4> colors(kRun);
  for (auto _ : state) {
    for (std::size_t first = 0; first < fragments.size(); first += kRun) {
      const int count = int(std::min<std::size_t>(kRun, fragments.size() - first));
      sample_texture_batch(texture, sampler, fragments.data() + first, count, colors.data(), labs, counters);
      benchmark::DoNotOptimize(colors.data());
      benchmark::ClobberMemory();
    }
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(fragments.size()));
  state.counters["texels/sample"] = double(counters.texels_fetched) / double(counters.texture_samples);
}

void Sampling_TrilinearBatched(benchmark::State& state) {
  static const std::vector<Fragment> fragments = as_fragments(plane_subset());
  run_batches(state, Sampler{}, fragments);
}

void Sampling_TrilinearClampToEdgeBatched(benchmark::State& state) {
  static const std::vector<Fragment> fragments = as_fragments(plane_subset());
  Sampler sampler;
  sampler.wrap = {Wrap::ClampToEdge, Wrap::ClampToEdge, vec4(0.0f)};
  run_batches(state, sampler, fragments);
}

// The whole frame's samples on one thread, batched (compare Sampling_GroundPlaneFrameTrilinear/threads:1).
void Sampling_GroundPlaneFrameTrilinearBatched(benchmark::State& state) {
  static const std::vector<Fragment> fragments = as_fragments(ground_plane());
  run_batches(state, Sampler{}, fragments);
}

// Levels 1..9 of a 512 x 512 texture with the reference box filter.
void Sampling_PyramidBuild512(benchmark::State& state) {
  const TextureLevel base = checker_level();
  for (auto _ : state) {
    TextureLevel level = mipmap::reference::downsample(base);
    while (level.width > 1 || level.height > 1) level = mipmap::reference::downsample(level);
    benchmark::DoNotOptimize(level.texels.data());
  }
}

BENCHMARK(Sampling_LookupBilinear);
BENCHMARK(Sampling_LookupNearest);
BENCHMARK(Sampling_Trilinear);
BENCHMARK(Sampling_TrilinearThroughTables);
BENCHMARK(Sampling_TrilinearClampToEdge);
BENCHMARK(Sampling_Magnified);
BENCHMARK(Sampling_Anisotropic8x);
BENCHMARK(Sampling_GroundPlaneFrameTrilinear)->Unit(benchmark::kMillisecond)->UseRealTime()->Threads(1)->Threads(2);
BENCHMARK(Sampling_TrilinearBatched);
BENCHMARK(Sampling_TrilinearClampToEdgeBatched);
BENCHMARK(Sampling_GroundPlaneFrameTrilinearBatched)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(Sampling_PyramidBuild512)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace texel
