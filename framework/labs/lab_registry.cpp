#include "framework/labs/lab_registry.hpp"

#include <iterator>

#include "texel_labs.hpp"  // generated: every lab's contract and TEXEL_FOR_EACH_LAB

namespace texel {

namespace {

template <class Lab>
LabInfo describe() {
  return {Lab::name, Lab::number, std::string(Lab::number) + "_" + Lab::name,
          std::vector<LabStep>(std::begin(Lab::steps), std::end(Lab::steps))};
}

}  // namespace

const std::vector<LabInfo>& lab_registry() {
#define TEXEL_DESCRIBE_LAB(name) describe<name::Lab>(),
  static const std::vector<LabInfo> labs{TEXEL_FOR_EACH_LAB(TEXEL_DESCRIBE_LAB)};
#undef TEXEL_DESCRIBE_LAB
  return labs;
}

const LabInfo* find_lab(const std::string& name) {
  for (const LabInfo& lab : lab_registry()) {
    if (lab.name == name) return &lab;
  }
  return nullptr;
}

}  // namespace texel
