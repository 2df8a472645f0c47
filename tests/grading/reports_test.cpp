// What report.md says about a grading (grading/reports.hpp): the score, and beside it the
// subtotal of the visible tests alone.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "grading/reports.hpp"

namespace texel::grading {
namespace {

TestResult result(const std::string& id, const std::string& visibility, double score, double max_score) {
  TestResult test;
  test.id = id;
  test.step = "L01.1";
  test.title = id;
  test.visibility = visibility;
  test.score = score;
  test.max_score = max_score;
  test.passed = score == max_score;
  test.output = test.passed ? "" : "wrong";
  return test;
}

// Each visibility once or more, with points that tell the sums apart: visible 3 of 3 and 0.5 of
// 2; hidden 5 of 5; after_due_date 1 of 4; after_published 0 of 7. By hand: visible 3.5 / 5,
// all 9.5 / 21.
SubmissionResult mixed() {
  SubmissionResult submission;
  submission.name = "mixed";
  submission.tests = {result("a", "visible", 3, 3), result("b", "hidden", 5, 5), result("c", "visible", 0.5, 2),
                      result("d", "after_due_date", 1, 4), result("e", "after_published", 0, 7)};
  finish_result(submission);
  return submission;
}

TEST(Reports, TheVisibleSubtotalCountsOnlyVisibleTests) {
  const Subtotal visible = visible_subtotal(mixed());
  EXPECT_EQ(visible.score, 3.5);
  EXPECT_EQ(visible.max_score, 5.0);
  EXPECT_EQ(visible_subtotal(SubmissionResult{}).max_score, 0.0);
}

TEST(Reports, TheMarkdownReportGivesTheScoreAndTheVisibleSubtotal) {
  char pattern[] = "/tmp/texel-report-test-XXXXXX";
  ASSERT_NE(::mkdtemp(pattern), nullptr);
  const std::string path = write_markdown_report(mixed(), pattern);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string markdown = text.str();
  std::filesystem::remove_all(pattern);
  EXPECT_NE(markdown.find("**Score: 9.5 / 21**"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("Visible tests only (visibility `visible`, what students see before the due date): 3.5 / 5\n"),
            std::string::npos)
      << markdown;
}

}  // namespace
}  // namespace texel::grading
