// The sandbox: limits, timeouts, exit reporting, and (where bubblewrap works) the isolation.
#include <gtest/gtest.h>

#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "grading/sandbox.hpp"
#include "texel_build_paths.hpp"  // this build tree's paths (cmake/build_paths.cmake)

namespace texel::grading {
namespace {

SandboxJob shell(const std::string& script) {
  SandboxJob job;
  job.argv = {"/bin/sh", "-c", script};
  job.working_directory = "/";
  job.environment = {{"PATH", "/usr/bin:/bin"}};
  return job;
}

SandboxLimits quick_limits() {
  SandboxLimits limits;
  limits.wall_seconds = 5.0;
  limits.cpu_seconds = 2.0;
  return limits;
}

TEST(Sandbox, ReportsExitCodesSignalsAndOutput) {
  const Sandbox sandbox = Sandbox::create("auto", 40);
  SandboxResult result = sandbox.run(shell("echo hello; exit 3"), quick_limits());
  EXPECT_TRUE(result.exited);
  EXPECT_EQ(result.exit_code, 3);
  EXPECT_EQ(result.log, "hello\n");
  result = sandbox.run(shell("kill -SEGV $$"), quick_limits());
  EXPECT_FALSE(result.exited);
  EXPECT_EQ(result.signal, 11);
  EXPECT_NE(result.describe(quick_limits()).find("SIGSEGV"), std::string::npos);
}

TEST(Sandbox, StopsAtTheWallClockLimitAndKillsTheChildren) {
  const Sandbox sandbox = Sandbox::create("auto", 41);
  SandboxLimits limits = quick_limits();
  limits.wall_seconds = 0.5;
  const SandboxResult result = sandbox.run(shell("sleep 100 & sleep 100; echo never"), limits);
  EXPECT_TRUE(result.timed_out);
  EXPECT_LT(result.wall_seconds, 5.0);
  EXPECT_EQ(result.log.find("never"), std::string::npos);
}

TEST(Sandbox, StopsAtTheCpuLimit) {
  const Sandbox sandbox = Sandbox::create("auto", 42);
  SandboxLimits limits = quick_limits();
  limits.cpu_seconds = 1.0;
  limits.wall_seconds = 20.0;
  const SandboxResult result = sandbox.run(shell("while :; do :; done"), limits);
  EXPECT_FALSE(result.timed_out);
  EXPECT_FALSE(result.exited);
  EXPECT_TRUE(result.signal == SIGXCPU || result.signal == SIGKILL) << result.signal;
}

TEST(Sandbox, KeepsOnlyTheFirstPartOfAFlood) {
  const Sandbox sandbox = Sandbox::create("auto", 43);
  SandboxLimits limits = quick_limits();
  limits.log_bytes = 1000;
  const SandboxResult result = sandbox.run(shell("head -c 50000000 /dev/zero | tr '\\0' x"), limits);
  EXPECT_TRUE(result.exited);
  EXPECT_EQ(result.log.size(), 1000u);
  EXPECT_EQ(result.log_bytes_total, 50000000u);
}

TEST(Sandbox, LimitsTheFileSize) {
  char pattern[] = "/tmp/texel-sandbox-test-XXXXXX";
  ASSERT_NE(::mkdtemp(pattern), nullptr);
  const Sandbox sandbox = Sandbox::create("auto", 44);
  std::filesystem::permissions(pattern, std::filesystem::perms(0777));
  SandboxLimits limits = quick_limits();
  limits.file_bytes = 1 << 20;
  SandboxJob job = shell(std::string("head -c 5000000 /dev/zero > ") + pattern + "/big");
  job.mounts = {{pattern, true}};
  const SandboxResult result = sandbox.run(job, limits);
  EXPECT_FALSE(result.succeeded());
  std::error_code error;
  EXPECT_LE(std::filesystem::file_size(std::string(pattern) + "/big", error), std::uintmax_t(1 << 20));
  std::filesystem::remove_all(pattern);
}

TEST(Sandbox, DescribesWhatIsInForce) {
  const Sandbox sandbox = Sandbox::create("auto", 45);
  const std::string text = sandbox.description(SandboxLimits{});
  EXPECT_NE(text.find("CPU 10 s"), std::string::npos) << text;
  EXPECT_NE(text.find("memory (address space) 2 GiB"), std::string::npos) << text;
  if (::geteuid() == 0) {
    EXPECT_NE(text.find("unprivileged uid"), std::string::npos) << text;
  }
  EXPECT_NE(Sandbox::create("none", 0).description(SandboxLimits{}).find("no isolation"), std::string::npos);
}

// The start pipe (SandboxLimits::start_seconds) at every level: a program that writes to it has
// started (and the callback says so once); one that does not is stopped at the start-up limit,
// not at the wall clock; without a start-up limit no descriptor 3 is passed.
void expect_start_pipe_works(const Sandbox& sandbox) {
  SandboxLimits limits = quick_limits();
  limits.wall_seconds = 60.0;
  limits.start_seconds = 30.0;
  SandboxJob job = shell("printf S >&3 && echo wrote");
  int calls = 0;
  job.on_started = [&calls] { ++calls; };
  SandboxResult result = sandbox.run(job, limits);
  EXPECT_TRUE(result.succeeded()) << result.log;
  EXPECT_TRUE(result.started);
  EXPECT_FALSE(result.start_timed_out);
  EXPECT_EQ(result.log, "wrote\n");
  EXPECT_EQ(calls, 1);

  limits.start_seconds = 0.5;
  job = shell("sleep 50");
  calls = 0;
  job.on_started = [&calls] { ++calls; };
  result = sandbox.run(job, limits);
  EXPECT_TRUE(result.start_timed_out);
  EXPECT_FALSE(result.timed_out);
  EXPECT_FALSE(result.started);
  EXPECT_FALSE(result.exited);
  EXPECT_EQ(calls, 0);
  EXPECT_NE(result.describe(limits).find("did not start within 0.5 s"), std::string::npos) << result.describe(limits);

  // Closing the pipe without writing is no start.
  result = sandbox.run(shell("exec 3>&-; sleep 50"), limits);
  EXPECT_TRUE(result.start_timed_out);
  EXPECT_FALSE(result.started);

  limits.start_seconds = 0.0;
  result = sandbox.run(shell("test -e /proc/self/fd/3 && echo open || echo closed"), limits);
  EXPECT_EQ(result.log, "closed\n");
  EXPECT_FALSE(result.started);
}

TEST(Sandbox, TheStartPipeWithoutIsolation) { expect_start_pipe_works(Sandbox::create("none", 0)); }

TEST(Sandbox, TheStartPipeAtTheLimitsLevel) { expect_start_pipe_works(Sandbox::create("limits", 49)); }

// What bubblewrap must guarantee; skipped (with the reason) where it cannot run.
class Bubblewrap : public ::testing::Test {
 protected:
  void SetUp() override {
    try {
      sandbox_ = Sandbox::create("bubblewrap", 46);
    } catch (const std::exception& error) {
      GTEST_SKIP() << error.what();
    }
  }
  Sandbox sandbox_ = Sandbox::create("none", 0);
};

TEST_F(Bubblewrap, PassesTheStartPipe) { expect_start_pipe_works(sandbox_); }

TEST_F(Bubblewrap, HasNoNetwork) {
  // Only the loopback device exists in a fresh network namespace, and it is down.
  const SandboxResult result = sandbox_.run(shell("cat /proc/net/dev | tail -n +3 | cut -d: -f1 | tr -d ' '"),
                                            quick_limits());
  EXPECT_TRUE(result.succeeded()) << result.log;
  EXPECT_EQ(result.log, "lo\n");
}

TEST_F(Bubblewrap, SeesOnlyTheSystemAndWhatIsGiven) {
  const SandboxResult result = sandbox_.run(
      shell("ls " TEXEL_SOURCE_DIR " 2>&1; touch /usr/x 2>&1; echo written > /tmp/x && cat /tmp/x"), quick_limits());
  EXPECT_NE(result.log.find("No such file"), std::string::npos) << result.log;
  EXPECT_NE(result.log.find("Read-only"), std::string::npos) << result.log;
  EXPECT_NE(result.log.find("written"), std::string::npos) << result.log;
}

TEST_F(Bubblewrap, ContainsAForkBomb) {
  SandboxLimits limits = quick_limits();
  limits.wall_seconds = 2.0;
  const SandboxResult result = sandbox_.run(shell("b() { b | b; }; b"), limits);
  EXPECT_FALSE(result.succeeded());
  // Afterwards nothing of it is left.
  if (sandbox_.switches_user()) {
    EXPECT_EQ(count_processes_of(sandbox_.uid()), 0);
  }
}

TEST_F(Bubblewrap, NoMemoryToFillButItsAddressSpaceAndSizedTmpfs) {
  // Files are memory in a tmpfs and not part of RLIMIT_AS: /dev/shm is sized, the root and /dev
  // cannot be written.
  SandboxLimits limits = quick_limits();
  limits.scratch_bytes = 8u << 20;
  limits.file_bytes = 64u << 20;
  const SandboxResult result = sandbox_.run(
      shell("head -c 33554432 /dev/zero > /dev/shm/fill 2>/dev/null; echo shm $(wc -c < /dev/shm/fill); "
            "echo x > /root-file 2>/dev/null && echo root written; echo x > /dev/file 2>/dev/null && echo dev written; "
            "echo ok"),
      limits);
  EXPECT_TRUE(result.succeeded()) << result.log;
  EXPECT_NE(result.log.find("ok"), std::string::npos) << result.log;
  EXPECT_EQ(result.log.find("written"), std::string::npos) << result.log;
  const auto at = result.log.find("shm ");
  ASSERT_NE(at, std::string::npos) << result.log;
  EXPECT_LE(std::stoull(result.log.substr(at + 4)), 8ull << 20) << result.log;
}

TEST_F(Bubblewrap, SystemVSharedMemoryIsBoundedAsRoot) {
  // Segments are memory outside the address space (attach, fill, detach, again): as root the
  // sandbox's IPC namespace allows scratch_bytes of them in all.
  if (!sandbox_.switches_user()) GTEST_SKIP() << "not root: the IPC namespace is bubblewrap's, without bounds";
  if (::access("/usr/bin/ipcmk", X_OK) != 0) GTEST_SKIP() << "no ipcmk (util-linux)";
  SandboxLimits limits = quick_limits();
  limits.scratch_bytes = 8u << 20;
  const SandboxResult result =
      sandbox_.run(shell("ipcmk -M 4194304 >/dev/null && echo first; ipcmk -M 67108864 >/dev/null 2>&1 && echo second; "
                         "ipcmk -M 4194304 >/dev/null 2>&1 && ipcmk -M 4194304 >/dev/null 2>&1 && echo third; echo done"),
                   limits);
  EXPECT_TRUE(result.succeeded()) << result.describe(limits) << ": " << result.log;
  EXPECT_NE(result.log.find("first"), std::string::npos) << result.log;
  EXPECT_EQ(result.log.find("second"), std::string::npos) << result.log;
  EXPECT_EQ(result.log.find("third"), std::string::npos) << result.log;
}

TEST_F(Bubblewrap, AnonymousFilesAreBoundedByOpenFilesTimesFileSize) {
  // memfd_create's files are memory outside the address space and outside every tmpfs: only
  // RLIMIT_NOFILE x RLIMIT_FSIZE bounds them (the grader's runners: 64 x 16 MiB).
  if (::access("/usr/bin/python3", X_OK) != 0) GTEST_SKIP() << "no python3 to call memfd_create";
  SandboxLimits limits = quick_limits();
  limits.open_files = 16;
  limits.file_bytes = 1u << 20;
  SandboxJob job = shell(
      "/usr/bin/python3 -c 'import os, signal\nsignal.signal(signal.SIGXFSZ, signal.SIG_IGN)\ntotal = 0\nfds = []\n"
      "try:\n  while True:\n    fd = os.memfd_create(\"m\")\n    fds.append(fd)\n    try:\n"
      "      while True: total += os.write(fd, bytes(65536))\n    except OSError: pass\nexcept OSError: pass\n"
      "print(\"held\", total)'");
  const SandboxResult result = sandbox_.run(job, limits);
  const auto at = result.log.find("held ");
  ASSERT_NE(at, std::string::npos) << result.describe(limits) << ": " << result.log;
  EXPECT_LE(std::stoull(result.log.substr(at + 5)), 16ull << 20) << result.log;
}

TEST_F(Bubblewrap, ManyRunsOfOneUserInARowAllStart) {
  // Each run's PID namespace init can outlive the outer bubblewrap; as a zombie nobody reaps it
  // would count against the user's 64 processes, and some 64 runs later none could start.
  if (!sandbox_.switches_user()) GTEST_SKIP() << "not root: no user of its own, no process limit";
  for (int k = 0; k < 100; ++k) {
    const SandboxResult result = sandbox_.run(shell("exit 0"), quick_limits());
    ASSERT_TRUE(result.succeeded()) << "run " << k << ": " << result.describe(quick_limits()) << ": " << result.log;
  }
  EXPECT_EQ(count_processes_of(sandbox_.uid(), true), 0);
}

// Without bubblewrap (missing, or refused by the machine) the "limits" level must still enforce
// every limit it claims: the CPU time, the address space, the wall clock, the output kept, the
// process count (as root, where it runs as a user of its own), and no network when the machine
// lets it make a network namespace.
class LimitsLevel : public ::testing::Test {
 protected:
  Sandbox sandbox_ = Sandbox::create("limits", 48);
};

TEST_F(LimitsLevel, SaysWhatItIs) {
  const std::string text = sandbox_.description(quick_limits());
  EXPECT_EQ(sandbox_.level(), SandboxLevel::Limits);
  EXPECT_NE(text.find("resource limits only"), std::string::npos) << text;
  EXPECT_NE(text.find("file system NOT read-only"), std::string::npos) << text;
}

TEST_F(LimitsLevel, StopsAtTheCpuLimit) {
  SandboxLimits limits = quick_limits();
  limits.cpu_seconds = 1.0;
  limits.wall_seconds = 20.0;
  const SandboxResult result = sandbox_.run(shell("while :; do :; done"), limits);
  EXPECT_FALSE(result.timed_out);
  EXPECT_FALSE(result.exited);
  EXPECT_TRUE(result.signal == SIGXCPU || result.signal == SIGKILL) << result.signal;
}

TEST_F(LimitsLevel, RefusesMoreMemoryThanItsAddressSpace) {
  // 300 MB of text in a shell variable, under a 64 MiB address space: the shell cannot get it.
  SandboxLimits limits = quick_limits();
  limits.memory_bytes = 64ull << 20;
  const SandboxResult result =
      sandbox_.run(shell("x=$(head -c 300000000 /dev/zero | tr '\\0' a); echo length ${#x}"), limits);
  EXPECT_EQ(result.log.find("length 300000000"), std::string::npos) << result.log;
}

TEST_F(LimitsLevel, StopsAtTheWallClockAndKeepsOnlyTheFirstPartOfAFlood) {
  SandboxLimits limits = quick_limits();
  limits.wall_seconds = 0.5;
  limits.log_bytes = 1000;
  const SandboxResult result = sandbox_.run(shell("yes flood"), limits);
  EXPECT_TRUE(result.timed_out);
  EXPECT_EQ(result.log.size(), 1000u);
  EXPECT_GT(result.log_bytes_total, 1000u);
}

TEST_F(LimitsLevel, ContainsAForkBombAsRoot) {
  if (!sandbox_.switches_user()) {
    GTEST_SKIP() << "not root: the process count is not limited (RLIMIT_NPROC would count all of this user's "
                    "processes); only the wall clock and the process group bound a fork bomb";
  }
  SandboxLimits limits = quick_limits();
  limits.wall_seconds = 2.0;
  const SandboxResult result = sandbox_.run(shell("b() { b | b; }; b"), limits);
  EXPECT_FALSE(result.succeeded());
  EXPECT_EQ(count_processes_of(sandbox_.uid()), 0);  // nothing of it is left
}

TEST_F(LimitsLevel, HasNoNetworkWhereANamespaceIsAllowed) {
  if (sandbox_.description(quick_limits()).find("NETWORK NOT ISOLATED") != std::string::npos) {
    GTEST_SKIP() << "this machine refuses network namespaces (the report says so)";
  }
  const SandboxResult result = sandbox_.run(shell("cat /proc/net/dev | tail -n +3 | cut -d: -f1 | tr -d ' '"),
                                            quick_limits());
  EXPECT_TRUE(result.succeeded()) << result.log;
  EXPECT_EQ(result.log, "lo\n");
}

TEST_F(LimitsLevel, AsRootTheProgramCannotWriteTheGradersFiles) {
  if (!sandbox_.switches_user()) GTEST_SKIP() << "not root: the program runs as the grader's own user";
  char pattern[] = "/tmp/texel-sandbox-owned-XXXXXX";
  ASSERT_NE(::mkdtemp(pattern), nullptr);
  const std::string file = std::string(pattern) + "/rubric.json";
  { std::ofstream(file) << "original\n"; }
  std::filesystem::permissions(pattern, std::filesystem::perms(0755));
  const SandboxResult result = sandbox_.run(shell("echo forged > " + file + "; echo forged > " + std::string(pattern) + "/new"),
                                            quick_limits());
  std::ifstream in(file);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "original");
  EXPECT_FALSE(std::filesystem::exists(std::string(pattern) + "/new"));
  std::filesystem::remove_all(pattern);
}

}  // namespace
}  // namespace texel::grading
