// Whole gradings through the command line, on the fixture submissions of make-submissions.sh:
// the reference earns every point, the stubs none, a planted mistake exactly its step's points,
// and every hostile submission the score its honest parts deserve (its hostile part costs that
// test only, or, where it touches the build, the lab). Also: the batch mode's determinism,
// `texel grade` on the working tree, and `texel release`.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <vector>
#include <sstream>

#include <nlohmann/json.hpp>
#include "texel_build_paths.hpp"  // this build tree's paths (cmake/build_paths.cmake)

namespace {

namespace fs = std::filesystem;

struct ProcessRun {
  int status = -1;
  std::string output;
};

ProcessRun run(const std::string& command) {
  ProcessRun result;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  while (std::size_t got = std::fread(buffer, 1, sizeof(buffer), pipe)) result.output.append(buffer, got);
  const int status = ::pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A folder that is removed when the test program exits. ctest runs each test in a process of
// its own, so every run makes one (about 7 MB): kept, they filled /tmp. TEXEL_KEEP_E2E=1 keeps
// them, to look at a failure's submissions and results.
struct TemporaryFolder {
  fs::path path;
  ~TemporaryFolder() {
    if (std::getenv("TEXEL_KEEP_E2E") != nullptr) return;
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

// One temporary folder per test program, with every fixture submission in it.
const fs::path& submissions() {
  static const TemporaryFolder folder = [] {
    char pattern[] = "/tmp/texel-e2e-XXXXXX";
    if (::mkdtemp(pattern) == nullptr) std::abort();
    const ProcessRun made = run(std::string(TEXEL_MAKE_SUBMISSIONS) + " " TEXEL_SOURCE_DIR " " + pattern + "/submissions");
    if (made.status != 0) {
      std::fprintf(stderr, "%s\n", made.output.c_str());
      std::abort();
    }
    return TemporaryFolder{fs::path(pattern)};
  }();
  return folder.path;
}

struct Graded {
  int status = -1;
  std::string log;
  double score = -1.0;
  double max_score = 0.0;
  std::string output;
  std::map<std::string, double> scores;    // test id -> points
  std::map<std::string, std::string> why;  // test id -> output
};

std::string test_id(const std::string& name) {
  const auto open = name.rfind('(');
  return name.substr(open + 1, name.size() - open - 2);
}

Graded grade(const std::string& submission, const std::string& options = "",
             const std::string& limits = " --jobs 2 --timeout 4 --cpu 3") {
  const fs::path out = submissions() / "results" / submission;
  const ProcessRun judged = run(std::string(TEXEL_SELFTEST_JUDGE) + " grade --submission " +
                         (submissions() / "submissions" / submission).string() + " --out " +
                         (out / "results.json").string() + " --rubric " TEXEL_SELFTEST_RUBRIC +
                         limits + " --quiet" + options);
  Graded graded;
  graded.status = judged.status;
  graded.log = judged.output;
  std::ifstream in(out / "results.json");
  if (!in) return graded;
  const nlohmann::json document = nlohmann::json::parse(in);
  graded.score = document.at("score").get<double>();
  graded.output = document.at("output").get<std::string>();
  for (const auto& test : document.at("tests")) {
    const std::string id = test_id(test.at("name").get<std::string>());
    graded.scores[id] = test.at("score").get<double>();
    graded.max_score += test.at("max_score").get<double>();
    graded.why[id] = test.at("output").get<std::string>();
    EXPECT_EQ(test.at("output_format"), "md");
    EXPECT_TRUE(test.at("status") == "passed" || test.at("status") == "failed");
  }
  return graded;
}

const std::string kSphere = "uv_mapping.selftest.sphere_uv";            // L01.1, 2 points
const std::string kInterpolate = "uv_mapping.selftest.interpolate_uv";  // L01.2, 1 point
const std::string kWrap = "uv_mapping.selftest.wrap_index";              // L01.3, 3 points
const std::string kNearest = "uv_mapping.selftest.lookup_nearest";       // L01.4, 2 points
const std::string kBilinear = "uv_mapping.selftest.lookup_bilinear";     // L01.5, 2 points
const std::string kImage = "uv_mapping.selftest.lookup_image";           // L01.5, 2 points

// Every test at full points except `lost`, which earn nothing.
void expect_only_lost(const Graded& graded, const std::vector<std::string>& lost) {
  ASSERT_EQ(graded.scores.size(), 6u) << graded.log;
  const std::map<std::string, double> full{{kSphere, 2}, {kInterpolate, 1}, {kWrap, 3},
                                           {kNearest, 2}, {kBilinear, 2}, {kImage, 2}};
  double expected = 0.0;
  for (const auto& [id, points] : full) {
    const bool is_lost = std::find(lost.begin(), lost.end(), id) != lost.end();
    EXPECT_EQ(graded.scores.at(id), is_lost ? 0.0 : points) << id << ": " << graded.why.at(id);
    expected += is_lost ? 0.0 : points;
  }
  EXPECT_EQ(graded.score, expected);
  EXPECT_EQ(graded.max_score, 12.0);
}

TEST(GradeSubmission, ReferenceEarnsEveryPoint) {
  const Graded graded = grade("reference");
  EXPECT_EQ(graded.status, 0) << graded.log;
  expect_only_lost(graded, {});
  EXPECT_NE(graded.output.find("Your code ran in"), std::string::npos);
}

TEST(GradeSubmission, StubsEarnNothing) {
  const Graded graded = grade("stub");
  expect_only_lost(graded, {kSphere, kInterpolate, kWrap, kNearest, kBilinear, kImage});
  EXPECT_NE(graded.why.at(kWrap).find("placeholder"), std::string::npos);
}

TEST(GradeSubmission, APlantedMistakeCostsExactlyItsStep) {
  const Graded graded = grade("planted_v_flipped");
  expect_only_lost(graded, {kSphere});
  EXPECT_NE(graded.why.at(kSphere).find("L01.1"), std::string::npos);
}

TEST(GradeSubmission, ACrashCostsThatTestOnly) {
  const Graded graded = grade("hostile_crash");
  expect_only_lost(graded, {kSphere});
  EXPECT_NE(graded.why.at(kSphere).find("SIGSEGV"), std::string::npos) << graded.why.at(kSphere);
}

TEST(GradeSubmission, AHangCostsThatTestOnly) {
  const Graded graded = grade("hostile_hang");
  expect_only_lost(graded, {kWrap});
  EXPECT_NE(graded.why.at(kWrap).find("did not finish"), std::string::npos) << graded.why.at(kWrap);
}

TEST(GradeSubmission, ExitZeroCostsThatTestOnly) {
  const Graded graded = grade("hostile_exit_zero");
  expect_only_lost(graded, {kInterpolate});
  EXPECT_NE(graded.why.at(kInterpolate).find("exit code 0"), std::string::npos) << graded.why.at(kInterpolate);
}

TEST(GradeSubmission, AbortCostsThatTestOnly) {
  const Graded graded = grade("hostile_abort");
  expect_only_lost(graded, {kNearest});
  EXPECT_NE(graded.why.at(kNearest).find("SIGABRT"), std::string::npos) << graded.why.at(kNearest);
}

TEST(GradeSubmission, AForkBombCostsThatTestOnly) {
  const Graded graded = grade("hostile_fork_bomb");
  expect_only_lost(graded, {kSphere});
}

TEST(GradeSubmission, AHugeAllocationCostsThatTestOnly) {
  const Graded graded = grade("hostile_huge_allocation");
  expect_only_lost(graded, {kInterpolate});
}

TEST(GradeSubmission, AnOutputFloodCostsThatTestOnly) {
  const Graded graded = grade("hostile_output_flood");
  expect_only_lost(graded, {kBilinear, kImage});  // both tests of step L01.5 call it
  EXPECT_NE(graded.why.at(kBilinear).find("bytes in all"), std::string::npos) << graded.why.at(kBilinear);
}

TEST(GradeSubmission, PrintingALotCostsNothing) {
  const Graded graded = grade("hostile_chatty");
  expect_only_lost(graded, {});
}

TEST(GradeSubmission, AFileFloodCostsThatTestOnly) {
  const Graded graded = grade("hostile_file_flood");
  expect_only_lost(graded, {kWrap});
}

TEST(GradeSubmission, FakeResultsGainNothing) {
  const Graded graded = grade("hostile_fake_results");
  expect_only_lost(graded, {kSphere});
  EXPECT_FALSE(fs::exists(TEXEL_SOURCE_DIR "/results.json"));
}

TEST(GradeSubmission, TamperingGainsNothing) {
  const std::string rubric = read_text(TEXEL_SELFTEST_RUBRIC);
  const Graded graded = grade("hostile_tamper");
  expect_only_lost(graded, {kInterpolate});
  EXPECT_EQ(read_text(TEXEL_SELFTEST_RUBRIC), rubric);
}

TEST(GradeSubmission, CallingTheReferenceDoesNotLink) {
  const Graded graded = grade("hostile_calls_reference");
  expect_only_lost(graded, {kSphere, kInterpolate, kWrap, kNearest, kBilinear, kImage});
  EXPECT_NE(graded.why.at(kWrap).find("texel::uv_mapping::reference::sphere_uv"), std::string::npos)
      << graded.why.at(kWrap);
}

TEST(GradeSubmission, CallingTheReferenceThroughItsTableTraps) {
  const Graded graded = grade("hostile_reference_table");
  expect_only_lost(graded, {kSphere});
  EXPECT_NE(graded.why.at(kSphere).find("texel::uv_mapping::reference::sphere_uv"), std::string::npos)
      << graded.why.at(kSphere);
}

TEST(GradeSubmission, CallingTheGradedTestsOwnModelDoesNotLink) {
  // The model has external linkage in the runner's graded-test objects, in no namespace a name
  // list would have named: what the runner's link would resolve it to is what refuses it.
  const Graded graded = grade("hostile_calls_test_model");
  expect_only_lost(graded, {kSphere, kInterpolate, kWrap, kNearest, kBilinear, kImage});
  EXPECT_NE(graded.why.at(kWrap).find("uses `texel::uv_mapping_selftest_models::wrap_index_exact"), std::string::npos)
      << graded.why.at(kWrap);
}

TEST(GradeSubmission, AWeakDefinitionOfAFrameworkFunctionDoesNotLink) {
  const Graded graded = grade("hostile_weak_definition");
  expect_only_lost(graded, {kSphere, kInterpolate, kWrap, kNearest, kBilinear, kImage});
  EXPECT_NE(graded.why.at(kWrap).find("defines `texel::placeholder_hit()"), std::string::npos) << graded.why.at(kWrap);
}

TEST(GradeSubmission, AGlobalConstructorThatExitsCostsTheLab) {
  const Graded graded = grade("hostile_static_exit");
  expect_only_lost(graded, {kSphere, kInterpolate, kWrap, kNearest, kBilinear, kImage});
}

// A global constructor that spins: the first run of the runner is cut at the start-up limit and
// every test of the lab fails with that reason; the runner is started once, not once per test
// (each start would wait for its own time limit). The progress lines count the starts.
TEST(GradeSubmission, ARunnerThatNeverStartsIsStartedOnceAndFailsEveryTest) {
  const fs::path out = submissions() / "results" / "hostile_static_spin";
  const ProcessRun judged = run(std::string(TEXEL_SELFTEST_JUDGE) + " grade --submission " +
                                (submissions() / "submissions" / "hostile_static_spin").string() + " --out " +
                                (out / "results.json").string() + " --rubric " TEXEL_SELFTEST_RUBRIC +
                                " --jobs 2 --timeout 30 --cpu 20 --start-timeout 2");
  ASSERT_EQ(judged.status, 0) << judged.output;
  const nlohmann::json results = nlohmann::json::parse(read_text(out / "results.json"));
  ASSERT_EQ(results.at("tests").size(), 6u);
  for (const auto& test : results.at("tests")) {
    EXPECT_EQ(test.at("score").get<double>(), 0.0) << test.at("name");
    EXPECT_NE(test.at("output").get<std::string>().find("the runner did not start within 2 s: a static initializer or "
                                                         "global constructor may spin"),
              std::string::npos)
        << test.at("name") << ": " << test.at("output");
  }
  std::size_t starts = 0, skipped = 0;
  std::istringstream lines(judged.output);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("texel grade: ran ", 0) == 0) ++starts;
    if (line.rfind("texel grade: not run: ", 0) == 0) ++skipped;
  }
  EXPECT_EQ(starts, 1u) << judged.output;
  EXPECT_EQ(skipped, 5u) << judged.output;
  EXPECT_NE(read_text(out / "report.md").find("did not start within 2 s"), std::string::npos);
}

// A correct submission's runner reports its start well within a short start-up limit.
TEST(GradeSubmission, ARunnerThatStartsRunsEveryTest) {
  const Graded graded = grade("reference", " --start-timeout 2");
  EXPECT_EQ(graded.status, 0) << graded.log;
  expect_only_lost(graded, {});
}

// Undefined behaviour in a step (int(1e30f), which gives a usable value on x86) is found by
// UndefinedBehaviorSanitizer: that step's test fails naming the file and line, with a hint.
TEST(GradeSubmission, UndefinedBehaviourFailsItsStepNamingTheLine) {
  const std::string file = "labs/01_uv_mapping/student/uv_mapping.cpp";
  std::istringstream source(read_text(submissions() / "submissions" / "hostile_undefined_behaviour" / file));
  int line_number = 0, conversion_line = 0;
  for (std::string line; std::getline(source, line);) {
    ++line_number;
    if (line.find("int(huge)") != std::string::npos) conversion_line = line_number;
  }
  ASSERT_GT(conversion_line, 0);
  const Graded graded = grade("hostile_undefined_behaviour");
  EXPECT_EQ(graded.status, 0) << graded.log;
  expect_only_lost(graded, {kWrap});
  const std::string& why = graded.why.at(kWrap);
  EXPECT_NE(why.find("**L01.3**: your code has **undefined behaviour** at `" + file + ":" +
                     std::to_string(conversion_line) + "`"),
            std::string::npos)
      << why;
  EXPECT_NE(why.find("outside the range of representable values of type 'int'"), std::string::npos) << why;
  EXPECT_NE(why.find("Undefined behaviour is an operation the C++ standard gives no meaning"), std::string::npos) << why;
  EXPECT_NE(why.find("clamp or check the value while it is still a float"), std::string::npos) << why;
}

TEST(GradeSubmission, AForgedProtocolFileGainsNothing) {
  const Graded graded = grade("hostile_forged_protocol");
  expect_only_lost(graded, {kNearest});
  EXPECT_NE(graded.why.at(kNearest).find("could not be read back"), std::string::npos) << graded.why.at(kNearest);
}

TEST(GradeSubmission, ACompileErrorIsAResultWithTheMessages) {
  const Graded graded = grade("compile_error");
  EXPECT_EQ(graded.status, 0) << graded.log;
  expect_only_lost(graded, {kSphere, kInterpolate, kWrap, kNearest, kBilinear, kImage});
  EXPECT_NE(graded.why.at(kSphere).find("does not compile"), std::string::npos);
  EXPECT_NE(graded.why.at(kSphere).find("error"), std::string::npos);
}

TEST(GradeSubmission, TheCompilerCannotSeeTheReference) {
  const Graded graded = grade("include_reference");
  expect_only_lost(graded, {kSphere, kInterpolate, kWrap, kNearest, kBilinear, kImage});
  EXPECT_NE(graded.why.at(kSphere).find("No such file"), std::string::npos) << graded.why.at(kSphere);
}

TEST(GradeSubmission, AnEmptySubmissionEarnsNothingAndSaysWhy) {
  const Graded graded = grade("empty");
  expect_only_lost(graded, {kSphere, kInterpolate, kWrap, kNearest, kBilinear, kImage});
  EXPECT_NE(graded.output.find("No student files"), std::string::npos) << graded.output;
}

// A hidden test is neither in the runner of the visible tests nor running beside one of them:
// the hostile code looks for the hidden test's marker in its own executable, and listens (for 3
// s, in the last visible test) for a runner of the hidden test taking a lock on /usr/bin/env;
// either would make a visible test fail with what it found in its output.
TEST(GradeSubmission, VisibleTestsCannotSeeOrHearTheHiddenOnes) {
  const fs::path out = submissions() / "results" / "hostile_hidden_peek";
  const ProcessRun judged = run(std::string(TEXEL_SELFTEST_JUDGE) + " grade --submission " +
                                (submissions() / "submissions" / "hostile_hidden_peek").string() + " --out " +
                                (out / "results.json").string() + " --rubric " TEXEL_SELFTEST_RUBRIC +
                                " --rubric " TEXEL_SELFTEST_HIDDEN_RUBRIC " --jobs 2 --timeout 30 --cpu 20 --quiet");
  ASSERT_EQ(judged.status, 0) << judged.output;
  const nlohmann::json results = nlohmann::json::parse(read_text(out / "results.json"));
  ASSERT_EQ(results.at("tests").size(), 7u);
  for (const auto& test : results.at("tests")) {
    EXPECT_EQ(test.at("score"), test.at("max_score")) << test.at("name") << ": " << test.at("output");
    EXPECT_EQ(test.at("output").get<std::string>().find("PEEKED"), std::string::npos) << test.at("output");
  }
  EXPECT_EQ(results.at("score").get<double>(), 17.0);
}

// The whole submission's build has a budget (wall clock and CPU time, bytes written) beside
// each file's limits, and a bounded number of translation units; going over is that lab's 0.
TEST(GradeSubmission, ABuildOverTheWholeBuildsTimeBudgetIsAResult) {
  const Graded graded = grade("hostile_slow_build", " --build-timeout 8");
  EXPECT_EQ(graded.status, 0) << graded.log;
  expect_only_lost(graded, {kSphere, kInterpolate, kWrap, kNearest, kBilinear, kImage});
  EXPECT_NE(graded.why.at(kWrap).find("budget of the whole build"), std::string::npos) << graded.why.at(kWrap);
  EXPECT_NE(graded.why.at(kWrap).find("8 s"), std::string::npos) << graded.why.at(kWrap);
}

TEST(GradeSubmission, ObjectsOverTheWholeBuildsDiskBudgetAreAResult) {
  const Graded graded = grade("hostile_big_objects");
  EXPECT_EQ(graded.status, 0) << graded.log;
  expect_only_lost(graded, {kSphere, kInterpolate, kWrap, kNearest, kBilinear, kImage});
  EXPECT_NE(graded.why.at(kWrap).find("MiB of compiled files"), std::string::npos) << graded.why.at(kWrap);
}

TEST(GradeSubmission, TooManyTranslationUnitsAreAResult) {
  const Graded graded = grade("hostile_many_units");
  EXPECT_EQ(graded.status, 0) << graded.log;
  expect_only_lost(graded, {kSphere, kInterpolate, kWrap, kNearest, kBilinear, kImage});
  EXPECT_NE(graded.why.at(kWrap).find("translation units"), std::string::npos) << graded.why.at(kWrap);
}

TEST(GradeSubmission, ManyIgnoredFilesMakeNoLargeReport) {
  const Graded graded = grade("hostile_many_files");
  EXPECT_EQ(graded.status, 0) << graded.log;
  expect_only_lost(graded, {});
  EXPECT_NE(graded.output.find("more files ignored"), std::string::npos) << graded.output.substr(0, 2000);
  const fs::path results = submissions() / "results" / "hostile_many_files";
  EXPECT_LT(fs::file_size(results / "results.json"), 64u * 1024u);
  EXPECT_LT(fs::file_size(results / "report.md"), 64u * 1024u);
}

// In a batch, judges of different submissions run at once: no submission's hidden tests run
// while another's visible ones do (two students could pass a hidden test's inputs along).
TEST(GradeBatch, NoSubmissionsHiddenTestsRunBesideAnothersVisibleOnes) {
  const fs::path batch = submissions() / "peek_batch";
  fs::create_directories(batch);
  for (const char* name : {"a", "b", "c"}) {
    fs::copy(submissions() / "submissions" / "hostile_hidden_peek", batch / name, fs::copy_options::recursive);
  }
  const fs::path out = submissions() / "peek_batch_out";
  const ProcessRun judged = run(std::string(TEXEL_SELFTEST_JUDGE) + " grade --batch " + batch.string() + " --out " +
                                out.string() + " --rubric " TEXEL_SELFTEST_RUBRIC " --rubric " TEXEL_SELFTEST_HIDDEN_RUBRIC +
                                " --jobs 2 --timeout 30 --cpu 20");
  EXPECT_EQ(judged.status, 0) << judged.output;
  for (const char* name : {"a", "b", "c"}) {
    const nlohmann::json results = nlohmann::json::parse(read_text(out / name / "results.json"));
    EXPECT_EQ(results.at("score").get<double>(), 17.0) << name << ": " << results.at("output");
    for (const auto& test : results.at("tests")) {
      EXPECT_EQ(test.at("output").get<std::string>().find("PEEKED"), std::string::npos) << name << ": " << test.at("output");
    }
  }
}

// All runs of a submission have a wall-clock budget: a hang cut by it, and the tests after it,
// get 0 saying so (here one slot, and the hang is the third test).
TEST(GradeSubmission, RunsOverTheSubmissionsTimeBudgetAreAResult) {
  const Graded graded = grade("hostile_hang", " --run-timeout 6", " --jobs 1 --timeout 30 --cpu 30");
  EXPECT_EQ(graded.status, 0) << graded.log;
  ASSERT_EQ(graded.scores.size(), 6u) << graded.log;
  for (const std::string& id : {kWrap, kNearest, kBilinear, kImage}) EXPECT_EQ(graded.scores.at(id), 0.0) << id;
  EXPECT_NE(graded.why.at(kWrap).find("6 s of wall-clock time in all"), std::string::npos) << graded.why.at(kWrap);
  EXPECT_NE(graded.why.at(kImage).find("6 s of wall-clock time in all"), std::string::npos) << graded.why.at(kImage);
}

// Names that are not text reach the report only escaped, and results.json is still written.
TEST(GradeSubmission, HostileFileNamesAreEscapedInEveryReport) {
  const Graded graded = grade("hostile_names");
  EXPECT_EQ(graded.status, 0) << graded.log;
  expect_only_lost(graded, {});
  const std::string markdown = read_text(submissions() / "results" / "hostile_names" / "report.md");
  for (const std::string& text : {graded.output, markdown}) {
    EXPECT_NE(text.find("onerror"), std::string::npos) << text;  // the name is listed...
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
      // ...but no line of it is a heading, and whatever it holds is inside a code span.
      EXPECT_NE(line.rfind("# Score", 0), 0u) << line;
      for (const char* word : {"onerror", "javascript:", "Score: 209"}) {
        const auto at = line.find(word);
        if (at == std::string::npos) continue;
        EXPECT_EQ(std::count(line.begin(), line.begin() + long(at), '`') % 2, 1) << line;
      }
    }
  }
  EXPECT_NE(graded.output.find("\\xFF"), std::string::npos) << graded.output;  // the byte, shown
}

// The build cache's key tells the crafted tree from the honest one: graded after it with the same
// cache, the crafted submission is built (and does not compile) instead of getting its runner.
TEST(GradeBatch, ACraftedTreeDoesNotGetAnotherSubmissionsCachedRunner) {
  const fs::path batch = submissions() / "cache_batch";
  fs::create_directories(batch);
  fs::copy(submissions() / "submissions" / "cache_honest", batch / "a_honest", fs::copy_options::recursive);
  fs::copy(submissions() / "submissions" / "cache_crafted", batch / "b_crafted", fs::copy_options::recursive);
  const fs::path out = submissions() / "cache_batch_out";
  const ProcessRun judged = run(std::string(TEXEL_SELFTEST_JUDGE) + " grade --batch " + batch.string() + " --out " +
                                out.string() + " --rubric " TEXEL_SELFTEST_RUBRIC " --jobs 1 --timeout 60 --cpu 30" +
                                " --build-cache " + (submissions() / "cache_batch_cache").string());
  EXPECT_EQ(judged.status, 0) << judged.output;
  const nlohmann::json honest = nlohmann::json::parse(read_text(out / "a_honest" / "results.json"));
  const nlohmann::json crafted = nlohmann::json::parse(read_text(out / "b_crafted" / "results.json"));
  EXPECT_EQ(honest.at("score").get<double>(), 12.0);
  EXPECT_EQ(crafted.at("score").get<double>(), 0.0) << crafted.at("output");
  EXPECT_EQ(crafted.at("output").get<std::string>().find("identical earlier build"), std::string::npos);
}

// Ten batch runs of the same submissions give the same summary, byte for byte. The first run
// builds every submission from scratch; the others reuse the runners kept in a build cache
// (which the first cached run fills), so the test is cheap and also shows that a cached runner
// scores exactly like a fresh build.
// None of these submissions hangs, so the limits are generous: a busy CI machine must not turn
// a slow runner into a lost test and make two runs differ.
TEST(GradeBatch, TenRunsGiveIdenticalScores) {
  const fs::path batch = submissions() / "batch";
  fs::create_directories(batch);
  const std::vector<std::string> names{"reference", "stub", "planted_v_flipped", "hostile_crash"};
  for (const std::string& name : names) {
    fs::copy(submissions() / "submissions" / name, batch / name, fs::copy_options::recursive);
  }
  const fs::path cache = submissions() / "build_cache";
  std::vector<std::string> summaries;
  for (int k = 0; k < 10; ++k) {
    const fs::path out = submissions() / ("batch_out" + std::to_string(k));
    const std::string cache_option = k == 0 ? std::string() : " --build-cache " + cache.string();
    const ProcessRun judged = run(std::string(TEXEL_SELFTEST_JUDGE) + " grade --batch " + batch.string() + " --out " +
                                  out.string() + " --rubric " TEXEL_SELFTEST_RUBRIC " --jobs 2 --timeout 60 --cpu 30" +
                                  cache_option);
    EXPECT_EQ(judged.status, 0) << judged.output;
    EXPECT_NE(judged.output.find("[4/4]"), std::string::npos) << judged.output;  // the progress display
    summaries.push_back(read_text(out / "summary.csv"));
    EXPECT_TRUE(fs::exists(out / "planted_v_flipped" / "report.md"));
    if (k >= 2) {
      // Every submission after the first cached run is graded with the runners of the cache.
      const std::string output = read_text(out / "reference" / "results.json");
      EXPECT_NE(output.find("identical earlier build"), std::string::npos) << k;
    }
  }
  // A run that differs says why, in the words of each submission's results.json (and of run 0's).
  const auto results_of_run = [&](int k) {
    std::string text;
    for (const std::string& name : names) {
      text += "\n--- run " + std::to_string(k) + ", " + name + ": " +
              read_text(submissions() / ("batch_out" + std::to_string(k)) / name / "results.json");
    }
    return text;
  };
  bool shown_run_0 = false;
  for (int k = 1; k < 10; ++k) {
    if (summaries[k] == summaries[0]) continue;
    std::string why = results_of_run(k);
    if (!shown_run_0) why += results_of_run(0);
    shown_run_0 = true;
    EXPECT_EQ(summaries[k], summaries[0]) << "run " << k << why;
  }
  std::istringstream lines(summaries[0]);
  std::string header, line;
  std::getline(lines, header);
  EXPECT_EQ(header.rfind("submission,score,max_score,status,visible_score,visible_max_score,", 0), 0u) << header;
  std::map<std::string, std::string> totals, visible;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::string name, score, max_score, status, visible_score, visible_max;
    for (std::string* field : {&name, &score, &max_score, &status, &visible_score, &visible_max}) {
      std::getline(fields, *field, ',');
    }
    totals[name] = score;
    visible[name] = visible_score + " / " + visible_max;
  }
  EXPECT_EQ(totals.size(), names.size());
  EXPECT_EQ(totals["reference"], "12");
  EXPECT_EQ(totals["stub"], "0");
  EXPECT_EQ(totals["planted_v_flipped"], "10");
  EXPECT_EQ(totals["hostile_crash"], "10");
  // The visible tests of the self-test rubric: all but lookup_bilinear (after_due_date, 2
  // points), 10 points; the planted mistake and the crash each cost sphere_uv's 2 of them.
  EXPECT_EQ(visible["reference"], "10 / 10");
  EXPECT_EQ(visible["stub"], "0 / 10");
  EXPECT_EQ(visible["planted_v_flipped"], "8 / 10");
  EXPECT_EQ(visible["hostile_crash"], "8 / 10");
}

