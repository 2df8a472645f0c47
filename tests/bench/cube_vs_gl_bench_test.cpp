// The cube panorama of `texel bench --vs-gl` (apps/texel/bench_gl_cube.hpp): its rows exist for
// every variant with finite, positive times, and texel's image agrees with GL's within what
// tests/glcheck/cube_map_vs_gl_test.cpp justifies for the same lookups. GL is the independent
// check; no timing is asserted beyond "finite and positive". Skips without OpenGL.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "apps/texel/bench_gl_cube.hpp"
#include "framework/texture/cube_sampling.hpp"
#include "glcheck/gl_renderer.hpp"

namespace texel::app {
namespace {

// Small enough for a test, large enough that every face, edge and corner is crossed (a face is
// about 128 pixels across at the equator); the bench's 256-texel faces.
constexpr int kWidth = 512;
constexpr int kHeight = 256;
constexpr int kFaceSize = 256;

struct Measured {
  bool available = false;
  std::string why_not;
  std::vector<CubeVsGlRow> rows;
};

// One measurement for the whole binary (it is the slow part), made on first use.
const Measured& measured() {
  static const Measured result = [] {
    Measured m;
    CubeVsGlOptions options;
    options.width = kWidth;
    options.height = kHeight;
    options.face_size = kFaceSize;
    options.repeat = 3;
    options.threads = 2;
    options.keep_images = true;
    try {
      m.rows = measure_cube_vs_gl(options);
      m.available = true;
    } catch (const gl::GlUnavailable& error) {
      m.why_not = error.what();
    }
    return m;
  }();
  return result;
}

#define TEXEL_REQUIRE_GL_PANORAMA()                     \
  const Measured& panorama = measured();                \
  if (!panorama.available) GTEST_SKIP() << "no OpenGL: " << panorama.why_not

const CubeVsGlRow* find_row(const std::vector<CubeVsGlRow>& rows, const std::string& variant) {
  for (const CubeVsGlRow& row : rows)
    if (row.variant == variant) return &row;
  return nullptr;
}

bool is_tie(vec3 d) {
  const float ax = std::fabs(d.x), ay = std::fabs(d.y), az = std::fabs(d.z);
  const float top = std::max({ax, ay, az});
  return int(ax == top) + int(ay == top) + int(az == top) >= 2;
}

// As tests/glcheck/cube_map_vs_gl_test.cpp: GL may round s and t differently (a reciprocal of
// |ma|), so nearest is compared only where (our) s and t are 1e-5 or more from a boundary
// between two texels; the face edges need no margin (both sides clamp to the edge texel).
bool near_texel_boundary(vec3 d, int face_size) {
  const vec2 st = cube_coord(d).st;
  for (float c : {st.x, st.y}) {
    const float scaled = c * float(face_size);
    const float boundary = std::round(scaled);
    if (boundary > 0.0f && boundary < float(face_size) && std::fabs(scaled - boundary) < 1e-5f * float(face_size))
      return true;
  }
  return false;
}

double max_channel_difference(vec4 a, vec4 b) {
  double worst = 0.0;
  for (int c = 0; c < 3; ++c) worst = std::max(worst, double(std::fabs(a[c] - b[c])));
  return worst;
}

// Hand-computed: pixel (0, 0) of a 4 x 2 panorama has longitude -3pi/4 and latitude pi/4, so
// (cos(pi/4) sin(-3pi/4), sin(pi/4), -cos(pi/4) cos(-3pi/4)) = (-1/2, sqrt(1/2), 1/2); pixel
// (2, 1) has longitude pi/4, latitude -pi/4: (1/2, -sqrt(1/2), -1/2).
TEST(CubePanorama, DirectionsFollowTheStatedConvention) {
  const std::vector<vec3> d = panorama_directions(4, 2);
  ASSERT_EQ(d.size(), 8u);
  const float r = std::sqrt(0.5f);
  const vec3 expected[2] = {{-0.5f, r, 0.5f}, {0.5f, -r, -0.5f}};
  const vec3 got[2] = {d[0], d[1 * 4 + 2]};
  for (int k = 0; k < 2; ++k)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[k][c], expected[k][c], 1e-6f) << "pixel " << k << " channel " << c;
}

// The panorama is meant to cross the whole cube: every face is selected by some pixel, and
// the cube itself is complete with values in [0, 1] (GL stores them exactly in RGBA32F).
TEST(CubePanorama, CoversEveryFaceOfACompleteCube) {
  const TextureCube cube = make_bench_cube(kFaceSize);
  ASSERT_TRUE(cube_is_complete(cube));
  for (const TextureLevel& face : cube.faces)
    for (const vec4& texel : face.texels)
      for (int c = 0; c < 4; ++c) ASSERT_TRUE(texel[c] >= 0.0f && texel[c] <= 1.0f);
  int hits[6] = {};
  for (const vec3& d : panorama_directions(kWidth, kHeight)) ++hits[int(cube_coord(d).face)];
  for (int f = 0; f < 6; ++f) EXPECT_GT(hits[f], kWidth * kHeight / 20) << "face " << f;
}

TEST(CubePanorama, RowsExistForEveryVariantWithFiniteTimes) {
  TEXEL_REQUIRE_GL_PANORAMA();
  ASSERT_EQ(panorama.rows.size(), 4u);
  for (const char* variant : {"nearest", "nearest seamless off", "linear", "linear seamless off"}) {
    const CubeVsGlRow* row = find_row(panorama.rows, variant);
    ASSERT_NE(row, nullptr) << variant;
    EXPECT_EQ(row->scene, "cube_panorama");
    EXPECT_EQ(row->lab, "environment");
    EXPECT_TRUE(row->compared);
    EXPECT_EQ(row->width, kWidth);
    EXPECT_EQ(row->height, kHeight);
    for (double ms : {row->texel_ms, row->gl_ms, row->ratio()})
      EXPECT_TRUE(std::isfinite(ms) && ms > 0.0) << variant << ": " << ms;
    for (double ms : {row->texel_cpu_ms, row->gl_cpu_ms})
      EXPECT_TRUE(std::isfinite(ms) && ms >= 0.0) << variant << ": " << ms;
    EXPECT_TRUE(std::isfinite(row->difference.pixels.rmse) && std::isfinite(row->difference.flip_mean)) << variant;
    EXPECT_EQ(row->difference.pixels.nonfinite_channels, 0) << variant;
    EXPECT_EQ(row->texel_image.width, kWidth);
    EXPECT_EQ(row->gl_image.height, kHeight);
    std::printf("cube panorama %-22s texel %8.3f ms  GL %8.3f ms  ratio %6.2f  max %.3g  >1/64 %.4f %%  FLIP %.4f\n",
                variant, row->texel_ms, row->gl_ms, row->ratio(), row->difference.pixels.max_abs,
                100.0 * double(row->pixels_over_tolerance) / (double(kWidth) * kHeight), row->difference.flip_mean);
  }
}

// Seamless linear: the glcheck test's 2/256 (filter weights to 8 bits, two lerp stages of
// values in [0, 1]); every pixel, ties included (the seamless value is continuous there). A
// wrong neighbour face or a missing corner average is off by about 0.3 with this cube's face
// colors. 2/256 < 1/64, so the row counts no pixel over the bench's tolerance either.
TEST(CubePanorama, SeamlessLinearAgreesWithGl) {
  TEXEL_REQUIRE_GL_PANORAMA();
  const CubeVsGlRow* row = find_row(panorama.rows, "linear");
  ASSERT_NE(row, nullptr);
  EXPECT_LE(row->difference.pixels.max_abs, 2.0 / 256.0)
      << "at pixel (" << row->difference.pixels.max_x << ", " << row->difference.pixels.max_y << ")";
  EXPECT_EQ(row->pixels_over_tolerance, 0);
}

// Seamless off, linear: the same 2/256 against GL with GL_TEXTURE_CUBE_MAP_SEAMLESS off, away
// from the exact tie directions (there the face chosen decides the value, and is GL's own
// choice). That GL really drew without seamless filtering shows in its own two images: the
// seams of this cube (faces of different colors) differ by far more than 2/256.
TEST(CubePanorama, SeamlessOffLinearAgreesWithGlSeamlessOff) {
  TEXEL_REQUIRE_GL_PANORAMA();
  const CubeVsGlRow* off = find_row(panorama.rows, "linear seamless off");
  const CubeVsGlRow* on = find_row(panorama.rows, "linear");
  ASSERT_TRUE(off != nullptr && on != nullptr);
  const std::vector<vec3> directions = panorama_directions(kWidth, kHeight);
  double worst = 0.0, gl_seam = 0.0;
  int ties = 0, over = 0;
  for (std::size_t k = 0; k < directions.size(); ++k) {
    gl_seam = std::max(gl_seam, max_channel_difference(off->gl_image.pixels[k], on->gl_image.pixels[k]));
    if (is_tie(directions[k])) {
      ++ties;
      continue;
    }
    const double difference = max_channel_difference(off->texel_image.pixels[k], off->gl_image.pixels[k]);
    worst = std::max(worst, difference);
    if (difference > 2.0 / 256.0) ++over;
  }
  std::printf("cube panorama linear seamless off: %d tie pixels left out, max difference %.3g elsewhere; GL seamless "
              "on vs off differ by up to %.3g\n",
              ties, worst, gl_seam);
  EXPECT_EQ(over, 0) << "worst " << worst;
  EXPECT_LE(off->pixels_over_tolerance, ties);
  EXPECT_GT(gl_seam, 0.1);
}

// Nearest (seamless on and off; GL clamps within the face either way): exactly GL's texel
// wherever s and t are clear of texel boundaries and the direction is no exact tie. The rows'
// pixels over 1/64 can only be among the pixels left out.
TEST(CubePanorama, NearestMatchesGlAwayFromTexelBoundaries) {
  TEXEL_REQUIRE_GL_PANORAMA();
  const std::vector<vec3> directions = panorama_directions(kWidth, kHeight);
  for (const char* variant : {"nearest", "nearest seamless off"}) {
    const CubeVsGlRow* row = find_row(panorama.rows, variant);
    ASSERT_NE(row, nullptr) << variant;
    int left_out = 0, compared = 0, mismatches = 0;
    for (std::size_t k = 0; k < directions.size(); ++k) {
      if (is_tie(directions[k]) || near_texel_boundary(directions[k], kFaceSize)) {
        ++left_out;
        continue;
      }
      ++compared;
      if (row->texel_image.pixels[k] != row->gl_image.pixels[k] && mismatches++ < 5)
        ADD_FAILURE() << variant << ": pixel (" << k % kWidth << ", " << k / kWidth << ") differs from GL";
    }
    const double total = double(kWidth) * kHeight;
    std::printf("cube panorama %s: %d compared exactly, %d mismatches; %d left out (%.4f %%); pixels over 1/64 in the "
                "row: %lld (%.4f %%)\n",
                variant, compared, mismatches, left_out, 100.0 * left_out / total, row->pixels_over_tolerance,
                100.0 * double(row->pixels_over_tolerance) / total);
    EXPECT_EQ(mismatches, 0) << variant;
    EXPECT_LE(row->pixels_over_tolerance, left_out) << variant;
    EXPECT_GT(compared, int(0.99 * total)) << variant;
  }
}

}  // namespace
}  // namespace texel::app
