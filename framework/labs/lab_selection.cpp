#include "framework/labs/lab_selection.hpp"

#include "framework/core/error.hpp"
#include "framework/labs/lab_registry.hpp"

namespace texel {

const std::vector<std::string>& lab_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all;
    for (const LabInfo& lab : lab_registry()) all.push_back(lab.name);
    return all;
  }();
  return names;
}

const std::vector<std::string>& lab_steps(const std::string& lab) {
  static const std::map<std::string, std::vector<std::string>> steps = [] {
    std::map<std::string, std::vector<std::string>> all;
    for (const LabInfo& info : lab_registry()) {
      for (const LabStep& step : info.steps) all[info.name].push_back(step.marker);
    }
    return all;
  }();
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

bool is_lab(const std::string& name) { return find_lab(name) != nullptr; }

void forget_steps_of(LabSelection& selection, const std::string& lab) {
  for (const std::string& step : lab_steps(lab)) selection.steps.erase(step);
}

}  // namespace

LabImpl LabSelection::lab(const std::string& name) const {
  const auto found = labs.find(name);
  return found == labs.end() ? LabImpl::Reference : found->second;
}

void LabSelection::set_lab(const std::string& name, LabImpl impl) {
  apply_lab_choice(*this, name + "=" + to_string(impl));
}

LabImpl LabSelection::step(const std::string& marker) const {
  const auto found = steps.find(marker);
  return found != steps.end() ? found->second : lab(lab_of_step(marker));
}

bool LabSelection::any_student() const {
  for (const auto& [name, impl] : labs) {
    if (impl == LabImpl::Student) return true;
  }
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
  if (name == "all") {
    for (const std::string& lab : lab_names()) selection.labs[lab] = impl;
    selection.steps.clear();
  } else if (is_lab(name)) {
    selection.labs[name] = impl;
    forget_steps_of(selection, name);
  } else if (!lab_of_step(name).empty()) {
    selection.steps[name] = impl;
  } else {
    std::string known;
    for (const auto& n : lab_names()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("--lab " + assignment + ": unknown lab or step '" + name + "' (labs: " + known +
                     ", or all; steps: their markers, e.g. L01.1)");
  }
}

}  // namespace texel