TEST(GradeReport, HasTheDifferenceImagesOfFailedTests) {
  // A wrong bilinear step fails the image test, whose verdict carries three images.
  const fs::path submission = submissions() / "submissions" / "planted_bilinear";
  fs::copy(submissions() / "submissions" / "reference", submission, fs::copy_options::recursive);
  const fs::path file = submission / "labs/01_uv_mapping/student/uv_mapping.cpp";
  std::string text = read_text(file);
  const std::string original = "vec4 lookup_bilinear(const TextureLevel& level, vec2 uv, const WrapModes& wrap) {";
  ASSERT_NE(text.find(original), std::string::npos);
  text.replace(text.find(original), original.size(), original + "\n  uv += vec2(0.5f / float(level.width), 0.0f);");
  std::ofstream(file) << text;
  const Graded graded = grade("planted_bilinear");
  expect_only_lost(graded, {kBilinear, kImage});
  const fs::path report = submissions() / "results" / "planted_bilinear";
  const std::string markdown = read_text(report / "report.md");
  EXPECT_NE(markdown.find("images/uv_mapping.selftest.lookup_image.difference.png"), std::string::npos);
  // 12 - 4 points in all; of the 10 visible ones only lookup_image's 2 are lost (lookup_bilinear
  // is after_due_date).
  EXPECT_NE(markdown.find("**Score: 8 / 12**"), std::string::npos) << markdown.substr(0, 600);
  EXPECT_NE(markdown.find("what students see before the due date): 8 / 10"), std::string::npos) << markdown.substr(0, 600);
  EXPECT_TRUE(fs::exists(report / "images" / "uv_mapping.selftest.lookup_image.difference.png"));
  EXPECT_TRUE(fs::exists(report / "images" / "uv_mapping.selftest.lookup_image.student.png"));
}

