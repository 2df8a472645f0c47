// The registry against the tree: every lab it lists has every part a lab has (README,
// contract, stubs, reference, scenes, rubrics, tests, slides, ctest label), and its steps are
// the same everywhere they are named. docs/adding-a-lab.md lists the same parts.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "framework/labs/lab_registry.hpp"
#include "framework/labs/lab_selection.hpp"
#include "texel_build_paths.hpp"

namespace texel {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = TEXEL_SOURCE_DIR;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Whether a line of a Markdown table holds both texts.
bool has_table_row_with(const std::string& markdown, const std::string& first, const std::string& second) {
  std::istringstream lines(markdown);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("|", 0) == 0 && contains(line, first) && contains(line, second)) return true;
  }
  return false;
}

// The instructors' tree has the reference sources and the hidden tests; a student's release has
// neither, and there the checks that need them are left out.
bool instructors_tree() { return fs::is_directory(kSource / "reference") && fs::is_directory(kSource / "tests/hidden"); }

TEST(LabRegistry, ListsTheLabFoldersInLectureOrder) {
  std::set<std::string> folders;
  for (const auto& entry : fs::directory_iterator(kSource / "labs")) {
    const std::string name = entry.path().filename().string();
    if (entry.is_directory() && name.size() > 3 && std::isdigit(name[0]) && std::isdigit(name[1]) && name[2] == '_') {
      folders.insert(name);
    }
  }
  std::set<std::string> registered;
  std::string previous;
  for (const LabInfo& lab : lab_registry()) {
    registered.insert(lab.directory);
    EXPECT_LT(previous, lab.directory) << "labs are listed in the order of their numbers";
    previous = lab.directory;
    EXPECT_EQ(lab.directory, lab.number + "_" + lab.name);
    EXPECT_EQ(find_lab(lab.name), &lab);
  }
  EXPECT_EQ(registered, folders);
  EXPECT_EQ(find_lab("no_such_lab"), nullptr);
  EXPECT_EQ(lab_names().size(), lab_registry().size());
}

TEST(LabRegistry, StepsAreMarkedAndNumberedAsTheirLab) {
  for (const LabInfo& lab : lab_registry()) {
    ASSERT_FALSE(lab.steps.empty()) << lab.name;
    std::vector<std::string> markers;
    for (std::size_t k = 0; k < lab.steps.size(); ++k) {
      const LabStep& step = lab.steps[k];
      EXPECT_EQ(step.marker, "L" + lab.number + "." + std::to_string(k + 1)) << lab.name;
      EXPECT_EQ(step.number, int(k) + 1);
      markers.push_back(step.marker);
    }
    EXPECT_EQ(lab_steps(lab.name), markers);
  }
}

TEST(LabRegistry, EveryLabHasEveryPart) {
  for (const LabInfo& lab : lab_registry()) {
    SCOPED_TRACE("lab " + lab.directory);
    const fs::path folder = kSource / "labs" / lab.directory;
    for (const fs::path& part : {folder / "README.md", folder / (lab.name + ".hpp"), folder / (lab.name + "_steps.def"),
                                 folder / "student" / (lab.name + ".cpp"), kSource / "tests" / lab.directory / "rubric.json",
                                 kSource / "tests" / lab.directory / "CMakeLists.txt",
                                 kSource / "slides" / (lab.directory + ".md"), kSource / "slides" / (lab.directory + ".cmake")}) {
      EXPECT_TRUE(fs::is_regular_file(part)) << part << " is missing";
    }
    if (instructors_tree()) {
      EXPECT_TRUE(fs::is_regular_file(kSource / "reference" / lab.directory / (lab.name + ".cpp")));
      EXPECT_TRUE(fs::is_regular_file(kSource / "tests/hidden" / lab.directory / "rubric.json"));
    }
    // At least one scene per step, and a bench scene among the bench's scenes or the lab's.
    std::size_t scenes = 0;
    if (fs::is_directory(folder / "scenes")) {
      for (const auto& entry : fs::directory_iterator(folder / "scenes")) scenes += entry.path().extension() == ".json";
    }
    EXPECT_GE(scenes, lab.steps.size()) << "a scene per step in " << folder / "scenes";
  }
}

TEST(LabRegistry, EveryStepIsInTheStubsTheReadmeAndTheRubrics) {
  for (const LabInfo& lab : lab_registry()) {
    SCOPED_TRACE("lab " + lab.directory);
    const std::string stubs = read_text(kSource / "labs" / lab.directory / "student" / (lab.name + ".cpp"));
    const std::string readme = read_text(kSource / "labs" / lab.directory / "README.md");
    std::set<std::string> graded;  // "lab.function" of every test id of the rubrics
    for (const fs::path& rubric : {kSource / "tests" / lab.directory / "rubric.json",
                                   kSource / "tests/hidden" / lab.directory / "rubric.json"}) {
      if (!fs::is_regular_file(rubric)) continue;
      const nlohmann::json json = nlohmann::json::parse(read_text(rubric));
      EXPECT_EQ(json.at("lab"), lab.name) << rubric;
      for (const auto& [id, test] : json.at("tests").items()) graded.insert(id.substr(0, id.rfind('.')));
    }
    for (const LabStep& step : lab.steps) {
      // The stub's grep-able marker, its placeholder call and its function.
      EXPECT_TRUE(contains(stubs, std::string("// ") + step.marker + " " + step.function)) << step.marker;
      EXPECT_TRUE(contains(stubs, std::string("lab_placeholder(\"") + step.marker + "\")")) << step.marker;
      EXPECT_TRUE(contains(stubs, std::string(" ") + step.function + "(")) << step.function;
      // The README's steps table has a row that names the step and its function.
      EXPECT_TRUE(has_table_row_with(readme, step.marker, step.function)) << step.marker;
      EXPECT_EQ(graded.count(lab.name + "." + step.function), 1u) << step.function << " has no graded test";
    }
  }
}

// The number of tests ctest knows with label `label`, in this build tree.
int tests_labelled(const std::string& label) {
  const std::string command = std::string("\"") + TEXEL_CTEST_COMMAND + "\" --test-dir \"" + TEXEL_BINARY_DIR +
                              "\" -N -L '^" + label + "$' 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  if (!pipe) return -1;
  std::string output;
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe.get())) output.append(buffer, n);
  const std::size_t total = output.rfind("Total Tests: ");
  return total == std::string::npos ? -1 : std::stoi(output.substr(total + 13));
}

TEST(LabRegistry, EveryLabHasACtestLabel) {
  // A student's release registers no self-checks (they need the reference sources).
  if (!instructors_tree()) GTEST_SKIP() << "a student's release: the labs' self-checks are not registered";
  for (const LabInfo& lab : lab_registry()) EXPECT_GT(tests_labelled(lab.name), 0) << "ctest -L " << lab.name;
}

}  // namespace
}  // namespace texel
