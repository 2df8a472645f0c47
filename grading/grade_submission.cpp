#include "grading/grade_submission.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <regex>
#include <thread>

#include "grading/judging.hpp"
#include "grading/outputs_io.hpp"
#include "grading/report_text.hpp"
#include "grading/runner.hpp"
#include "grading/traps/trap.hpp"

namespace texel::grading {

namespace fs = std::filesystem;

namespace {

std::string seconds_text(double seconds) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g s", seconds);
  return text;
}

std::string trapped_function(const std::string& log) {
  static const std::regex pattern("texel: called ([A-Za-z0-9_:]+), which this program does not contain");
  std::smatch match;
  return std::regex_search(log, match, pattern) ? match[1].str() : std::string();
}

// The first UndefinedBehaviorSanitizer report of a runner's output ("FILE:LINE:COLUMN: runtime
// error: WHAT"), and a hint for its kind.
struct UndefinedBehaviourReport {
  std::string file;
  std::string line;
  std::string what;
};

std::optional<UndefinedBehaviourReport> find_undefined_behaviour(const std::string& log) {
  static const std::regex pattern("([^\\s:]+):([0-9]+):[0-9]+: runtime error: ([^\\n]*)");
  std::smatch match;
  if (!std::regex_search(log, match, pattern)) return std::nullopt;
  std::string file = match[1].str();
  if (file.rfind("./", 0) == 0) file = file.substr(2);
  return UndefinedBehaviourReport{file, match[2].str(), match[3].str()};
}

std::string undefined_behaviour_hint(const std::string& what) {
  if (what.find("outside the range of representable values") != std::string::npos) {
    return "Converting a floating-point value to an integer type that cannot hold it (`int(1e30f)`, `int(NAN)`) is "
           "undefined: clamp or check the value while it is still a float, then convert.";
  }
  if (what.find("signed integer overflow") != std::string::npos) {
    return "A signed integer result that does not fit its type (`INT_MAX + 1`) is undefined (it does not wrap): "
           "compute in a wider type, or check the operands first.";
  }
  if (what.find("shift") != std::string::npos) {
    return "Shifting by a negative amount or by the width of the type or more, or shifting a negative value left, is "
           "undefined.";
  }
  if (what.find("out of bounds") != std::string::npos) {
    return "Indexing an array outside its bounds is undefined (it reads or writes other memory).";
  }
  return "";
}

std::string undefined_behaviour_text(const std::string& log) {
  const std::optional<UndefinedBehaviourReport> report = find_undefined_behaviour(log);
  const std::string where =
      report ? " at " + code_span(report->file + ":" + report->line, 300) + " (" + code_span(report->what, 500) + ")"
             : std::string(" (the report itself is not in the part of the output that was kept)");
  const std::string hint = report ? undefined_behaviour_hint(report->what) : std::string();
  return "your code has **undefined behaviour**" + where +
         ", found by UndefinedBehaviorSanitizer, with which the grader compiles your files. Undefined behaviour is an "
         "operation the C++ standard gives no meaning: the compiler may assume it never happens, so the code can seem "
         "right on one machine and give other results, or crash, on another or with other optimizations. A step "
         "that relies on it earns no points, even where its results looked right." +
         (hint.empty() ? std::string() : " " + hint) +
         " Fix that line (the `debug` preset has the same checks: build it and run the test to see the report).";
}

struct PlannedTest {
  const RubricEntry* entry = nullptr;
  std::string lab;
  std::optional<RunnerCommand> runner;
  std::string why_not;
  SandboxResult run;
  std::string outputs_path;
  SandboxLimits limits;      // those it ran with
  bool over_budget = false;  // not run, or stopped, because the submission's runs went over run_seconds
  bool not_started = false;  // its runner did not reach main() within the start-up limit (this run or an earlier one)
};

// Whether a run was stopped before its runner reached main(): at the start-up limit, or at the
// CPU time limit before it (a --cpu lower than the start-up limit).
bool did_not_start(const SandboxResult& run, const SandboxLimits& limits) {
  if (limits.start_seconds <= 0.0 || !run.launched || run.started) return false;
  const bool cpu_limit = !run.exited && (run.signal == SIGXCPU || (run.signal == SIGKILL && run.cpu_seconds >= limits.cpu_seconds));
  return run.start_timed_out || run.timed_out || cpu_limit;
}

// How far each runner (a lab's runner of visible or of hidden tests) got: its first run is
// alone until it has started, so a runner that never starts is started (and killed) once and
// the rest of its tests fail without running.
class RunnerStarts {
 public:
  enum class State { Unknown, Probing, Started, Failed };
  // Waits while another run of `runner` is starting. Returns Failed (do not run), Started, or
  // Probing (this run is the probe: call started() or finished()).
  State begin(const std::string& runner) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return states_[runner] != State::Probing; });
    State& state = states_[runner];
    if (state == State::Unknown) {
      state = State::Probing;
      return State::Probing;
    }
    return state;
  }
  void started(const std::string& runner) { set(runner, State::Started); }
  // After the probe's run: failed at start-up, or ended before it started (an exit in a static
  // initializer: each test then tries again, quickly).
  void finished(const std::string& runner, bool failed) {
    std::lock_guard<std::mutex> lock(mutex_);
    State& state = states_[runner];
    if (state == State::Probing) state = failed ? State::Failed : State::Unknown;
    changed_.notify_all();
  }

 private:
  void set(const std::string& runner, State value) {
    std::lock_guard<std::mutex> lock(mutex_);
    states_[runner] = value;
    changed_.notify_all();
  }
  std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::string, State> states_;
};

