#pragma once
// Which body of each lab runs: the student's or the reference. Chosen at run time, per lab
// (`--lab mipmap=student`); every lab defaults to the reference, so an unfinished lab never
// blocks work on another.
#include <map>
#include <string>
#include <vector>

namespace texel {

enum class LabImpl { Reference, Student };

struct LabSelection {
  // Each lab's choice by name (`--lab mipmap=student`); a lab not listed runs the reference.
  std::map<std::string, LabImpl> labs;
  // Single steps that run another body than their lab (`--lab L01.1=student`), keyed by the
  // step's marker: a student sees the one step just written while the lab's later steps,
  // still stubs, stay on the reference instead of painting the placeholder everywhere.
  std::map<std::string, LabImpl> steps;

  // The choice of a whole lab.
  LabImpl lab(const std::string& name) const;
  // Sets a whole lab (its steps follow it): the same as apply_lab_choice("NAME=..."), so an
  // unknown lab throws InputError.
  void set_lab(const std::string& name, LabImpl impl);
  // The body step `marker` (e.g. "L03.2") runs: its own override, else its lab's choice.
  LabImpl step(const std::string& marker) const;
  // Whether any step of any lab runs the student's body.
  bool any_student() const;
};

// The lab names accepted by `--lab`, in lecture order (from lab_registry()).
const std::vector<std::string>& lab_names();

// The step markers of a lab, in order (lab 01: L01.1 .. L01.5); empty for an unknown lab.
const std::vector<std::string>& lab_steps(const std::string& lab);

// Bit k set: step k of `lab` (in lab_steps order) runs the student's body. Each lab's
// functions(const LabSelection&) picks its table by this (framework/labs/lab_table.hpp).
unsigned student_step_mask(const LabSelection& selection, const std::string& lab);

// Applies one "NAME=student|reference" assignment, NAME a lab, a step marker or "all". A lab
// (or all) set after one of its steps replaces that step's choice: the later one wins. Throws
// InputError naming the bad part.
void apply_lab_choice(LabSelection& selection, const std::string& assignment);

const char* to_string(LabImpl impl);

}  // namespace texel
