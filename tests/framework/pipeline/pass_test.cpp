// Whole passes: depth test and bias, blending, culling, statistics, placeholders, depth-only
// passes, determinism across thread counts, and robustness (no NaN or Inf for finite input).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "framework/labs/placeholder.hpp"
#include "framework/pipeline/pipeline.hpp"
#include "pipeline_test_support.hpp"

namespace texel {
namespace {

using test::ndc_rectangle;

bool all_finite(const RenderTarget& target) {
  for (const vec4& c : target.color) {
    if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b) || !std::isfinite(c.a)) return false;
  }
  for (float d : target.depth) {
    if (!std::isfinite(d) || d < 0.0f || d > 1.0f) return false;
  }
  return true;
}

TEST(PipelineDepth, NearerTriangleWinsInEitherOrder) {
  constexpr int n = 32;
  const Mesh near_mesh = ndc_rectangle(-0.8f, -0.8f, 0.4f, 0.4f, -0.5f);  // window depth 0.25
  const Mesh far_mesh = ndc_rectangle(-0.4f, -0.4f, 0.8f, 0.8f, 0.5f);    // window depth 0.75
  const test::ConstantShader red(vec4(1, 0, 0, 1)), blue(vec4(0, 0, 1, 1));
  for (bool near_first : {true, false}) {
    PassDesc pass;
    DrawCall a, b;
    a.mesh = &near_mesh;
    a.shader = &red;
    b.mesh = &far_mesh;
    b.shader = &blue;
    pass.draws = near_first ? std::vector<DrawCall>{a, b} : std::vector<DrawCall>{b, a};
    RenderTarget target = RenderTarget::color_and_depth(n, n);
    const PassStats stats = run_pass(target, pass, PipelineOptions{});
    ASSERT_TRUE(all_finite(target));
    // NDC [-0.4, 0.4] in both: pixels 10..21 (centers 10.5..21.5 map to -0.34..0.34).
    for (int y = 10; y < 22; ++y) {
      for (int x = 10; x < 22; ++x) {
        const std::size_t i = std::size_t(y) * n + x;
        EXPECT_EQ(target.color[i], vec4(1, 0, 0, 1)) << "overlap pixel " << x << ", " << y;
        EXPECT_EQ(target.depth[i], 0.25f);
      }
    }
    EXPECT_EQ(target.depth[std::size_t(5) * n + 27], 0.75f);  // only the far one (upper right)
    EXPECT_EQ(target.depth[std::size_t(27) * n + 27], 1.0f);  // neither: the clear value
    // The overlap is 12 x 12 pixels; when the far one comes first it is shaded there, then
    // overwritten; when it comes second, those 144 fragments fail the depth test.
    EXPECT_EQ(stats.fragments_depth_rejected, near_first ? 144u : 0u);
  }
}

TEST(PipelineDepth, TheTestIsStrictlyLessThan) {
  constexpr int n = 16;
  const Mesh mesh = ndc_rectangle(-1, -1, 1, 1, 0.25f);
  const test::ConstantShader red(vec4(1, 0, 0, 1)), blue(vec4(0, 0, 1, 1));
  PassDesc pass = test::single_draw_pass(mesh, &red);
  pass.draws.push_back(pass.draws[0]);
  pass.draws[1].shader = &blue;
  RenderTarget target = RenderTarget::color_and_depth(n, n);
  const PassStats stats = run_pass(target, pass, PipelineOptions{});
  // The second draw is at exactly the same depth: it fails everywhere.
  EXPECT_EQ(stats.fragments_depth_rejected, std::uint64_t(n * n));
  for (const vec4& c : target.color) EXPECT_EQ(c, vec4(1, 0, 0, 1));
  // Without the test, it wins.
  pass.draws[1].depth_test = false;
  run_pass(target, pass, PipelineOptions{});
  for (const vec4& c : target.color) EXPECT_EQ(c, vec4(0, 0, 1, 1));
}

