#pragma once
// Lab 03 — MIP mapping: the contract. Students never edit this file.
// The steps are listed once, in mipmap_steps.def (see labs/01_uv_mapping/uv_mapping.hpp).
#include "framework/core/types.hpp"
#include "framework/sampling/mip_selection.hpp"
#include "framework/texture/texture.hpp"

namespace texel::mipmap {

// The framework's types of the steps' arguments and results (framework/sampling/mip_selection.hpp).
using texel::AnisotropicFootprint;
using texel::LevelBlend;
using texel::LodOptions;

}  // namespace texel::mipmap

#define TEXEL_LAB_NAME mipmap
#define TEXEL_LAB_NUMBER 03
#define TEXEL_LAB_STEPS "labs/03_mipmap/mipmap_steps.def"
#include "framework/labs/declare_lab.inl"
