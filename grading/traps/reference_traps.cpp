// One lab's reference functions as traps: what a runner grading that lab links instead of
// them. Compiled once per lab (grading/CMakeLists.txt), with TEXEL_TRAP_LAB_NAME the lab and
// TEXEL_TRAP_LAB_STEPS its list of steps.
#include "grading/traps/trap.hpp"
#include "texel_labs.hpp"  // generated: every lab's contract

#pragma GCC diagnostic ignored "-Wunused-parameter"  // a trap ignores its arguments

#define TEXEL_LAB_NAME TEXEL_TRAP_LAB_NAME
#define TEXEL_TRAP_NAMESPACE reference
namespace texel::TEXEL_LAB_NAME::TEXEL_TRAP_NAMESPACE {
#define TEXEL_STEP TEXEL_TRAP_STEP
#include TEXEL_TRAP_LAB_STEPS
}  // namespace texel::TEXEL_LAB_NAME::TEXEL_TRAP_NAMESPACE
