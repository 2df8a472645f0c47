#include "grading/sandbox.hpp"

#include <fcntl.h>
#include <grp.h>
#include <poll.h>
#include <pwd.h>
#include <sched.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <initializer_list>
#include <stdexcept>
#include <string_view>

namespace texel::grading {

namespace {

constexpr uid_t kFirstSandboxUid = 61000;

// Exit codes of the child between fork and exec (the program never ran).
constexpr int kSetupFailed = 125;
constexpr int kExecFailed = 126;

std::string find_bwrap() {
  for (const char* path : {"/usr/bin/bwrap", "/bin/bwrap", "/usr/local/bin/bwrap"}) {
    if (::access(path, X_OK) == 0) return path;
  }
  return {};
}

bool path_is_symlink(const char* path) {
  struct stat info {};
  return ::lstat(path, &info) == 0 && S_ISLNK(info.st_mode);
}

void set_limit(int resource, rlim_t soft, rlim_t hard) {
  const rlimit limit{soft, hard};
  ::setrlimit(resource, &limit);
}

const char* signal_name(int signal) {
  switch (signal) {
    case SIGSEGV: return "SIGSEGV (invalid memory access)";
    case SIGABRT: return "SIGABRT (abort, e.g. a failed assertion or std::terminate)";
    case SIGFPE: return "SIGFPE (arithmetic error, e.g. integer division by zero)";
    case SIGBUS: return "SIGBUS (bus error)";
    case SIGILL: return "SIGILL (illegal instruction)";
    case SIGKILL: return "SIGKILL";
    case SIGXCPU: return "SIGXCPU (CPU time limit)";
    case SIGXFSZ: return "SIGXFSZ (file size limit)";
    case SIGTERM: return "SIGTERM";
    case SIGPIPE: return "SIGPIPE";
    default: return nullptr;
  }
}

// Text from pieces, appended into one string sized once. Chains of std::string operator+ made
// GCC 12 report a -Wrestrict false positive here at -O3; appending has no temporaries to alias.
std::string join(std::initializer_list<std::string_view> pieces) {
  std::size_t size = 0;
  for (const std::string_view piece : pieces) size += piece.size();
  std::string text;
  text.reserve(size);
  for (const std::string_view piece : pieces) text.append(piece);
  return text;
}

std::string format_bytes(std::uint64_t bytes) {
  if (bytes >= (1ull << 30) && bytes % (1ull << 30) == 0) return join({std::to_string(bytes >> 30), " GiB"});
  if (bytes >= (1ull << 20)) return join({std::to_string(bytes >> 20), " MiB"});
  return join({std::to_string(bytes), " bytes"});
}

std::string format_seconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g s", seconds);
  return text;
}

}  // namespace

std::string SandboxResult::describe(const SandboxLimits& limits) const {
  if (!launched) return join({"could not be started: ", launch_error});
  if (start_timed_out) return join({"did not start within ", format_seconds(limits.start_seconds), " (start-up limit)"});
  if (timed_out) return join({"was stopped after ", format_seconds(limits.wall_seconds), " (wall-clock limit)"});
  if (exited) {
    if (exit_code == kSetupFailed) return "could not be started (sandbox setup failed)";
    if (exit_code == kExecFailed) return "could not be started (exec failed)";
    return join({"ended with exit code ", std::to_string(exit_code)});
  }
  const char* name = signal_name(signal);
  std::string text = name ? join({"was killed by ", name}) : join({"was killed by signal ", std::to_string(signal)});
  if (signal == SIGKILL && cpu_seconds >= limits.cpu_seconds) text += " at the CPU time limit";
  if (signal == SIGKILL && cpu_seconds < limits.cpu_seconds) {
    text.append(" (perhaps the memory limit of ").append(format_bytes(limits.memory_bytes)).append(")");
  }
  return text;
}

