#pragma once
// The framework's types for choosing MIP levels: the options of the level of detail, the two
// levels a trilinear lookup blends, and the probes of an anisotropic lookup. Lab 03's steps
// take and return them (labs/03_mipmap/mipmap_steps.def says how each is computed).
#include "framework/core/types.hpp"

namespace texel {

// lambda = clamp(log2(rho) + bias, min_lod, max_lod)
struct LodOptions {
  float bias = 0.0f;
  float min_lod = -1000.0f;
  float max_lod = 1000.0f;
};

// Two levels and the blend between them: result = (1 - weight) * lower + weight * upper.
struct LevelBlend {
  int lower = 0;
  int upper = 0;
  float weight = 0.0f;
};

// The probes of an anisotropic lookup: `probe_count` samples spaced evenly along the major
// axis of the pixel footprint, each taken isotropically at level of detail from `rho`.
struct AnisotropicFootprint {
  int probe_count = 1;
  vec2 major_axis{0.0f};  // the footprint's major axis, in texels of the base level
  float rho = 0.0f;       // texels per pixel for the level choice of each probe
};

}  // namespace texel
