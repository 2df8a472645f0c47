#include "framework/texture/cube_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace texel {

namespace {

// Each face's major axis and the axes of sc and tc, as integer unit vectors (the table in the
// header): sc = dot(d, s_axis), tc = dot(d, t_axis), |ma| = dot(d, major).
struct FaceAxes {
  int major[3];
  int s_axis[3];
  int t_axis[3];
};

constexpr FaceAxes face_axes[6] = {
    {{1, 0, 0}, {0, 0, -1}, {0, -1, 0}},   // +X: sc = -z, tc = -y
    {{-1, 0, 0}, {0, 0, 1}, {0, -1, 0}},   // -X: sc = +z, tc = -y
    {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}},     // +Y: sc = +x, tc = +z
    {{0, -1, 0}, {1, 0, 0}, {0, 0, -1}},   // -Y: sc = +x, tc = -z
    {{0, 0, 1}, {1, 0, 0}, {0, -1, 0}},    // +Z: sc = +x, tc = -y
    {{0, 0, -1}, {-1, 0, 0}, {0, -1, 0}},  // -Z: sc = -x, tc = -y
};

int nonzero_axis(const int (&v)[3]) { return v[0] != 0 ? 0 : (v[1] != 0 ? 1 : 2); }

int dot3(const int (&a)[3], const int (&b)[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// (c / ma + 1) / 2, kept in [0, 1] and finite for every input: ma = 0 is the zero direction,
// ma = NaN a NaN one, and c / ma = NaN comes from infinite components.
float face_coordinate(float c, float ma) {
  if (!(ma > 0.0f)) return 0.5f;
  float q = c / ma;
  if (!(q == q)) q = 0.0f;
  q = std::clamp(q, -1.0f, 1.0f);
  return 0.5f * q + 0.5f;
}

struct FaceTexel {
  int face;
  int i;
  int j;
};

// The texel across the edge from texel (i, j) of `face`, which lies one step beyond exactly
// one edge. Texel centers in units of 1/N on the cube [-N, N]^3 are integers: the center is
// P = N major + sc s_axis + tc t_axis with sc = 2i + 1 - N, tc = 2j + 1 - N, and the
// overflowing coordinate is +-(N + 1). Folding P over the edge onto the neighbouring face
// puts that coordinate at +-N (the neighbour's major axis) and moves the old major
// coordinate in from N to N - 1: the center of the neighbour's texel that touches the edge.
FaceTexel across_edge(int face, int i, int j, int n) {
  const FaceAxes& axes = face_axes[face];
  const int sc = 2 * i + 1 - n;
  const int tc = 2 * j + 1 - n;
  int p[3];
  for (int k = 0; k < 3; ++k) p[k] = n * axes.major[k] + sc * axes.s_axis[k] + tc * axes.t_axis[k];
  const int over_axis = std::abs(sc) > n ? nonzero_axis(axes.s_axis) : nonzero_axis(axes.t_axis);
  const int major_axis = nonzero_axis(axes.major);
  p[over_axis] = p[over_axis] > 0 ? n : -n;
  p[major_axis] = axes.major[major_axis] > 0 ? n - 1 : -(n - 1);
  const int neighbour = 2 * over_axis + (p[over_axis] < 0 ? 1 : 0);
  const FaceAxes& next = face_axes[neighbour];
  return {neighbour, (dot3(p, next.s_axis) + n - 1) / 2, (dot3(p, next.t_axis) + n - 1) / 2};
}

vec4 lerp4(const vec4& a, const vec4& b, float w) { return (1.0f - w) * a + w * b; }

}  // namespace

CubeCoord cube_coord(vec3 d) {
  const float ax = std::fabs(d.x);
  const float ay = std::fabs(d.y);
  const float az = std::fabs(d.z);
  CubeCoord result;
  float sc = 0.0f, tc = 0.0f, ma = 0.0f;
  if (az >= ax && az >= ay) {  // z wins ties (Vulkan's first rule)
    ma = az;
    if (d.z < 0.0f) {
      result.face = CubeFace::NegativeZ;
      sc = -d.x;
      tc = -d.y;
    } else {
      result.face = CubeFace::PositiveZ;
      sc = d.x;
      tc = -d.y;
    }
  } else if (ay >= ax) {  // then y wins over x
    ma = ay;
    if (d.y < 0.0f) {
      result.face = CubeFace::NegativeY;
      sc = d.x;
      tc = -d.z;
    } else {
      result.face = CubeFace::PositiveY;
      sc = d.x;
      tc = d.z;
    }
  } else {
    ma = ax;
    if (d.x < 0.0f) {
      result.face = CubeFace::NegativeX;
      sc = d.z;
      tc = -d.y;
    } else {
      result.face = CubeFace::PositiveX;
      sc = -d.z;
      tc = -d.y;
    }
  }
  result.st = vec2(face_coordinate(sc, ma), face_coordinate(tc, ma));
  return result;
}

bool cube_is_complete(const TextureCube& cube) {
  const int n = cube.faces[0].width;
  if (n < 1) return false;
  for (const TextureLevel& face : cube.faces)
    if (face.width != n || face.height != n || face.texels.size() != std::size_t(n) * std::size_t(n)) return false;
  return true;
}

bool cube_edge_texel(const TextureCube& cube, CubeFace face, int i, int j, vec4& out) {
  const int n = cube.faces[0].width;
  const bool i_inside = i >= 0 && i < n;
  const bool j_inside = j >= 0 && j < n;
  if (i_inside && j_inside) {
    out = cube.faces[int(face)].at(i, j);
    return true;
  }
  if (!i_inside && !j_inside) return false;  // a corner: three texels meet there, not one
  if (i < -1 || i > n || j < -1 || j > n) return false;
  const FaceTexel across = across_edge(int(face), i, j, n);
  out = cube.faces[across.face].at(across.i, across.j);
  return true;
}

vec4 sample_cube(const TextureCube& cube, vec3 direction, const CubeSampleOptions& options) {
  if (!cube_is_complete(cube)) return vec4(0.0f);
  const int n = cube.faces[0].width;
  const CubeCoord coord = cube_coord(direction);
  const TextureLevel& level = cube.faces[int(coord.face)];
  const float nf = float(n);

  if (options.filter == Filter::Nearest) {
    const int i = std::clamp(int(std::floor(coord.st.x * nf)), 0, n - 1);
    const int j = std::clamp(int(std::floor(coord.st.y * nf)), 0, n - 1);
    return level.at(i, j);
  }

  // s, t in [0, 1] keep u, v in [-1/2, N - 1/2]: i0 in [-1, N - 1], i0 + 1 in [0, N].
  const float u = coord.st.x * nf - 0.5f;
  const float v = coord.st.y * nf - 0.5f;
  const float u_floor = std::floor(u);
  const float v_floor = std::floor(v);
  const float alpha = u - u_floor;
  const float beta = v - v_floor;
  const int i0 = int(u_floor);
  const int j0 = int(v_floor);

  vec4 texel[2][2];  // [dj][di]
  if (!options.seamless) {
    for (int dj = 0; dj < 2; ++dj)
      for (int di = 0; di < 2; ++di)
        texel[dj][di] = level.at(std::clamp(i0 + di, 0, n - 1), std::clamp(j0 + dj, 0, n - 1));
  } else {
    int corner_di = -1, corner_dj = -1;
    for (int dj = 0; dj < 2; ++dj)
      for (int di = 0; di < 2; ++di)
        if (!cube_edge_texel(cube, coord.face, i0 + di, j0 + dj, texel[dj][di])) {
          corner_di = di;
          corner_dj = dj;
        }
    if (corner_di >= 0) {
      // The footprint's other three texels are the three that meet at this cube corner.
      const vec4 sum = texel[corner_dj][1 - corner_di] + texel[1 - corner_dj][corner_di] +
                       texel[1 - corner_dj][1 - corner_di];
      texel[corner_dj][corner_di] = sum / 3.0f;
    }
  }
  return lerp4(lerp4(texel[0][0], texel[0][1], alpha), lerp4(texel[1][0], texel[1][1], alpha), beta);
}

}  // namespace texel