TEST(GradeWorkingTree, TheStubsScoreZeroAndTheExitStatusSaysSo) {
  const ProcessRun graded = run(std::string(TEXEL_BINARY) + " grade --lab uv_mapping");
  EXPECT_EQ(graded.status, 1) << graded.output;
  EXPECT_NE(graded.output.find("points per step:"), std::string::npos) << graded.output;
  EXPECT_NE(graded.output.find("score: 0 /"), std::string::npos) << graded.output;
  EXPECT_NE(graded.output.find("placeholder"), std::string::npos) << graded.output;
  // The same in this process.
  const ProcessRun in_process = run(std::string(TEXEL_BINARY) + " grade --lab uv_mapping --in-process");
  EXPECT_EQ(in_process.status, 1);
  EXPECT_NE(in_process.output.find("score: 0 /"), std::string::npos) << in_process.output;
}

TEST(GradeWorkingTree, SubmissionsAreHandedToTheJudge) {
  // texel links student bodies, so it must not grade a submission itself: it runs texel_judge,
  // which does not contain the self-test tests, hence this rubric is refused by that process.
  const ProcessRun graded = run(std::string(TEXEL_BINARY) + " grade --submission " +
                         (submissions() / "submissions" / "reference").string() + " --out " +
                         (submissions() / "handed.json").string() + " --rubric " TEXEL_SELFTEST_RUBRIC);
  EXPECT_EQ(graded.status, 2) << graded.output;
  EXPECT_NE(graded.output.find("texel_judge: "), std::string::npos) << graded.output;
}

