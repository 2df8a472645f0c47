#pragma once
// `texel grade`: the command line of grading, shared by texel (students: the working tree) and
// texel_judge (instructors: submissions, batches). texel links student bodies, so it hands any
// submission or batch to texel_judge (exec), which links none: the process that decides a score
// never contains student code.
//
//   texel grade [--lab NAME]... [--hidden]          the working tree's visible tests (the
//                                                   student's own build), points per step with
//                                                   hints; exit 0 only if all passed
//   texel grade --submission DIR --out results.json one submission, sandboxed (Gradescope's format,
//                                                   report.md and images beside it)
//   texel grade --batch DIR --jobs N --out OUTDIR   every subfolder of DIR, summary.csv
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace texel::grading {

struct GradeOptions {
  std::vector<std::string> labs;
  bool hidden = false;
  bool in_process = false;
  std::string submission;
  std::string batch;
  std::string out;
  std::string report;
  int jobs = 0;  // 0: the machine's cores
  std::string sandbox = "auto";
  std::vector<std::string> rubrics;
  double timeout_seconds = 20.0;
  double cpu_seconds = 10.0;
  int memory_mib = 1024;  // 8x what the reference needs at most (every test passes at 128 MiB)
  double build_seconds = 300.0;  // the whole build of a submission: wall clock, and CPU time summed
  double run_seconds = 480.0;    // all runs of a submission's tests together, wall clock
  double start_seconds = 5.0;    // a runner must reach main() within this, or all its tests fail
  std::string work_dir;
  std::string build_cache;  // keep built runners here and reuse them for identical inputs
  bool keep_workspace = false;
  std::string kit;
  bool quiet = false;
  // Internal: act as the runner of one test (local grading), or the batch worker's slot.
  std::string runner_request;
  std::string runner_out;
  int runner_started_fd = -1;
  int slot = 0;
  std::string phase_lock;  // a batch's (GradeContext::phase_lock)
};

struct GradeEnvironment {
  bool has_student_bodies = true;  // texel: yes; texel_judge: no
  std::string judge_executable;    // texel_judge, for texel to hand submissions to ("" if none)
  std::string source_dir;          // the tree whose rubrics (tests/NN_name/rubric.json) are used
  std::string kit_path;            // the runner kit of that tree's build ("" in a student release)
  int argc = 0;
  char** argv = nullptr;  // the whole command line, handed unchanged to the judge
};

CLI::App* add_grade_command(CLI::App& app, GradeOptions& options);
int run_grade_command(const GradeOptions& options, const GradeEnvironment& environment);

// The rubric files of a tree: tests/NN_name/rubric.json, and with `hidden` also
// tests/hidden/NN_name/rubric.json, in lab order.
std::vector<std::string> tree_rubrics(const std::string& source_dir, bool hidden);

}  // namespace texel::grading
