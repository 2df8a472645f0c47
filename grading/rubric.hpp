#pragma once
// A lab's rubric (tests/NN_name/rubric.json and tests/hidden/NN_name/rubric.json): points,
// visibility, seed and tolerances per graded test, in a file an instructor edits without C++.
//
//   {
//     "lab": "uv_mapping",
//     "tests": {
//       "uv_mapping.wrap_index.edges": {"points": 2, "visibility": "visible", "seed": 7,
//                                       "tolerances": {"index": 0}},
//       ...
//     }
//   }
// "visibility" is one of visible, hidden, after_due_date, after_published (Gradescope's);
// "seed" defaults to 1 and "tolerances" to the test's own defaults.
#include <string>
#include <utility>
#include <vector>

#include "grading/graded_test.hpp"

namespace texel::grading {

struct RubricEntry {
  const GradedTest* test = nullptr;
  TestSettings settings;
};

struct Rubric {
  std::string source;
  std::string lab;
  std::vector<RubricEntry> entries;  // in the file's order
  double max_points() const;
};

// Loads and checks a rubric against the registered tests: every key is checked, every id must
// name a registered test of the rubric's lab. Throws InputError naming the file and JSON path.
Rubric load_rubric(const std::string& path);

// The registered tests of `lab` that no rubric in `rubrics` lists (a test without points is
// almost always a mistake in the rubric). Hidden tests (ids with ".hidden.") count only when
// some rubric given lists a hidden test: grading with the visible rubrics alone, as students
// do, is not a rubric mistake.
std::vector<std::string> unlisted_tests(const std::string& lab, const std::vector<Rubric>& rubrics);

}  // namespace texel::grading