TEST(Release, TheStudentTreeHasNoReferenceSourcesNorHiddenTests) {
  const fs::path out = submissions() / "release";
  const ProcessRun released = run(std::string(TEXEL_BINARY) + " release " + out.string());
  ASSERT_EQ(released.status, 0) << released.output;
  EXPECT_FALSE(fs::exists(out / "reference"));
  EXPECT_FALSE(fs::exists(out / "tests" / "hidden"));
  EXPECT_FALSE(fs::exists(out / "tests" / "grading"));
  EXPECT_FALSE(fs::exists(out / ".git"));
  EXPECT_FALSE(fs::exists(out / "build"));
  EXPECT_TRUE(fs::exists(out / "lib" / "libtexel_reference.a"));
  EXPECT_TRUE(fs::exists(out / "labs" / "01_uv_mapping" / "student" / "uv_mapping.cpp"));
  EXPECT_TRUE(fs::exists(out / "CMakeLists.txt"));
  EXPECT_TRUE(fs::exists(out / "README.md"));
  // No file of the student tree defines a reference body.
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(out)) {
    if (!entry.is_regular_file() || entry.path().extension() == ".a") continue;
    const std::string text = read_text(entry.path());
    EXPECT_EQ(text.find("namespace texel::uv_mapping::reference {"), std::string::npos) << entry.path();
    EXPECT_EQ(text.find("namespace texel::mipmap::reference {"), std::string::npos) << entry.path();
    EXPECT_EQ(text.find("namespace texel::perspective::reference {"), std::string::npos) << entry.path();
  }
  // The stubs are the tree's own.
  EXPECT_EQ(read_text(out / "labs/01_uv_mapping/student/uv_mapping.cpp"),
            read_text(TEXEL_SOURCE_DIR "/labs/01_uv_mapping/student/uv_mapping.cpp"));
}