Sandbox Sandbox::create(const std::string& level, int slot) {
  Sandbox sandbox;
  if (level == "none") return sandbox;
  if (level != "auto" && level != "bubblewrap" && level != "limits") {
    throw std::runtime_error(join({"unknown sandbox level \"", level, "\" (auto, bubblewrap, limits or none)"}));
  }
  if (::geteuid() == 0) {
    sandbox.switch_user_ = true;
    // A sandbox's processes that outlive their parent (bubblewrap's init of the PID namespace,
    // when the outer bubblewrap is gone first) become children of this process instead of the
    // machine's init, which may never reap them: as zombies they still count against the
    // user's RLIMIT_NPROC, and after some 64 runs the next sandbox of that user could not fork.
    // kill_leftovers() reaps them.
    ::prctl(PR_SET_CHILD_SUBREAPER, 1, 0, 0, 0);
    const std::string lock_folder = "/tmp/texel-sandbox-uids";
    ::mkdir(lock_folder.c_str(), 0755);
    for (uid_t uid = kFirstSandboxUid + uid_t(std::max(slot, 0));; ++uid) {
      if (uid > kFirstSandboxUid + 4000) throw std::runtime_error("no free user id for a sandbox");
      if (::getpwuid(uid) != nullptr) continue;  // a user of that id exists: not ours to use
      const std::string lock = join({lock_folder, "/", std::to_string(uid), ".lock"});
      const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0600);
      if (fd < 0) continue;
      if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        ::close(fd);
        continue;
      }
      sandbox.uid_lock_ = std::shared_ptr<int>(new int(fd), [](int* held) {
        ::close(*held);
        delete held;
      });
      sandbox.uid_ = uid;
      sandbox.gid_ = gid_t(uid);
      break;
    }
  } else {
    sandbox.uid_ = ::geteuid();
    sandbox.gid_ = ::getegid();
  }

  // The limits level, with a network namespace when unshare allows it (probed in a child).
  sandbox.level_ = SandboxLevel::Limits;
  {
    const pid_t pid = ::fork();
    if (pid == 0) {
      const int flags = ::geteuid() == 0 ? CLONE_NEWNET : (CLONE_NEWUSER | CLONE_NEWNET);
      ::_exit(::unshare(flags) == 0 ? 0 : 1);
    }
    int status = 0;
    if (pid > 0 && ::waitpid(pid, &status, 0) == pid) sandbox.network_namespace_ = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  }
  if (level == "limits") return sandbox;

  sandbox.bwrap_path_ = find_bwrap();
  if (!sandbox.bwrap_path_.empty()) {
    Sandbox probe = sandbox;
    probe.level_ = SandboxLevel::Bubblewrap;
    // Built whole, not assigned member by member: assigning "/" to the string here is what
    // made GCC 12 report a -Wrestrict false positive (the inlined _M_replace) at -O3.
    const SandboxJob job{{"/bin/sh", "-c", "exit 0"}, {}, std::string("/"), {}, {}, {}};
    SandboxLimits limits;
    limits.wall_seconds = 10.0;
    const SandboxResult result = probe.run(job, limits);
    if (result.succeeded()) return probe;
    if (level == "bubblewrap") {
      throw std::runtime_error(join({"bubblewrap is installed but cannot create a sandbox here: ", result.describe(limits),
                                     result.log.empty() ? "" : ": ", printable_log(result.log, 300)}));
    }
  } else if (level == "bubblewrap") {
    throw std::runtime_error("bubblewrap (bwrap) is not installed; apt-get install bubblewrap");
  }
  return sandbox;
}

