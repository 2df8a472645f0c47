// Makes a lab's contract from its one list of steps. A lab's contract header defines
//   TEXEL_LAB_NAME    the lab's name and namespace (uv_mapping)
//   TEXEL_LAB_NUMBER  its two-digit number (01), which the step markers carry (L01.1)
//   TEXEL_LAB_STEPS   the list's file name ("labs/01_uv_mapping/uv_mapping_steps.def")
// and includes this file once; it undefines the three at the end. From the list, whose entries
// are TEXEL_STEP(number, function, result, (parameters), (arguments)), come:
//   texel::NAME::student::function and texel::NAME::reference::function, declared;
//   texel::NAME::Functions, a table with one pointer per step, in the list's order;
//   texel::NAME::Lab, the description the registry and the table templates use;
//   texel::NAME::functions(LabImpl) and functions(const LabSelection&), defined for every lab
//   at once in labs/lab_tables.cpp.
// docs/adding-a-lab.md says how to write a list. No include guard: once per contract header.
#include "framework/labs/lab_table.hpp"

#if !defined(TEXEL_LAB_NAME) || !defined(TEXEL_LAB_NUMBER) || !defined(TEXEL_LAB_STEPS)
#error "define TEXEL_LAB_NAME, TEXEL_LAB_NUMBER and TEXEL_LAB_STEPS before including declare_lab.inl"
#endif

namespace texel::TEXEL_LAB_NAME::student {
#define TEXEL_STEP(number, function, result, parameters, arguments) result function parameters;
#include TEXEL_LAB_STEPS
#undef TEXEL_STEP
}  // namespace texel::TEXEL_LAB_NAME::student

namespace texel::TEXEL_LAB_NAME::reference {
#define TEXEL_STEP(number, function, result, parameters, arguments) result function parameters;
#include TEXEL_LAB_STEPS
#undef TEXEL_STEP
}  // namespace texel::TEXEL_LAB_NAME::reference

namespace texel::TEXEL_LAB_NAME {

// The functions of one implementation (or of a mixture of both), for callers that choose at
// run time.
struct Functions {
#define TEXEL_STEP(number, function, result, parameters, arguments) result(*function) parameters = nullptr;
#include TEXEL_LAB_STEPS
#undef TEXEL_STEP
};

struct Lab {
  using Table = Functions;
  static constexpr const char* name = TEXEL_LAB_STRINGIFY(TEXEL_LAB_NAME);
  static constexpr const char* number = TEXEL_LAB_STRINGIFY(TEXEL_LAB_NUMBER);
  static constexpr LabStep steps[] = {
#define TEXEL_STEP(number, function, result, parameters, arguments) \
  {"L" TEXEL_LAB_STRINGIFY(TEXEL_LAB_NUMBER) "." #number, #function, number},
#include TEXEL_LAB_STEPS
#undef TEXEL_STEP
  };
  static_assert(lab_steps_are_numbered_in_order(steps), "a lab's steps are numbered 1, 2, 3, ... in the list's order");

  // Only lab_tables.cpp calls these two: a program that includes the contract without calling
  // them references neither namespace's bodies.
  static Functions student_bodies() {
    Functions table;
#define TEXEL_STEP(number, function, result, parameters, arguments) table.function = &student::function;
#include TEXEL_LAB_STEPS
#undef TEXEL_STEP
    return table;
  }
  static Functions reference_bodies() {
    Functions table;
#define TEXEL_STEP(number, function, result, parameters, arguments) table.function = &reference::function;
#include TEXEL_LAB_STEPS
#undef TEXEL_STEP
    return table;
  }
  // Bit k of `student_mask` set: step k + 1 from `student`, else from `reference`.
  static Functions mix(unsigned student_mask, const Functions& student, const Functions& reference) {
    Functions table;
#define TEXEL_STEP(number, function, result, parameters, arguments) \
  table.function = (student_mask >> ((number) - 1)) & 1u ? student.function : reference.function;
#include TEXEL_LAB_STEPS
#undef TEXEL_STEP
    return table;
  }
};

const Functions& functions(LabImpl impl);

// The table for a selection that may choose single steps (`--lab L0N.K=student`): each
// function from the body its step runs. All-reference gives functions(LabImpl::Reference).
const Functions& functions(const LabSelection& selection);

}  // namespace texel::TEXEL_LAB_NAME

#undef TEXEL_LAB_NAME
#undef TEXEL_LAB_NUMBER
#undef TEXEL_LAB_STEPS
