#pragma once
// Lab 02 — perspective-correct interpolation: the contract. Students never edit this file.
// Declared once per namespace from perspective_functions.inl (see labs/01_uv_mapping/uv_mapping.hpp).
#include "framework/core/types.hpp"
#include "framework/labs/lab_selection.hpp"

#define TEXEL_LAB_NAMESPACE student
#include "labs/02_perspective/perspective_functions.inl"
#undef TEXEL_LAB_NAMESPACE
#define TEXEL_LAB_NAMESPACE reference
#include "labs/02_perspective/perspective_functions.inl"
#undef TEXEL_LAB_NAMESPACE

namespace texel::perspective {

// How attributes are interpolated across a triangle (the lab's knob that trades time for error).
enum class InterpolationMode {
  Exact,        // perspective-correct at every pixel
  Affine,       // screen-space barycentrics (wrong under perspective; for contrast)
  AffineSpans,  // perspective-correct every `span` pixels along a row, affine in between
};

struct InterpolationOptions {
  InterpolationMode mode = InterpolationMode::Exact;
  int span = 16;  // pixels per span in AffineSpans mode
};

struct Functions {
  decltype(&reference::perspective_barycentrics) perspective_barycentrics;
  decltype(&reference::affine_barycentrics) affine_barycentrics;
};

const Functions& functions(LabImpl impl);

// The table for a selection that may choose single steps (`--lab L0N.K=student`): each
// function from the body its step runs. All-reference gives functions(LabImpl::Reference).
const Functions& functions(const LabSelection& selection);

}  // namespace texel::perspective