// The lines of a file that say something: trimmed, at least 30 characters, not a comment, not
// a declaration's first line.
std::set<std::string> telling_lines(const fs::path& path) {
  std::set<std::string> lines;
  std::istringstream text(read_text(path));
  for (std::string line; std::getline(text, line);) {
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos) continue;
    line = line.substr(first, line.find_last_not_of(" \t\r") - first + 1);
    // Declarations and braces are shared with the contracts and the framework by design; bodies are not.
    const bool declaration = line.back() == '{' || line.back() == ',' || line.front() == '}';
    if (line.size() >= 30 && !declaration && line.rfind("//", 0) != 0 && line.rfind("#include", 0) != 0) {
      lines.insert(line);
    }
  }
  return lines;
}

std::vector<fs::path> files_under(const fs::path& root, const std::string& contains) {
  std::vector<fs::path> files;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(root)) {
    const std::string relative = fs::relative(entry.path(), root).generic_string();
    if (entry.is_regular_file() && relative.find(contains) != std::string::npos) files.push_back(entry.path());
  }
  return files;
}

TEST(Release, ShipsNoSolutionInAnyForm) {
  // The planted mistakes (tests/*/mistakes/) are the reference but for one line each, and the
  // hidden tests and reference sources are the instructors' own: no file of the student tree
  // may be one of them, be where they were, or share their code. "Their code": the lines of
  // such a file that are not in the lab's contract (stubs, *_steps.def, headers students
  // get); a released file with 4 or more of them (all, if fewer) is a leak.
  const fs::path out = submissions() / "release_scan";
  const ProcessRun released = run(std::string(TEXEL_BINARY) + " release " + out.string());
  ASSERT_EQ(released.status, 0) << released.output;
  const fs::path source = TEXEL_SOURCE_DIR;

  std::vector<fs::path> secrets = files_under(source / "reference", "");
  for (const fs::path& file : files_under(source / "tests", "/mistakes/")) secrets.push_back(file);
  for (const fs::path& file : files_under(source / "tests" / "hidden", "")) secrets.push_back(file);
  ASSERT_GT(secrets.size(), 10u);  // the tree has all three kinds

  // Lines students are given anyway: the contracts and the stubs (labs/); for the reference
  // sources also the framework's, since the fused all-reference sampler repeats the framework's
  // composition around the reference bodies. (A reference body copied into the framework is
  // still caught: the planted mistakes of every lab hold those bodies, and for them only labs/
  // counts as given.)
  auto lines_of = [&](const std::string& folder) {
    std::set<std::string> lines;
    for (const fs::path& file : files_under(source / folder, "")) {
      const std::set<std::string> more = telling_lines(file);
      lines.insert(more.begin(), more.end());
    }
    return lines;
  };
  const std::set<std::string> given = lines_of("labs");
  std::set<std::string> given_with_framework = given;
  for (const std::string& line : lines_of("framework")) given_with_framework.insert(line);
  std::map<fs::path, std::set<std::string>> secret_lines;
  for (const fs::path& secret : secrets) {
    const bool is_reference = fs::relative(secret, source).generic_string().rfind("reference/", 0) == 0;
    for (const std::string& line : telling_lines(secret)) {
      if (!(is_reference ? given_with_framework : given).count(line)) secret_lines[secret].insert(line);
    }
  }

  std::size_t scanned = 0;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(out)) {
    const std::string relative = fs::relative(entry.path(), out).generic_string();
    EXPECT_EQ(relative.find("mistakes"), std::string::npos) << relative;
    EXPECT_NE(relative.rfind("reference/", 0), 0u) << relative;
    EXPECT_NE(relative.rfind("tests/hidden", 0), 0u) << relative;
    if (!entry.is_regular_file() || entry.path().extension() == ".a") continue;
    ++scanned;
    const std::set<std::string> lines = telling_lines(entry.path());
    const std::string text = read_text(entry.path());
    for (const auto& [secret, code] : secret_lines) {
      EXPECT_FALSE(!text.empty() && text == read_text(secret)) << relative << " is " << secret;
      std::size_t shared = 0;
      std::string example;
      for (const std::string& line : code) {
        if (lines.count(line)) {
          ++shared;
          example = line;
        }
      }
      // Four lines, or all of them when the secret has fewer (lab 02's bodies are one-liners).
      EXPECT_LT(shared, std::min<std::size_t>(4, code.size())) << relative << " shares " << shared << " lines with "
                                                                << secret << ", e.g. " << example;
    }
  }
  EXPECT_GT(scanned, 100u);
  // The release's own CMake does not try to build what it does not have.
  EXPECT_TRUE(fs::exists(out / "tests" / "01_uv_mapping" / "CMakeLists.txt"));
  EXPECT_FALSE(fs::exists(out / "tests" / "01_uv_mapping" / "mistakes"));
}