std::vector<std::string> Sandbox::bubblewrap_argv(const SandboxJob& job, const SandboxLimits& limits) const {
  // As root, the IPC namespace is made (with bounds) before bubblewrap starts: see run().
  std::vector<std::string> args =
      switch_user_ ? std::vector<std::string>{bwrap_path_, "--unshare-user", "--unshare-pid", "--unshare-net",
                                              "--unshare-uts", "--unshare-cgroup-try"}
                   : std::vector<std::string>{bwrap_path_, "--unshare-all", "--unshare-user"};
  args.insert(args.end(), {"--disable-userns", "--die-with-parent", "--new-session", "--clearenv"});
  if (switch_user_) {
    // The same ids inside as outside, so files handed over keep making sense.
    args.insert(args.end(), {"--uid", std::to_string(uid_), "--gid", std::to_string(gid_)});
  }
  for (const auto& [name, value] : job.environment) args.insert(args.end(), {"--setenv", name, value});
  args.insert(args.end(), {"--ro-bind", "/usr", "/usr"});
  for (const char* top : {"/bin", "/sbin", "/lib", "/lib64", "/lib32", "/libx32"}) {
    if (path_is_symlink(top)) {
      std::error_code error;
      const std::string target = std::filesystem::read_symlink(top, error).string();
      if (!error) args.insert(args.end(), {"--symlink", target, top});
    } else if (std::filesystem::exists(top)) {
      args.insert(args.end(), {"--ro-bind", top, top});
    }
  }
  // What programs need from /etc: the loader's cache and the compiler's alternatives.
  args.insert(args.end(), {"--ro-bind-try", "/etc/ld.so.cache", "/etc/ld.so.cache", "--ro-bind-try",
                           "/etc/alternatives", "/etc/alternatives", "--dev", "/dev", "--proc", "/proc", "--size",
                           std::to_string(limits.scratch_bytes), "--tmpfs", "/tmp"});
  // POSIX shared memory is files in /dev/shm: a tmpfs of its own with a size, not the /dev
  // tmpfs bubblewrap makes (which has none).
  args.insert(args.end(), {"--size", std::to_string(limits.scratch_bytes), "--tmpfs", "/dev/shm"});
  if (!job.scratch_path.empty()) {
    args.insert(args.end(), {"--size", std::to_string(limits.scratch_bytes), "--tmpfs", job.scratch_path});
  }
  for (const SandboxMount& mount : job.mounts) {
    args.insert(args.end(), {mount.writable ? "--bind" : "--ro-bind", mount.path, mount.path});
  }
  // The root and /dev are tmpfs without a size: read-only, so the only memory a program can fill
  // besides its address space is the sized tmpfs above (/tmp, /dev/shm, its scratch folder).
  args.insert(args.end(), {"--remount-ro", "/dev", "--remount-ro", "/"});
  args.insert(args.end(), {"--chdir", job.working_directory.empty() ? "/" : job.working_directory, "--"});
  args.insert(args.end(), job.argv.begin(), job.argv.end());
  return args;
}

