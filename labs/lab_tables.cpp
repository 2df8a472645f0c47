// Every lab's tables, from the one template of framework/labs/lab_table.hpp. Which bodies they
// point to is decided by what a program links: the student's, the reference's or the grader's
// traps.
#include "texel_labs.hpp"  // generated: every lab's contract and TEXEL_FOR_EACH_LAB

namespace texel {

#define TEXEL_DEFINE_LAB_TABLES(lab)                                                              \
  const lab::Functions& lab::functions(LabImpl impl) { return lab_functions<lab::Lab>(impl); } \
  const lab::Functions& lab::functions(const LabSelection& selection) { return lab_functions<lab::Lab>(selection); }
TEXEL_FOR_EACH_LAB(TEXEL_DEFINE_LAB_TABLES)
#undef TEXEL_DEFINE_LAB_TABLES

}  // namespace texel
