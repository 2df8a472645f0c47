#pragma once
// What a grading writes: Gradescope's results.json, a Markdown report with the images of the
// failed tests, and the terminal summary students see (points per step, the hints).
#include <iosfwd>
#include <string>

#include "grading/grade_submission.hpp"

namespace texel::grading {

// Points on the tests students see before the due date (visibility "visible"), for instructors
// who compare them with the whole score (report.md, summary.csv).
struct Subtotal {
  double score = 0.0;
  double max_score = 0.0;
};
Subtotal visible_subtotal(const SubmissionResult& result);

// Gradescope's format: score, execution_time, output, output_format "md", tests[] with name,
// number (the step), score, max_score, status passed/failed, visibility, output, output_format.
std::string gradescope_json(const SubmissionResult& result);
void write_gradescope_results(const SubmissionResult& result, const std::string& path);

// report.md in `folder`, the failed tests' images in folder/images/ (PNG). Returns the report's path.
std::string write_markdown_report(const SubmissionResult& result, const std::string& folder);

// One line per test, the failures' explanations, points per step, the total.
void print_summary(const SubmissionResult& result, std::ostream& out, bool details);

}  // namespace texel::grading