std::string not_started_text(double seconds) {
  return "the runner did not start within " + seconds_text(seconds) +
         ": a static initializer or global constructor may spin (the constructors of global and static objects run "
         "before `main`, before any test). Every test of this runner fails, and it was started only once.";
}

// The batch's phase lock (GradeContext::phase_lock), or nothing when there is none.
class PhaseLock {
 public:
  explicit PhaseLock(const std::string& path) {
    if (path.empty()) return;
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0600);
    if (fd_ < 0) throw std::runtime_error("cannot open the batch's phase lock " + path);
  }
  ~PhaseLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  PhaseLock(const PhaseLock&) = delete;
  PhaseLock& operator=(const PhaseLock&) = delete;
  // LOCK_SH, LOCK_EX (waiting as long as it takes) or LOCK_UN; flock converts a held lock.
  void hold(int operation) const {
    if (fd_ < 0) return;
    while (::flock(fd_, operation) != 0 && errno == EINTR) {
    }
  }

 private:
  int fd_ = -1;
};

}  // namespace

StudentSide student_side_from_run(const SandboxResult& run, const std::string& outputs_path, const SandboxLimits& limits) {
  StudentSide side;
  side.log = printable_log(run.log, 3000);
  if (run.log_bytes_total > run.log.size()) {
    side.log += "\n[... your code printed " + std::to_string(run.log_bytes_total) + " bytes in all; the rest was dropped]";
  }
  if (!run.launched) {
    side.failure = "grader error (not your fault): the runner could not be started: " + run.launch_error;
    return side;
  }
  if (did_not_start(run, limits)) {
    side.failure = not_started_text(limits.start_seconds);
    return side;
  }
  if (run.timed_out) {
    side.failure = "your code did not finish within " + seconds_text(limits.wall_seconds) +
                   " of wall-clock time (an endless loop, a wait that never ends, or a step far slower than it "
                   "should be?)";
    return side;
  }
  // The CPU time limit ends a busy loop before the wall clock does: SIGXCPU at the soft limit,
  // SIGKILL at the hard one. Either is a time limit, not a crash.
  const bool cpu_limit = !run.exited && (run.signal == SIGXCPU || (run.signal == SIGKILL && run.cpu_seconds >= limits.cpu_seconds));
  if (cpu_limit) {
    side.failure = "your code did not finish within its CPU time limit of " + seconds_text(limits.cpu_seconds) +
                   " (an endless loop, or a step far slower than it should be?)";
    return side;
  }
  if (run.exited && run.exit_code == kTrapExitCode) {
    const std::string function = trapped_function(run.log);
    side.failure = "your code called `" + (function.empty() ? std::string("a function") : function) +
                   "`, which is not available while this lab is graded (the reference implementation of the "
                   "lab being graded is not linked into your program).";
    side.log.clear();
    return side;
  }
  if (run.exited && run.exit_code == kRunnerUndefinedBehaviour) {
    side.failure = undefined_behaviour_text(run.log);
    return side;
  }
  if (run.exited && run.exit_code == kRunnerWroteReport) {
    try {
      const RunnerReport report = read_report_file(outputs_path);
      if (report.threw) {
        side.failure = "your code threw an exception: " + code_span(report.exception_message, 500);
        return side;
      }
      side.outputs = report.outputs;
      side.produced = true;
    } catch (const ProtocolError& error) {
      side.failure = std::string("the test's results could not be read back (") + error.what() + ")";
    }
    return side;
  }
  if (run.exited) {
    if (run.exit_code == kRunnerBadRequest || run.exit_code == kRunnerUnknownTest ||
        run.exit_code == kRunnerCannotWrite) {
      side.failure = "the runner failed (exit code " + std::to_string(run.exit_code) + "); if your code does not call "
                     "exit(), this is a grader error: tell your instructor";
    } else {
      side.failure = "your code ended the program with exit code " + std::to_string(run.exit_code) +
                     " before the test finished (does it call exit() or quick_exit()?)";
    }
    return side;
  }
  side.failure = "your code crashed: the program " + run.describe(limits);
  return side;
}