TEST(PipelineDepth, SlopeScaledAndConstantBias) {
  constexpr int n = 16;
  // A plane with z_ndc = 0.5 x_ndc: window depth z_w = (0.5 x_ndc + 1) / 2, x_ndc = 2 x_w / n - 1,
  // so dz_w / dx_w = 0.5 / n per pixel and dz_w / dy_w = 0.
  const Mesh slanted =
      test::triangle_mesh({{-1, -1, -0.5f}, {1, -1, 0.5f}, {1, 1, 0.5f}, {-1, 1, -0.5f}}, {}, {0, 1, 2, 0, 2, 3});
  const test::ConstantShader white(vec4(1));
  PassDesc pass = test::single_draw_pass(slanted, &white);
  pass.draws[0].depth_bias_slope = 2.0f;
  pass.draws[0].depth_bias_constant = 0.001f;
  RenderTarget target = RenderTarget::color_and_depth(n, n);
  run_pass(target, pass, PipelineOptions{});
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const double x_ndc = (x + 0.5) * 2.0 / n - 1.0;
      const double expected = (0.5 * x_ndc + 1.0) / 2.0 + 2.0 * (0.5 / n) + 0.001;
      EXPECT_NEAR(target.depth[std::size_t(y) * n + x], expected, 1e-6) << x << ", " << y;
    }
  }
}

TEST(PipelineDepth, DepthOnlyPassWritesDepthAndShadesNothing) {
  constexpr int n = 16;
  const Mesh mesh = ndc_rectangle(-1, -1, 1, 1, 0.2f);
  const test::RecordingShader shader(n, n);
  for (bool null_shader : {true, false}) {
    PassDesc pass = test::single_draw_pass(mesh, null_shader ? nullptr : &shader);
    RenderTarget target = null_shader ? RenderTarget::color_and_depth(n, n) : RenderTarget::depth_only(n, n);
    const PassStats stats = run_pass(target, pass, PipelineOptions{});
    EXPECT_EQ(stats.fragments_shaded, 0u);
    for (float d : target.depth) EXPECT_FLOAT_EQ(d, 0.6f);
    if (null_shader) {
      for (const vec4& c : target.color) EXPECT_EQ(c, vec4(0.0f));
    }
  }
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) EXPECT_EQ(shader.count(x, y), 0);
  }
}

TEST(PipelineBlending, OpaqueAlphaAndAdditive) {
  constexpr int n = 8;
  const Mesh mesh = ndc_rectangle(-1, -1, 1, 1, 0.0f);
  const vec4 source(1.0f, 0.5f, 0.0f, 0.25f);
  const vec4 destination(0.2f, 0.4f, 0.6f, 1.0f);
  const test::ConstantShader shader(source);
  const struct {
    BlendMode mode;
    vec4 expected;
  } cases[] = {{BlendMode::Opaque, source},
               {BlendMode::Alpha, source * 0.25f + destination * 0.75f},
               {BlendMode::Additive, source + destination}};
  for (const auto& c : cases) {
    PassDesc pass = test::single_draw_pass(mesh, &shader);
    pass.clear_color = destination;
    pass.draws[0].blend = c.mode;
    RenderTarget target = RenderTarget::color_and_depth(n, n);
    run_pass(target, pass, PipelineOptions{});
    for (const vec4& pixel : target.color) {
      for (int k = 0; k < 4; ++k) EXPECT_NEAR(pixel[k], c.expected[k], 1e-6f);
    }
  }
}

TEST(PipelineCulling, CounterClockwiseInNdcIsFront) {
  constexpr int n = 8;
  const Mesh ccw = test::triangle_mesh({{-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}}, {}, {0, 1, 2});
  const Mesh cw = test::triangle_mesh({{-1, -1, 0}, {-1, 1, 0}, {1, -1, 0}}, {}, {0, 1, 2});
  const struct {
    const Mesh* mesh;
    CullMode cull;
    bool drawn;
  } cases[] = {{&ccw, CullMode::Back, true}, {&ccw, CullMode::Front, false}, {&ccw, CullMode::None, true},
               {&cw, CullMode::Back, false}, {&cw, CullMode::Front, true},   {&cw, CullMode::None, true}};
  for (const auto& c : cases) {
    test::RecordingShader shader(n, n);
    RenderTarget target = RenderTarget::color_and_depth(n, n);
    const PassStats stats = run_pass(target, test::single_draw_pass(*c.mesh, &shader, c.cull), PipelineOptions{});
    EXPECT_EQ(stats.triangles_in, 1u);
    EXPECT_EQ(stats.triangles_culled, c.drawn ? 0u : 1u);
    EXPECT_EQ(stats.triangles_rasterized, c.drawn ? 1u : 0u);
    // The lower-left half: pixel (1, 6) (window y from the top) is inside.
    EXPECT_EQ(shader.count(1, 6), c.drawn ? 1 : 0);
    if (c.drawn) {
      EXPECT_EQ(shader.at(1, 6).front_facing, c.mesh == &ccw);
    }
  }
}

