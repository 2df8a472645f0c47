// Lab 03 — the table of either implementation, chosen at run time (`--lab mipmap=student`).
#include <array>

#include "labs/03_mipmap/mipmap.hpp"

namespace texel::mipmap {

const Functions& functions(LabImpl impl) {
  static const Functions student_functions{
      &student::downsample,    &student::scale_factor,     &student::level_of_detail,
      &student::nearest_level, &student::trilinear_levels, &student::anisotropic_footprint,
  };
  static const Functions reference_functions{
      &reference::downsample,    &reference::scale_factor,     &reference::level_of_detail,
      &reference::nearest_level, &reference::trilinear_levels, &reference::anisotropic_footprint,
  };
  return impl == LabImpl::Student ? student_functions : reference_functions;
}

const Functions& functions(const LabSelection& selection) {
  const unsigned mask = student_step_mask(selection, "mipmap");
  if (mask == 0) return functions(LabImpl::Reference);
  if (mask == (1u << 6) - 1) return functions(LabImpl::Student);
  // Every mixture of the 6 steps, built once (bit k: step k runs the student's body).
  static const std::array<Functions, (1u << 6)> mixtures = [] {
    const Functions& student = functions(LabImpl::Student);
    const Functions& reference = functions(LabImpl::Reference);
    std::array<Functions, (1u << 6)> all{};
    for (unsigned m = 0; m < all.size(); ++m) {
      const auto pick = [m](unsigned k, auto student_body, auto reference_body) {
        return (m >> k) & 1u ? student_body : reference_body;
      };
      all[m] = Functions{
          pick(0, student.downsample, reference.downsample),
          pick(1, student.scale_factor, reference.scale_factor),
          pick(2, student.level_of_detail, reference.level_of_detail),
          pick(3, student.nearest_level, reference.nearest_level),
          pick(4, student.trilinear_levels, reference.trilinear_levels),
          pick(5, student.anisotropic_footprint, reference.anisotropic_footprint),
      };
    }
    return all;
  }();
  return mixtures[mask];
}

}  // namespace texel::mipmap
