#pragma once
// Lab 03 — MIP mapping: the contract. Students never edit this file.
// Declared once per namespace from mipmap_functions.inl (see labs/01_uv_mapping/uv_mapping.hpp).
#include "framework/core/types.hpp"
#include "framework/labs/lab_selection.hpp"
#include "framework/texture/texture.hpp"

namespace texel::mipmap {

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

}  // namespace texel::mipmap

#define TEXEL_LAB_NAMESPACE student
#include "labs/03_mipmap/mipmap_functions.inl"
#undef TEXEL_LAB_NAMESPACE
#define TEXEL_LAB_NAMESPACE reference
#include "labs/03_mipmap/mipmap_functions.inl"
#undef TEXEL_LAB_NAMESPACE

namespace texel::mipmap {

struct Functions {
  decltype(&reference::downsample) downsample;
  decltype(&reference::scale_factor) scale_factor;
  decltype(&reference::level_of_detail) level_of_detail;
  decltype(&reference::nearest_level) nearest_level;
  decltype(&reference::trilinear_levels) trilinear_levels;
  decltype(&reference::anisotropic_footprint) anisotropic_footprint;
};

const Functions& functions(LabImpl impl);

// The table for a selection that may choose single steps (`--lab L0N.K=student`): each
// function from the body its step runs. All-reference gives functions(LabImpl::Reference).
const Functions& functions(const LabSelection& selection);

}  // namespace texel::mipmap
