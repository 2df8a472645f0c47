#pragma once
// What every lab's contract is made of (framework/labs/declare_lab.inl), and the one template
// that builds every lab's tables: the student's, the reference's and each per-step mixture.
#include <array>
#include <cstddef>
#include <iterator>
#include <string>

#include "framework/labs/lab_selection.hpp"

#define TEXEL_LAB_STRINGIFY_INNER(x) #x
#define TEXEL_LAB_STRINGIFY(x) TEXEL_LAB_STRINGIFY_INNER(x)

namespace texel {

// One step of a lab: its marker (L01.1, what students grep for and `--lab L01.1=student`
// names), its function's name and its number within the lab (1, 2, ...).
struct LabStep {
  const char* marker;
  const char* function;
  int number;
};

template <std::size_t N>
constexpr bool lab_steps_are_numbered_in_order(const LabStep (&steps)[N]) {
  for (std::size_t k = 0; k < N; ++k) {
    if (steps[k].number != static_cast<int>(k) + 1) return false;
  }
  return true;
}

// A step mask has one bit per step; 2^steps mixtures are built once, so keep labs small.
inline constexpr std::size_t kMaxStepsPerLab = 12;

// The table of the student's bodies or of the reference's, built once.
template <class Lab>
const typename Lab::Table& lab_functions(LabImpl impl) {
  static const typename Lab::Table student = Lab::student_bodies();
  static const typename Lab::Table reference = Lab::reference_bodies();
  return impl == LabImpl::Student ? student : reference;
}

// The table a selection asks for: each step from the body its step runs. No student step gives
// the very table of lab_functions<Lab>(LabImpl::Reference) (callers compare addresses to take
// the fused reference paths), every student step that of LabImpl::Student.
template <class Lab>
const typename Lab::Table& lab_functions(const LabSelection& selection) {
  constexpr std::size_t step_count = std::size(Lab::steps);
  static_assert(step_count <= kMaxStepsPerLab, "split the lab: each mixture of its steps is built");
  const unsigned mask = student_step_mask(selection, Lab::name);
  if (mask == 0) return lab_functions<Lab>(LabImpl::Reference);
  constexpr unsigned all = (1u << step_count) - 1;
  if (mask == all) return lab_functions<Lab>(LabImpl::Student);
  static const std::array<typename Lab::Table, all + 1> mixtures = [] {
    std::array<typename Lab::Table, all + 1> tables{};
    for (unsigned m = 0; m <= all; ++m) {
      tables[m] = Lab::mix(m, lab_functions<Lab>(LabImpl::Student), lab_functions<Lab>(LabImpl::Reference));
    }
    return tables;
  }();
  return mixtures[mask];
}

}  // namespace texel