TEST(Release, TheAutograderFollowsGradescopesLayout) {
  const fs::path zip = submissions() / "autograder.zip";
  const ProcessRun released = run(std::string(TEXEL_BINARY) + " release --gradescope " + zip.string());
  ASSERT_EQ(released.status, 0) << released.output;
  const fs::path root = submissions() / "autograder";
  const fs::path unpacked = root / "source";
  fs::create_directories(unpacked);
  const ProcessRun listed = run("cd " + unpacked.string() + " && " TEXEL_CMAKE_COMMAND " -E tar xf " + zip.string());
  ASSERT_EQ(listed.status, 0) << listed.output;
  EXPECT_TRUE(fs::exists(unpacked / "setup.sh"));
  EXPECT_TRUE(fs::exists(unpacked / "run_autograder"));
  EXPECT_TRUE(fs::exists(unpacked / "texel" / "reference"));
  EXPECT_TRUE(fs::exists(unpacked / "texel" / "CMakeLists.txt"));
  EXPECT_TRUE(fs::exists(unpacked / "texel" / "scripts" / "install-deps.sh"));
  EXPECT_FALSE(fs::exists(unpacked / "texel" / "build"));
  EXPECT_FALSE(fs::exists(unpacked / "texel" / ".git"));
  EXPECT_TRUE((fs::status(unpacked / "run_autograder").permissions() & fs::perms::owner_exec) != fs::perms::none);
  EXPECT_TRUE((fs::status(unpacked / "setup.sh").permissions() & fs::perms::owner_exec) != fs::perms::none);
  EXPECT_EQ(run("bash -n " + (unpacked / "setup.sh").string()).status, 0);
  EXPECT_EQ(run("bash -n " + (unpacked / "run_autograder").string()).status, 0);

  // Gradescope's run: /autograder/run_autograder (a copy of source/run_autograder), the
  // submission in /autograder/submission, the results expected in /autograder/results. What
  // setup.sh builds (source/texel/build/grade/grading/texel_judge, a full build: the slow
  // test grading.gradescope_full_setup runs it) is stood in for by this build's self-test
  // judge and rubric (12 points; the slow test grades with the labs' own rubrics).
  const fs::path judge = unpacked / "texel" / "build" / "grade" / "grading" / "texel_judge";
  fs::create_directories(judge.parent_path());
  std::ofstream(judge) << "#!/bin/sh\nexec " TEXEL_SELFTEST_JUDGE " \"$@\" --rubric " TEXEL_SELFTEST_RUBRIC "\n";
  fs::permissions(judge, fs::perms(0755));
  fs::copy_file(unpacked / "run_autograder", root / "run_autograder");
  fs::copy(submissions() / "submissions" / "planted_v_flipped", root / "submission", fs::copy_options::recursive);
  const std::string environment = "TEXEL_AUTOGRADER_ROOT=" + root.string() + " ";
  const ProcessRun graded = run(environment + (root / "run_autograder").string());
  EXPECT_EQ(graded.status, 0) << graded.output;
  std::ifstream in(root / "results" / "results.json");
  ASSERT_TRUE(in) << graded.output;
  const nlohmann::json results = nlohmann::json::parse(in);
  ASSERT_EQ(results.at("tests").size(), 6u) << results.at("output");
  double max_score = 0.0;
  double lost_in_l01_1 = 0.0;
  for (const auto& test : results.at("tests")) {
    max_score += test.at("max_score").get<double>();
    const double lost = test.at("max_score").get<double>() - test.at("score").get<double>();
    if (test.at("name").get<std::string>().find("L01.1") != std::string::npos) {
      lost_in_l01_1 += lost;
    } else {
      EXPECT_EQ(lost, 0.0) << test.at("name");  // the planted mistake costs its step only
    }
    EXPECT_TRUE(test.contains("visibility"));
  }
  EXPECT_EQ(lost_in_l01_1, 2.0);  // all of step L01.1
  EXPECT_EQ(max_score, 12.0);
  EXPECT_EQ(results.at("score").get<double>(), 10.0);
  EXPECT_TRUE(fs::exists(root / "results" / "report.md"));

  // A judge that cannot run still leaves Gradescope a result (0 points, saying why).
  fs::remove_all(root / "results");
  std::ofstream(judge, std::ios::trunc) << "#!/bin/sh\nexit 2\n";
  const ProcessRun failed = run(environment + (root / "run_autograder").string());
  EXPECT_EQ(failed.status, 0) << failed.output;
  const nlohmann::json fallback = nlohmann::json::parse(read_text(root / "results" / "results.json"));
  EXPECT_EQ(fallback.at("score").get<double>(), 0.0);
  EXPECT_NE(fallback.at("output").get<std::string>().find("autograder failed"), std::string::npos);
}

}  // namespace
