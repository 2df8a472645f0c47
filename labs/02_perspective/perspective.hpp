#pragma once
// Lab 02 — perspective-correct interpolation: the contract. Students never edit this file.
// The steps are listed once, in perspective_steps.def (see labs/01_uv_mapping/uv_mapping.hpp).
#include "framework/core/types.hpp"
#include "framework/pipeline/interpolation.hpp"

#define TEXEL_LAB_NAME perspective
#define TEXEL_LAB_NUMBER 02
#define TEXEL_LAB_STEPS "labs/02_perspective/perspective_steps.def"
#include "framework/labs/declare_lab.inl"

namespace texel::perspective {

// The knob the steps serve is the framework's (framework/pipeline/interpolation.hpp).
using texel::InterpolationMode;
using texel::InterpolationOptions;

}  // namespace texel::perspective
