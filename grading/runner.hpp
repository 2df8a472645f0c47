#pragma once
// The runner: the process that runs student code for one graded test and writes what produce()
// returned to the protocol file (outputs_io.hpp). It decides nothing; the judge reads the file
// after the runner has ended. A submission's runner is linked from its student files
// (texel grade --submission); locally `texel grade` runs itself as the runner.
#include <string>

#include "grading/graded_test.hpp"

namespace texel::grading {

// What the judge asks a runner to do, written to a small JSON file the runner reads:
//   {"test": ID, "seed": N, "points": P, "visibility": V, "tolerances": {NAME: VALUE}}
struct RunnerRequest {
  std::string test_id;
  TestSettings settings;
};

std::string request_json(const RunnerRequest& request);
void write_request_file(const std::string& path, const RunnerRequest& request);

// Exit codes of a runner (anything else is the student's code ending the process). Success is
// not 0, so a submission that calls exit(0) in the middle of a test is told apart from a runner
// that finished (the judge still reads the file strictly: exiting with this code gains nothing).
inline constexpr int kRunnerWroteReport = 83;
inline constexpr int kRunnerBadRequest = 64;
inline constexpr int kRunnerUnknownTest = 65;
inline constexpr int kRunnerCannotWrite = 66;
// A submission's files are compiled with UndefinedBehaviorSanitizer checks (submission_build.hpp);
// with these options (UBSAN_OPTIONS of every runner) its first report ends the runner with this
// exit code, and the judge turns the report into the test's failure.
inline constexpr int kRunnerUndefinedBehaviour = 86;
inline constexpr const char* kRunnerUbsanOptions = "halt_on_error=1:print_stacktrace=0:print_summary=0:exitcode=86";

// Reads the request, runs produce() with the student bodies and writes the report to
// `output_path`. Returns the exit code.
int run_runner(const std::string& request_path, const std::string& output_path);

// main() of a runner executable: `RUNNER --request FILE --out FILE [--started-fd N]`. Ends the
// process itself (std::_Exit after flushing), so no student static destructor or atexit handler
// runs after the report was written.
int runner_main(int argc, char** argv);

// Tells the judge that this process reached main(), by writing a byte to descriptor `fd` (the
// sandbox's start pipe, kSandboxStartFd) and closing it. Every static initializer, the
// student's included, has run by then; one that never ends is cut at the start-up limit.
void report_started(int fd);

}  // namespace texel::grading
