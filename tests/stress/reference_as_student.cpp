// Every student function of every lab, as a call to the reference body (see CMakeLists.txt):
// with --lab X=student this program runs the lab-table path with the reference's arithmetic.
// A complete replacement of each labs/NN/student/NAME.cpp, so no stub object is linked; made
// from each lab's list of steps, so a new lab needs nothing here.
#include "texel_labs.hpp"  // generated: every lab's contract

#define TEXEL_EACH_LAB_BEGIN namespace texel::TEXEL_LAB_NAME::student {
#define TEXEL_EACH_LAB_END }
#define TEXEL_STEP(number, function, result, parameters, arguments) \
  result function parameters { return reference::function arguments; }
#include "texel_lab_steps_each.inl"
