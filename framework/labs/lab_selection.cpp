#include "framework/labs/lab_selection.hpp"

#include "framework/core/error.hpp"

namespace texel {

const std::vector<std::string>& lab_names() {
  static const std::vector<std::string> names{"uv_mapping", "perspective", "mipmap"};
  return names;
}

const std::vector<std::string>& lab_steps(const std::string& lab) {
  // The markers of each lab's *_functions.inl, one per function, in the order of its Functions.
  static const std::map<std::string, std::vector<std::string>> steps{
      {"uv_mapping", {"L01.1", "L01.2", "L01.3", "L01.4", "L01.5"}},
      {"perspective", {"L02.1", "L02.2"}},
      {"mipmap", {"L03.1", "L03.2", "L03.3", "L03.4", "L03.5", "L03.6"}},
  };
  static const std::vector<std::string> none;
  const auto found = steps.find(lab);
  return found == steps.end() ? none : found->second;
}

namespace {

// The lab a step marker belongs to ("L03.2" -> "mipmap"), or "" when it is no known step.
std::string lab_of_step(const std::string& marker) {
  for (const std::string& lab : lab_names()) {
    for (const std::string& step : lab_steps(lab)) {
      if (step == marker) return lab;
    }
  }
  return "";
}

LabImpl lab_choice(const LabSelection& selection, const std::string& lab) {
  if (lab == "uv_mapping") return selection.uv_mapping;
  if (lab == "perspective") return selection.perspective;
  if (lab == "mipmap") return selection.mipmap;
  return LabImpl::Reference;
}

void forget_steps_of(LabSelection& selection, const std::string& lab) {
  for (const std::string& step : lab_steps(lab)) selection.steps.erase(step);
}

}  // namespace

LabImpl LabSelection::step(const std::string& marker) const {
  const auto found = steps.find(marker);
  return found != steps.end() ? found->second : lab_choice(*this, lab_of_step(marker));
}

bool LabSelection::any_student() const {
  if (uv_mapping == LabImpl::Student || perspective == LabImpl::Student || mipmap == LabImpl::Student) return true;
  for (const auto& [marker, impl] : steps) {
    if (impl == LabImpl::Student) return true;
  }
  return false;
}

unsigned student_step_mask(const LabSelection& selection, const std::string& lab) {
  const std::vector<std::string>& steps = lab_steps(lab);
  unsigned mask = 0;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    if (selection.step(steps[k]) == LabImpl::Student) mask |= 1u << k;
  }
  return mask;
}

const char* to_string(LabImpl impl) { return impl == LabImpl::Student ? "student" : "reference"; }

void apply_lab_choice(LabSelection& selection, const std::string& assignment) {
  const auto equals = assignment.find('=');
  if (equals == std::string::npos) {
    throw InputError("--lab " + assignment + ": expected NAME=student or NAME=reference");
  }
  const std::string name = assignment.substr(0, equals);
  const std::string value = assignment.substr(equals + 1);
  LabImpl impl;
  if (value == "student") {
    impl = LabImpl::Student;
  } else if (value == "reference") {
    impl = LabImpl::Reference;
  } else {
    throw InputError("--lab " + assignment + ": '" + value + "' is neither student nor reference");
  }
  if (name == "uv_mapping") {
    selection.uv_mapping = impl;
  } else if (name == "perspective") {
    selection.perspective = impl;
  } else if (name == "mipmap") {
    selection.mipmap = impl;
  } else if (name == "all") {
    selection.uv_mapping = selection.perspective = selection.mipmap = impl;
    selection.steps.clear();
    return;
  } else if (!lab_of_step(name).empty()) {
    selection.steps[name] = impl;
    return;
  } else {
    std::string known;
    for (const auto& n : lab_names()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("--lab " + assignment + ": unknown lab or step '" + name + "' (labs: " + known +
                     ", or all; steps: their markers, e.g. L01.1)");
  }
  forget_steps_of(selection, name);
}

}  // namespace texel
