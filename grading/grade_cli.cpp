#include "grading/grade_cli.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "framework/core/error.hpp"
#include "framework/labs/lab_selection.hpp"
#include "grading/grade_submission.hpp"
#include "grading/report_text.hpp"
#include "grading/reports.hpp"
#include "grading/runner.hpp"

namespace texel::grading {

namespace fs = std::filesystem;

namespace {

constexpr int kGradedWithInternalErrors = 3;

std::string self_executable() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  return error ? std::string() : self.string();
}

int job_count(const GradeOptions& options) {
  if (options.jobs > 0) return options.jobs;
  return std::max(1, int(std::thread::hardware_concurrency()));
}

std::vector<Rubric> load_rubrics(const GradeOptions& options, const GradeEnvironment& environment, bool hidden) {
  std::vector<std::string> paths = options.rubrics;
  if (paths.empty()) paths = tree_rubrics(environment.source_dir, hidden);
  if (paths.empty()) throw InputError(environment.source_dir + "/tests: no rubric.json in any tests/NN_name/ folder");
  std::vector<Rubric> rubrics;
  for (const std::string& path : paths) rubrics.push_back(load_rubric(path));
  std::vector<std::string> labs;
  for (const Rubric& rubric : rubrics) {
    if (std::find(labs.begin(), labs.end(), rubric.lab) == labs.end()) labs.push_back(rubric.lab);
  }
  for (const std::string& lab : labs) {
    for (const std::string& id : unlisted_tests(lab, rubrics)) {
      if (!options.quiet) std::cerr << "texel grade: warning: test " << id << " is in no rubric given\n";
    }
  }
  return rubrics;
}

GradeContext make_context(const GradeOptions& options, std::vector<Rubric> rubrics, const std::string& level, int slots) {
  GradeContext context;
  context.rubrics = std::move(rubrics);
  context.test_limits.wall_seconds = options.timeout_seconds;
  context.test_limits.cpu_seconds = options.cpu_seconds;
  context.test_limits.memory_bytes = std::uint64_t(options.memory_mib) << 20;
  // Memory a runner can hold outside its address space in anonymous files (memfd_create, or
  // files it unlinks) is at most open files x file size: 64 x 16 MiB. The largest output of a
  // graded test is under 2 MiB.
  context.test_limits.open_files = 64;
  context.test_limits.file_bytes = 16ull << 20;
  context.phase_lock = options.phase_lock;
  context.run_seconds = options.run_seconds;
  context.test_limits.start_seconds = options.start_seconds;
  context.build_limits.whole.wall_seconds = options.build_seconds;
  context.build_limits.whole.cpu_seconds = options.build_seconds;
  context.work_root = options.work_dir;
  context.build_cache = options.build_cache;
  context.keep_workspace = options.keep_workspace;
  const int cores = std::max(1, int(std::thread::hardware_concurrency()));
  context.omp_threads = std::max(1, cores / std::max(slots, 1));
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < slots; ++k) context.slots.push_back(Sandbox::create(level, options.slot * 16 + k));
  if (!options.quiet) {
    std::cerr << "texel grade: " << slots << " sandbox slot(s) ready in "
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s\n";
  }
  if (!options.quiet) {
    // The sandbox slots' worker threads report at once: each line goes out in one piece, or two
    // lines can interleave (seen: "texel grade: texel grade: not run: ...").
    context.progress = [](const std::string& line) {
      static std::mutex mutex;
      const std::string text = "texel grade: " + line + "\n";
      const std::lock_guard<std::mutex> lock(mutex);
      std::cerr << text << std::flush;
    };
  }
  return context;
}

void write_outputs(const SubmissionResult& result, const GradeOptions& options, const std::string& default_report) {
  if (!options.out.empty()) write_gradescope_results(result, options.out);
  std::string report = options.report;
  if (report.empty()) report = default_report;
  if (!report.empty()) write_markdown_report(result, report);
}

