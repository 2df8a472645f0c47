// Copies of the lab's scene files, verbatim: graded tests must not depend on the working
// directory (the autograder runs them elsewhere). The ctest uv_mapping.scene_copies_match fails
// when a file and its copy here differ; after editing a scene, paste the whole file between
// the delimiters.
#include "tests/01_uv_mapping/uv_mapping_grading.hpp"

namespace texel::uv_mapping_grading {

// labs/01_uv_mapping/scenes/interpolate_uv.json
const char* const kInterpolateUvScene = R"scene({
  "description": "L01.2 interpolate_uv: a cube (each face its own uv square 0..1) and a quad whose uv run -0.5..1.5 and -0.25..1.25, with an 8 x 8 texture that marks its corner texel (0, 0): the light L sits on the left (u = 0) and bottom (v = 0) edges of every copy. Every pixel's uv is b0 uv0 + b1 uv1 + b2 uv2 of its triangle; swapped weights turn or mirror the L. In the viewer, the uv view (V) shows the interpolated uv itself: red = fract(u), green = fract(v).",
  "width": 640,
  "height": 480,
  "background": [0.08, 0.08, 0.1, 1],
  "camera": {"eye": [0, 0.3, 5], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y_degrees": 40, "near": 0.1, "far": 20},
  "textures": {
    "corner": {"procedural": "grid", "size": 8, "spacing": 8, "line_width": 2,
               "line_color": [0.95, 0.95, 0.9, 1], "background": [0.15, 0.35, 0.75, 1]}
  },
  "samplers": {
    "texels": {"mag_filter": "nearest", "min_filter": "nearest", "mip_mode": "none", "wrap_u": "repeat", "wrap_v": "repeat"}
  },
  "materials": {
    "corner": {"model": "unlit", "base_texture": {"texture": "corner", "sampler": "texels"}, "cull": "none"}
  },
  "objects": [
    {"name": "cube", "mesh": {"primitive": "cube"}, "material": "corner",
     "transform": {"translate": [-1.25, 0, 0], "rotate_degrees": [25, 35, 0], "scale": 0.7}},
    {"name": "quad", "mesh": {"primitive": "quad", "uv_scale": [2, 1.5], "uv_offset": [-0.5, -0.25]}, "material": "corner",
     "transform": {"translate": [1.25, 0, 0], "rotate_degrees": [0, -20, 15], "scale": 0.8}}
  ]
}
)scene";

// labs/01_uv_mapping/scenes/wrap_modes.json
const char* const kWrapModesScene = R"scene({
  "description": "L01.3 wrap_index (seen through your lookups once L01.4 is done): four quads whose uv run -1..2, so the middle ninth of each shows the texture itself, left to right: repeat, mirrored_repeat, clamp_to_edge, clamp_to_border (blue border). The 8 x 6 texture marks its corner texel (0, 0) with a dark L on its left two columns and bottom two rows: repeat shows one L per copy, mirrored repeat mirrors every other copy (the Ls meet in pairs), clamp to edge stretches the edge texels outward, clamp to border reads the border color outside [0, 1]. Nearest filtering shows every texel as it is.",
  "width": 1200,
  "height": 400,
  "background": [0.2, 0.2, 0.2, 1],
  "camera": {"eye": [0, 0, 4.5], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y_degrees": 40, "near": 0.1, "far": 20},
  "textures": {
    "corner": {"procedural": "grid", "size": [8, 6], "spacing": 8, "line_width": 2,
               "line_color": [0.05, 0.05, 0.05, 1], "background": [0.95, 0.6, 0.15, 1]}
  },
  "samplers": {
    "repeat": {"mag_filter": "nearest", "min_filter": "nearest", "mip_mode": "none",
               "wrap_u": "repeat", "wrap_v": "repeat"},
    "mirrored_repeat": {"mag_filter": "nearest", "min_filter": "nearest", "mip_mode": "none",
                        "wrap_u": "mirrored_repeat", "wrap_v": "mirrored_repeat"},
    "clamp_to_edge": {"mag_filter": "nearest", "min_filter": "nearest", "mip_mode": "none",
                      "wrap_u": "clamp_to_edge", "wrap_v": "clamp_to_edge"},
    "clamp_to_border": {"mag_filter": "nearest", "min_filter": "nearest", "mip_mode": "none",
                        "wrap_u": "clamp_to_border", "wrap_v": "clamp_to_border", "border_color": [0.1, 0.3, 0.9, 1]}
  },
  "materials": {
    "repeat": {"base_texture": {"texture": "corner", "sampler": "repeat"}, "cull": "none"},
    "mirrored_repeat": {"base_texture": {"texture": "corner", "sampler": "mirrored_repeat"}, "cull": "none"},
    "clamp_to_edge": {"base_texture": {"texture": "corner", "sampler": "clamp_to_edge"}, "cull": "none"},
    "clamp_to_border": {"base_texture": {"texture": "corner", "sampler": "clamp_to_border"}, "cull": "none"}
  },
  "objects": [
    {"name": "repeat", "mesh": {"primitive": "quad", "uv_scale": 3, "uv_offset": [-1, -1]}, "material": "repeat",
     "transform": {"translate": [-3.3, 0, 0]}},
    {"name": "mirrored_repeat", "mesh": {"primitive": "quad", "uv_scale": 3, "uv_offset": [-1, -1]}, "material": "mirrored_repeat",
     "transform": {"translate": [-1.1, 0, 0]}},
    {"name": "clamp_to_edge", "mesh": {"primitive": "quad", "uv_scale": 3, "uv_offset": [-1, -1]}, "material": "clamp_to_edge",
     "transform": {"translate": [1.1, 0, 0]}},
    {"name": "clamp_to_border", "mesh": {"primitive": "quad", "uv_scale": 3, "uv_offset": [-1, -1]}, "material": "clamp_to_border",
     "transform": {"translate": [3.3, 0, 0]}}
  ]
}
)scene";

