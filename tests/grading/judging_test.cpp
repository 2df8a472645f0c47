// Judging: the shape check that protects every test's judge() from hostile outputs, the rules
// that turn a verdict into points, and in-process runs of the self-test tests.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <limits>
#include <stdexcept>

#include "grading/grade_submission.hpp"
#include "grading/judging.hpp"
#include "grading/rubric.hpp"
#include "grading/run_local.hpp"
#include "grading/runner.hpp"
#include "texel_build_paths.hpp"  // this build tree's paths (cmake/build_paths.cmake)

namespace texel::grading {
namespace {

Outputs numbers_and_image() {
  Outputs outputs;
  outputs.numbers["a"] = {1.0, 2.0, 3.0};
  outputs.images["img"] = Image(4, 2);
  return outputs;
}

TEST(ShapeCheck, AcceptsTheSameShape) {
  Outputs student = numbers_and_image();
  student.numbers["a"] = {7.0, std::numeric_limits<double>::quiet_NaN(), 0.0};
  EXPECT_EQ(shape_mismatch(student, numbers_and_image()), "");
}

TEST(ShapeCheck, NamesWhatIsWrong) {
  Outputs missing = numbers_and_image();
  missing.numbers.erase("a");
  EXPECT_NE(shape_mismatch(missing, numbers_and_image()).find("`a` is missing"), std::string::npos);
  Outputs shorter = numbers_and_image();
  shorter.numbers["a"].pop_back();
  EXPECT_NE(shape_mismatch(shorter, numbers_and_image()).find("has 2 values, expected 3"), std::string::npos);
  Outputs resized = numbers_and_image();
  resized.images["img"] = Image(2, 4);
  EXPECT_NE(shape_mismatch(resized, numbers_and_image()).find("is 2x4, expected 4x2"), std::string::npos);
  Outputs inconsistent = numbers_and_image();
  inconsistent.images["img"].pixels.pop_back();  // width x height no longer matches the pixels
  EXPECT_NE(shape_mismatch(inconsistent, numbers_and_image()), "");
  Outputs extra = numbers_and_image();
  extra.numbers["b"] = {};
  EXPECT_NE(shape_mismatch(extra, numbers_and_image()).find("unexpected output `b`"), std::string::npos);
}

// A test whose judge would read out of bounds if the harness let a wrong shape through.
GradedTest indexing_test(double fraction, bool passed, bool judge_throws = false) {
  GradedTest test;
  test.id = "uv_mapping.selftest.harness_only";
  test.lab = "uv_mapping";
  test.step = "L01.9";
  test.title = "harness";
  test.produce = [](LabImpl, const TestSettings&) {
    Outputs outputs;
    outputs.numbers["v"] = {1.0, 2.0};
    return outputs;
  };
  test.judge = [=](const Outputs& student, const Outputs&, const TestSettings&) {
    if (judge_throws) throw std::runtime_error("judge bug");
    Verdict verdict;
    verdict.passed = passed && student.numbers.at("v")[1] == 2.0;
    verdict.fraction = fraction;
    verdict.message = "checked";
    return verdict;
  };
  return test;
}

StudentSide produced(std::vector<double> v) {
  StudentSide side;
  side.produced = true;
  side.outputs.numbers["v"] = std::move(v);
  return side;
}

TEST(JudgeStudentSide, PointsFollowTheVerdict) {
  TestSettings settings;
  settings.points = 4.0;
  EXPECT_DOUBLE_EQ(judge_student_side(indexing_test(0.0, true), settings, produced({1.0, 2.0})).score, 4.0);
  EXPECT_DOUBLE_EQ(judge_student_side(indexing_test(0.25, false), settings, produced({1.0, 2.0})).score, 1.0);
  // A fraction outside [0, 1], or not a number, is clamped: never negative, never a bonus.
  EXPECT_DOUBLE_EQ(judge_student_side(indexing_test(7.0, false), settings, produced({1.0, 2.0})).score, 4.0);
  EXPECT_DOUBLE_EQ(judge_student_side(indexing_test(-3.0, false), settings, produced({1.0, 2.0})).score, 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_DOUBLE_EQ(judge_student_side(indexing_test(nan, false), settings, produced({1.0, 2.0})).score, 0.0);
}

TEST(JudgeStudentSide, WrongShapeNeverReachesTheJudge) {
  const TestResult result = judge_student_side(indexing_test(1.0, true), TestSettings{}, produced({1.0}));
  EXPECT_FALSE(result.passed);
  EXPECT_EQ(result.score, 0.0);
  EXPECT_NE(result.output.find("expected shape"), std::string::npos);
}

TEST(JudgeStudentSide, PlaceholdersFail) {
  StudentSide side = produced({1.0, 2.0});
  side.outputs.placeholders = {"L01.9"};
  const TestResult result = judge_student_side(indexing_test(1.0, true), TestSettings{}, side);
  EXPECT_FALSE(result.passed);
  EXPECT_NE(result.output.find("placeholder"), std::string::npos);
}

TEST(JudgeStudentSide, NoOutputsFailWithTheReason) {
  StudentSide side;
  side.failure = "your code crashed";
  side.log = "printed this";
  const TestResult result = judge_student_side(indexing_test(1.0, true), TestSettings{}, side);
  EXPECT_FALSE(result.passed);
  EXPECT_NE(result.output.find("your code crashed"), std::string::npos);
  EXPECT_NE(result.output.find("printed this"), std::string::npos);
  EXPECT_FALSE(result.internal_error);
}

TEST(JudgeStudentSide, AThrowingJudgeIsAGraderError) {
  const TestResult result = judge_student_side(indexing_test(1.0, true, true), TestSettings{}, produced({1.0, 2.0}));
  EXPECT_FALSE(result.passed);
  EXPECT_TRUE(result.internal_error);
}

// How a runner's end becomes the reason a test failed (student_side_from_run): UBSan's report
// (exit code kRunnerUndefinedBehaviour) and the start-up limit.
SandboxResult ended(int exit_code, const std::string& log) {
  SandboxResult run;
  run.launched = true;
  run.exited = true;
  run.exit_code = exit_code;
  run.log = log;
  run.log_bytes_total = log.size();
  return run;
}

TEST(StudentSideFromRun, UndefinedBehaviourNamesTheFileLineAndKind) {
  const std::string report =
      "some output\n./labs/01_uv_mapping/student/extra.hpp:12:9: runtime error: signed integer overflow: "
      "2147483647 + 1 cannot be represented in type 'int'\nlabs/x.cpp:3:1: runtime error: a second one\n";
  const StudentSide side = student_side_from_run(ended(kRunnerUndefinedBehaviour, report), "", SandboxLimits{});
  EXPECT_FALSE(side.produced);
  EXPECT_NE(side.failure.find("**undefined behaviour** at `labs/01_uv_mapping/student/extra.hpp:12` (`signed integer "
                              "overflow: 2147483647 + 1 cannot be represented in type 'int'`)"),
            std::string::npos)
      << side.failure;
  EXPECT_NE(side.failure.find("compute in a wider type"), std::string::npos) << side.failure;
  EXPECT_EQ(side.failure.find("a second one"), std::string::npos) << side.failure;

  // The report cut from the kept output, and the same text without UBSan's exit code.
  const StudentSide cut = student_side_from_run(ended(kRunnerUndefinedBehaviour, "flood"), "", SandboxLimits{});
  EXPECT_NE(cut.failure.find("**undefined behaviour** (the report itself is not in the part of the output"),
            std::string::npos)
      << cut.failure;
  const StudentSide printed = student_side_from_run(ended(3, report), "", SandboxLimits{});
  EXPECT_EQ(printed.failure.find("undefined behaviour"), std::string::npos) << printed.failure;
  EXPECT_NE(printed.failure.find("exit code 3"), std::string::npos) << printed.failure;
}

TEST(StudentSideFromRun, ARunnerStoppedBeforeMainDidNotStart) {
  SandboxLimits limits;
  limits.start_seconds = 4.0;
  SandboxResult run;
  run.launched = true;
  run.start_timed_out = true;
  EXPECT_NE(student_side_from_run(run, "", limits).failure.find("the runner did not start within 4 s"), std::string::npos);
  // The CPU limit before the start is the same finding; after it, a time limit of the test.
  run.start_timed_out = false;
  run.signal = SIGXCPU;
  EXPECT_NE(student_side_from_run(run, "", limits).failure.find("did not start within 4 s"), std::string::npos);
  run.started = true;
  EXPECT_NE(student_side_from_run(run, "", limits).failure.find("CPU time limit"), std::string::npos);
}

TEST(SelfTests, ReferenceScoresFullAndStubsNothingInProcess) {
  const Rubric rubric = load_rubric(TEXEL_SOURCE_DIR "/tests/grading/fixtures/selftest_rubric.json");
  ASSERT_EQ(rubric.entries.size(), 6u);
  double reference = 0.0;
  double stubs = 0.0;
  for (const RubricEntry& entry : rubric.entries) {
    reference += run_in_process(*entry.test, entry.settings, LabImpl::Reference).score;
    const TestResult stub = run_in_process(*entry.test, entry.settings, LabImpl::Student);
    stubs += stub.score;
    EXPECT_NE(stub.output.find("placeholder"), std::string::npos) << entry.test->id;
  }
  EXPECT_DOUBLE_EQ(reference, rubric.max_points());
  EXPECT_DOUBLE_EQ(rubric.max_points(), 12.0);
  EXPECT_EQ(stubs, 0.0);
}

}  // namespace
}  // namespace texel::grading
