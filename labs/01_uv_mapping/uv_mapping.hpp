#pragma once
// Lab 01 — UV mapping: the contract. Students never edit this file.
//
// The functions below are declared twice from one list (uv_mapping_functions.inl): once in
// texel::uv_mapping::student (bodies in labs/01_uv_mapping/student/) and once in
// texel::uv_mapping::reference (bodies in reference/01_uv_mapping/). The doc comments in the
// list are the specification.
#include "framework/core/types.hpp"
#include "framework/labs/lab_selection.hpp"
#include "framework/texture/sampler.hpp"
#include "framework/texture/texture.hpp"

#define TEXEL_LAB_NAMESPACE student
#include "labs/01_uv_mapping/uv_mapping_functions.inl"
#undef TEXEL_LAB_NAMESPACE
#define TEXEL_LAB_NAMESPACE reference
#include "labs/01_uv_mapping/uv_mapping_functions.inl"
#undef TEXEL_LAB_NAMESPACE

namespace texel::uv_mapping {

// The functions of one implementation, for callers that choose at run time.
struct Functions {
  decltype(&reference::sphere_uv) sphere_uv;
  decltype(&reference::interpolate_uv) interpolate_uv;
  decltype(&reference::wrap_index) wrap_index;
  decltype(&reference::lookup_nearest) lookup_nearest;
  decltype(&reference::lookup_bilinear) lookup_bilinear;
};

const Functions& functions(LabImpl impl);

// The table for a selection that may choose single steps (`--lab L0N.K=student`): each
// function from the body its step runs. All-reference gives functions(LabImpl::Reference).
const Functions& functions(const LabSelection& selection);

}  // namespace texel::uv_mapping
