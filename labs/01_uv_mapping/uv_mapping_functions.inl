// Lab 01 — the functions a student writes. Included by uv_mapping.hpp once per namespace;
// no include guard on purpose.

namespace texel::uv_mapping::TEXEL_LAB_NAMESPACE {

// L01.1 sphere_uv — the lecture's spherical parametrization of a point on a sphere.
//   theta = arccos((z - z_c) / R)              polar angle from the +z axis, in [0, pi]
//   phi   = atan2(y - y_c, x - x_c) in [0, 2 pi)  (add 2 pi to negative results)
//   u = phi / (2 pi),  v = (pi - theta) / pi
// R is the distance from `center` to `point`. The argument of arccos is clamped to [-1, 1]
// so rounding never produces NaN. At the poles (x = x_c and y = y_c) phi is 0, also when the
// differences are -0 (atan2(-0, -0) is -pi, so test for the pole before calling it). A point
// at the center (R = 0) has no direction: return any finite uv in [0, 1]^2 (the reference
// returns (0, 1)); 0 / 0 is NaN, and clamping does not remove a NaN.
vec2 sphere_uv(vec3 point, vec3 center);

// L01.2 interpolate_uv — barycentric interpolation of per-vertex uv:
//   uv = b0 * uv0 + b1 * uv1 + b2 * uv2, with b = (b0, b1, b2) = (1 - beta - gamma, beta, gamma).
vec2 interpolate_uv(vec3 barycentric, vec2 uv0, vec2 uv1, vec2 uv2);

// L01.3 wrap_index — maps an integer texel index to a texel of a level of `size` texels:
//   repeat:          i mod n (the non-negative remainder)
//   mirrored repeat: (n - 1) - mirror((i mod 2n) - n), mirror(a) = a >= 0 ? a : -1 - a
//   clamp to edge:   clamp(i, 0, n - 1)
//   clamp to border: i itself if 0 <= i < n, else -1 (meaning "read the border color")
int wrap_index(int index, int size, Wrap mode);

// L01.4 lookup_nearest — the texel whose cell contains uv:
//   i = floor(u * W), j = floor(v * H), each wrapped with wrap_index (floor, not a conversion
//   to int, which rounds toward zero: u * W = -0.3 is in texel -1).
// Texel (i, j) has its center at ((i + 1/2) / W, (j + 1/2) / H); row j = 0 is v = 0.
vec4 lookup_nearest(const TextureLevel& level, vec2 uv, const WrapModes& wrap);

// L01.5 lookup_bilinear — bilinear filtering of the four texels around uv:
//   x = u * W - 1/2, y = v * H - 1/2, i0 = floor(x), j0 = floor(y), a = x - i0, b = y - j0,
//   result = (1-a)(1-b) T(i0, j0) + a (1-b) T(i0+1, j0) + (1-a) b T(i0, j0+1) + a b T(i0+1, j0+1)
// with every index wrapped by wrap_index (a border index reads wrap.border_color). With floor,
// a and b are in [0, 1) for negative x and y too.
vec4 lookup_bilinear(const TextureLevel& level, vec2 uv, const WrapModes& wrap);

}  // namespace texel::uv_mapping::TEXEL_LAB_NAMESPACE
