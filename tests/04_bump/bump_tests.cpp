// Lab 04's visible graded tests: hand-computed cases, degenerate inputs and random inputs for
// every step, judged against the double-precision models of bump_grading.cpp; for L04.1 also
// the closed form of the central difference on a sampled sine height field.
#include "tests/04_bump/bump_grading.hpp"

namespace texel::bump_grading {
namespace {

// ---- L04.1 height_gradient --------------------------------------------------------------------
TEXEL_GRADED_TEST(height_gradient_test("bump.height_gradient.hand",
                                       "height_gradient on a ramp, a single bump, 1 x 1 and 2 x 1 maps; centers, edges, outside [0, 1]",
                                       [](std::uint64_t) { return gradient_hand_cases(); }));
TEXEL_GRADED_TEST(height_gradient_test("bump.height_gradient.random",
                                       "height_gradient on random maps at random uv in [-2, 3), both differences, random steps",
                                       [](std::uint64_t seed) {
                                         Random random(seed, 1);
                                         return gradient_random_cases(random, 6, 40, 400);
                                       }));
TEXEL_GRADED_TEST(height_gradient_sine_test("bump.height_gradient.sine_closed_form",
                                            "the central difference of h = A sin(2 pi f u) sin(2 pi f v) against its closed form",
                                            [](std::uint64_t seed) {
                                              Random random(seed, 2);
                                              return gradient_sine_cases(random, 64, 0.5, 2.0, 200);
                                            }));

// ---- L04.2 bumped_normal ----------------------------------------------------------------------
TEXEL_GRADED_TEST(bumped_normal_test("bump.bumped_normal.hand", "bumped_normal on planes with known slopes, k, and flipped normals",
                                     [](std::uint64_t) { return bump_hand_cases(); }));
TEXEL_GRADED_TEST(bumped_normal_test("bump.bumped_normal.random", "bumped_normal on random tangents, normals, gradients and k",
                                     [](std::uint64_t seed) {
                                       Random random(seed, 3);
                                       return bump_random_cases(random, 400, 3.0);
                                     }));
TEXEL_GRADED_TEST(bumped_normal_test("bump.bumped_normal.degenerate",
                                     "bumped_normal with n = 0, zero or parallel tangents, and a very large k",
                                     [](std::uint64_t seed) {
                                       Random random(seed, 4);
                                       return bump_degenerate_cases(random);
                                     }));

TEXEL_GRADED_TEST(bumped_normal_image_test("bump.bumped_normal.image_sine",
                                           "the bumped normals of a plane under a sine height field, half of it a mirrored chart",
                                           SineImage{}));

// ---- L04.3 triangle_tangent -------------------------------------------------------------------
TEXEL_GRADED_TEST(triangle_tangent_test("bump.triangle_tangent.hand",
                                        "triangle_tangent on axis-aligned, stretched, sheared and mirrored uv charts",
                                        [](std::uint64_t) { return tangent_hand_cases(); }));
TEXEL_GRADED_TEST(triangle_tangent_test("bump.triangle_tangent.random",
                                        "triangle_tangent on random triangles, half of them with mirrored uv",
                                        [](std::uint64_t seed) {
                                          Random random(seed, 5);
                                          return tangent_random_cases(random, 300, true);
                                        }));
TEXEL_GRADED_TEST(triangle_tangent_test("bump.triangle_tangent.degenerate",
                                        "triangle_tangent with equal or collinear uv, and a triangle that is a point",
                                        [](std::uint64_t seed) {
                                          Random random(seed, 6);
                                          return tangent_degenerate_cases(random);
                                        }));

// ---- L04.4 decode_normal_map ------------------------------------------------------------------
TEXEL_GRADED_TEST(decode_normal_map_test("bump.decode_normal_map.hand",
                                         "decode_normal_map on axis texels, OpenGL and DirectX green, both handednesses",
                                         [](std::uint64_t) { return decode_hand_cases(); }));
TEXEL_GRADED_TEST(decode_normal_map_test("bump.decode_normal_map.random",
                                         "decode_normal_map on random texels, normals and tangents that are not perpendicular",
                                         [](std::uint64_t seed) {
                                           Random random(seed, 7);
                                           return decode_random_cases(random, 400);
                                         }));

// ---- L04.5 displace_vertex --------------------------------------------------------------------
TEXEL_GRADED_TEST(displace_vertex_test("bump.displace_vertex.hand",
                                       "displace_vertex with unit and non-unit normals, a midlevel, n = 0",
                                       [](std::uint64_t) { return displace_hand_cases(); }));
TEXEL_GRADED_TEST(displace_vertex_test("bump.displace_vertex.random", "displace_vertex on random vertices, normals, heights and scales",
                                       [](std::uint64_t seed) {
                                         Random random(seed, 8);
                                         return displace_random_cases(random, 300);
                                       }));

}  // namespace
}  // namespace texel::bump_grading