int exec_judge(const GradeEnvironment& environment) {
  if (environment.judge_executable.empty() || ::access(environment.judge_executable.c_str(), X_OK) != 0) {
    std::cerr << "texel grade: grading submissions needs the instructors' build (texel_judge"
              << (environment.judge_executable.empty() ? "" : " at " + environment.judge_executable)
              << " is missing); the student release grades only the working tree\n";
    return 2;
  }
  std::vector<std::string> args{environment.judge_executable};
  for (int i = 1; i < environment.argc; ++i) args.emplace_back(environment.argv[i]);
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  std::cout.flush();
  ::execv(argv[0], argv.data());
  std::cerr << "texel grade: cannot start " << environment.judge_executable << "\n";
  return 2;
}

// When grading fails before it has a result, results.json still says so (0 points, why), so
// Gradescope never shows an empty result and a batch's summary has the row.
void write_failure_results(const GradeOptions& options, const std::string& why) {
  SubmissionResult failure;
  failure.name = fs::path(options.submission).filename().string();
  failure.internal_error = true;
  failure.output = "**The grader failed before it could grade this submission** (not your fault; please tell your "
                   "instructor): " + code_span(why, 2000) + "\n";
  try {
    write_gradescope_results(failure, options.out);
  } catch (const std::exception& error) {
    std::cerr << "texel grade: cannot write " << options.out << " either: " << error.what() << "\n";
  }
}

int grade_one_submission_unguarded(const GradeOptions& options, const GradeEnvironment& environment);

int grade_one_submission(const GradeOptions& options, const GradeEnvironment& environment) {
  if (options.out.empty()) throw InputError("--submission needs --out results.json");
  try {
    return grade_one_submission_unguarded(options, environment);
  } catch (const std::exception& error) {
    write_failure_results(options, error.what());
    throw;  // the caller says what failed and exits non-zero
  }
}

int grade_one_submission_unguarded(const GradeOptions& options, const GradeEnvironment& environment) {
  const std::string kit_path = options.kit.empty() ? environment.kit_path : options.kit;
  if (kit_path.empty()) throw InputError("no runner kit: this build cannot grade submissions");
  const RunnerKit kit = load_runner_kit(kit_path);
  if (!fs::is_directory(options.submission)) throw InputError(options.submission + ": not a folder");
  GradeContext context = make_context(options, load_rubrics(options, environment, true), options.sandbox, job_count(options));
  const SubmissionResult result = grade_submission(options.submission, kit, context);
  write_outputs(result, options, fs::path(options.out).parent_path().string());
  if (!options.quiet) {
    print_summary(result, std::cout, false);
    std::cout << "results: " << options.out << "\n";
  }
  return result.internal_error ? kGradedWithInternalErrors : 0;
}

struct BatchEntry {
  std::string name;
  std::string folder;
  pid_t pid = -1;
  int exit_status = -1;
  double seconds = 0.0;
  std::chrono::steady_clock::time_point started;
};