std::string make_workspace(const std::string& root, const std::string& name) {
  std::string base = root;
  if (base.empty()) {
    const char* tmp = std::getenv("TMPDIR");
    base = tmp && *tmp ? tmp : "/tmp";
  }
  fs::create_directories(base);
  std::string safe;
  for (const char c : name) safe += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  std::string pattern = (fs::path(base) / ("texel-grade-" + safe.substr(0, 40) + "-XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("cannot make a workspace under " + base);
  fs::permissions(pattern, fs::perms(0755));
  return pattern;
}

std::vector<TestResult> run_and_judge(
    const GradeContext& context, const std::string& workspace,
    const std::function<std::optional<RunnerCommand>(const std::string& lab, std::string& why_not)>& runner_for_lab,
    const std::vector<std::string>& labs) {
  std::vector<PlannedTest> plan;
  std::map<std::string, std::pair<std::optional<RunnerCommand>, std::string>> runners;
  for (const Rubric& rubric : context.rubrics) {
    if (!labs.empty() && std::find(labs.begin(), labs.end(), rubric.lab) == labs.end()) continue;
    if (!runners.count(rubric.lab)) {
      std::string why;
      std::optional<RunnerCommand> runner = runner_for_lab(rubric.lab, why);
      runners[rubric.lab] = {runner, why};
    }
    for (const RubricEntry& entry : rubric.entries) {
      PlannedTest test;
      test.entry = &entry;
      test.lab = rubric.lab;
      test.runner = runners[rubric.lab].first;
      test.why_not = runners[rubric.lab].second;
      plan.push_back(std::move(test));
    }
  }

  // The runners, in parallel (one sandbox slot each); nothing of a test runs in this process yet.
  const fs::path runs = fs::path(workspace) / "runs";
  fs::create_directories(runs);
  fs::permissions(runs, fs::perms(0755));
  std::vector<std::size_t> visible, hidden;
  for (std::size_t k = 0; k < plan.size(); ++k) {
    (is_hidden_test(plan[k].entry->test->id) ? hidden : visible).push_back(k);
  }
  std::atomic<std::size_t> next{0};
  const std::vector<std::size_t>* phase = &visible;
  auto deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                          std::chrono::duration<double>(context.run_seconds));
  RunnerStarts starts;
  auto worker = [&](const Sandbox& sandbox) {
    for (std::size_t n = next++; n < phase->size(); n = next++) {
      const std::size_t k = (*phase)[n];
      PlannedTest& test = plan[k];
      if (!test.runner) continue;
      const std::string runner_name = test.lab + (phase == &hidden ? "/hidden" : "/visible");
      const bool watch_start = context.test_limits.start_seconds > 0.0;
      const RunnerStarts::State state = watch_start ? starts.begin(runner_name) : RunnerStarts::State::Started;
      if (state == RunnerStarts::State::Failed) {
        test.not_started = true;
        if (context.progress) context.progress("not run: " + test.entry->test->id + " (its runner did not start)");
        continue;
      }
      const bool probe = state == RunnerStarts::State::Probing;
      test.limits = context.test_limits;
      const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
      if (left < 0.1) {
        test.over_budget = true;
        if (probe) starts.finished(runner_name, false);
        continue;
      }
      test.limits.wall_seconds = std::min(test.limits.wall_seconds, left);
      const bool hidden_test = phase == &hidden;
      const fs::path folder = runs / std::to_string(k);
      fs::create_directories(folder / "scratch");
      fs::permissions(folder, fs::perms(0755));
      const std::string request = (folder / "request.json").string();
      write_request_file(request, RunnerRequest{test.entry->test->id, test.entry->settings});
      fs::permissions(request, fs::perms(0644));
      test.outputs_path = (folder / "outputs.bin").string();
      { std::ofstream create(test.outputs_path, std::ios::trunc); }
      sandbox.hand_over(test.outputs_path);
      sandbox.hand_over((folder / "scratch").string());
      SandboxJob job;
      job.argv = (*test.runner)(request, test.outputs_path, hidden_test);
      job.mounts = {{job.argv.front(), false}, {request, false}, {test.outputs_path, true}};
      job.scratch_path = (folder / "scratch").string();
      job.working_directory = job.scratch_path;
      const std::string scratch = job.scratch_path;
      job.environment = {{"PATH", "/usr/bin:/bin"},
                         {"HOME", scratch},
                         {"TMPDIR", scratch},
                         {"LANG", "C"},
                         {"UBSAN_OPTIONS", kRunnerUbsanOptions},
                         {"OMP_NUM_THREADS", std::to_string(std::max(context.omp_threads, 1))}};
      if (probe) job.on_started = [&starts, runner_name] { starts.started(runner_name); };
      test.run = sandbox.run(job, test.limits);
      // A run the submission's budget cut short of the start-up limit is over budget, not "not started".
      const bool cut_by_budget = test.limits.wall_seconds < context.test_limits.wall_seconds;
      test.not_started = did_not_start(test.run, test.limits) &&
                         !(cut_by_budget && test.limits.wall_seconds <= test.limits.start_seconds);
      if (probe) starts.finished(runner_name, test.not_started);
      test.over_budget = !test.not_started && (test.run.timed_out || test.run.start_timed_out) && cut_by_budget;
      if (context.progress) context.progress("ran " + test.entry->test->id + " (" + seconds_text(test.run.wall_seconds) + ")");
    }
  };
  const PhaseLock lock(context.phase_lock);
  lock.hold(LOCK_SH);
  std::vector<std::thread> threads;
  for (const Sandbox& sandbox : context.slots) threads.emplace_back(worker, std::cref(sandbox));
  for (std::thread& thread : threads) thread.join();
  // The hidden tests: every visible runner has ended; one at a time, in the first slot.
  phase = &hidden;
  next = 0;
  if (!hidden.empty()) {
    const auto waited_from = std::chrono::steady_clock::now();
    lock.hold(LOCK_EX);
    deadline += std::chrono::steady_clock::now() - waited_from;  // waiting for other judges is not running
  }
  if (!context.slots.empty()) worker(context.slots.front());
  lock.hold(LOCK_UN);

  // Judging, in order, after every runner has ended.
  std::vector<TestResult> results;
  for (const PlannedTest& test : plan) {
    const GradedTest& graded = *test.entry->test;
    if (!test.runner) {
      results.push_back(unbuilt_result(graded, test.entry->settings, test.why_not));
      continue;
    }
    if (test.not_started && !test.run.launched) {  // not run: an earlier run of its runner did not start
      results.push_back(unbuilt_result(graded, test.entry->settings, not_started_text(context.test_limits.start_seconds)));
      continue;
    }
    if (test.over_budget) {
      results.push_back(unbuilt_result(graded, test.entry->settings,
                                       "the tests of a submission may run for " + seconds_text(context.run_seconds) +
                                           " of wall-clock time in all, and this one did not finish (or start) "
                                           "within it"));
      continue;
    }
    const StudentSide side = student_side_from_run(test.run, test.outputs_path, test.limits);
    TestResult result = judge_student_side(graded, test.entry->settings, side);
    if (!test.run.launched) result.internal_error = true;
    results.push_back(std::move(result));
  }
  return results;
}

void finish_result(SubmissionResult& result) {
  result.score = 0.0;
  result.max_score = 0.0;
  for (const TestResult& test : result.tests) {
    result.score += test.score;
    result.max_score += test.max_score;
    result.internal_error = result.internal_error || test.internal_error;
  }
  // Points are summed in rubric order from the same values every run: identical every time.
}

SubmissionResult grade_submission(const std::string& submission_dir, const RunnerKit& kit, const GradeContext& context) {
  const auto start = std::chrono::steady_clock::now();
  SubmissionResult result;
  result.name = fs::path(submission_dir).filename().string();
  if (result.name.empty()) result.name = fs::path(submission_dir).parent_path().filename().string();
  const std::string workspace = make_workspace(context.work_root, result.name);

  const SubmissionContents contents = find_submission_files(submission_dir, kit);
  std::vector<std::string> labs;
  for (const Rubric& rubric : context.rubrics) {
    if (std::find(labs.begin(), labs.end(), rubric.lab) == labs.end()) labs.push_back(rubric.lab);
  }
  if (context.progress) context.progress("building " + result.name);
  const SubmissionBuild build = build_submission(kit, contents, workspace, context.slots, context.build_limits, labs,
                                                     context.build_cache);
  if (context.progress) context.progress("built " + result.name + " in " + seconds_text(build.seconds));

  result.tests = run_and_judge(context, workspace, [&](const std::string& lab, std::string& why) -> std::optional<RunnerCommand> {
    const LabBuild* entry = build.find(lab);
    if (entry == nullptr) {
      why = "this lab is not part of the runner kit (rebuild the grader)";
      return std::nullopt;
    }
    if (!entry->built) {
      why = entry->why;
      return std::nullopt;
    }
    const std::string runner = entry->runner;
    const std::string hidden_runner = entry->hidden_runner.empty() ? entry->runner : entry->hidden_runner;
    return RunnerCommand([runner, hidden_runner](const std::string& request, const std::string& output, bool hidden) {
      return std::vector<std::string>{hidden ? hidden_runner : runner, "--request", request, "--out", output,
                                      "--started-fd", std::to_string(kSandboxStartFd)};
    });
  });
  finish_result(result);

  std::string output = "## Build\n\n" + build.summary + "\n";
  for (const LabBuild& lab : build.labs) {
    output += "- **" + lab.lab + "**: " +
              (lab.built ? std::string(lab.from_cache ? "built (the runner of an identical earlier build)" : "built")
                         : "not built: " + lab.why) +
              "\n";
  }
  output += "\n## Isolation\n\nYour code ran in: " + context.slots.front().description(context.test_limits) + ".\n";
  result.output = output;
  if (!context.keep_workspace) {
    std::error_code error;
    fs::remove_all(workspace, error);
  } else {
    result.output += "\n(workspace kept: `" + workspace + "`)\n";
  }
  result.execution_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

SubmissionResult grade_working_tree(const std::string& self, const GradeContext& context,
                                    const std::vector<std::string>& labs) {
  const auto start = std::chrono::steady_clock::now();
  SubmissionResult result;
  result.name = "working tree";
  const std::string workspace = make_workspace(context.work_root, "local");
  result.tests = run_and_judge(
      context, workspace,
      [&](const std::string&, std::string&) -> std::optional<RunnerCommand> {
        return RunnerCommand([self](const std::string& request, const std::string& output, bool) {
          return std::vector<std::string>{self, "grade", "--runner-request", request, "--runner-out", output,
                                          "--runner-started-fd", std::to_string(kSandboxStartFd)};
        });
      },
      labs);
  finish_result(result);
  result.output = "Graded your working tree; your code ran with: " + context.slots.front().description(context.test_limits) + ".\n";
  std::error_code error;
  if (!context.keep_workspace) fs::remove_all(workspace, error);
  result.execution_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace texel::grading