SandboxResult Sandbox::run(const SandboxJob& job, const SandboxLimits& limits) const {
  SandboxResult result;
  std::vector<std::string> args = level_ == SandboxLevel::Bubblewrap ? bubblewrap_argv(job, limits) : job.argv;
  std::vector<std::string> environment_strings;
  if (level_ != SandboxLevel::Bubblewrap) {
    for (const auto& [name, value] : job.environment) environment_strings.push_back(join({name, "=", value}));
  } else {
    environment_strings.push_back("PATH=/usr/bin:/bin");
  }
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  std::vector<char*> envp;
  for (std::string& entry : environment_strings) envp.push_back(entry.data());
  envp.push_back(nullptr);
  const std::string working_directory = job.working_directory.empty() ? "/" : job.working_directory;

  // System V shared memory and message queues are memory outside the address space, and a new
  // IPC namespace allows gigabytes of them: as root the child makes its IPC namespace itself and
  // bounds them (all segments together at most scratch_bytes; a few small queues). Formatted
  // here: between fork and exec only async-signal-safe calls.
  const bool own_ipc_namespace = level_ == SandboxLevel::Bubblewrap && switch_user_;
  struct IpcBound {
    const char* path;
    std::string value;
  };
  const std::vector<IpcBound> ipc_bounds{
      {"/proc/sys/kernel/shmmax", std::to_string(limits.scratch_bytes)},
      {"/proc/sys/kernel/shmall", std::to_string(std::max<std::uint64_t>(limits.scratch_bytes / 4096, 1))},
      {"/proc/sys/kernel/shmmni", "16"},
      {"/proc/sys/kernel/msgmni", "16"},
      {"/proc/sys/kernel/msgmnb", "16384"},
  };

  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) {
    result.launch_error = join({"pipe: ", std::strerror(errno)});
    return result;
  }
  // The start pipe: the program writes a byte to kSandboxStartFd once it has started.
  const bool watch_start = limits.start_seconds > 0.0;
  int start_fds[2] = {-1, -1};
  if (watch_start && ::pipe2(start_fds, O_CLOEXEC) != 0) {
    result.launch_error = join({"pipe: ", std::strerror(errno)});
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    return result;
  }
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) {
    result.launch_error = join({"fork: ", std::strerror(errno)});
    for (const int fd : {pipe_fds[0], pipe_fds[1], start_fds[0], start_fds[1]}) {
      if (fd >= 0) ::close(fd);
    }
    return result;
  }
  if (pid == 0) {
    // The child: only async-signal-safe calls from here to exec.
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    const int null_fd = ::open("/dev/null", O_RDONLY);
    if (null_fd >= 0) ::dup2(null_fd, 0);
    ::dup2(pipe_fds[1], 1);
    ::dup2(pipe_fds[1], 2);
    if (watch_start) {
      // dup2 onto itself would keep O_CLOEXEC; clear it then.
      if (start_fds[1] == kSandboxStartFd) {
        ::fcntl(kSandboxStartFd, F_SETFD, 0);
      } else {
        ::dup2(start_fds[1], kSandboxStartFd);
      }
      ::syscall(SYS_close_range, unsigned(kSandboxStartFd) + 1u, ~0u, 0u);
    } else {
      ::syscall(SYS_close_range, 3u, ~0u, 0u);
    }
    if (own_ipc_namespace) {
      if (::unshare(CLONE_NEWIPC) != 0) ::_exit(kSetupFailed);
      for (const IpcBound& bound : ipc_bounds) {
        const int fd = ::open(bound.path, O_WRONLY | O_CLOEXEC);
        if (fd < 0 || ::write(fd, bound.value.data(), bound.value.size()) != ssize_t(bound.value.size())) {
          ::_exit(kSetupFailed);
        }
        ::close(fd);
      }
    }
    if (level_ != SandboxLevel::None) {
      const rlim_t cpu = rlim_t(std::ceil(limits.cpu_seconds));
      set_limit(RLIMIT_CPU, cpu, cpu + 1);
      set_limit(RLIMIT_AS, limits.memory_bytes, limits.memory_bytes);
      set_limit(RLIMIT_FSIZE, limits.file_bytes, limits.file_bytes);
      set_limit(RLIMIT_NOFILE, rlim_t(limits.open_files), rlim_t(limits.open_files));
      set_limit(RLIMIT_CORE, 0, 0);
      if (switch_user_) set_limit(RLIMIT_NPROC, rlim_t(limits.processes), rlim_t(limits.processes));
      if (level_ == SandboxLevel::Limits && network_namespace_) {
        if (::unshare(::geteuid() == 0 ? CLONE_NEWNET : (CLONE_NEWUSER | CLONE_NEWNET)) != 0) ::_exit(kSetupFailed);
      }
      if (switch_user_) {
        if (::setgroups(0, nullptr) != 0 || ::setgid(gid_) != 0 || ::setuid(uid_) != 0) ::_exit(kSetupFailed);
        if (::setuid(0) == 0) ::_exit(kSetupFailed);  // dropping root must be permanent
      }
      ::prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0);
    }
    if (::chdir(working_directory.c_str()) != 0) ::_exit(kSetupFailed);
    ::execve(argv[0], argv.data(), envp.data());
    ::_exit(kExecFailed);
  }
  ::close(pipe_fds[1]);
  if (watch_start) ::close(start_fds[1]);
  result.launched = true;
  const int read_fd = pipe_fds[0];
  ::fcntl(read_fd, F_SETFL, O_NONBLOCK);
  if (watch_start) ::fcntl(start_fds[0], F_SETFL, O_NONBLOCK);

  const auto deadline = start + std::chrono::duration<double>(limits.wall_seconds);
  const auto start_deadline = start + std::chrono::duration<double>(std::min(limits.start_seconds, limits.wall_seconds));
  pollfd poll_fds[2] = {{read_fd, POLLIN, 0}, {watch_start ? start_fds[0] : -1, POLLIN, 0}};
  pollfd& poll_fd = poll_fds[0];
  // One byte (or more) on the start pipe is the start; its end of file without one (the program
  // closed it, or is gone) only stops the watching: the start-up limit still applies.
  auto check_start = [&]() {
    if (poll_fds[1].fd < 0) return;
    char byte = 0;
    const ssize_t got = ::read(poll_fds[1].fd, &byte, 1);
    if (got > 0) {
      result.started = true;
    } else if (got < 0 && (errno == EAGAIN || errno == EINTR)) {
      return;
    }
    ::close(poll_fds[1].fd);
    poll_fds[1].fd = -1;
    if (result.started && job.on_started) job.on_started();
  };
  char buffer[65536];
  auto drain = [&]() {
    for (;;) {
      const ssize_t got = ::read(read_fd, buffer, sizeof(buffer));
      if (got > 0) {
        result.log_bytes_total += std::uint64_t(got);
        if (result.log.size() < limits.log_bytes) {
          result.log.append(buffer, std::min(std::size_t(got), limits.log_bytes - result.log.size()));
        }
        continue;
      }
      if (got == 0) poll_fd.fd = -1;  // end of file: stop polling, keep waiting for the process
      return;
    }
  };
  int status = 0;
  rusage usage {};
  for (;;) {
    ::poll(poll_fds, 2, 20);
    if (poll_fd.fd >= 0) drain();
    check_start();
    const pid_t done = ::wait4(pid, &status, WNOHANG, &usage);
    if (done == pid) break;
    if (watch_start && !result.started && std::chrono::steady_clock::now() >= start_deadline) {
      result.start_timed_out = true;
      ::kill(-pid, SIGKILL);
      ::kill(pid, SIGKILL);
      ::wait4(pid, &status, 0, &usage);
      break;
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      result.timed_out = true;
      ::kill(-pid, SIGKILL);
      ::kill(pid, SIGKILL);
      ::wait4(pid, &status, 0, &usage);
      break;
    }
  }
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.cpu_seconds = double(usage.ru_utime.tv_sec) + 1e-6 * double(usage.ru_utime.tv_usec) +
                       double(usage.ru_stime.tv_sec) + 1e-6 * double(usage.ru_stime.tv_usec);
  ::kill(-pid, SIGKILL);  // whatever is left of its process group
  kill_leftovers();
  if (poll_fd.fd >= 0) drain();
  ::close(read_fd);
  check_start();  // a byte written just before the end still counts
  if (poll_fds[1].fd >= 0) ::close(poll_fds[1].fd);

  if (!result.timed_out && !result.start_timed_out) {
    if (WIFEXITED(status)) {
      result.exited = true;
      result.exit_code = WEXITSTATUS(status);
      // bubblewrap reports its child's death by signal N as exit code 128 + N.
      if (level_ == SandboxLevel::Bubblewrap && result.exit_code > 128 && result.exit_code <= 128 + 64) {
        result.exited = false;
        result.signal = result.exit_code - 128;
      }
    } else if (WIFSIGNALED(status)) {
      result.signal = WTERMSIG(status);
    }
  }
  return result;
}