TEST(PipelineStats, CountsTrianglesAndFragments) {
  constexpr int n = 32;
  Mesh mesh = ndc_rectangle(-1, -1, 0, 0, 0.0f);  // 2 triangles, 16 x 16 pixels
  const std::uint32_t base = std::uint32_t(mesh.positions.size());
  // A degenerate triangle, one entirely off screen, and one behind the far plane.
  mesh.positions.insert(mesh.positions.end(), {{0.1f, 0.1f, 0},
                                               {0.2f, 0.2f, 0},
                                               {0.3f, 0.3f, 0},
                                               {2, 2, 0},
                                               {3, 2, 0},
                                               {2, 3, 0},
                                               {0.1f, 0.1f, 2},
                                               {0.9f, 0.1f, 2},
                                               {0.1f, 0.9f, 2}});
  for (std::uint32_t k = 0; k < 9; ++k) mesh.indices.push_back(base + k);
  test::RecordingShader shader(n, n);
  RenderTarget target = RenderTarget::color_and_depth(n, n);
  const PassStats stats = run_pass(target, test::single_draw_pass(mesh, &shader, CullMode::Back), PipelineOptions{});
  EXPECT_EQ(stats.triangles_in, 5u);
  EXPECT_EQ(stats.triangles_culled, 3u);
  EXPECT_EQ(stats.triangles_rasterized, 2u);
  EXPECT_EQ(stats.triangles_clipped, 0u);
  EXPECT_EQ(stats.fragments_shaded, 256u);
  EXPECT_EQ(stats.fragments_depth_rejected, 0u);
  EXPECT_EQ(stats.shading.texture_samples, 256u);  // the shader's counters are merged
  EXPECT_GE(stats.milliseconds, 0.0);
}

// ---- placeholders -----------------------------------------------------------------------------

TEST(PipelinePlaceholders, StudentStubPaintsTheChecker) {
  constexpr int n = 32;
  const Mesh mesh = ndc_rectangle(-1, -1, 1, 1, 0.0f);
  const test::ConstantShader white(vec4(1));
  RenderTarget target = RenderTarget::color_and_depth(n, n);
  PipelineOptions options;
  options.labs.set_lab("perspective", LabImpl::Student);  // its stubs call lab_placeholder
  for (DerivativeMode derivatives : {DerivativeMode::Analytic, DerivativeMode::QuadDifferences}) {
    options.derivatives = derivatives;
    run_pass(target, test::single_draw_pass(mesh, &white), options);
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        const vec4 expected = placeholder_is_magenta(x, y) ? vec4(1, 0, 1, 1) : vec4(0, 0, 0, 1);
        ASSERT_EQ(target.color[std::size_t(y) * n + x], expected) << x << ", " << y;
      }
    }
  }
}

// A shader that marks a placeholder only on the left half: the checker must follow it exactly
// (the flag is reset per fragment, not left set by a neighbor).
class HalfPlaceholderShader : public FragmentShader {
 public:
  vec4 shade(const Fragment& fragment, ShadingCounters&) const override {
    if (fragment.pixel.x < 16) lab_placeholder("L03.9");
    return vec4(0.25f);
  }
};