int grade_batch(const GradeOptions& options) {
  if (options.out.empty()) throw InputError("--batch needs --out OUTDIR");
  if (!fs::is_directory(options.batch)) throw InputError(options.batch + ": not a folder");
  std::vector<BatchEntry> entries;
  for (const fs::directory_entry& entry : fs::directory_iterator(options.batch)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory() || entry.is_symlink() || name.empty() || name[0] == '.') continue;
    BatchEntry batch_entry;
    batch_entry.name = name;
    batch_entry.folder = entry.path().string();
    entries.push_back(batch_entry);
  }
  std::sort(entries.begin(), entries.end(), [](const BatchEntry& a, const BatchEntry& b) { return a.name < b.name; });
  fs::create_directories(options.out);
  const int workers = job_count(options);
  const std::string self = self_executable();
  // Shared by every judge of this batch (GradeContext::phase_lock); only the grader writes OUTDIR.
  const std::string phase_lock = (fs::path(options.out) / ".phase.lock").string();

  // Each submission is graded by a judge process of its own (this program, --jobs 1, its own
  // sandbox slot): a grader crash costs one submission, and no two submissions share anything.
  std::vector<int> free_slots;
  for (int k = workers - 1; k >= 0; --k) free_slots.push_back(k);
  std::map<pid_t, std::pair<std::size_t, int>> running;  // pid -> entry, slot
  std::size_t next = 0;
  std::size_t done = 0;
  while (done < entries.size()) {
    while (next < entries.size() && !free_slots.empty()) {
      const int slot = free_slots.back();
      free_slots.pop_back();
      BatchEntry& entry = entries[next];
      const fs::path folder = fs::path(options.out) / entry.name;
      std::vector<std::string> args{self, "grade", "--submission", entry.folder, "--out", (folder / "results.json").string(),
                                    "--report", folder.string(), "--jobs", "1", "--slot", std::to_string(slot + 1),
                                    "--sandbox", options.sandbox, "--timeout", std::to_string(options.timeout_seconds),
                                    "--cpu", std::to_string(options.cpu_seconds), "--memory", std::to_string(options.memory_mib),
                                    "--build-timeout", std::to_string(options.build_seconds),
                                    "--phase-lock", phase_lock, "--run-timeout", std::to_string(options.run_seconds),
                                    "--start-timeout", std::to_string(options.start_seconds),
                                    "--quiet"};
      for (const std::string& rubric : options.rubrics) args.insert(args.end(), {"--rubric", rubric});
      if (!options.kit.empty()) args.insert(args.end(), {"--kit", options.kit});
      if (!options.work_dir.empty()) args.insert(args.end(), {"--work-dir", options.work_dir});
      if (!options.build_cache.empty()) args.insert(args.end(), {"--build-cache", options.build_cache});
      std::vector<char*> argv;
      for (std::string& arg : args) argv.push_back(arg.data());
      argv.push_back(nullptr);
      fs::create_directories(folder);
      const std::string log = (folder / "judge.log").string();
      std::cout.flush();
      std::cerr.flush();
      entry.started = std::chrono::steady_clock::now();
      const pid_t pid = ::fork();
      if (pid == 0) {
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        if (fd >= 0) {
          ::dup2(fd, 1);
          ::dup2(fd, 2);
        }
        ::execv(argv[0], argv.data());
        ::_exit(127);
      }
      if (pid < 0) throw std::runtime_error("fork failed");
      entry.pid = pid;
      running[pid] = {next, slot};
      ++next;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) break;
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    BatchEntry& entry = entries[it->second.first];
    free_slots.push_back(it->second.second);
    running.erase(it);
    entry.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    entry.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - entry.started).count();
    ++done;
    if (!options.quiet) {
      std::string score = "no result";
      std::ifstream in(fs::path(options.out) / entry.name / "results.json");
      if (in) {
        try {
          const nlohmann::json document = nlohmann::json::parse(in);
          double max_score = 0.0;
          for (const auto& test : document.at("tests")) max_score += test.at("max_score").get<double>();
          std::ostringstream text;
          text << document.at("score").get<double>() << " / " << max_score;
          score = text.str();
        } catch (const std::exception&) {
          score = "unreadable result";
        }
      }
      std::cerr << "[" << done << "/" << entries.size() << "] " << std::left << std::setw(24) << code_span(entry.name, 60) << " "
                << std::setw(14) << score << " " << std::fixed << std::setprecision(1) << entry.seconds << " s"
                << (entry.exit_status == 0 ? "" : entry.exit_status == kGradedWithInternalErrors ? "  GRADER ERROR"
                                                                                                  : "  FAILED")
                << std::defaultfloat << "\n";
    }
  }

  // summary.csv: one row per submission, one column per test (in rubric order).
  std::vector<std::string> columns;
  std::vector<std::map<std::string, double>> scores(entries.size());
  std::vector<double> totals(entries.size(), 0.0);
  std::vector<double> maxima(entries.size(), 0.0);
  std::vector<Subtotal> visible(entries.size());  // visibility "visible" only (reports.hpp)
  std::vector<bool> readable(entries.size(), false);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    std::ifstream in(fs::path(options.out) / entries[k].name / "results.json");
    if (!in) continue;
    try {
      const nlohmann::json document = nlohmann::json::parse(in);
      for (const auto& test : document.at("tests")) {
        std::string name = test.at("name").get<std::string>();
        const auto open = name.rfind('(');
        const std::string id = open == std::string::npos ? name : name.substr(open + 1, name.size() - open - 2);
        if (std::find(columns.begin(), columns.end(), id) == columns.end()) columns.push_back(id);
        scores[k][id] = test.at("score").get<double>();
        maxima[k] += test.at("max_score").get<double>();
        if (test.value("visibility", std::string()) == "visible") {
          visible[k].score += test.at("score").get<double>();
          visible[k].max_score += test.at("max_score").get<double>();
        }
      }
      totals[k] = document.at("score").get<double>();
      readable[k] = true;
    } catch (const std::exception&) {
    }
  }
  std::ofstream csv(fs::path(options.out) / "summary.csv", std::ios::trunc);
  csv << "submission,score,max_score,status,visible_score,visible_max_score";
  for (const std::string& column : columns) csv << "," << column;
  csv << "\n";
  bool all_ok = true;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const std::string status = !readable[k] ? "not graded"
                               : entries[k].exit_status == 0 ? "graded"
                               : entries[k].exit_status == kGradedWithInternalErrors ? "grader error"
                                                                                     : "judge failed";
    all_ok = all_ok && status == "graded";
    csv << csv_field(entries[k].name) << "," << totals[k] << "," << maxima[k] << "," << status << "," << visible[k].score
        << "," << visible[k].max_score;
    for (const std::string& column : columns) {
      const auto it = scores[k].find(column);
      csv << ",";
      if (it != scores[k].end()) csv << it->second;
    }
    csv << "\n";
  }
  csv.close();
  if (!options.quiet) std::cerr << "summary: " << (fs::path(options.out) / "summary.csv").string() << "\n";
  return all_ok ? 0 : kGradedWithInternalErrors;
}

