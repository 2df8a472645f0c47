#pragma once
// Cube-map lookup: which face a direction hits, where on that face, and the filtered value.
//
// Face selection and face coordinates follow the table of OpenGL 4.6 core §8.13 ("Cube Map
// Texture Selection"; Vulkan 1.x "Cube Map Face Selection" has the same table):
//
//   major axis   face   sc     tc     ma
//   +x           +X     -z     -y     x
//   -x           -X     +z     -y     x
//   +y           +Y     +x     +z     y
//   -y           -Y     +x     -z     y
//   +z           +Z     +x     -y     z
//   -z           -Z     -x     -y     z
//
//   s = (sc / |ma| + 1) / 2,   t = (tc / |ma| + 1) / 2,   both in [0, 1].
//
// Ties (two or three components of the same, largest magnitude: the cube's edges and
// corners). OpenGL 4.6 §8.13 lets the implementation define the rule (deterministic, and a
// function of the direction only). Vulkan (textures chapter, "Cube Map Face Selection") says
// the first rule should be that z wins over y and x, and the second that y wins over x. We
// use Vulkan's rule, which Mesa's llvmpipe follows too (tests/glcheck/cube_map_vs_gl_test.cpp):
// |z| >= |x| and |z| >= |y| picks a Z face, else |y| >= |x| picks a Y face, else an X face;
// the sign of the winning component picks + or - (-0.0 counts as +). The zero direction
// therefore selects +Z, with (s, t) = (1/2, 1/2). Any input, even a NaN or infinite one, gives
// s and t in [0, 1] (never NaN).
//
// Face (s, t) -> texel: face f is the TextureLevel faces[f] (N x N), addressed exactly like a
// 2D level with u = s, v = t: texel (i, j) has its center at ((i + 1/2) / N, (j + 1/2) / N),
// and row j = 0 is t = 0. That is what OpenGL does when the face is uploaded with
// glTexImage2D from the level's texels in storage order (row j = 0 first): GL's first row is
// t = 0. docs/conventions.md, "Cube maps", says the same.
//
// Filtering, on the faces' single level (no mipmaps):
//  - Nearest: i = clamp(floor(s N), 0, N - 1), j likewise (Vulkan: a cube with nearest
//    filtering clamps to the edge within the selected face; so does seamless GL).
//  - Linear: the 2 x 2 footprint of u = s N - 1/2, v = t N - 1/2. Seamless (as with
//    GL_TEXTURE_CUBE_MAP_SEAMLESS, ARB_seamless_cube_map, and always in Vulkan): a texel one
//    step beyond an edge of the face is read from the adjacent face, the texel that touches
//    that edge there. A texel beyond the face in both i and j (a corner of the cube, where
//    only three texels meet) is the average of the footprint's other three texels, which are
//    the three texels at that corner of the cube: ARB_seamless_cube_map (core since GL 3.2)
//    calls this "the recommended method", and Vulkan ("Cube Map Edge Handling") says the
//    corner texel should be replaced by that average. So the filtered value is continuous
//    across every edge and corner. With `seamless = false` each face is sampled on its own
//    with clamp to edge (GL with seamless filtering off and GL_CLAMP_TO_EDGE): a value that
//    jumps at edges, kept to show what seamless filtering fixes.
#include "framework/core/types.hpp"
#include "framework/texture/sampler.hpp"
#include "framework/texture/texture.hpp"

namespace texel {

struct CubeCoord {
  CubeFace face = CubeFace::PositiveZ;
  vec2 st{0.5f, 0.5f};  // (s, t) on the face, in [0, 1]
};

// The face a direction selects, and its (s, t) there (the table above, ties as above).
CubeCoord cube_coord(vec3 direction);

struct CubeSampleOptions {
  Filter filter = Filter::Linear;
  bool seamless = true;
};

// Six square faces of one size N >= 1, each with N * N texels.
bool cube_is_complete(const TextureCube& cube);

// The texel (i, j) of `face` for i and j in [-1, N], seamless: inside the face its own
// texel; one step beyond exactly one edge, the touching texel of the adjacent face. A
// corner index pair (beyond both) has no single texel: this returns false there and for
// indices further out, else true with the texel in `out`.
bool cube_edge_texel(const TextureCube& cube, CubeFace face, int i, int j, vec4& out);

// The filtered value of the cube in `direction`; vec4(0) if the cube is not complete.
vec4 sample_cube(const TextureCube& cube, vec3 direction, const CubeSampleOptions& options = {});

}  // namespace texel