// labs/01_uv_mapping/scenes/magnify_nearest.json
const char* const kMagnifyNearestScene = R"scene({
  "description": "L01.4 lookup_nearest: a 6 x 4 texture magnified about 100 times (one texel is about 80 pixels here). Nearest filtering: every texel is a flat rectangle, its edges at u = i / 6 and v = j / 4. The quad's uv run -0.125..1.125, so a margin of the wrapped texture shows around the texture itself. The same scene with the other filter: magnify_bilinear.json.",
  "width": 600,
  "height": 400,
  "background": [0.05, 0.05, 0.05, 1],
  "camera": {"eye": [0, 0, 3.2], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y_degrees": 40, "near": 0.1, "far": 20},
  "textures": {
    "small": {"procedural": "noise", "size": [6, 4], "cells": 6, "octaves": 1, "seed": 11,
              "color_a": [0.01, 0.03, 0.3, 1], "color_b": [1, 0.6, 0.02, 1]}
  },
  "samplers": {
    "magnify": {"mag_filter": "nearest", "min_filter": "nearest", "mip_mode": "none", "wrap_u": "repeat", "wrap_v": "repeat"}
  },
  "materials": {
    "small": {"model": "unlit", "base_texture": {"texture": "small", "sampler": "magnify"}}
  },
  "objects": [
    {"name": "quad", "mesh": {"primitive": "quad", "uv_scale": 1.25, "uv_offset": [-0.125, -0.125]}, "material": "small",
     "transform": {"scale": [1.5, 1, 1]}}
  ]
}
)scene";

// labs/01_uv_mapping/scenes/magnify_bilinear.json
const char* const kMagnifyBilinearScene = R"scene({
  "description": "L01.5 lookup_bilinear: a 6 x 4 texture magnified about 100 times (one texel is about 80 pixels here). Bilinear filtering: each texel's color is exact only at its center ((i + 1/2) / 6, (j + 1/2) / 4) and blends linearly toward its neighbours' centers; across u = 0 and u = 1 (and v) repeat blends the first and last texels. The quad's uv run -0.125..1.125, so a margin of the wrapped texture shows around the texture itself. The same scene with the other filter: magnify_nearest.json.",
  "width": 600,
  "height": 400,
  "background": [0.05, 0.05, 0.05, 1],
  "camera": {"eye": [0, 0, 3.2], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y_degrees": 40, "near": 0.1, "far": 20},
  "textures": {
    "small": {"procedural": "noise", "size": [6, 4], "cells": 6, "octaves": 1, "seed": 11,
              "color_a": [0.01, 0.03, 0.3, 1], "color_b": [1, 0.6, 0.02, 1]}
  },
  "samplers": {
    "magnify": {"mag_filter": "linear", "min_filter": "linear", "mip_mode": "none", "wrap_u": "repeat", "wrap_v": "repeat"}
  },
  "materials": {
    "small": {"model": "unlit", "base_texture": {"texture": "small", "sampler": "magnify"}}
  },
  "objects": [
    {"name": "quad", "mesh": {"primitive": "quad", "uv_scale": 1.25, "uv_offset": [-0.125, -0.125]}, "material": "small",
     "transform": {"scale": [1.5, 1, 1]}}
  ]
}
)scene";

// labs/01_uv_mapping/scenes/nearest_vs_bilinear.json
const char* const kNearestVsBilinearScene = R"scene({
  "description": "The lab's knob, nearest against bilinear: the same 6 x 4 texture magnified on two quads, uv 0..1, nearest on the left (flat texels, hard edges at u = i / 6) and bilinear on the right (each texel's color exact only at its center, blending linearly in between; at the border of the texture repeat blends in the opposite edge). Bilinear reads four texels per lookup, nearest one.",
  "width": 960,
  "height": 360,
  "background": [0.05, 0.05, 0.05, 1],
  "camera": {"eye": [0, 0, 3.6], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y_degrees": 40, "near": 0.1, "far": 20},
  "textures": {
    "small": {"procedural": "noise", "size": [6, 4], "cells": 6, "octaves": 1, "seed": 11,
              "color_a": [0.01, 0.03, 0.3, 1], "color_b": [1, 0.6, 0.02, 1]}
  },
  "samplers": {
    "nearest": {"mag_filter": "nearest", "min_filter": "nearest", "mip_mode": "none", "wrap_u": "repeat", "wrap_v": "repeat"},
    "bilinear": {"mag_filter": "linear", "min_filter": "linear", "mip_mode": "none", "wrap_u": "repeat", "wrap_v": "repeat"}
  },
  "materials": {
    "nearest": {"model": "unlit", "base_texture": {"texture": "small", "sampler": "nearest"}},
    "bilinear": {"model": "unlit", "base_texture": {"texture": "small", "sampler": "bilinear"}}
  },
  "objects": [
    {"name": "nearest", "mesh": {"primitive": "quad"}, "material": "nearest",
     "transform": {"translate": [-1.55, 0, 0], "scale": [1.5, 1, 1]}},
    {"name": "bilinear", "mesh": {"primitive": "quad"}, "material": "bilinear",
     "transform": {"translate": [1.55, 0, 0], "scale": [1.5, 1, 1]}}
  ]
}
)scene";

}  // namespace texel::uv_mapping_grading
