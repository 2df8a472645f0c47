#pragma once
// Running untrusted programs (a submission's compiler and its runner) with limits and, where
// the machine allows, inside a sandbox. Three levels, the strongest available chosen by "auto":
//
//   bubblewrap  a private mount, PID, network, IPC and UTS namespace: no network, the system
//               (/usr) and the given paths read-only, only the given paths and a size-limited
//               tmpfs writable; the whole sandbox dies with its first process.
//   limits      no namespaces but the network one (when allowed), the file system as it is.
//   none        no isolation at all (a student's own code on their own machine).
//
// In every level but "none" the program runs with resource limits (setrlimit: CPU time,
// address space, file size, processes, open files, no core dumps), a wall-clock timeout, its
// own process group, stdin from /dev/null and stdout+stderr captured through a pipe (only the
// first part kept, so a flood costs nothing). When the grader runs as root (CI, Gradescope) the
// program runs as an unprivileged user of its own (uid 61000 + slot), so RLIMIT_NPROC binds
// and it can write nothing of the grader's; after it ends, every process left of that user is
// killed.
#include <sys/types.h>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace texel::grading {

enum class SandboxLevel { None, Limits, Bubblewrap };

struct SandboxLimits {
  double cpu_seconds = 10.0;                     // RLIMIT_CPU (SIGXCPU, then SIGKILL a second later)
  double wall_seconds = 20.0;                    // then the whole process group is killed
  std::uint64_t memory_bytes = 2ull << 30;       // RLIMIT_AS
  std::uint64_t file_bytes = 64ull << 20;        // RLIMIT_FSIZE: the largest file it may write
  std::uint64_t scratch_bytes = 64ull << 20;     // the size of its private tmpfs (bubblewrap)
  int processes = 64;                            // RLIMIT_NPROC (binds only for a non-root user)
  int open_files = 256;                          // RLIMIT_NOFILE
  std::size_t log_bytes = 16 * 1024;             // of stdout+stderr kept
  // > 0: the program gets a pipe as file descriptor kSandboxStartFd and must write a byte to it
  // within this many seconds (of wall clock), or it is killed (SandboxResult::start_timed_out).
  // A runner writes it in main(): code that spins before main (a static initializer) is cut
  // here, long before the test's own limits.
  double start_seconds = 0.0;
};

// The descriptor of the start pipe (SandboxLimits::start_seconds) in the program.
inline constexpr int kSandboxStartFd = 3;

// A host path the program may see, at the same path inside the sandbox.
struct SandboxMount {
  std::string path;
  bool writable = false;
};

struct SandboxJob {
  std::vector<std::string> argv;  // argv[0] is an absolute path
  std::vector<SandboxMount> mounts;
  std::string working_directory;
  std::map<std::string, std::string> environment;  // the program's whole environment
  std::string scratch_path;  // bubblewrap: a private tmpfs here (limits.scratch_bytes); others: nothing
  // Optional: called (in the thread of run()) when the program reports its start.
  std::function<void()> on_started;
};

struct SandboxResult {
  bool launched = false;
  std::string launch_error;
  bool exited = false;   // exited normally with exit_code (else: killed by `signal` or timed out)
  int exit_code = -1;
  int signal = 0;
  bool timed_out = false;
  bool started = false;          // it wrote to the start pipe (only with limits.start_seconds > 0)
  bool start_timed_out = false;  // killed because it did not, within limits.start_seconds
  double wall_seconds = 0.0;
  double cpu_seconds = 0.0;
  std::string log;                  // the first limits.log_bytes of stdout+stderr
  std::uint64_t log_bytes_total = 0;

  bool succeeded() const { return launched && exited && exit_code == 0 && !timed_out; }
  // "exit code 3", "killed by SIGSEGV", "timed out after 20 s", ...
  std::string describe(const SandboxLimits& limits) const;
};

class Sandbox {
 public:
  // level: "auto", "bubblewrap", "limits" or "none". When running as root, the sandbox takes a
  // user id of its own, the first free one from 61000 + `slot` on (free: no such user exists and
  // no other sandbox on the machine holds its lock file), and keeps it while any copy of it
  // lives, so no two sandboxes ever share a process count or kill each other's leftovers.
  // Throws std::runtime_error if the level asked for is not available.
  static Sandbox create(const std::string& level, int slot);

  SandboxResult run(const SandboxJob& job, const SandboxLimits& limits) const;

  SandboxLevel level() const { return level_; }
  bool switches_user() const { return switch_user_; }
  uid_t uid() const { return uid_; }
  // Gives a host file or folder to the sandboxed user (so it can write there).
  void hand_over(const std::string& path) const;
  // One paragraph for reports: the isolation in force and the limits.
  std::string description(const SandboxLimits& limits) const;

 private:
  SandboxLevel level_ = SandboxLevel::None;
  bool switch_user_ = false;
  uid_t uid_ = 0;
  gid_t gid_ = 0;
  bool network_namespace_ = false;  // limits level: whether unshare(CLONE_NEWNET) is possible
  std::string bwrap_path_;
  std::shared_ptr<int> uid_lock_;  // the open lock file that reserves uid_ (closed with the last copy)

  std::vector<std::string> bubblewrap_argv(const SandboxJob& job, const SandboxLimits& limits) const;
  void kill_leftovers() const;
};

// The processes of user `uid` now (from /proc; zombies only `with_zombies`: a zombie is dead but
// still counts against its user's RLIMIT_NPROC until it is reaped).
int count_processes_of(uid_t uid, bool with_zombies = false);

// Strips what a terminal or Markdown would misread from captured output (control bytes,
// Markdown fences) and cuts it to `max_bytes`.
std::string printable_log(const std::string& log, std::size_t max_bytes = 4096);

}  // namespace texel::grading
