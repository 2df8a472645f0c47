#include "grading/runner.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "grading/outputs_io.hpp"
#include "grading/run_local.hpp"

namespace texel::grading {

std::string request_json(const RunnerRequest& request) {
  nlohmann::json document;
  document["test"] = request.test_id;
  document["seed"] = request.settings.seed;
  document["points"] = request.settings.points;
  document["visibility"] = request.settings.visibility;
  document["tolerances"] = nlohmann::json::object();
  for (const auto& [name, value] : request.settings.tolerances) document["tolerances"][name] = value;
  return document.dump();
}

void write_request_file(const std::string& path, const RunnerRequest& request) {
  std::ofstream out(path, std::ios::trunc);
  out << request_json(request);
  out.close();
  if (!out) throw std::runtime_error("cannot write the runner request " + path);
}

int run_runner(const std::string& request_path, const std::string& output_path) {
  RunnerRequest request;
  try {
    std::ifstream in(request_path);
    std::stringstream text;
    text << in.rdbuf();
    const nlohmann::json document = nlohmann::json::parse(text.str());
    request.test_id = document.at("test").get<std::string>();
    request.settings.seed = document.at("seed").get<std::uint64_t>();
    request.settings.points = document.at("points").get<double>();
    request.settings.visibility = document.at("visibility").get<std::string>();
    for (const auto& [name, value] : document.at("tolerances").items()) {
      request.settings.tolerances[name] = value.get<double>();
    }
  } catch (const std::exception& error) {
    std::cerr << "runner: bad request " << request_path << ": " << error.what() << "\n";
    return kRunnerBadRequest;
  }
  const GradedTest* test = find_test(request.test_id);
  if (test == nullptr) {
    std::cerr << "runner: no graded test " << request.test_id << "\n";
    return kRunnerUnknownTest;
  }

  RunnerReport report;
  try {
    report.outputs = produce_with_placeholders(*test, request.settings, LabImpl::Student);
  } catch (const std::exception& error) {
    report = RunnerReport{};
    report.threw = true;
    report.exception_message = error.what();
  } catch (...) {
    report = RunnerReport{};
    report.threw = true;
    report.exception_message = "an exception that is not a std::exception";
  }
  std::cout.flush();
  if (!write_report_file(output_path, report)) {
    std::cerr << "runner: cannot write " << output_path << "\n";
    return kRunnerCannotWrite;
  }
  return kRunnerWroteReport;
}

void report_started(int fd) {
  if (fd < 0) return;
  const char byte = 'S';
  while (::write(fd, &byte, 1) < 0 && errno == EINTR) {
  }
  ::close(fd);
}

int runner_main(int argc, char** argv) {
  std::string request_path;
  std::string output_path;
  int started_fd = -1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    if (key == "--request") {
      request_path = argv[i + 1];
    } else if (key == "--out") {
      output_path = argv[i + 1];
    } else if (key == "--started-fd") {
      started_fd = std::atoi(argv[i + 1]);
    }
  }
  report_started(started_fd);
  if (request_path.empty() || output_path.empty()) {
    std::cerr << "usage: " << (argc > 0 ? argv[0] : "runner") << " --request FILE --out FILE\n";
    return kRunnerBadRequest;
  }
  const int code = run_runner(request_path, output_path);
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(code);
}

}  // namespace texel::grading
