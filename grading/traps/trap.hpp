#pragma once
// Traps: bodies that stand in for lab functions a program must not contain. The judge links
// traps instead of the student bodies (it never runs student code); a submission's runner links
// traps instead of the reference bodies of the lab it grades (so calling them earns nothing).
// A trap ends the process at once with kTrapExitCode and names the function on stderr.
namespace texel::grading {

inline constexpr int kTrapExitCode = 97;

[[noreturn]] void trap_unavailable(const char* function_name) noexcept;

}  // namespace texel::grading

#define TEXEL_TRAP_STRINGIFY_INNER(x) #x
#define TEXEL_TRAP_STRINGIFY(x) TEXEL_TRAP_STRINGIFY_INNER(x)
// A trap's body for step `function` of lab TEXEL_LAB_NAME in namespace TEXEL_TRAP_NAMESPACE
// (student or reference).
#define TEXEL_TRAP(function)                                                                        \
  ::texel::grading::trap_unavailable("texel::" TEXEL_TRAP_STRINGIFY(TEXEL_LAB_NAME) "::" TEXEL_TRAP_STRINGIFY( \
      TEXEL_TRAP_NAMESPACE) "::" #function)
// A lab's list of steps (labs/NN_name/NAME_steps.def) read with this TEXEL_STEP defines a trap
// per step. The parameters are named in the list and unused here.
#define TEXEL_TRAP_STEP(number, function, result, parameters, arguments) \
  result function parameters { TEXEL_TRAP(function); }
