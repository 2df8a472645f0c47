// L01.3 wrap_index: the contract's wrap modes in 64 bits (detail::wrap_exact), the common wrong
// versions of each, and the unit test.
#include <algorithm>
#include <cstdlib>

#include "tests/01_uv_mapping/uv_mapping_grading.hpp"
#include "tests/01_uv_mapping/uv_mapping_grading_detail.hpp"

namespace texel::uv_mapping_grading {
namespace {

using namespace detail;
using grading::GradedTest;
using grading::Outputs;
using grading::TestSettings;

const char* const kStep = "L01.3 wrap_index";

const char* hint(Wrap mode) {
  switch (mode) {
    case Wrap::Repeat:
      return "repeat: i mod n, the remainder that is never negative. C++'s % keeps the sign of i (-1 % 4 is -1), "
             "so add n to a negative remainder.";
    case Wrap::MirroredRepeat:
      return "mirrored repeat: m = i mod 2n (never negative), then (n - 1) - mirror(m - n) with mirror(a) = a "
             "when a >= 0 and -1 - a otherwise. For n = 4 the indices -2 .. 9 give 1 0 0 1 2 3 3 2 1 0 0 1: each "
             "edge texel repeats once.";
    case Wrap::ClampToEdge: return "clamp to edge: clamp(i, 0, n - 1); the last texel is n - 1.";
    case Wrap::ClampToBorder:
      return "clamp to border: i itself when 0 <= i < n, and -1 (\"read the border color\") for every other i, "
             "including i = n.";
  }
  return "";
}

// The wrong answers students give, per mode (64-bit arithmetic, so none of them overflows here).
struct Wrong {
  const char* name;
  long long (*index)(long long i, long long n);
};

long long positive_mod(long long i, long long m) {
  const long long r = i % m;
  return r < 0 ? r + m : r;
}

const Wrong kRepeatWrongs[] = {
    {"repeat with % gives negative indices: in C++ -1 % n is -1, not n - 1; add n to a negative remainder",
     [](long long i, long long n) { return i % n; }},
    {"repeat mirrors negative indices: |i| mod n is not i mod n for i < 0 (i = -1 must give n - 1, not 1)",
     [](long long i, long long n) { return std::llabs(i) % n; }},
};

const Wrong kMirroredWrongs[] = {
    {"mirrored repeat off by one: mirror(a) is -1 - a for a < 0 (not -a), so that each edge texel appears twice "
     "in a row",
     [](long long i, long long n) {
       const long long a = positive_mod(i, 2 * n) - n;
       return (n - 1) - (a >= 0 ? a : -a);
     }},
    {"mirrored repeat off by one: the result is (n - 1) - mirror(m - n), not n - mirror(m - n)",
     [](long long i, long long n) {
       const long long a = positive_mod(i, 2 * n) - n;
       return n - (a >= 0 ? a : -1 - a);
     }},
    {"mirrored repeat off by one: the period is 2n with each edge texel repeated (... 1 0 0 1 ...), not 2n - 2 "
     "(... 1 0 1 ...)",
     [](long long i, long long n) {
       if (n == 1) return 0LL;
       const long long m = positive_mod(i, 2 * n - 2);
       return m < n ? m : 2 * n - 2 - m;
     }},
    {"mirrored repeat with % gives negative indices: take i mod 2n as the non-negative remainder first",
     [](long long i, long long n) {
       const long long a = i % (2 * n) - n;
       return (n - 1) - (a >= 0 ? a : -1 - a);
     }},
};

const Wrong kClampWrongs[] = {
    {"clamp to edge off by one: the last texel is n - 1, so clamp(i, 0, n - 1), not clamp(i, 0, n)",
     [](long long i, long long n) { return std::clamp(i, 0LL, n); }},
    {"clamp to edge reads the border: clamp to edge never leaves the level (only clamp to border returns -1)",
     [](long long i, long long n) { return (i >= 0 && i < n) ? i : -1LL; }},
};

const Wrong kBorderWrongs[] = {
    {"clamp to border reads the edge texel: an index outside [0, n) must give -1 (the border color), not be "
     "clamped to the edge",
     [](long long i, long long n) { return std::clamp(i, 0LL, n - 1); }},
    {"clamp to border off by one: i = n is already outside the level (valid indices are 0 .. n - 1)",
     [](long long i, long long n) { return (i >= 0 && i <= n) ? i : -1LL; }},
    {"clamp to border off by one: i = 0 is inside the level (valid indices are 0 .. n - 1)",
     [](long long i, long long n) { return (i > 0 && i < n) ? i : -1LL; }},
};

std::vector<const Wrong*> wrongs_for(Wrap mode) {
  std::vector<const Wrong*> list;
  auto add = [&](const auto& array) {
    for (const Wrong& w : array) list.push_back(&w);
  };
  switch (mode) {
    case Wrap::Repeat: add(kRepeatWrongs); break;
    case Wrap::MirroredRepeat: add(kMirroredWrongs); break;
    case Wrap::ClampToEdge: add(kClampWrongs); break;
    case Wrap::ClampToBorder: add(kBorderWrongs); break;
  }
  return list;
}

// Names the mistake of each mode whose results are all explained by one wrong version (or by
// another mode's rule: the modes mixed up).
std::string recognize(const std::vector<WrapCase>& cases, const std::vector<double>& student) {
  std::vector<std::string> names;
  for (const Wrap mode : {Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::ClampToBorder}) {
    bool any = false, failed = false;
    for (std::size_t k = 0; k < cases.size(); ++k) {
      if (cases[k].mode != mode) continue;
      any = true;
      failed = failed || student[k] != double(wrap_exact(cases[k].index, cases[k].size, mode));
    }
    if (!any || !failed) continue;
    auto explained_by = [&](auto index_of) {
      for (std::size_t k = 0; k < cases.size(); ++k) {
        if (cases[k].mode == mode && student[k] != double(index_of(cases[k].index, cases[k].size))) return false;
      }
      return true;
    };
    std::string found;
    for (const Wrong* wrong : wrongs_for(mode)) {
      if (explained_by(wrong->index)) {
        found = wrong->name;
        break;
      }
    }
    if (found.empty()) {
      for (const Wrap other : {Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::ClampToBorder}) {
        if (other != mode && explained_by([other](long long i, long long n) { return wrap_exact(i, n, other); })) {
          found = std::string("wrap modes mixed up: your ") + wrap_name(mode) + " gives the results of " +
                  wrap_name(other) + " (check which case of the switch handles which Wrap value)";
          break;
        }
      }
    }
    if (!found.empty()) names.push_back(found);
  }
  std::string joined;
  for (const std::string& name : names) joined += (joined.empty() ? "" : "; also ") + name;
  return joined;
}

}  // namespace

grading::GradedTest wrap_index_test(std::string id, std::string title, WrapCases cases) {
  GradedTest test;
  test.id = id;
  test.lab = "uv_mapping";
  test.step = "L01.3";
  test.title = std::move(title);
  test.produce = [id, cases](LabImpl impl, const TestSettings& settings) {
    const uv_mapping::Functions& lab = uv_mapping::functions(impl);
    Outputs outputs;
    std::vector<double>& results = outputs.numbers["index"];
    for (const WrapCase& c : cases(mix_seed(settings.seed, id))) results.push_back(lab.wrap_index(c.index, c.size, c.mode));
    return outputs;
  };
  test.judge = [id, cases](const Outputs& student, const Outputs& reference, const TestSettings& settings) {
    const std::vector<WrapCase> inputs = cases(mix_seed(settings.seed, id));
    std::string problem;
    const std::vector<double>* ref = find_numbers(reference, "index", inputs.size(), problem);
    if (!ref) return unreadable_verdict(kStep, "reference", problem);
    const std::vector<double>* mine = find_numbers(student, "index", inputs.size(), problem);
    if (!mine) return unreadable_verdict(kStep, "student", problem);
    const double tol = settings.tolerance("index", 0.0);  // indices are exact
    std::vector<Row> rows;
    std::size_t failures = 0;
    std::vector<Wrap> failed_modes;
    for (std::size_t k = 0; k < inputs.size(); ++k) {
      if (std::abs((*mine)[k] - (*ref)[k]) <= tol) continue;
      ++failures;
      if (std::find(failed_modes.begin(), failed_modes.end(), inputs[k].mode) == failed_modes.end())
        failed_modes.push_back(inputs[k].mode);
      if (rows.size() < kRowsShown) {
        rows.push_back({"wrap_index(" + std::to_string(inputs[k].index) + ", " + std::to_string(inputs[k].size) +
                            ", " + wrap_name(inputs[k].mode) + ")",
                        number((*ref)[k]), number((*mine)[k])});
      }
    }
    if (failures == 0) return passed_verdict(std::to_string(inputs.size()) + " indices agree.");
    std::string hints;
    for (const Wrap mode : failed_modes) {
      if (!hints.empty()) hints += " ";
      hints += hint(mode);
    }
    hints += " See L01.3 in labs/01_uv_mapping/uv_mapping_steps.def.";
    return failed_verdict(failure_message(kStep,
                                          std::to_string(failures) + " of " + std::to_string(inputs.size()) +
                                              " wrapped indices differ from the contract's.",
                                          rows, failures, "none: indices must be exact.", hints),
                          recognize(inputs, *mine));
  };
  return test;
}

}  // namespace texel::uv_mapping_grading