void reap_orphans_of(uid_t uid);  // below

void Sandbox::kill_leftovers() const {
  // As root, kill every process of the sandbox's own user, from a child that has become that
  // user (kill(-1) then reaches exactly them), until none is left. A bubblewrap sandbox dies
  // with its PID namespace anyway, but not at once: this also waits for that. Without a user of
  // its own (not root) only the process group could be killed (above).
  if (!switch_user_) return;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  for (int round = 0;; ++round) {
    reap_orphans_of(uid_);
    if (count_processes_of(uid_, true) == 0) return;
    if (std::chrono::steady_clock::now() > give_up) return;
    const pid_t pid = ::fork();
    if (pid == 0) {
      if (::setgid(gid_) != 0 || ::setuid(uid_) != 0) ::_exit(1);
      ::kill(-1, SIGKILL);
      ::_exit(0);
    }
    int status = 0;
    if (pid > 0) ::waitpid(pid, &status, 0);
    if (round > 0) ::usleep(10000);
  }
}

namespace {

// The state letter of a process (the field after the command's closing parenthesis in
// /proc/PID/stat), or 0 when the process is gone. A process can exit while its file is being
// read: read() then fails with ESRCH, which a std::ifstream reports by throwing from
// underflow(), so plain POSIX reads, whose failures simply mean "gone".
char process_state(const std::filesystem::path& stat_path) {
  const int fd = ::open(stat_path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  char buffer[4096];  // the whole line is well under 1 KiB; the parenthesis comes in its first 20 bytes
  const ssize_t got = ::read(fd, buffer, sizeof buffer);
  ::close(fd);
  if (got <= 0) return 0;
  const std::string_view text(buffer, std::size_t(got));
  const auto paren = text.rfind(')');
  return paren != std::string_view::npos && paren + 2 < text.size() ? text[paren + 2] : '?';
}

// The parent's pid of a process (the field after the state), or 0.
pid_t parent_of(const std::filesystem::path& stat_path) {
  const int fd = ::open(stat_path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  char buffer[4096];
  const ssize_t got = ::read(fd, buffer, sizeof buffer - 1);
  ::close(fd);
  if (got <= 0) return 0;
  buffer[got] = '\0';
  const char* paren = std::strrchr(buffer, ')');
  if (paren == nullptr || paren[1] == '\0' || paren[2] == '\0') return 0;
  return pid_t(std::strtol(paren + 3, nullptr, 10));
}

}  // namespace

// Reaps the zombies of user `uid` that are this process's children (orphans it adopted as a
// subreaper). Only that user's: another slot's runner (another user) is waited for by its own thread.
void reap_orphans_of(uid_t uid) {
  std::error_code error;
  std::filesystem::directory_iterator entries("/proc", error);
  for (; !error && entries != std::filesystem::directory_iterator(); entries.increment(error)) {
    const std::string name = entries->path().filename().string();
    if (name.empty() || !std::isdigit(static_cast<unsigned char>(name[0]))) continue;
    struct stat info {};
    if (::stat(entries->path().c_str(), &info) != 0 || info.st_uid != uid) continue;
    if (process_state(entries->path() / "stat") != 'Z') continue;
    const pid_t pid = pid_t(std::stol(name));
    if (::getpgid(pid) >= 0 && parent_of(entries->path() / "stat") == ::getpid()) {
      int status = 0;
      ::waitpid(pid, &status, WNOHANG);
    }
  }
}

int count_processes_of(uid_t uid, bool with_zombies) {
  int count = 0;
  std::error_code error;
  std::filesystem::directory_iterator entries("/proc", error);
  for (; !error && entries != std::filesystem::directory_iterator(); entries.increment(error)) {
    const std::filesystem::path& path = entries->path();
    const std::string name = path.filename().string();
    if (name.empty() || !std::isdigit(static_cast<unsigned char>(name[0]))) continue;
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0 || info.st_uid != uid) continue;
    // A zombie is dead already (only its parent has not collected it yet).
    const char state = process_state(path / "stat");
    if (state != 0 && (with_zombies || (state != 'Z' && state != 'X'))) ++count;
  }
  return count;
}

void Sandbox::hand_over(const std::string& path) const {
  if (switch_user_) {
    if (::lchown(path.c_str(), uid_, gid_) != 0) {
      throw std::runtime_error(join({"cannot hand ", path, " to the sandbox user: ", std::strerror(errno)}));
    }
  }
}

std::string Sandbox::description(const SandboxLimits& limits) const {
  std::string text;
  switch (level_) {
    case SandboxLevel::Bubblewrap:
      text = join({"bubblewrap sandbox: no network, private PID/IPC/UTS/mount namespaces, system and inputs "
                   "read-only, writable only /tmp, /dev/shm and its scratch folder (tmpfs, ",
                   format_bytes(limits.scratch_bytes), " each) and the files given to it",
                   switch_user_ ? join({"; System V shared memory ", format_bytes(limits.scratch_bytes), " in all"})
                                : std::string()});
      break;
    case SandboxLevel::Limits:
      text = join({"resource limits only (bubblewrap unavailable): ",
                   network_namespace_ ? "no network (network namespace)" : "NETWORK NOT ISOLATED",
                   ", file system NOT read-only (the program can read what its user can read)"});
      break;
    case SandboxLevel::None:
      return "no isolation (the program runs as you, without limits)";
  }
  if (switch_user_) {
    text.append("; runs as unprivileged uid ").append(std::to_string(uid_));
  } else {
    text.append("; runs as the current user");
  }
  const std::string processes =
      switch_user_ ? join({std::to_string(limits.processes), " processes"}) : std::string("processes not limited");
  text.append(join({"; limits: CPU ", format_seconds(limits.cpu_seconds), ", wall clock ",
                    format_seconds(limits.wall_seconds), ", memory (address space) ", format_bytes(limits.memory_bytes),
                    ", file size ", format_bytes(limits.file_bytes), ", ", processes, ", ",
                    std::to_string(limits.open_files), " open files, output kept ", format_bytes(limits.log_bytes)}));
  return text;
}

std::string printable_log(const std::string& log, std::size_t max_bytes) {
  std::string out;
  for (const char c : log.substr(0, max_bytes)) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (c == '\n' || c == '\t' || (u >= 0x20 && u < 0x7f)) {
      out += c;
    } else {
      out += '?';
    }
  }
  // No Markdown fence may close the block the log is shown in.
  for (std::size_t at = out.find("```"); at != std::string::npos; at = out.find("```", at)) out.replace(at, 3, "'''");
  if (log.size() > max_bytes) out += "\n[... cut]";
  return out;
}

}  // namespace texel::grading
