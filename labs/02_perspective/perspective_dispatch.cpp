// Lab 02's dispatch table: which namespace's bodies a caller gets for a LabImpl.
#include <array>

#include "labs/02_perspective/perspective.hpp"

namespace texel::perspective {

const Functions& functions(LabImpl impl) {
  static const Functions reference_functions{&reference::perspective_barycentrics, &reference::affine_barycentrics};
  static const Functions student_functions{&student::perspective_barycentrics, &student::affine_barycentrics};
  return impl == LabImpl::Student ? student_functions : reference_functions;
}

const Functions& functions(const LabSelection& selection) {
  const unsigned mask = student_step_mask(selection, "perspective");
  if (mask == 0) return functions(LabImpl::Reference);
  if (mask == (1u << 2) - 1) return functions(LabImpl::Student);
  // Every mixture of the 2 steps, built once (bit k: step k runs the student's body).
  static const std::array<Functions, (1u << 2)> mixtures = [] {
    const Functions& student = functions(LabImpl::Student);
    const Functions& reference = functions(LabImpl::Reference);
    std::array<Functions, (1u << 2)> all{};
    for (unsigned m = 0; m < all.size(); ++m) {
      const auto pick = [m](unsigned k, auto student_body, auto reference_body) {
        return (m >> k) & 1u ? student_body : reference_body;
      };
      all[m] = Functions{
          pick(0, student.perspective_barycentrics, reference.perspective_barycentrics),
          pick(1, student.affine_barycentrics, reference.affine_barycentrics),
      };
    }
    return all;
  }();
  return mixtures[mask];
}

}  // namespace texel::perspective
