// Every lab's student functions as traps: what the judge links instead of student bodies.
#include "grading/traps/trap.hpp"
#include "texel_labs.hpp"  // generated: every lab's contract

#pragma GCC diagnostic ignored "-Wunused-parameter"  // a trap ignores its arguments

#define TEXEL_TRAP_NAMESPACE student
#define TEXEL_EACH_LAB_BEGIN namespace texel::TEXEL_LAB_NAME::TEXEL_TRAP_NAMESPACE {
#define TEXEL_EACH_LAB_END }
#define TEXEL_STEP TEXEL_TRAP_STEP
#include "texel_lab_steps_each.inl"
