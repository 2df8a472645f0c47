// Lab 01 — the table of either implementation, chosen at run time (`--lab uv_mapping=student`).
#include <array>

#include "labs/01_uv_mapping/uv_mapping.hpp"

namespace texel::uv_mapping {

const Functions& functions(LabImpl impl) {
  static const Functions student_functions{
      &student::sphere_uv,      &student::interpolate_uv,  &student::wrap_index,
      &student::lookup_nearest, &student::lookup_bilinear,
  };
  static const Functions reference_functions{
      &reference::sphere_uv,      &reference::interpolate_uv,  &reference::wrap_index,
      &reference::lookup_nearest, &reference::lookup_bilinear,
  };
  return impl == LabImpl::Student ? student_functions : reference_functions;
}

const Functions& functions(const LabSelection& selection) {
  const unsigned mask = student_step_mask(selection, "uv_mapping");
  if (mask == 0) return functions(LabImpl::Reference);
  if (mask == (1u << 5) - 1) return functions(LabImpl::Student);
  // Every mixture of the 5 steps, built once (bit k: step k runs the student's body).
  static const std::array<Functions, (1u << 5)> mixtures = [] {
    const Functions& student = functions(LabImpl::Student);
    const Functions& reference = functions(LabImpl::Reference);
    std::array<Functions, (1u << 5)> all{};
    for (unsigned m = 0; m < all.size(); ++m) {
      const auto pick = [m](unsigned k, auto student_body, auto reference_body) {
        return (m >> k) & 1u ? student_body : reference_body;
      };
      all[m] = Functions{
          pick(0, student.sphere_uv, reference.sphere_uv),
          pick(1, student.interpolate_uv, reference.interpolate_uv),
          pick(2, student.wrap_index, reference.wrap_index),
          pick(3, student.lookup_nearest, reference.lookup_nearest),
          pick(4, student.lookup_bilinear, reference.lookup_bilinear),
      };
    }
    return all;
  }();
  return mixtures[mask];
}

}  // namespace texel::uv_mapping
