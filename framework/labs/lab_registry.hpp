#pragma once
// Every lab the build has, in lecture order. The list is made by the build from the folders
// labs/NN_name/ (CMakeLists.txt, "The labs"): adding a lab's folder registers it, and
// `--lab`, `--stats`, `texel bench`, texel-view, the grader and the release all read it here.
#include <string>
#include <vector>

#include "framework/labs/lab_table.hpp"

namespace texel {

struct LabInfo {
  std::string name;       // "uv_mapping": its namespace, its `--lab` name and its ctest label
  std::string number;     // "01"
  std::string directory;  // "01_uv_mapping": labs/, reference/, tests/ and tests/hidden/ use it
  std::vector<LabStep> steps;
};

const std::vector<LabInfo>& lab_registry();

// The lab called `name`, or nullptr.
const LabInfo* find_lab(const std::string& name);

}  // namespace texel