TEST(PipelinePlaceholders, CheckerOnlyWhereAPlaceholderRan) {
  constexpr int n = 32;
  const Mesh mesh = ndc_rectangle(-1, -1, 1, 1, 0.0f);
  const HalfPlaceholderShader shader;
  PipelineOptions options;
  options.labs.set_lab("mipmap", LabImpl::Student);  // any student lab turns the checks on
  for (DerivativeMode derivatives : {DerivativeMode::Analytic, DerivativeMode::QuadDifferences}) {
    options.derivatives = derivatives;
    RenderTarget target = RenderTarget::color_and_depth(n, n);
    run_pass(target, test::single_draw_pass(mesh, &shader), options);
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        const vec4 checker = placeholder_is_magenta(x, y) ? vec4(1, 0, 1, 1) : vec4(0, 0, 0, 1);
        ASSERT_EQ(target.color[std::size_t(y) * n + x], x < 16 ? checker : vec4(0.25f)) << x << ", " << y;
      }
    }
  }
  // All reference: no checks, the shader's color everywhere.
  RenderTarget target = RenderTarget::color_and_depth(n, n);
  run_pass(target, test::single_draw_pass(mesh, &shader), PipelineOptions{});
  for (const vec4& c : target.color) ASSERT_EQ(c, vec4(0.25f));
}

// ---- determinism and robustness -----------------------------------------------------------------

// Hundreds of overlapping random triangles at random depths, half of them alpha-blended (so
// the order of fragments within a pixel matters).
Mesh random_soup(unsigned seed, int count) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> coordinate(-1.3f, 1.3f), uv(-3.0f, 3.0f), w(0.2f, 3.0f);
  Mesh mesh;
  for (int i = 0; i < 3 * count; ++i) {
    const float wi = w(random);
    mesh.positions.push_back(vec3(coordinate(random) * wi, coordinate(random) * wi, wi));
    mesh.uvs.push_back(vec2(uv(random), uv(random)));
    mesh.normals.push_back(vec3(0, 0, 1));
    mesh.indices.push_back(std::uint32_t(i));
  }
  return mesh;
}

class UvColorShader : public FragmentShader {
 public:
  vec4 shade(const Fragment& f, ShadingCounters&) const override {
    return vec4(std::fmod(std::abs(f.uv.x), 1.0f), std::fmod(std::abs(f.uv.y), 1.0f), f.duv_dx.x + f.duv_dy.y, 0.5f);
  }
};

TEST(PipelineDeterminism, OneAndTwoThreadsGiveIdenticalBits) {
  const Mesh soup = random_soup(7, 400);
  const UvColorShader shader;
  // Clip-space z from x and y via the projection: random depths that also hit near and far.
  mat4 projection = test::w_from_z_projection();
  projection[0][2] = 0.9f;
  projection[1][2] = -0.7f;
  for (DerivativeMode derivatives : {DerivativeMode::Analytic, DerivativeMode::QuadDifferences}) {
    for (auto mode : {perspective::InterpolationMode::Exact, perspective::InterpolationMode::AffineSpans}) {
      RenderTarget targets[3];
      PassStats stats[3];
      for (int threads = 1; threads <= 3; ++threads) {
        PassDesc pass;
        for (int half = 0; half < 2; ++half) {
          DrawCall draw;
          draw.mesh = &soup;
          draw.shader = &shader;
          draw.cull = CullMode::None;
          draw.blend = half ? BlendMode::Alpha : BlendMode::Opaque;
          draw.depth_write = half == 0;
          draw.model = glm::translate(mat4(1.0f), vec3(0.1f * half, 0.0f, 0.0f));
          pass.draws.push_back(draw);
        }
        pass.projection = projection;
        PipelineOptions options;
        options.threads = threads;
        options.derivatives = derivatives;
        options.interpolation.mode = mode;
        options.tile_size = 16;
        targets[threads - 1] = RenderTarget::color_and_depth(200, 150);
        stats[threads - 1] = run_pass(targets[threads - 1], pass, options);
        ASSERT_TRUE(all_finite(targets[threads - 1]));
      }
      for (int k = 1; k < 3; ++k) {
        EXPECT_EQ(std::memcmp(targets[0].color.data(), targets[k].color.data(), targets[0].color.size() * sizeof(vec4)),
                  0);
        EXPECT_EQ(
            std::memcmp(targets[0].depth.data(), targets[k].depth.data(), targets[0].depth.size() * sizeof(float)), 0);
        EXPECT_EQ(stats[0].fragments_shaded, stats[k].fragments_shaded);
        EXPECT_EQ(stats[0].fragments_depth_rejected, stats[k].fragments_depth_rejected);
        EXPECT_EQ(stats[0].triangles_rasterized, stats[k].triangles_rasterized);
      }
      EXPECT_GT(stats[0].fragments_shaded, 10000u);
      EXPECT_GT(stats[0].triangles_clipped, 0u);
    }
  }
}

