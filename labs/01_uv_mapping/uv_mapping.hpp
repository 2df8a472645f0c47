#pragma once
// Lab 01 — UV mapping: the contract. Students never edit this file.
//
// The steps are listed once, in uv_mapping_steps.def, whose comments are the specification.
// framework/labs/declare_lab.inl declares them twice from that list: in
// texel::uv_mapping::student (bodies in labs/01_uv_mapping/student/) and in
// texel::uv_mapping::reference (the reference bodies, prebuilt in a student's release), with
// texel::uv_mapping::Functions, the table callers choose at run time through functions().
#include "framework/core/types.hpp"
#include "framework/texture/sampler.hpp"
#include "framework/texture/texture.hpp"

#define TEXEL_LAB_NAME uv_mapping
#define TEXEL_LAB_NUMBER 01
#define TEXEL_LAB_STEPS "labs/01_uv_mapping/uv_mapping_steps.def"
#include "framework/labs/declare_lab.inl"