int grade_working_tree_command(const GradeOptions& options, const GradeEnvironment& environment) {
  std::vector<Rubric> rubrics = load_rubrics(options, environment, options.hidden);
  for (const std::string& lab : options.labs) {
    if (std::find(lab_names().begin(), lab_names().end(), lab) == lab_names().end()) {
      throw InputError("--lab " + lab + ": unknown lab");
    }
  }
  SubmissionResult result;
  if (options.in_process) {
    result.name = "working tree";
    for (const Rubric& rubric : rubrics) {
      if (!options.labs.empty() && std::find(options.labs.begin(), options.labs.end(), rubric.lab) == options.labs.end()) {
        continue;
      }
      for (const RubricEntry& entry : rubric.entries) {
        result.tests.push_back(run_in_process(*entry.test, entry.settings, LabImpl::Student));
      }
    }
    finish_result(result);
  } else {
    GradeOptions quiet = options;
    quiet.quiet = true;  // no progress lines for students
    const GradeContext context = make_context(quiet, std::move(rubrics), options.sandbox == "auto" ? "none" : options.sandbox,
                                              job_count(options));
    result = grade_working_tree(self_executable(), context, options.labs);
  }
  if (result.tests.empty()) throw InputError("no graded tests to run (is --lab right?)");
  print_summary(result, std::cout, true);
  write_outputs(result, options, options.out.empty() ? std::string() : fs::path(options.out).parent_path().string());
  const bool all_passed = std::all_of(result.tests.begin(), result.tests.end(), [](const TestResult& t) { return t.passed; });
  std::cout << (all_passed ? "all tests passed\n" : "some tests failed\n");
  return all_passed ? 0 : 1;
}

}  // namespace

std::vector<std::string> tree_rubrics(const std::string& source_dir, bool hidden) {
  std::vector<std::string> paths;
  const std::vector<fs::path> roots =
      hidden ? std::vector<fs::path>{fs::path(source_dir) / "tests", fs::path(source_dir) / "tests" / "hidden"}
             : std::vector<fs::path>{fs::path(source_dir) / "tests"};
  std::vector<std::pair<std::string, std::string>> found;  // (lab folder, path): visible before hidden per lab
  for (std::size_t r = 0; r < roots.size(); ++r) {
    std::error_code error;
    for (const fs::directory_entry& entry : fs::directory_iterator(roots[r], error)) {
      const std::string name = entry.path().filename().string();
      if (name.size() < 4 || !std::isdigit(static_cast<unsigned char>(name[0])) ||
          !std::isdigit(static_cast<unsigned char>(name[1])) || name[2] != '_') {
        continue;
      }
      const fs::path rubric = entry.path() / "rubric.json";
      if (fs::is_regular_file(rubric)) found.emplace_back(name + "/" + std::to_string(r), rubric.string());
    }
  }
  std::sort(found.begin(), found.end());
  for (const auto& entry : found) paths.push_back(entry.second);
  return paths;
}