TEST(PipelineRobustness, HostileGeometryNeverProducesNanOrInf) {
  // Huge coordinates, degenerate triangles, vertices at the eye (w = 0), at w = 1e-30, behind
  // the eye, and triangles spanning the guard band, in one mesh.
  const float big = 1e30f;
  Mesh mesh = test::triangle_mesh(
      {{-big, -big, 1},
       {big, -big, 1},
       {0, big, 1},  // enormous, at w = 1
       {0, 0, 0},
       {1, 0, 1},
       {0, 1, 1},  // one vertex at the eye point
       {0.5f, 0.5f, 1e-30f},
       {-0.5f, 0.2f, 1},
       {0.1f, -0.7f, 2},  // w = 1e-30
       {0.2f, 0.2f, -1},
       {-0.5f, 0.5f, 1},
       {0.5f, -0.5f, 1},  // behind the eye
       {0.3f, 0.3f, 1},
       {0.3f, 0.3f, 1},
       {0.7f, 0.7f, 1},  // degenerate
       {-3e5f, 0.1f, 1},
       {3e5f, 0.2f, 1},
       {0.0f, 1e-7f, 1e-7f},  // guard band both sides
       {1e-38f, 1e-38f, 1e-38f},
       {2e-38f, 1e-38f, 1e-38f},
       {1e-38f, 3e-38f, 1e-38f}},  // tiny
      {{0, 0}, {1e30f, 0}, {0, -1e30f}, {0, 0}, {1, 0}, {0, 1}, {0, 0}, {1, 0}, {0, 1}, {0, 0}, {1, 0},
       {0, 1}, {0, 0},     {1, 0},      {0, 1}, {0, 0}, {5, 0}, {0, 7}, {0, 0}, {1, 0}, {0, 1}},
      {});
  for (std::uint32_t i = 0; i < mesh.positions.size(); ++i) mesh.indices.push_back(i);
  mesh.normals.assign(mesh.positions.size(), vec3(0, 0, 1));
  const UvColorShader shader;
  for (DerivativeMode derivatives : {DerivativeMode::Analytic, DerivativeMode::QuadDifferences}) {
    for (auto mode : {perspective::InterpolationMode::Exact, perspective::InterpolationMode::Affine,
                      perspective::InterpolationMode::AffineSpans}) {
      PassDesc pass = test::single_draw_pass(mesh, &shader);
      pass.projection = test::w_from_z_projection();
      pass.draws[0].periodic_u = true;
      PipelineOptions options;
      options.derivatives = derivatives;
      options.interpolation.mode = mode;
      RenderTarget target = RenderTarget::color_and_depth(64, 48);
      run_pass(target, pass, options);
      ASSERT_TRUE(all_finite(target));
    }
  }
  // The same mesh through a real perspective camera and a degenerate (singular) model matrix.
  PassDesc pass = test::single_draw_pass(mesh, &shader);
  pass.projection = glm::perspective(glm::radians(70.0f), 1.0f, 0.01f, 100.0f);
  pass.draws[0].model = glm::scale(mat4(1.0f), vec3(1.0f, 0.0f, -1.0f));
  RenderTarget target = RenderTarget::color_and_depth(32, 32);
  run_pass(target, pass, PipelineOptions{});
  EXPECT_TRUE(all_finite(target));
}

TEST(PipelineRobustness, ShaderNanNeverReachesTheTarget) {
  class NanShader : public FragmentShader {
   public:
    vec4 shade(const Fragment&, ShadingCounters&) const override {
      return vec4(std::nanf(""), std::numeric_limits<float>::infinity(), 0.5f, 1.0f);
    }
  };
  const Mesh mesh = ndc_rectangle(-1, -1, 1, 1, 0.0f);
  const NanShader shader;
  RenderTarget target = RenderTarget::color_and_depth(8, 8);
  run_pass(target, test::single_draw_pass(mesh, &shader), PipelineOptions{});
  EXPECT_TRUE(all_finite(target));
  EXPECT_EQ(target.color[0].b, 0.5f);
}

