// Cube-map face selection, face coordinates and filtering (framework/texture/cube_sampling.hpp),
// against values worked out by hand from the table of OpenGL 4.6 §8.13 / Vulkan's "Cube Map
// Face Selection", and Vulkan's tie rule (z wins over y and x, y wins over x).
#include "framework/texture/cube_sampling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "tests/framework/texture/cube_face_points.hpp"
#include "tests/framework/texture/texture_test_support.hpp"

namespace texel {
namespace {

using testing::describe;
using testing::finite4;
using testing::near4;
using testing::face_point;

const char* face_name(CubeFace face) {
  static const char* names[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
  return names[int(face)];
}

// The center of texel (i, j) of an N x N face, on the cube: s = (i + 1/2) / N, sc = 2 s - 1.
dvec3 texel_center(int face, int i, int j, int n) {
  return face_point(face, 2.0 * (i + 0.5) / n - 1.0, 2.0 * (j + 0.5) / n - 1.0);
}

// A cube whose texels hold their own center as a point on the cube (alpha 1): a filtered
// value then says which texels were mixed, and with what weights.
TextureCube position_cube(int n) {
  TextureCube cube;
  cube.name = "positions";
  for (int f = 0; f < 6; ++f)
    cube.faces[f] = testing::level_from(n, n, [&](int i, int j) { return vec4(vec3(texel_center(f, i, j, n)), 1.0f); });
  return cube;
}

// A cube whose texel (i, j) of face f reads (f, i, j, 1).
TextureCube coded_cube(int n) {
  TextureCube cube;
  for (int f = 0; f < 6; ++f)
    cube.faces[f] = testing::level_from(n, n, [&](int i, int j) { return vec4(float(f), float(i), float(j), 1.0f); });
  return cube;
}

::testing::AssertionResult selects(vec3 direction, CubeFace face, vec2 st) {
  const CubeCoord got = cube_coord(direction);
  if (got.face != face || got.st != st)
    return ::testing::AssertionFailure() << "direction (" << direction.x << ", " << direction.y << ", " << direction.z
                                         << ") gave face " << face_name(got.face) << " at (" << got.st.x << ", "
                                         << got.st.y << "), expected " << face_name(face) << " at (" << st.x << ", "
                                         << st.y << ")";
  return ::testing::AssertionSuccess();
}

// ---- face selection and (s, t) -------------------------------------------------------------

TEST(CubeCoord, TheSixAxesHitTheirFaceCenters) {
  EXPECT_TRUE(selects({1, 0, 0}, CubeFace::PositiveX, {0.5f, 0.5f}));
  EXPECT_TRUE(selects({-1, 0, 0}, CubeFace::NegativeX, {0.5f, 0.5f}));
  EXPECT_TRUE(selects({0, 1, 0}, CubeFace::PositiveY, {0.5f, 0.5f}));
  EXPECT_TRUE(selects({0, -1, 0}, CubeFace::NegativeY, {0.5f, 0.5f}));
  EXPECT_TRUE(selects({0, 0, 1}, CubeFace::PositiveZ, {0.5f, 0.5f}));
  EXPECT_TRUE(selects({0, 0, -1}, CubeFace::NegativeZ, {0.5f, 0.5f}));
  // Length does not matter: only sc / |ma| does.
  EXPECT_TRUE(selects({0, 0, -1e-30f}, CubeFace::NegativeZ, {0.5f, 0.5f}));
  EXPECT_TRUE(selects({3e38f, 0, 0}, CubeFace::PositiveX, {0.5f, 0.5f}));
}

// One direction per face, off the axis; s = (sc/|ma| + 1)/2, t = (tc/|ma| + 1)/2 from the table:
//   +X ( 2, 0.5, -1): sc = -z =  1,   tc = -y = -0.5, |ma| = 2  ->  s = 0.75,  t = 0.375
//   -X (-2, 0.5, -1): sc = +z = -1,   tc = -y = -0.5, |ma| = 2  ->  s = 0.25,  t = 0.375
//   +Y (0.5, 2, -1):  sc = +x = 0.5,  tc = +z = -1,   |ma| = 2  ->  s = 0.625, t = 0.25
//   -Y (0.5, -2, -1): sc = +x = 0.5,  tc = -z =  1,   |ma| = 2  ->  s = 0.625, t = 0.75
//   +Z (0.5, -1, 2):  sc = +x = 0.5,  tc = -y =  1,   |ma| = 2  ->  s = 0.625, t = 0.75
//   -Z (0.5, -1, -2): sc = -x = -0.5, tc = -y =  1,   |ma| = 2  ->  s = 0.375, t = 0.75
TEST(CubeCoord, OffAxisDirectionsFollowTheSpecTable) {
  EXPECT_TRUE(selects({2, 0.5f, -1}, CubeFace::PositiveX, {0.75f, 0.375f}));
  EXPECT_TRUE(selects({-2, 0.5f, -1}, CubeFace::NegativeX, {0.25f, 0.375f}));
  EXPECT_TRUE(selects({0.5f, 2, -1}, CubeFace::PositiveY, {0.625f, 0.25f}));
  EXPECT_TRUE(selects({0.5f, -2, -1}, CubeFace::NegativeY, {0.625f, 0.75f}));
  EXPECT_TRUE(selects({0.5f, -1, 2}, CubeFace::PositiveZ, {0.625f, 0.75f}));
  EXPECT_TRUE(selects({0.5f, -1, -2}, CubeFace::NegativeZ, {0.375f, 0.75f}));
}

// On an edge two components tie: z beats x and y, y beats x. Every edge, with (s, t) from the
// winning face's row of the table (the losing component sits at s or t = 0 or 1).
TEST(CubeCoord, EdgeTiesGoToZThenY) {
  // The four edges around +Z and the four around -Z: z wins.
  EXPECT_TRUE(selects({1, 0, 1}, CubeFace::PositiveZ, {1.0f, 0.5f}));
  EXPECT_TRUE(selects({-1, 0, 1}, CubeFace::PositiveZ, {0.0f, 0.5f}));
  EXPECT_TRUE(selects({0, 1, 1}, CubeFace::PositiveZ, {0.5f, 0.0f}));
  EXPECT_TRUE(selects({0, -1, 1}, CubeFace::PositiveZ, {0.5f, 1.0f}));
  EXPECT_TRUE(selects({1, 0, -1}, CubeFace::NegativeZ, {0.0f, 0.5f}));
  EXPECT_TRUE(selects({-1, 0, -1}, CubeFace::NegativeZ, {1.0f, 0.5f}));
  EXPECT_TRUE(selects({0, 1, -1}, CubeFace::NegativeZ, {0.5f, 0.0f}));
  EXPECT_TRUE(selects({0, -1, -1}, CubeFace::NegativeZ, {0.5f, 1.0f}));
  // The four edges in the plane z = 0: y wins over x (+Y: sc = x, tc = z; -Y: sc = x, tc = -z).
  EXPECT_TRUE(selects({1, 1, 0}, CubeFace::PositiveY, {1.0f, 0.5f}));
  EXPECT_TRUE(selects({-1, 1, 0}, CubeFace::PositiveY, {0.0f, 0.5f}));
  EXPECT_TRUE(selects({1, -1, 0}, CubeFace::NegativeY, {1.0f, 0.5f}));
  EXPECT_TRUE(selects({-1, -1, 0}, CubeFace::NegativeY, {0.0f, 0.5f}));
  // Off the middle of an edge too: (0.5, 2, 2) ties y and z, so +Z with sc = 0.5, tc = -2.
  EXPECT_TRUE(selects({0.5f, 2, 2}, CubeFace::PositiveZ, {0.625f, 0.0f}));
  EXPECT_TRUE(selects({2, 2, 0.5f}, CubeFace::PositiveY, {1.0f, 0.625f}));
}

// At a corner all three tie and z wins: +Z has s = (x + 1)/2, t = (1 - y)/2; -Z has
// s = (1 - x)/2, t = (1 - y)/2.
TEST(CubeCoord, CornerTiesGoToZ) {
  for (int corner = 0; corner < 8; ++corner) {
    const float x = (corner & 1) ? 1.0f : -1.0f;
    const float y = (corner & 2) ? 1.0f : -1.0f;
    const float z = (corner & 4) ? 1.0f : -1.0f;
    const vec2 st = z > 0 ? vec2((x + 1) / 2, (1 - y) / 2) : vec2((1 - x) / 2, (1 - y) / 2);
    EXPECT_TRUE(selects({x, y, z}, z > 0 ? CubeFace::PositiveZ : CubeFace::NegativeZ, st));
    EXPECT_TRUE(selects({x * 0x1p-140f, y * 0x1p-140f, z * 0x1p-140f}, z > 0 ? CubeFace::PositiveZ : CubeFace::NegativeZ, st))
        << "denormal corner";
  }
}

TEST(CubeCoord, ZeroAndNonFiniteDirectionsStayFinite) {
  EXPECT_TRUE(selects({0, 0, 0}, CubeFace::PositiveZ, {0.5f, 0.5f}));
  EXPECT_TRUE(selects({-0.0f, -0.0f, -0.0f}, CubeFace::PositiveZ, {0.5f, 0.5f}));
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (vec3 d : {vec3(inf, inf, 1), vec3(nan, 0, 0), vec3(1, nan, 2), vec3(-inf, 0, 0), vec3(inf, -inf, inf)}) {
    const vec2 st = cube_coord(d).st;
    EXPECT_TRUE(st.x >= 0.0f && st.x <= 1.0f && st.y >= 0.0f && st.y <= 1.0f) << st.x << ", " << st.y;
  }
}

// ---- face (s, t) -> texel ------------------------------------------------------------------

// On +Z, (-0.6, -0.6, 1) has s = 0.2, t = 0.8: on a 4 x 4 face, column floor(0.8) = 0 and row
// floor(3.2) = 3, the top row (t = 0 is row j = 0). On -Y, (0.6, -1, -0.1): s = 0.8, t = -z/|y|
// mapped = (0.1 + 1)/2 = 0.55: texel (3, 2).
TEST(CubeSampling, NearestReadsTheTexelUnderSAndTWithRowZeroAtTZero) {
  const TextureCube cube = coded_cube(4);
  const CubeSampleOptions nearest{Filter::Nearest, true};
  EXPECT_EQ(sample_cube(cube, {-0.6f, -0.6f, 1.0f}, nearest), vec4(4, 0, 3, 1));
  EXPECT_EQ(sample_cube(cube, {0.6f, -1.0f, -0.1f}, nearest), vec4(3, 3, 2, 1));
  // s = 1 (the edge, a tie given to +Z) clamps to column 3; t = 1/2 is the boundary between
  // rows 1 and 2 and floor gives row 2.
  EXPECT_EQ(sample_cube(cube, {1.0f, 0.0f, 1.0f}, nearest), vec4(4, 3, 2, 1));
}

// At a texel center the bilinear weights are (1, 0): the texel itself. s N - 1/2 carries a
// rounding error of a few ulps of N (here N = 8: about 1e-6), times a texel difference of at
// most 2 in the position cube: 1e-5 bounds it.
TEST(CubeSampling, BilinearAtTexelCentersReturnsTheTexel) {
  const int n = 8;
  const TextureCube cube = position_cube(n);
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const vec3 direction = vec3(texel_center(f, i, j, n));
        EXPECT_TRUE(near4(sample_cube(cube, direction), cube.faces[f].at(i, j), 1e-5f))
            << "face " << f << " texel (" << i << ", " << j << ")";
      }
}

// Every texel one step beyond an edge must be the adjacent face's texel that touches that
// edge at the same place along it: then the two centers are each 1/N from the edge (on the
// [-1, 1] cube) at the same position along it, on faces at a right angle, so they are
// sqrt(2)/N apart. A wrong neighbour face, or one read in the flipped direction along the
// edge, is further away (N = 5: only the middle texel of a flipped edge would pass).
TEST(CubeSampling, TexelsBeyondAnEdgeComeFromTheTouchingTexelOfTheAdjacentFace) {
  const int n = 5;
  const TextureCube cube = position_cube(n);
  int checked = 0;
  for (int f = 0; f < 6; ++f) {
    for (int k = 0; k < n; ++k) {
      const int outside[4][2] = {{-1, k}, {n, k}, {k, -1}, {k, n}};
      const int inside[4][2] = {{0, k}, {n - 1, k}, {k, 0}, {k, n - 1}};
      for (int e = 0; e < 4; ++e) {
        vec4 got;
        ASSERT_TRUE(cube_edge_texel(cube, CubeFace(f), outside[e][0], outside[e][1], got));
        const dvec3 p = texel_center(f, inside[e][0], inside[e][1], n);
        const dvec3 q = dvec3(vec3(got));
        const double distance = glm::length(p - q);
        EXPECT_NEAR(distance, std::sqrt(2.0) / n, 1e-6)
            << "face " << f << " texel (" << outside[e][0] << ", " << outside[e][1] << ") read the texel at "
            << describe(got);
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 6 * 4 * n);
  vec4 unused;
  EXPECT_FALSE(cube_edge_texel(cube, CubeFace::PositiveX, -1, -1, unused)) << "a corner has no single texel";
  EXPECT_FALSE(cube_edge_texel(cube, CubeFace::PositiveX, n + 1, 0, unused)) << "two steps out";
}

// (0.1, 1, 1) ties y and z: +Z, s = 0.55, t = 0 (the edge with +Y). On a 4 x 4 face,
// u = 0.55 * 4 - 1/2 = 1.7 (columns 1 and 2, alpha = 0.7) and v = -1/2 (row -1, beyond the
// edge, and row 0, beta = 0.5). +Z's row 0 has centers (x, 0.75, 1) with x = -0.25, 0.25;
// the texels across on +Y have centers (x, 1, 0.75). So the value is
//   0.5 (0.3 (-0.25, 0.75, 1) + 0.7 (0.25, 0.75, 1)) + 0.5 (same x, 1, 0.75) = (0.1, 0.875, 0.875).
TEST(CubeSampling, BilinearAcrossAnEdgeMixesTheNeighbourFacesTexels) {
  const TextureCube cube = position_cube(4);
  EXPECT_TRUE(near4(sample_cube(cube, {0.1f, 1.0f, 1.0f}), vec4(0.1f, 0.875f, 0.875f, 1.0f), 1e-6f));
  // The same point from the +Y side, a hair inside +Y: (0.1, 1, 1 - 1e-6) gives the same value
  // up to the change of the position over that distance (about 1e-6).
  EXPECT_TRUE(near4(sample_cube(cube, {0.1f, 1.0f, 1.0f - 1e-6f}), vec4(0.1f, 0.875f, 0.875f, 1.0f), 1e-5f));
  // Constant faces: half +X, half -Z at +X's s = 1 edge (sc = -z = |x|), e.g. (1, 0, -0.999):
  // s = (0.999 + 1)/2 = 0.9995, u = 4 s - 1/2 = 3.498, so 0.502 of +X and 0.498 of -Z.
  TextureCube constant;
  for (int f = 0; f < 6; ++f) constant.faces[f] = TextureLevel(4, 4, vec4(float(f), float(f * f), 0.0f, 1.0f));
  const float w = 0.498f;
  EXPECT_TRUE(near4(sample_cube(constant, {1.0f, 0.0f, -0.999f}), (1 - w) * vec4(0, 0, 0, 1) + w * vec4(5, 25, 0, 1), 2e-4f));
}

// At the corner (1, 1, 1) (+Z, s = 1, t = 0) the footprint holds +Z's texel (N-1, 0), the +X
// and +Y texels across its two edges, and the corner texel, the average of those three; with
// alpha = beta = 1/2 the value is their mean. Each of them has two coordinates 1 - 1/N and one
// 1, so the mean is 1 - 2/(3N) in every coordinate: 5/6 for N = 4.
TEST(CubeSampling, BilinearAtACubeCornerAveragesTheThreeCornerTexels) {
  const TextureCube cube = position_cube(4);
  const float expected = 1.0f - 2.0f / 12.0f;
  for (int corner = 0; corner < 8; ++corner) {
    const vec3 sign((corner & 1) ? 1.0f : -1.0f, (corner & 2) ? 1.0f : -1.0f, (corner & 4) ? 1.0f : -1.0f);
    EXPECT_TRUE(near4(sample_cube(cube, sign), vec4(expected * sign, 1.0f), 1e-6f)) << "corner " << corner;
  }
}

// Without seamless filtering the footprint is clamped inside the face: at +Z's t = 0 edge the
// row beyond repeats row 0, so (0.1, 1, 1) reads only +Z texels.
TEST(CubeSampling, NonSeamlessClampsInsideTheFace) {
  const TextureCube cube = position_cube(4);
  const CubeSampleOptions clamped{Filter::Linear, false};
  EXPECT_TRUE(near4(sample_cube(cube, {0.1f, 1.0f, 1.0f}, clamped), vec4(0.1f, 0.75f, 1.0f, 1.0f), 1e-6f));
}

TEST(CubeSampling, EveryFaceSizeFromOneTexelUpGivesFiniteValuesAndIncompleteCubesGiveZero) {
  for (int n : {1, 2, 3}) {
    const TextureCube cube = position_cube(n);
    for (vec3 d : {vec3(1, 1, 1), vec3(-1, 1, 0), vec3(0.3f, -0.2f, 1), vec3(0), vec3(1e-45f, 0, -1e-45f)}) {
      for (Filter filter : {Filter::Nearest, Filter::Linear}) {
        const vec4 value = sample_cube(cube, d, {filter, true});
        EXPECT_TRUE(finite4(value)) << "n = " << n;
        // Every texel center lies in [-1, 1]^3, and so does any average of them.
        for (int c = 0; c < 3; ++c) EXPECT_LE(std::abs(value[c]), 1.0f + 1e-6f);
      }
    }
  }
  TextureCube ragged = position_cube(4);
  ragged.faces[3] = TextureLevel(4, 3);
  EXPECT_FALSE(cube_is_complete(ragged));
  EXPECT_EQ(sample_cube(ragged, {0, -1, 0}), vec4(0.0f));
  EXPECT_FALSE(cube_is_complete(TextureCube{}));
  EXPECT_EQ(sample_cube(TextureCube{}, {0, 0, 1}), vec4(0.0f));
}

}  // namespace
}  // namespace texel
