#pragma once
// Building a submission: only its labs/*/student/** files are taken, laid over a pristine copy
// of the student-visible part of the instructors' tree (framework/, labs/), compiled in the
// sandbox (so the compiler sees nothing else: no reference sources, no hidden tests), checked
// for references to what they may not call, and linked into one runner per lab with the
// prebuilt objects of the runner kit. A lab whose files do not compile gets no runner and its
// tests are failed with the compiler's messages; the other labs are graded as usual.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "grading/build_budget.hpp"
#include "grading/runner_kit.hpp"
#include "grading/sandbox.hpp"

namespace texel::grading {

struct SubmissionFile {
  std::string relative;  // in the tree: "labs/01_uv_mapping/student/uv_mapping.cpp"
  std::string source;    // where it is in the submission
};

struct SubmissionContents {
  std::vector<SubmissionFile> files;
  std::vector<std::string> missing;  // expected student files the submission lacks (the stub stays)
  std::vector<std::string> notes;    // files ignored, and why (the first few; Markdown, names escaped)
  std::size_t notes_left_out = 0;    // ignored files not listed in notes
};

struct SubmissionLimits {
  std::uint64_t max_file_bytes = 1u << 20;
  std::size_t max_files = 200;
};

// Finds the student files in a submission folder: DIR/labs/NN_name/student/**, the same one or
// two folders down (an uploaded copy of the whole tree), or bare files named like the tree's
// student files (DIR/uv_mapping.cpp). Only regular files with a C++ extension are taken;
// symbolic links, large files and everything else are listed in notes.
SubmissionContents find_submission_files(const std::string& submission_dir, const RunnerKit& kit,
                                         const SubmissionLimits& limits = {});

struct LabBuild {
  std::string lab;
  bool submitted = false;  // the submission had files for this lab
  bool built = false;
  bool from_cache = false;  // the runner was a copy of an earlier build of the very same inputs
  std::string runner;         // the runner of the visible tests, when built
  std::string hidden_runner;  // the runner of the hidden tests (the same file when the kit has none)
  std::string why;         // Markdown, when not built: the compiler's messages or what was refused
};

struct SubmissionBuild {
  std::vector<LabBuild> labs;
  std::string summary;  // Markdown: files taken, missing, ignored; warnings
  double seconds = 0.0;
  const LabBuild* find(const std::string& lab) const;
};

// The UndefinedBehaviorSanitizer checks a submission's files are compiled with, each ending the
// program at its first report (`FILE:LINE:COLUMN: runtime error: ...`): a float converted to an
// integer type that cannot hold it, signed integer overflow, bad shifts, indices outside an
// array's bounds. The runners are linked with the same -fsanitize (GCC's libubsan); the kit's
// own objects are not instrumented.
const std::vector<std::string>& student_sanitizer_compile_flags();
const std::vector<std::string>& student_sanitizer_link_flags();

struct BuildLimits {
  SandboxLimits compile;  // per compiler run
  SandboxLimits link;
  BuildBudgetLimits whole;                 // the whole build of a submission (build_budget.hpp)
  std::size_t max_translation_units = 32;  // .cpp files compiled, over all labs of a submission
  BuildLimits();
};

// The pristine tree a submission is laid over: from each of `folders` of `source_dir` (the
// instructors' tree), only the C++ sources and headers (what a compiler may read), copied file
// by file into `destination`. Build folders (with a CMakeCache.txt, or named build, build-*,
// build_*, cmake-build-* or CMakeFiles) and
// hidden folders are never entered; symbolic links, devices and other odd files are skipped; a
// file that vanishes while it is copied (someone editing the tree) is skipped. Anything else that
// cannot be read throws std::runtime_error naming the file. Returns the number of files copied.
std::size_t copy_pristine_tree(const std::string& source_dir, const std::vector<std::string>& folders,
                               const std::string& destination);

// What one lab's runner is built from, for the build cache: `manifest`, length-prefixed records
// of every input (the kit file's SHA-256, the compiler, its size and time, the flags, the size and
// time of every prebuilt object and library, and the name and SHA-256 of every file of `tree`,
// the pristine copy with the submission laid over it); `key`, "LAB-" and the manifest's SHA-256.
// A cached runner is used only when its stored manifest equals this one byte for byte.
struct RunnerCacheInputs {
  std::string manifest;
  std::string key;
};
RunnerCacheInputs runner_cache_inputs(const RunnerKit& kit, const KitLab& lab, const std::string& tree);
std::string runner_cache_key(const RunnerKit& kit, const KitLab& lab, const std::string& tree);

// Builds the runners of `labs` (all of the kit's when empty) in `workspace` (an empty folder),
// one compiler run per sandbox at a time (each sandbox has a user id of its own).
// `cache_dir` (optional, a folder only the grader writes): built runners are kept there under
// runner_cache_key, and a lab whose key is there already is not built again (batch runs of the
// same submissions, re-grading after a rubric change). Failed builds are never cached.
SubmissionBuild build_submission(const RunnerKit& kit, const SubmissionContents& contents, const std::string& workspace,
                                 const std::vector<Sandbox>& sandboxes, const BuildLimits& limits,
                                 const std::vector<std::string>& labs = {}, const std::string& cache_dir = {});

}  // namespace texel::grading