TEST(PipelineRobustness, EmptyTargetsAndMissingMeshesAreHarmless) {
  const Mesh mesh = ndc_rectangle(-1, -1, 1, 1, 0.0f);
  const test::ConstantShader white(vec4(1));
  RenderTarget empty;
  EXPECT_EQ(run_pass(empty, test::single_draw_pass(mesh, &white), PipelineOptions{}).fragments_shaded, 0u);
  PassDesc pass = test::single_draw_pass(mesh, &white);
  pass.draws[0].mesh = nullptr;
  RenderTarget target = RenderTarget::color_and_depth(4, 4);
  EXPECT_EQ(run_pass(target, pass, PipelineOptions{}).triangles_in, 0u);
  RenderTarget broken = RenderTarget::color_and_depth(4, 4);
  broken.depth.resize(3);
  EXPECT_THROW(run_pass(broken, test::single_draw_pass(mesh, &white), PipelineOptions{}), std::invalid_argument);
}

// ---- vertex stage -------------------------------------------------------------------------------

TEST(PipelineVertexStage, WorldAttributesFollowTheModelMatrix) {
  constexpr int n = 16;
  Mesh mesh = ndc_rectangle(-0.5f, -0.5f, 0.5f, 0.5f, 0.0f);
  mesh.normals.assign(4, vec3(0.0f, 0.0f, 1.0f));
  mesh.tangents.assign(4, vec4(1.0f, 0.0f, 0.0f, -1.0f));
  // Non-uniform scale and a shear: the normal must use the inverse transpose.
  mat4 model(1.0f);
  model[0] = vec4(2.0f, 0.0f, 0.0f, 0.0f);
  model[1] = vec4(0.0f, 1.0f, 0.0f, 0.0f);
  model[2] = vec4(1.0f, 0.0f, 0.5f, 0.0f);  // z feeds x: shear
  test::RecordingShader shader(n, n);
  PassDesc pass = test::single_draw_pass(mesh, &shader);
  pass.draws[0].model = model;
  pass.draws[0].needs_tangents = true;
  pass.projection = glm::ortho(-2.0f, 2.0f, -2.0f, 2.0f, -2.0f, 2.0f);
  RenderTarget target = RenderTarget::color_and_depth(n, n);
  run_pass(target, pass, PipelineOptions{});
  const Fragment& f = shader.at(n / 2, n / 2);
  ASSERT_EQ(shader.count(n / 2, n / 2), 1);
  // Normal: transpose(inverse(M3)) * (0, 0, 1). M3 = [[2,0,1],[0,1,0],[0,0,0.5]] (rows), whose
  // inverse has the rows (0.5, 0, -1), (0, 1, 0), (0, 0, 2); its transpose times z is the last
  // row, (0, 0, 2): still perpendicular to the image plane z = 0, while M3 itself would give
  // (1, 0, 0.5).
  EXPECT_NEAR(f.normal.x, 0.0f, 1e-6f);
  EXPECT_NEAR(f.normal.y, 0.0f, 1e-6f);
  EXPECT_NEAR(f.normal.z, 2.0f, 1e-6f);
  // Tangent: M3 * (1, 0, 0) = (2, 0, 0), handedness kept.
  EXPECT_NEAR(f.tangent.x, 2.0f, 1e-6f);
  EXPECT_NEAR(f.tangent.w, -1.0f, 1e-6f);
  // Position: world x = 2 x_object at the center pixel (object x ~ window center).
  const double x_world = ((n / 2 + 0.5) / n * 2.0 - 1.0) * 2.0;  // the ortho maps [-2, 2] to NDC
  EXPECT_NEAR(f.position.x, x_world, 1e-5);
  EXPECT_NEAR(f.position.z, 0.0f, 1e-6f);
  // Barycentrics sum to 1.
  EXPECT_NEAR(f.barycentric.x + f.barycentric.y + f.barycentric.z, 1.0f, 1e-6f);
}

}  // namespace
}  // namespace texel