CLI::App* add_grade_command(CLI::App& app, GradeOptions& options) {
  CLI::App* grade = app.add_subcommand("grade", "Run the graded tests: of your working tree, or (instructors) of submissions");
  grade->add_option("--lab", options.labs, "Only this lab's tests (repeatable; working tree)");
  grade->add_flag("--hidden", options.hidden, "Also the hidden tests (the instructors' tree)");
  grade->add_flag("--in-process", options.in_process, "Run your code in this process (for a debugger)");
  grade->add_option("--submission", options.submission, "Grade this submission folder (instructors)");
  grade->add_option("--batch", options.batch, "Grade every subfolder of this folder (instructors)");
  grade->add_option("--out", options.out, "results.json (Gradescope format); with --batch a folder");
  grade->add_option("--report", options.report, "Folder for report.md and the failed tests' images");
  grade->add_option("--jobs", options.jobs, "Parallel runners, or submissions with --batch (0: all cores)")
      ->check(CLI::Range(0, 256));
  grade->add_option("--sandbox", options.sandbox, "Isolation of submitted code")
      ->check(CLI::IsMember({"auto", "bubblewrap", "limits", "none"}));
  grade->add_option("--rubric", options.rubrics, "Rubric file(s) instead of the tree's tests/*/rubric.json");
  grade->add_option("--timeout", options.timeout_seconds, "Wall-clock seconds per test")->check(CLI::Range(0.1, 3600.0));
  grade->add_option("--cpu", options.cpu_seconds, "CPU seconds per test")->check(CLI::Range(0.1, 3600.0));
  grade->add_option("--memory", options.memory_mib, "Address space per runner, MiB")->check(CLI::Range(64, 1 << 20));
  grade->add_option("--build-timeout", options.build_seconds,
                    "Seconds (wall clock, and CPU summed) for the whole build of a submission")
      ->check(CLI::Range(1.0, 36000.0));
  grade->add_option("--run-timeout", options.run_seconds,
                    "Seconds (wall clock) for all the runs of a submission's tests together")
      ->check(CLI::Range(1.0, 36000.0));
  grade->add_option("--start-timeout", options.start_seconds,
                    "Seconds (wall clock) a runner may take to reach main(); if it does not, all its tests fail at once")
      ->check(CLI::Range(0.1, 3600.0));
  grade->add_option("--work-dir", options.work_dir, "Where workspaces are made (default: $TMPDIR or /tmp)");
  grade->add_option("--build-cache", options.build_cache,
                    "Keep built runners in this folder and reuse them for identical submissions (instructors)");
  grade->add_flag("--keep-workspace", options.keep_workspace, "Keep the workspace (to look at a build)");
  grade->add_option("--kit", options.kit, "The runner kit (default: this build's)");
  grade->add_flag("--quiet", options.quiet, "No progress lines");
  grade->add_option("--runner-request", options.runner_request)->group("");
  grade->add_option("--runner-out", options.runner_out)->group("");
  grade->add_option("--runner-started-fd", options.runner_started_fd)->group("");
  grade->add_option("--slot", options.slot)->group("")->check(CLI::Range(0, 1000));
  grade->add_option("--phase-lock", options.phase_lock)->group("");
  return grade;
}

int run_grade_command(const GradeOptions& options, const GradeEnvironment& environment) {
  if (!options.runner_request.empty()) {
    if (!environment.has_student_bodies) {
      std::cerr << "texel grade: the judge runs no student code\n";
      return 2;
    }
    report_started(options.runner_started_fd);
    // As a submission's runner does: end here, so no destructor of student code runs after the report.
    const int code = run_runner(options.runner_request, options.runner_out);
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    std::_Exit(code);
  }
  if (!options.submission.empty() && !options.batch.empty()) throw InputError("give --submission or --batch, not both");
  if (!options.submission.empty() || !options.batch.empty()) {
    if (environment.has_student_bodies) return exec_judge(environment);
    return options.batch.empty() ? grade_one_submission(options, environment) : grade_batch(options);
  }
  if (!environment.has_student_bodies) {
    throw InputError("the judge grades submissions only (--submission or --batch); use texel grade for your tree");
  }
  return grade_working_tree_command(options, environment);
}

}  // namespace texel::grading
