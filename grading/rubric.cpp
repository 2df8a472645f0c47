#include "grading/rubric.hpp"

#include <fstream>
#include <set>
#include <sstream>

#include "framework/core/error.hpp"
#include "framework/scene/json_reader.hpp"

namespace texel::grading {

double Rubric::max_points() const {
  double total = 0.0;
  for (const RubricEntry& entry : entries) total += entry.settings.points;
  return total;
}

Rubric load_rubric(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the rubric");
  std::stringstream text;
  text << in.rdbuf();

  Rubric rubric;
  rubric.source = path;
  const json::Json document = json::parse_document(text.str(), path);
  const json::Location root{&rubric.source, ""};
  const json::ObjectReader top(document, root, {"lab", "description", "tests"}, "a rubric");
  rubric.lab = json::read_name(top.require("lab"), top.at("lab"));
  bool known_lab = false;
  for (const std::string& name : lab_names()) known_lab = known_lab || name == rubric.lab;
  if (!known_lab) top.at("lab").fail("unknown lab \"" + rubric.lab + "\"");

  const json::Json& tests = top.require("tests");
  if (!tests.is_object()) top.at("tests").fail("expected an object of test ids, got " + json::describe(tests));
  for (const auto& [id, value] : tests.items()) {
    const json::Location where = top.at("tests").child(id);
    RubricEntry entry;
    entry.test = find_test(id);
    if (entry.test == nullptr) where.fail("no graded test has this id");
    if (entry.test->lab != rubric.lab) where.fail("the test belongs to lab " + entry.test->lab);
    const json::ObjectReader r(value, where, {"points", "visibility", "seed", "tolerances"}, "a rubric entry");
    entry.settings.points = json::read_float(r.require("points"), r.at("points"), 0.0, 1000.0);
    if (const auto* v = r.find("visibility")) {
      entry.settings.visibility = json::read_choice<std::string>(
          *v, r.at("visibility"),
          {{"visible", "visible"}, {"hidden", "hidden"}, {"after_due_date", "after_due_date"},
           {"after_published", "after_published"}});
    }
    if (const auto* v = r.find("seed")) entry.settings.seed = std::uint64_t(json::read_int(*v, r.at("seed"), 0, 1LL << 62));
    if (const auto* v = r.find("tolerances")) {
      if (!v->is_object()) r.at("tolerances").fail("expected an object of named tolerances");
      for (const auto& [name, tolerance] : v->items()) {
        entry.settings.tolerances[name] = json::read_number(tolerance, r.at("tolerances").child(name));
      }
    }
    rubric.entries.push_back(entry);
  }
  return rubric;
}

std::vector<std::string> unlisted_tests(const std::string& lab, const std::vector<Rubric>& rubrics) {
  const auto is_hidden = [](const std::string& id) { return id.find(".hidden.") != std::string::npos; };
  std::set<std::string> listed;
  bool hidden_given = false;
  for (const Rubric& rubric : rubrics) {
    for (const RubricEntry& entry : rubric.entries) {
      listed.insert(entry.test->id);
      hidden_given = hidden_given || is_hidden(entry.test->id);
    }
  }
  std::vector<std::string> missing;
  for (const GradedTest& test : registered_tests()) {
    if (test.lab != lab || listed.count(test.id)) continue;
    if (is_hidden(test.id) && !hidden_given) continue;
    missing.push_back(test.id);
  }
  return missing;
}

}  // namespace texel::grading
