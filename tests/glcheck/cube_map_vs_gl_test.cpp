// texel's cube lookup (framework/texture/cube_sampling.hpp) against OpenGL's, through
// glcheck/gl_cube_probe.hpp: a random RGBA32F cube, GL_TEXTURE_CUBE_MAP_SEAMLESS on, and a few
// thousand directions (random ones, directions just beside every edge and corner, and the exact
// tie directions on them), for nearest and linear filtering.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "framework/texture/cube_sampling.hpp"
#include "glcheck/gl_cube_probe.hpp"
#include "tests/glcheck/gl_test_support.hpp"

namespace texel::gl::testing {
namespace {

// The process's probe, made on first use; null if GL is unavailable, with the reason.
GlCubeProbe* shared_probe(std::string* why_not) {
  static std::string reason;
  static std::unique_ptr<GlCubeProbe> probe = try_make_cube_probe(&reason);
  if (!probe && why_not != nullptr) *why_not = reason;
  return probe.get();
}

#define TEXEL_REQUIRE_GL_CUBE(probe_variable)                                \
  std::string texel_gl_cube_why_not;                                         \
  GlCubeProbe* probe_variable = shared_probe(&texel_gl_cube_why_not);        \
  if (probe_variable == nullptr) GTEST_SKIP() << texel_gl_cube_why_not

constexpr int face_size = 8;

TextureCube random_cube() {
  TextureCube cube;
  cube.name = "random";
  for (int f = 0; f < 6; ++f) cube.faces[f] = random_level(face_size, face_size, 101u + unsigned(f));
  return cube;
}

struct Direction {
  vec3 d;
  bool tie;  // two or three components share the largest magnitude
};

bool is_tie(vec3 d) {
  const float ax = std::fabs(d.x), ay = std::fabs(d.y), az = std::fabs(d.z);
  const float top = std::max({ax, ay, az});
  return int(ax == top) + int(ay == top) + int(az == top) >= 2;
}

// Random directions, every edge and corner exactly (at mid-texel points along the edges, and
// scaled by 2^-100 and 2^100), and directions 1e-3 and 1e-6 (relative) beside them.
std::vector<Direction> probe_directions() {
  std::vector<vec3> list;
  std::uint32_t state = 777u;
  auto next = [&state] {
    state = state * 1664525u + 1013904223u;
    return float(state >> 8) / float(1u << 24) * 2.0f - 1.0f;
  };
  for (int k = 0; k < 3000; ++k) list.push_back(vec3(next(), next(), next()));
  for (int f = 0; f < 3; ++f)
    for (float sign : {1.0f, -1.0f}) {
      vec3 axis(0.0f);
      axis[f] = sign;
      list.push_back(axis);
    }
  const int pairs[3][3] = {{0, 1, 2}, {0, 2, 1}, {1, 2, 0}};
  for (const auto& pair : pairs)
    for (float sp : {1.0f, -1.0f})
      for (float sq : {1.0f, -1.0f}) {
        for (int m = 0; m < face_size; ++m) {
          vec3 d;
          d[pair[0]] = sp;
          d[pair[1]] = sq;
          d[pair[2]] = float(2 * m + 1) / float(face_size) - 1.0f;  // a texel center along the edge
          for (float scale : {1.0f, 0x1p-100f, 0x1p100f}) list.push_back(d * scale);
        }
        for (int m = 1; m < 32; ++m) {
          vec3 d;
          d[pair[0]] = sp;
          d[pair[1]] = sq;
          d[pair[2]] = -1.0f + 2.0f * float(m) / 32.0f;
          for (float nudge : {1e-3f, 1e-6f}) {
            vec3 a = d, b = d;
            a[pair[1]] *= 1.0f - nudge;
            b[pair[0]] *= 1.0f - nudge;
            list.push_back(a);
            list.push_back(b);
          }
        }
      }
  for (int corner = 0; corner < 8; ++corner) {
    const vec3 sign((corner & 1) ? 1.0f : -1.0f, (corner & 2) ? 1.0f : -1.0f, (corner & 4) ? 1.0f : -1.0f);
    for (float scale : {1.0f, 0x1p-100f, 0x1p100f}) list.push_back(sign * scale);
    for (float nudge : {1e-3f, 1e-6f})
      for (int axis = 0; axis < 3; ++axis) {
        vec3 d = sign * (1.0f - nudge);
        d[axis] = sign[axis];
        list.push_back(d);
        d = sign;
        d[axis] *= 1.0f - nudge;
        list.push_back(d);
      }
  }
  std::vector<Direction> directions;
  for (const vec3& d : list) directions.push_back({d, is_tie(d)});
  return directions;
}

double max_channel_difference(vec4 a, vec4 b) {
  double worst = 0.0;
  for (int c = 0; c < 4; ++c) worst = std::max(worst, double(std::fabs(a[c] - b[c])));
  return worst;
}

// Linear, every direction (ties included: the seamless value is continuous, so the tie rule
// cannot change it). The spec leaves the filter's precision open; the tolerance allows weights
// computed to 8 bits (as GlConventions.BilinearQuadAtTexelCentersReproducesTheTexture does):
// a weight off by at most 1/256 moves a lerp of values in [0, 1] by at most 1/256, and the
// footprint is two lerp stages (alpha, then beta; the row values also lie in [0, 1]), so
// 2/256 bounds the difference. (llvmpipe on RGBA32F measures about 1e-6.) A wrong neighbour
// face, a flipped edge or a missing corner average is off by about a third with random texels.
TEST(GlCubeMap, SeamlessLinearMatchesOurLookup) {
  TEXEL_REQUIRE_GL_CUBE(probe);
  const TextureCube cube = random_cube();
  const std::vector<Direction> directions = probe_directions();
  std::vector<vec3> list;
  for (const Direction& d : directions) list.push_back(d.d);
  const std::vector<vec4> gl = probe->sample(cube, list, {Filter::Linear, true});
  ASSERT_EQ(gl.size(), list.size());
  const double tolerance = 2.0 / 256.0;
  double worst = 0.0, worst_tie = 0.0;
  std::size_t worst_index = 0;
  int over = 0;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const double difference = max_channel_difference(sample_cube(cube, list[k], {Filter::Linear, true}), gl[k]);
    if (difference > tolerance) ++over;
    if (directions[k].tie) worst_tie = std::max(worst_tie, difference);
    if (difference > worst) {
      worst = difference;
      worst_index = k;
    }
  }
  std::printf("glcheck cube linear: %zu directions (%s), max difference %.3g (ties %.3g) at (%.9g, %.9g, %.9g)\n",
              list.size(), probe->description().c_str(), worst, worst_tie, list[worst_index].x, list[worst_index].y,
              list[worst_index].z);
  RecordProperty("cube linear max difference", std::to_string(worst));
  EXPECT_EQ(over, 0) << "directions where linear differs from GL by more than 2/256; worst " << worst;
}

// Nearest on RGBA32F textures and targets is exact: the same texel or not. Directions whose s
// or t (in our computation) lies within 1e-5 of a boundary between two texels (k/N, 0 < k < N)
// are left out, since GL may compute s and t with a different rounding (a reciprocal of |ma|).
// The face edges s, t = 0, 1 need no such margin: both sides of them clamp to the same edge
// texel. The exact tie directions are left out here and checked on their own below, against
// the texel each tied face would give.
TEST(GlCubeMap, NearestMatchesOurLookupAwayFromTexelBoundaries) {
  TEXEL_REQUIRE_GL_CUBE(probe);
  const TextureCube cube = random_cube();
  const std::vector<Direction> directions = probe_directions();
  std::vector<vec3> list;
  for (const Direction& d : directions) list.push_back(d.d);
  const std::vector<vec4> gl = probe->sample(cube, list, {Filter::Nearest, true});
  ASSERT_EQ(gl.size(), list.size());
  int compared = 0, near_boundary = 0, ties = 0, mismatches = 0;
  for (std::size_t k = 0; k < list.size(); ++k) {
    if (directions[k].tie) {
      ++ties;
      continue;
    }
    const vec2 st = cube_coord(list[k]).st;
    bool close = false;
    for (float c : {st.x, st.y}) {
      const float scaled = c * float(face_size);
      const float boundary = std::round(scaled);
      close = close || (boundary > 0.0f && boundary < float(face_size) &&
                        std::fabs(scaled - boundary) < 1e-5f * float(face_size));
    }
    if (close) {
      ++near_boundary;
      continue;
    }
    ++compared;
    const vec4 ours = sample_cube(cube, list[k], {Filter::Nearest, true});
    if (ours != gl[k] && mismatches++ < 5)
      ADD_FAILURE() << "direction (" << list[k].x << ", " << list[k].y << ", " << list[k].z << "): ours ("
                    << ours.r << ", " << ours.g << ", " << ours.b << "), GL (" << gl[k].r << ", " << gl[k].g << ", "
                    << gl[k].b << ")";
  }
  std::printf("glcheck cube nearest: %d compared, %d left out within 1e-5 of a boundary between texels, %d ties apart, "
              "%d mismatches\n",
              compared, near_boundary, ties, mismatches);
  RecordProperty("cube nearest compared", std::to_string(compared));
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(compared, 2500);
}

// Which face GL picks on ties. For each exact tie direction (edge points at texel centers
// along the edge, corners, and both scaled by 2^+-100), the candidate values are the nearest
// texels our lookup gives when one tied component is made one ulp larger (that face then wins
// outright; s and t move by an ulp, and the texel centers along the edge keep them away from
// boundaries). GL's value is matched against the candidates, and the winning axis tallied.
// Our rule (Vulkan's) is z over y over x.
TEST(GlCubeMap, NearestTieBreaksFollowZOverYOverX) {
  TEXEL_REQUIRE_GL_CUBE(probe);
  const TextureCube cube = random_cube();
  std::vector<vec3> ties;
  for (const Direction& d : probe_directions())
    if (d.tie) ties.push_back(d.d);
  const std::vector<vec4> gl = probe->sample(cube, ties, {Filter::Nearest, true});
  int tally[3] = {0, 0, 0};
  int ambiguous = 0, unmatched = 0, ours_differs = 0;
  for (std::size_t k = 0; k < ties.size(); ++k) {
    const vec3 d = ties[k];
    const float top = std::max({std::fabs(d.x), std::fabs(d.y), std::fabs(d.z)});
    int matches = 0, matched_axis = -1;
    for (int axis = 0; axis < 3; ++axis) {
      if (std::fabs(d[axis]) != top) continue;
      vec3 nudged = d;
      nudged[axis] = std::nextafter(d[axis], 2.0f * d[axis]);
      if (sample_cube(cube, nudged, {Filter::Nearest, true}) == gl[k]) {
        ++matches;
        matched_axis = axis;
      }
    }
    if (matches == 0) ++unmatched;
    else if (matches > 1) ++ambiguous;
    else ++tally[matched_axis];
    if (sample_cube(cube, d, {Filter::Nearest, true}) != gl[k]) ++ours_differs;
  }
  std::printf("glcheck cube ties: %zu tie directions; GL picked x %d, y %d, z %d; %d ambiguous, %d matching no "
              "tied face; ours differs from GL on %d\n",
              ties.size(), tally[0], tally[1], tally[2], ambiguous, unmatched, ours_differs);
  EXPECT_EQ(unmatched, 0);
  EXPECT_EQ(ours_differs, 0) << "GL (" << probe->description() << ") breaks ties differently from z > y > x";
}

// Without seamless filtering GL filters each face on its own with the wrap mode (clamp to
// edge): our `seamless = false` mode must agree, with the same 2/256 as above.
TEST(GlCubeMap, NonSeamlessLinearMatchesOurClampedFaces) {
  TEXEL_REQUIRE_GL_CUBE(probe);
  const TextureCube cube = random_cube();
  std::vector<vec3> list;
  for (const Direction& d : probe_directions())
    if (!d.tie) list.push_back(d.d);  // on a tie the face matters here, and is GL's own choice
  const std::vector<vec4> gl = probe->sample(cube, list, {Filter::Linear, false});
  double worst = 0.0;
  int over = 0;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const double difference = max_channel_difference(sample_cube(cube, list[k], {Filter::Linear, false}), gl[k]);
    worst = std::max(worst, difference);
    if (difference > 2.0 / 256.0) ++over;
  }
  std::printf("glcheck cube linear, not seamless: %zu directions, max difference %.3g\n", list.size(), worst);
  EXPECT_EQ(over, 0) << "worst " << worst;
}

}  // namespace
}  // namespace texel::gl::testing
