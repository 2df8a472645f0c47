// Hidden graded tests of lab 04 (instructors only; left out of the student release): other
// seeds, larger maps and finer sine fields, larger bump scales, only mirrored charts.
#include "tests/04_bump/bump_grading.hpp"

namespace texel::bump_grading {
namespace {

TEXEL_GRADED_TEST(height_gradient_test("bump.hidden.height_gradient.large_maps",
                                       "height_gradient on maps up to 200 texels a side",
                                       [](std::uint64_t seed) {
                                         Random random(seed, 11);
                                         return gradient_random_cases(random, 4, 200, 500);
                                       }));
TEXEL_GRADED_TEST(height_gradient_sine_test("bump.hidden.height_gradient.sine_fine",
                                            "the central difference of a finer sine field (256 texels, f = 5)",
                                            [](std::uint64_t seed) {
                                              Random random(seed, 12);
                                              return gradient_sine_cases(random, 256, 0.25, 5.0, 300);
                                            }));
TEXEL_GRADED_TEST(bumped_normal_test("bump.hidden.bumped_normal.large_k", "bumped_normal with |k| up to 100",
                                     [](std::uint64_t seed) {
                                       Random random(seed, 13);
                                       return bump_random_cases(random, 500, 100.0);
                                     }));
TEXEL_GRADED_TEST(triangle_tangent_test("bump.hidden.triangle_tangent.mirrored", "triangle_tangent on random triangles",
                                        [](std::uint64_t seed) {
                                          Random random(seed, 14);
                                          return tangent_random_cases(random, 500, true);
                                        }));
TEXEL_GRADED_TEST(decode_normal_map_test("bump.hidden.decode_normal_map.random", "decode_normal_map on other random inputs",
                                         [](std::uint64_t seed) {
                                           Random random(seed, 15);
                                           return decode_random_cases(random, 600);
                                         }));
TEXEL_GRADED_TEST(displace_vertex_test("bump.hidden.displace_vertex.random", "displace_vertex on other random inputs",
                                       [](std::uint64_t seed) {
                                         Random random(seed, 16);
                                         return displace_random_cases(random, 500);
                                       }));

}  // namespace
}  // namespace texel::bump_grading
