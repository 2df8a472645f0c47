// The batched fragment stage (taken when every lab is the reference) must give exactly what the
// per-fragment stage gives (taken when a student body may mark placeholders): the same
// fragments, bit for bit, in every field the shader reads, the same colors, depths and counts,
// with every SIMD kernel variant. The per-fragment path is the independent check here: it
// evaluates window_depth and analytic_derivatives one pixel at a time in scalar double, while
// the batched one runs the run kernels (fragment_kernels.cpp) and compacts depth survivors.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <atomic>
#include <bit>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "framework/pipeline/fragment_kernels.hpp"
#include "framework/pipeline/pipeline.hpp"
#include "pipeline_test_support.hpp"

namespace texel {
namespace {

using pipeline_detail::KernelIsa;

// Every fragment each pixel received, in order (a pixel belongs to one tile, hence one thread).
class FragmentLog : public FragmentShader {
 public:
  FragmentLog(int width, int height) : width_(width), fragments_(std::size_t(width) * height) {}

  vec4 shade(const Fragment& f, ShadingCounters& counters) const override {
    fragments_[std::size_t(f.pixel.y) * width_ + f.pixel.x].push_back(f);
    ++counters.texture_samples;
    // A color from the fields (blending mixes it with what was there).
    return vec4(f.uv.x + f.duv_dx.x, f.uv.y - f.duv_dy.y, f.position.x + f.normal.z + f.depth,
                0.25f + 0.5f * f.barycentric.y);
  }

  const std::vector<Fragment>& at(std::size_t pixel) const { return fragments_[pixel]; }
  std::size_t pixels() const { return fragments_.size(); }

 private:
  int width_;
  mutable std::vector<std::vector<Fragment>> fragments_;
};

bool same_bits(float a, float b) { return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b); }
template <int N>
bool same_bits(const glm::vec<N, float>& a, const glm::vec<N, float>& b) {
  for (int i = 0; i < N; ++i) {
    if (!same_bits(a[i], b[i])) return false;
  }
  return true;
}

// Which field of two fragments differs, or "" if none.
std::string first_difference(const Fragment& a, const Fragment& b) {
  if (a.pixel != b.pixel) return "pixel";
  if (!same_bits(a.depth, b.depth)) return "depth";
  if (!same_bits(a.barycentric, b.barycentric)) return "barycentric";
  if (!same_bits(a.uv, b.uv)) return "uv";
  if (!same_bits(a.duv_dx, b.duv_dx)) return "duv_dx";
  if (!same_bits(a.duv_dy, b.duv_dy)) return "duv_dy";
  if (!same_bits(a.position, b.position)) return "position";
  if (!same_bits(a.normal, b.normal)) return "normal";
  if (!same_bits(a.tangent, b.tangent)) return "tangent";
  if (a.front_facing != b.front_facing) return "front_facing";
  return "";
}

// Overlapping random triangles at random w (so perspective matters and depth tests reject),
// a few crossing the near plane, and one spanning the guard band, whose edge values are too
// large for the kernels' exact double stepping (they then convert each integer).
Mesh soup(unsigned seed, int count) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> coordinate(-1.3f, 1.3f), uv(-3.0f, 3.0f), w(0.2f, 3.0f), unit(-1.0f, 1.0f);
  Mesh mesh;
  auto vertex = [&](vec3 p) {
    mesh.positions.push_back(p);
    mesh.uvs.push_back(vec2(uv(random), uv(random)));
    mesh.normals.push_back(vec3(unit(random), unit(random), 1.0f));
    mesh.indices.push_back(std::uint32_t(mesh.positions.size() - 1));
  };
  for (int i = 0; i < 3 * count; ++i) {
    const float wi = w(random);
    vertex(vec3(coordinate(random) * wi, coordinate(random) * wi, wi));
  }
  vertex(vec3(-3.0e5f, -2.0e5f, 1.0f));
  vertex(vec3(4.0e5f, -1.0e5f, 1.5f));
  vertex(vec3(1.0e3f, 5.0e5f, 2.0f));
  return mesh;
}

struct PassResult {
  RenderTarget target;
  PassStats stats;
};

PassResult render(const Mesh& mesh, const FragmentShader& shader, perspective::InterpolationMode mode, int tile_size,
                  LabSelection labs) {
  mat4 projection = test::w_from_z_projection();
  projection[0][2] = 0.9f;  // clip z from x and y: random depths that also reach near and far
  projection[1][2] = -0.7f;
  PassDesc pass;
  pass.projection = projection;
  const BlendMode blends[3] = {BlendMode::Opaque, BlendMode::Alpha, BlendMode::Additive};
  for (int k = 0; k < 3; ++k) {
    DrawCall draw;
    draw.mesh = &mesh;
    draw.shader = &shader;
    draw.cull = CullMode::None;
    draw.blend = blends[k];
    draw.depth_write = k == 0;
    draw.depth_test = k != 2;
    draw.model = glm::translate(mat4(1.0f), vec3(0.07f * float(k), -0.05f * float(k), 0.0f));
    pass.draws.push_back(draw);
  }
  PipelineOptions options;
  options.threads = 2;
  options.tile_size = tile_size;
  options.interpolation.mode = mode;
  options.interpolation.span = 5;
  options.labs = labs;
  PassResult result;
  result.target = RenderTarget::color_and_depth(173, 141);
  result.stats = run_pass(result.target, pass, options);
  return result;
}

