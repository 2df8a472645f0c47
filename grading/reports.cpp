#include "grading/reports.hpp"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "framework/image/image_io.hpp"
#include "grading/report_text.hpp"

namespace texel::grading {

namespace fs = std::filesystem;

namespace {

std::string points(double value) {
  std::ostringstream out;
  out << std::setprecision(6) << value;
  return out.str();
}

std::string safe_file_name(const std::string& name) {
  std::string out;
  for (const char c : name) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-') ? c : '_';
  return out;
}

// Bounds of what a report shows, so no submission can make results.json large: the summary and
// each test's explanation are cut (the full text of compiler messages is not needed to see why).
constexpr std::size_t kMaxSummaryBytes = 64 * 1024;
constexpr std::size_t kMaxTestOutputBytes = 32 * 1024;

}  // namespace

Subtotal visible_subtotal(const SubmissionResult& result) {
  Subtotal subtotal;
  for (const TestResult& test : result.tests) {
    if (test.visibility != "visible") continue;
    subtotal.score += test.score;
    subtotal.max_score += test.max_score;
  }
  return subtotal;
}

std::string gradescope_json(const SubmissionResult& result) {
  nlohmann::json document;
  document["score"] = result.score;
  document["execution_time"] = result.execution_time;
  document["output"] = cut_markdown(result.output, kMaxSummaryBytes) +
                       (result.internal_error ? "\n\n**Grader error in some test: see below.**\n" : "");
  document["output_format"] = "md";
  document["stdout_visibility"] = "hidden";
  document["tests"] = nlohmann::json::array();
  for (const TestResult& test : result.tests) {
    nlohmann::json entry;
    entry["name"] = "[" + test.step + "] " + test.title + " (" + test.id + ")";
    entry["number"] = test.step;
    entry["score"] = test.score;
    entry["max_score"] = test.max_score;
    entry["status"] = test.passed ? "passed" : "failed";
    entry["visibility"] = test.visibility;
    entry["output"] = test.passed ? std::string("Passed.") : cut_markdown(test.output, kMaxTestOutputBytes);
    entry["output_format"] = "md";
    document["tests"].push_back(entry);
  }
  // Everything from a submission is escaped before it gets here; `replace` is the last guard: a
  // byte that is not UTF-8 becomes U+FFFD instead of an exception and no results.json.
  return document.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

void write_gradescope_results(const SubmissionResult& result, const std::string& path) {
  const fs::path target(path);
  if (target.has_parent_path()) fs::create_directories(target.parent_path());
  const std::string temporary = path + ".partial";
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << gradescope_json(result) << "\n";
    if (!out) throw std::runtime_error("cannot write " + temporary);
  }
  fs::rename(temporary, path);
}

std::string write_markdown_report(const SubmissionResult& result, const std::string& folder) {
  fs::create_directories(folder);
  std::ostringstream out;
  out << "# Grading report: " << code_span(result.name) << "\n\n";
  out << "**Score: " << points(result.score) << " / " << points(result.max_score) << "**\n\n";
  const Subtotal visible = visible_subtotal(result);
  out << "Visible tests only (visibility `visible`, what students see before the due date): " << points(visible.score)
      << " / " << points(visible.max_score) << "\n\n";
  out << "| step | test | points | status |\n|---|---|---|---|\n";
  for (const TestResult& test : result.tests) {
    out << "| " << test.step << " | " << test.title << " (`" << test.id << "`) | " << points(test.score) << " / "
        << points(test.max_score) << " | " << (test.passed ? "passed" : "**failed**") << " |\n";
  }
  out << "\n" << cut_markdown(result.output, kMaxSummaryBytes) << "\n";
  for (const TestResult& test : result.tests) {
    if (test.passed) continue;
    out << "\n## " << test.step << " " << test.title << " (`" << test.id << "`): " << points(test.score) << " / "
        << points(test.max_score) << "\n\n" << cut_markdown(test.output, kMaxTestOutputBytes) << "\n";
    for (const auto& [name, image] : test.images) {
      const std::string file = "images/" + safe_file_name(test.id + "." + name) + ".png";
      fs::create_directories(fs::path(folder) / "images");
      write_png((fs::path(folder) / file).string(), image, ColorEncoding::Srgb);
      out << "\n" << name << ":\n\n![" << name << "](" << file << ")\n";
    }
  }
  const std::string path = (fs::path(folder) / "report.md").string();
  std::ofstream file(path, std::ios::trunc);
  file << out.str();
  return path;
}

void print_summary(const SubmissionResult& result, std::ostream& out, bool details) {
  std::map<std::string, std::pair<double, double>> steps;
  std::vector<std::string> step_order;
  for (const TestResult& test : result.tests) {
    out << (test.passed ? "[PASS] " : "[FAIL] ") << std::left << std::setw(7) << test.step << " " << std::setw(48)
        << test.id << " " << points(test.score) << "/" << points(test.max_score) << "\n";
    if (!test.passed && details) {
      std::istringstream lines(test.output);
      std::string line;
      while (std::getline(lines, line)) out << "       " << line << "\n";
    }
    if (!steps.count(test.step)) step_order.push_back(test.step);
    steps[test.step].first += test.score;
    steps[test.step].second += test.max_score;
  }
  out << "\npoints per step:\n";
  for (const std::string& step : step_order) {
    out << "  " << std::left << std::setw(7) << step << " " << points(steps[step].first) << " / "
        << points(steps[step].second) << "\n";
  }
  out << "score: " << points(result.score) << " / " << points(result.max_score) << "\n";
}

}  // namespace texel::grading