class BatchedPath : public ::testing::TestWithParam<KernelIsa> {
 protected:
  void TearDown() override { pipeline_detail::choose_kernel_isa(KernelIsa::Best); }
};

TEST_P(BatchedPath, MatchesThePerFragmentPathBitForBit) {
  pipeline_detail::choose_kernel_isa(GetParam());
  const Mesh mesh = soup(11, 200);
  LabSelection per_fragment;
  per_fragment.set_lab("mipmap", LabImpl::Student);  // any student lab selects the per-fragment path; the shader samples nothing
  // Tiles 48 wide make runs shorter than a full run (kRunLength = 64); 200 wide make rows of
  // several runs, the last one partial.
  for (int tile_size : {48, 200}) {
    for (auto mode : {perspective::InterpolationMode::Exact, perspective::InterpolationMode::Affine,
                      perspective::InterpolationMode::AffineSpans}) {
      SCOPED_TRACE("tile size " + std::to_string(tile_size) + ", interpolation " + std::to_string(int(mode)));
      const FragmentLog batched_log(173, 141), reference_log(173, 141);
      const PassResult batched = render(mesh, batched_log, mode, tile_size, LabSelection{});
      const PassResult reference = render(mesh, reference_log, mode, tile_size, per_fragment);

      EXPECT_EQ(batched.stats.fragments_shaded, reference.stats.fragments_shaded);
      EXPECT_EQ(batched.stats.fragments_depth_rejected, reference.stats.fragments_depth_rejected);
      EXPECT_EQ(batched.stats.shading.texture_samples, reference.stats.shading.texture_samples);
      EXPECT_GT(reference.stats.fragments_shaded, 20000u);
      EXPECT_GT(reference.stats.fragments_depth_rejected, 1000u);
      EXPECT_EQ(std::memcmp(batched.target.color.data(), reference.target.color.data(),
                            reference.target.color.size() * sizeof(vec4)),
                0);
      EXPECT_EQ(std::memcmp(batched.target.depth.data(), reference.target.depth.data(),
                            reference.target.depth.size() * sizeof(float)),
                0);
      int reported = 0;
      for (std::size_t p = 0; p < reference_log.pixels() && reported < 5; ++p) {
        const auto& a = batched_log.at(p);
        const auto& b = reference_log.at(p);
        if (a.size() != b.size()) {
          ADD_FAILURE() << "pixel " << p << ": " << a.size() << " fragments batched, " << b.size() << " per fragment";
          ++reported;
          continue;
        }
        for (std::size_t i = 0; i < a.size(); ++i) {
          const std::string field = first_difference(a[i], b[i]);
          if (!field.empty()) {
            ADD_FAILURE() << "pixel " << p << " fragment " << i << ": " << field << " differs";
            ++reported;
            break;
          }
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryKernel, BatchedPath,
                         ::testing::Values(KernelIsa::Best, KernelIsa::Scalar, KernelIsa::Sse2, KernelIsa::Avx2));

// A shader that reads only uv and derivatives, drawn over a draw with tangents and one whose
// shader reads everything: its fragments carry zeros where the defaults are promised, never
// values left from the fragments of an earlier draw.
class UvOnlyLog : public FragmentShader {
 public:
  vec4 shade(const Fragment& f, ShadingCounters&) const override {
    if (f.position != vec3(0.0f) || f.normal != vec3(0.0f) || f.tangent != vec4(0.0f)) ++stale;
    ++seen;
    return vec4(f.uv, 0.0f, 1.0f);
  }
  FragmentInputs inputs() const override { return {.position = false, .normal = false}; }
  mutable std::atomic<int> stale{0};
  mutable std::atomic<int> seen{0};
};

class EverythingShader : public FragmentShader {
 public:
  vec4 shade(const Fragment& f, ShadingCounters&) const override { return vec4(f.position + f.normal, f.tangent.w); }
};

TEST(BatchedPathInputs, UnreadAttributesStayZero) {
  Mesh far_quad = test::triangle_mesh({{-1, -1, 0.5f}, {1, -1, 0.5f}, {1, 1, 0.5f}, {-1, 1, 0.5f}},
                                      {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {0, 1, 2, 0, 2, 3});
  far_quad.normals.assign(4, vec3(0.3f, 0.4f, 0.5f));
  far_quad.tangents.assign(4, vec4(1.0f, 0.0f, 0.0f, -1.0f));
  Mesh near_quad = far_quad;
  for (vec3& p : near_quad.positions) p.z = -0.5f;
  const EverythingShader everything;
  const UvOnlyLog uv_only;
  PassDesc pass;
  DrawCall first;
  first.mesh = &far_quad;
  first.shader = &everything;
  first.needs_tangents = true;
  first.cull = CullMode::None;
  DrawCall second = first;
  second.mesh = &near_quad;
  second.shader = &uv_only;
  second.needs_tangents = false;
  pass.draws = {first, second};
  for (int threads : {1, 2}) {
    PipelineOptions options;
    options.threads = threads;
    RenderTarget target = RenderTarget::color_and_depth(96, 80);
    uv_only.stale = 0;
    uv_only.seen = 0;
    run_pass(target, pass, options);
    EXPECT_EQ(uv_only.seen.load(), 96 * 80);
    EXPECT_EQ(uv_only.stale.load(), 0);
  }
}

}  // namespace
}  // namespace texel
