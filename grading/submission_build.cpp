#include "grading/submission_build.hpp"

#include <cxxabi.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <thread>

#include "grading/report_text.hpp"
#include "grading/sha256.hpp"
#include "grading/symbol_check.hpp"

namespace texel::grading {

namespace fs = std::filesystem;

namespace {

bool has_source_extension(const fs::path& path) {
  const std::string extension = path.extension().string();
  return extension == ".cpp" || extension == ".cc" || extension == ".hpp" || extension == ".h" || extension == ".inl" ||
         extension == ".def";
}

bool is_translation_unit(const fs::path& path) {
  const std::string extension = path.extension().string();
  return extension == ".cpp" || extension == ".cc";
}

bool safe_relative_name(const std::string& name) {
  if (name.empty() || name.size() > 200) return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '-' || c == '.' || c == '/';
    if (!ok) return false;
  }
  return name.find("..") == std::string::npos && name.front() != '/' && name.front() != '-';
}

// The student files of the pristine tree, relative to it (labs/NN_name/student/...).
std::vector<std::string> pristine_student_files(const RunnerKit& kit) {
  std::vector<std::string> files;
  for (const KitLab& lab : kit.labs) {
    const fs::path folder = fs::path(kit.source_dir) / "labs" / lab.directory / "student";
    std::error_code error;
    for (fs::recursive_directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
      if (it->is_regular_file() && has_source_extension(it->path())) {
        files.push_back(fs::relative(it->path(), kit.source_dir).generic_string());
      }
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Looks for DIR/labs, or the same one or two levels down.
std::string find_tree_root(const fs::path& dir, const RunnerKit& kit) {
  auto has_lab_folder = [&](const fs::path& root) {
    for (const KitLab& lab : kit.labs) {
      std::error_code error;
      const fs::path student = root / "labs" / lab.directory / "student";
      if (fs::is_directory(fs::symlink_status(root / "labs", error)) &&
          fs::is_directory(fs::symlink_status(student, error))) {
        return true;
      }
    }
    return false;
  };
  if (has_lab_folder(dir)) return dir.string();
  std::error_code error;
  for (fs::recursive_directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
    if (it.depth() >= 2) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_symlink()) continue;
    if (it->is_directory() && it->path().filename() != "labs" && has_lab_folder(it->path())) return it->path().string();
  }
  return {};
}

std::string read_file_bytes(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot read " + path);
  std::string bytes;
  char buffer[65536];
  for (;;) {
    const ssize_t got = ::read(fd, buffer, sizeof(buffer));
    if (got <= 0) break;
    bytes.append(buffer, std::size_t(got));
  }
  ::close(fd);
  return bytes;
}

void write_file_bytes(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

// Everything under `root` readable (and folders enterable) by the sandbox's user.
void make_world_readable(const fs::path& root) {
  std::error_code error;
  fs::permissions(root, fs::perms(0755), error);
  for (fs::recursive_directory_iterator it(root, error), end; !error && it != end; it.increment(error)) {
    if (it->is_symlink()) continue;
    fs::permissions(it->path(), it->is_directory() ? fs::perms(0755) : fs::perms(0644), error);
  }
}

std::string demangle(const std::string& symbol) {
  int status = 0;
  char* text = abi::__cxa_demangle(symbol.c_str(), nullptr, nullptr, &status);
  if (status != 0 || text == nullptr) return symbol;
  std::string out = text;
  std::free(text);
  return out;
}

std::string fenced(const std::string& text) { return "```\n" + printable_log(text, 12000) + "\n```"; }

std::string find_tool(const std::string& compiler, const std::string& name) {
  const fs::path beside = fs::path(compiler).parent_path() / name;
  if (::access(beside.c_str(), X_OK) == 0) return beside.string();
  for (const char* folder : {"/usr/bin/", "/bin/", "/usr/local/bin/"}) {
    const std::string path = std::string(folder) + name;
    if (::access(path.c_str(), X_OK) == 0) return path;
  }
  return name;
}

std::map<std::string, std::string> build_environment() {
  return {{"PATH", "/usr/bin:/bin"}, {"LANG", "C"}, {"LC_ALL", "C"}, {"TMPDIR", "/tmp"}, {"HOME", "/tmp"}};
}

bool is_build_folder(const fs::path& folder) {
  const std::string name = folder.filename().string();
  std::error_code error;
  const bool build_name = name == "build" || name.rfind("build-", 0) == 0 || name.rfind("build_", 0) == 0 ||
                          name.rfind("cmake-build-", 0) == 0 || name == "CMakeFiles";
  return name.empty() || name.front() == '.' || build_name || fs::exists(folder / "CMakeCache.txt", error);
}

// The inputs of a cached runner, written as records that cannot be misread: every field is its
// length (8 bytes, little endian) and then its bytes, so no content, however crafted (NUL bytes
// included), reads as a field boundary; file contents enter as their SHA-256.
struct CacheManifest {
  std::string bytes;
  void field(std::string_view value) {
    std::uint64_t length = value.size();
    for (int k = 0; k < 8; ++k) bytes += char((length >> (8 * k)) & 0xFF);
    bytes.append(value);
  }
  void number(std::uint64_t value) { field(std::to_string(value)); }
};

void add_file_stamp(CacheManifest& manifest, const std::string& path) {
  manifest.field(path);
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    manifest.field("missing");
    return;
  }
  manifest.number(std::uint64_t(info.st_size));
  manifest.number(std::uint64_t(info.st_mtim.tv_sec));
  manifest.number(std::uint64_t(info.st_mtim.tv_nsec));
}

// Notes beyond the first few are only counted: 50,000 ignored files must not make a report of megabytes.
constexpr std::size_t kNotesListed = 30;
void add_note(SubmissionContents& contents, std::string note) {
  if (contents.notes.size() < kNotesListed) {
    contents.notes.push_back(std::move(note));
  } else {
    ++contents.notes_left_out;
  }
}

void copy_executable(const fs::path& from, const fs::path& to) {
  fs::create_directories(to.parent_path());
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
  fs::permissions(to, fs::perms(0755));
}

}  // namespace

const std::vector<std::string>& student_sanitizer_compile_flags() {
  static const std::vector<std::string> flags{"-fsanitize=float-cast-overflow,signed-integer-overflow,shift,bounds",
                                              "-fno-sanitize-recover=float-cast-overflow,signed-integer-overflow,shift,bounds"};
  return flags;
}

const std::vector<std::string>& student_sanitizer_link_flags() {
  static const std::vector<std::string> flags{"-fsanitize=float-cast-overflow,signed-integer-overflow,shift,bounds"};
  return flags;
}

std::size_t copy_pristine_tree(const std::string& source_dir, const std::vector<std::string>& folders,
                               const std::string& destination) {
  std::size_t copied = 0;
  for (const std::string& folder : folders) {
    const fs::path root = fs::path(source_dir) / folder;
    std::error_code error;
    if (!fs::is_directory(fs::symlink_status(root, error))) {
      throw std::runtime_error("the pristine tree needs the folder " + root.string() + ", which is missing");
    }
    // Walked by hand, so a build folder is never entered and one odd entry stops nothing.
    std::vector<fs::path> pending{root};
    while (!pending.empty()) {
      const fs::path current = pending.back();
      pending.pop_back();
      fs::directory_iterator it(current, error);
      if (error) throw std::runtime_error("cannot list " + current.string() + ": " + error.message());
      for (const fs::directory_iterator end; it != end; it.increment(error)) {
        if (error) throw std::runtime_error("cannot list " + current.string() + ": " + error.message());
        const fs::path path = it->path();
        const fs::file_status status = it->symlink_status(error);
        if (error) continue;  // vanished since it was listed
        if (fs::is_directory(status)) {
          if (!is_build_folder(path)) pending.push_back(path);
          continue;
        }
        if (!fs::is_regular_file(status) || !has_source_extension(path)) continue;
        const fs::path target = fs::path(destination) / fs::relative(path, source_dir);
        fs::create_directories(target.parent_path());
        std::error_code copy_error;
        fs::copy_file(path, target, fs::copy_options::overwrite_existing, copy_error);
        if (copy_error) {
          std::error_code gone;
          if (!fs::exists(fs::symlink_status(path, gone))) continue;  // removed while we copied
          throw std::runtime_error("cannot copy " + path.string() + " into the pristine tree: " + copy_error.message());
        }
        ++copied;
      }
    }
  }
  return copied;
}

RunnerCacheInputs runner_cache_inputs(const RunnerKit& kit, const KitLab& lab, const std::string& tree) {
  CacheManifest manifest;
  manifest.field("texel runner cache 3");
  manifest.field(lab.name);
  manifest.field(sha256_hex(read_file_bytes(kit.path)));
  manifest.field(kit.compiler);
  add_file_stamp(manifest, kit.compiler);
  manifest.number(kit.compile_flags.size());
  for (const std::string& flag : kit.compile_flags) manifest.field(flag);
  manifest.number(kit.link_flags.size());
  for (const std::string& flag : kit.link_flags) manifest.field(flag);
  for (const auto* flags : {&student_sanitizer_compile_flags(), &student_sanitizer_link_flags()}) {
    manifest.number(flags->size());
    for (const std::string& flag : *flags) manifest.field(flag);
  }
  manifest.number(lab.objects.size());
  for (const std::string& object : lab.objects) add_file_stamp(manifest, object);
  manifest.number(lab.hidden_objects.size());
  for (const std::string& object : lab.hidden_objects) add_file_stamp(manifest, object);
  manifest.number(lab.libraries.size());
  for (const std::string& library : lab.libraries) add_file_stamp(manifest, library);
  manifest.number(lab.callable.size());
  for (const std::string& file : lab.callable) manifest.field(file);
  std::vector<std::string> files;
  std::error_code error;
  for (fs::recursive_directory_iterator it(tree, error), end; !error && it != end; it.increment(error)) {
    if (it->is_regular_file() && !it->is_symlink()) files.push_back(fs::relative(it->path(), tree).generic_string());
  }
  if (error) throw std::runtime_error("cannot list " + tree + ": " + error.message());
  std::sort(files.begin(), files.end());
  manifest.number(files.size());
  for (const std::string& file : files) {
    manifest.field(file);
    manifest.field(sha256_hex(read_file_bytes((fs::path(tree) / file).string())));
  }
  return {manifest.bytes, lab.name + "-" + sha256_hex(manifest.bytes)};
}

std::string runner_cache_key(const RunnerKit& kit, const KitLab& lab, const std::string& tree) {
  return runner_cache_inputs(kit, lab, tree).key;
}

BuildLimits::BuildLimits() {
  compile.cpu_seconds = 120.0;
  compile.wall_seconds = 240.0;
  compile.memory_bytes = 4ull << 30;
  compile.file_bytes = 64ull << 20;  // an object; the whole build's files: whole.output_bytes
  compile.scratch_bytes = 256ull << 20;
  compile.log_bytes = 32 * 1024;
  link = compile;
  link.cpu_seconds = 60.0;
  link.wall_seconds = 120.0;
}

const LabBuild* SubmissionBuild::find(const std::string& lab) const {
  for (const LabBuild& build : labs) {
    if (build.lab == lab) return &build;
  }
  return nullptr;
}

SubmissionContents find_submission_files(const std::string& submission_dir, const RunnerKit& kit,
                                         const SubmissionLimits& limits) {
  SubmissionContents contents;
  const std::vector<std::string> expected = pristine_student_files(kit);
  std::set<std::string> taken;
  auto consider = [&](const fs::directory_entry& entry, const std::string& relative, const std::string& shown) {
    std::error_code error;
    const fs::file_status status = fs::symlink_status(entry.path(), error);
    if (fs::is_symlink(status)) {
      add_note(contents, code_span(shown) + ": a symbolic link, ignored");
      return;
    }
    if (!fs::is_regular_file(status)) return;
    if (!has_source_extension(entry.path())) {
      add_note(contents, code_span(shown) + ": not a C++ source or header, ignored");
      return;
    }
    if (!safe_relative_name(relative)) {
      add_note(contents, code_span(shown) + ": unusual characters in the name, ignored");
      return;
    }
    const std::uintmax_t size = fs::file_size(entry.path(), error);
    if (error || size > limits.max_file_bytes) {
      add_note(contents, code_span(shown) + ": larger than " + std::to_string(limits.max_file_bytes) + " bytes, ignored");
      return;
    }
    if (contents.files.size() >= limits.max_files) {
      add_note(contents, code_span(shown) + ": more than " + std::to_string(limits.max_files) + " files, ignored");
      return;
    }
    if (!taken.insert(relative).second) return;
    contents.files.push_back({relative, entry.path().string()});
  };

  const std::string root = find_tree_root(submission_dir, kit);
  if (!root.empty()) {
    for (const KitLab& lab : kit.labs) {
      const fs::path folder = fs::path(root) / "labs" / lab.directory / "student";
      std::error_code error;
      if (!fs::is_directory(fs::symlink_status(folder, error))) continue;
      for (fs::recursive_directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
        if (it->is_directory() && !it->is_symlink()) continue;
        const std::string relative = fs::relative(it->path(), root).generic_string();
        consider(*it, relative, fs::relative(it->path(), submission_dir).generic_string());
      }
    }
  } else {
    // Bare files: match them by name with the tree's student files.
    std::map<std::string, std::vector<std::string>> by_name;
    for (const std::string& file : expected) by_name[fs::path(file).filename().string()].push_back(file);
    std::error_code error;
    for (fs::recursive_directory_iterator it(submission_dir, error), end; !error && it != end; it.increment(error)) {
      if (it.depth() >= 2) it.disable_recursion_pending();
      if (it->is_directory()) continue;
      const std::string name = it->path().filename().string();
      const auto match = by_name.find(name);
      const std::string shown = fs::relative(it->path(), submission_dir).generic_string();
      if (match == by_name.end()) {
        if (has_source_extension(it->path())) add_note(contents, code_span(shown) + ": not a student file of any lab, ignored");
        continue;
      }
      if (match->second.size() != 1) {
        add_note(contents, code_span(shown) + ": the name fits several labs; submit the labs/ folders instead");
        continue;
      }
      consider(*it, match->second.front(), shown);
    }
  }
  for (const std::string& file : expected) {
    if (is_translation_unit(file) && !taken.count(file)) contents.missing.push_back(file);
  }
  std::sort(contents.files.begin(), contents.files.end(),
            [](const SubmissionFile& a, const SubmissionFile& b) { return a.relative < b.relative; });
  return contents;
}

namespace {

bool is_callable(const KitLab& lab, const std::string& file) {
  return std::find(lab.callable.begin(), lab.callable.end(), file) != lab.callable.end();
}

// Whether the lab's hidden tests have a runner of their own (the kit's instructors' tree has
// hidden tests; a kit without them links the same objects for both).
bool has_hidden_runner(const KitLab& lab) { return !lab.hidden_objects.empty() && lab.hidden_objects != lab.objects; }

}  // namespace

SubmissionBuild build_submission(const RunnerKit& kit, const SubmissionContents& contents, const std::string& workspace,
                                 const std::vector<Sandbox>& sandboxes, const BuildLimits& limits,
                                 const std::vector<std::string>& labs, const std::string& cache_dir) {
  if (sandboxes.empty()) throw std::invalid_argument("build_submission: no sandbox");
  const Sandbox& sandbox = sandboxes.front();
  const std::string nm = find_tool(kit.compiler, "nm");
  // nm's listing of the files a job names; throws std::runtime_error when nm fails.
  auto run_nm = [&](SandboxJob job) {
    job.working_directory = "/";
    job.environment = build_environment();
    SandboxLimits nm_limits = limits.link;
    nm_limits.log_bytes = 256u << 20;
    const SandboxResult result = sandbox.run(job, nm_limits);
    if (!result.succeeded() || result.log_bytes_total > result.log.size()) {
      throw std::runtime_error("nm " + result.describe(nm_limits) + (result.log.empty() ? "" : ": " + result.log.substr(0, 300)));
    }
    return result.log;
  };
  // Everything the lab's runners are linked from (the hidden one's objects include the
  // visible one's), in two parts: what a submission may call, and the rest.
  std::map<std::string, KitSymbols> kit_symbols;
  auto kit_symbols_of = [&](const KitLab& lab) -> const KitSymbols& {
    auto it = kit_symbols.find(lab.name);
    if (it != kit_symbols.end()) return it->second;
    std::set<std::string> files(lab.objects.begin(), lab.objects.end());
    files.insert(lab.hidden_objects.begin(), lab.hidden_objects.end());
    files.insert(lab.callable.begin(), lab.callable.end());
    KitSymbols symbols;
    for (const bool callable : {true, false}) {
      SandboxJob job{{nm, "-P"}, {{kit.binary_dir, false}}, {}, {}, {}, {}};
      for (const std::string& file : files) {
        if (is_callable(lab, file) == callable) job.argv.push_back(file);
      }
      if (job.argv.size() > 2) symbols.add(parse_nm(run_nm(job)), callable);
    }
    return kit_symbols.emplace(lab.name, std::move(symbols)).first->second;
  };
  const auto start = std::chrono::steady_clock::now();
  SubmissionBuild build;
  const fs::path work(workspace);
  const fs::path tree = work / "src";

  // The pristine student-visible tree, then the submission's files over it.
  fs::create_directories(tree);
  copy_pristine_tree(kit.source_dir, kit.visible_folders, tree.string());
  for (const SubmissionFile& file : contents.files) write_file_bytes(tree / file.relative, read_file_bytes(file.source));
  make_world_readable(work);

  std::ostringstream summary;
  if (!contents.files.empty()) {
    summary << "Files taken from the submission:";
    for (const SubmissionFile& file : contents.files) summary << " " << code_span(file.relative);
    summary << "\n\n";
  } else {
    summary << "**No student files were found in the submission** (expected `labs/NN_name/student/...`).\n\n";
  }
  if (!contents.missing.empty()) {
    summary << "Missing (the lab's tests are not run):";
    for (const std::string& file : contents.missing) summary << " " << code_span(file);
    summary << "\n\n";
  }
  for (const std::string& note : contents.notes) summary << "- " << note << "\n";
  if (contents.notes_left_out > 0) summary << "- and " << contents.notes_left_out << " more files ignored (not listed)\n";

  struct CompileTask {
    std::string lab;
    std::string source;
    std::string object;
    SandboxResult result;
    bool over_budget = false;  // not run, or stopped, because the whole build's budget ran out
  };
  BuildBudget budget(limits.whole);
  std::size_t units = 0;
  std::vector<CompileTask> tasks;
  for (const KitLab& lab : kit.labs) {
    if (!labs.empty() && std::find(labs.begin(), labs.end(), lab.name) == labs.end()) continue;
    LabBuild entry;
    entry.lab = lab.name;
    const std::string prefix = "labs/" + lab.directory + "/student/";
    for (const SubmissionFile& file : contents.files) entry.submitted = entry.submitted || file.relative.rfind(prefix, 0) == 0;
    bool main_missing = false;
    for (const std::string& file : contents.missing) main_missing = main_missing || file.rfind(prefix, 0) == 0;
    if (!entry.submitted || main_missing) {
      entry.why = "the submission has no `" + prefix + "` file" +
                  (main_missing ? std::string(" it needs (") + "see the missing files above)" : std::string()) +
                  ", so this lab was not built";
      build.labs.push_back(entry);
      continue;
    }
    if (!cache_dir.empty()) {
      const RunnerCacheInputs inputs = runner_cache_inputs(kit, lab, tree.string());
      const fs::path cached = fs::path(cache_dir) / inputs.key;
      std::error_code error;
      // A hit only when the stored inputs are these, byte for byte (not the key alone).
      const bool stored = fs::is_regular_file(fs::symlink_status(cached / "runner", error)) &&
                          (!has_hidden_runner(lab) || fs::is_regular_file(fs::symlink_status(cached / "hidden-runner", error))) &&
                          fs::is_regular_file(fs::symlink_status(cached / "inputs", error));
      if (stored && read_file_bytes((cached / "inputs").string()) == inputs.manifest) {
        const fs::path runner = work / "bin" / lab.name / "runner";
        copy_executable(cached / "runner", runner);
        entry.hidden_runner = runner.string();
        if (has_hidden_runner(lab)) {
          entry.hidden_runner = (runner.parent_path() / "hidden-runner").string();
          copy_executable(cached / "hidden-runner", entry.hidden_runner);
        }
        fs::permissions(runner.parent_path(), fs::perms(0755));
        entry.built = true;
        entry.from_cache = true;
        entry.runner = runner.string();
        const std::string messages = read_file_bytes((cached / "messages.md").string());
        if (!messages.empty()) summary << "\n**" << entry.lab << "**: " << messages;
        build.labs.push_back(entry);
        continue;
      }
    }
    const fs::path objects = work / "obj" / lab.name;
    fs::create_directories(objects);
    fs::permissions(objects, fs::perms(0755));
    std::error_code error;
    int index = 0;
    std::vector<std::string> sources;
    for (fs::recursive_directory_iterator it(tree / prefix, error), end; !error && it != end; it.increment(error)) {
      if (it->is_regular_file() && is_translation_unit(it->path())) sources.push_back(it->path().string());
    }
    std::sort(sources.begin(), sources.end());
    if (units + sources.size() > limits.max_translation_units) {
      entry.why = "the submission has more than " + std::to_string(limits.max_translation_units) +
                  " translation units (`.cpp` files) in all, so this lab's " + std::to_string(sources.size()) +
                  " were not compiled";
      build.labs.push_back(entry);
      continue;
    }
    units += sources.size();
    for (const std::string& source : sources) {
      const fs::path folder = objects / std::to_string(index++);
      fs::create_directories(folder);
      fs::permissions(folder, fs::perms(0755));
      tasks.push_back({lab.name, source, (folder / "unit.o").string(), {}});
    }
    build.labs.push_back(entry);
  }

  // Compile, `jobs` at a time. The compiler sees the system and the pristine tree, nothing else.
  std::atomic<std::size_t> next{0};
  auto compile_worker = [&](const Sandbox& sandbox) {
    for (std::size_t k = next++; k < tasks.size(); k = next++) {
      CompileTask& task = tasks[k];
      sandbox.hand_over(fs::path(task.object).parent_path().string());
      SandboxJob job;
      job.argv.push_back(kit.compiler);
      for (const std::string& flag : kit.compile_flags) {
        if (flag != "-Werror") job.argv.push_back(flag);
      }
      const auto& sanitizers = student_sanitizer_compile_flags();
      job.argv.insert(job.argv.end(), sanitizers.begin(), sanitizers.end());
      // From inside the tree, with paths relative to it: the compiler's messages and the
      // sanitizer's reports then name `labs/NN_name/student/FILE`, not the workspace.
      job.argv.insert(job.argv.end(), {"-fdiagnostics-color=never", "-fmax-errors=20", "-I.", "-c",
                                       fs::relative(task.source, tree).generic_string(), "-o", task.object});
      job.mounts = {{tree.string(), false}, {fs::path(task.object).parent_path().string(), true}};
      job.working_directory = tree.string();
      job.environment = build_environment();
      SandboxLimits run_limits = limits.compile;
      if (!budget.limits_for_run(run_limits)) {
        task.over_budget = true;
        continue;
      }
      task.result = sandbox.run(job, run_limits);
      budget.spend(task.result.cpu_seconds, task.object);
      task.over_budget = !task.result.succeeded() && budget.exhausted();
    }
  };
  std::vector<std::thread> workers;
  for (std::size_t k = 0; k < std::min(sandboxes.size(), tasks.size()); ++k) {
    workers.emplace_back(compile_worker, std::cref(sandboxes[k]));
  }
  for (std::thread& worker : workers) worker.join();

  for (LabBuild& entry : build.labs) {
    if (!entry.submitted || !entry.why.empty()) continue;
    const KitLab& lab = *kit.find_lab(entry.lab);
    std::vector<std::string> objects;
    std::string messages;
    bool compiled = true;
    bool over_budget = false;
    for (const CompileTask& task : tasks) over_budget = over_budget || (task.lab == entry.lab && task.over_budget);
    if (over_budget) {
      entry.why = "this lab was not built: its files were not all compiled within the budget of the whole build (" +
                  budget.what_ran_out() + ").";
      continue;
    }
    for (const CompileTask& task : tasks) {
      if (task.lab != entry.lab) continue;
      const std::string shown = "`" + fs::relative(task.source, tree).generic_string() + "`";
      if (!task.result.succeeded()) {
        compiled = false;
        messages += "Compiling " + shown + " failed (the compiler " + task.result.describe(limits.compile) + "):\n\n" +
                    fenced(task.result.log) + "\n\n";
      } else {
        if (!task.result.log.empty()) messages += "Warnings for " + shown + ":\n\n" + fenced(task.result.log) + "\n\n";
        objects.push_back(task.object);
      }
    }
    if (!compiled) {
      entry.why = "your code for this lab does not compile.\n\n" + messages;
      continue;
    }

    // What the code uses and defines, against what the runner is linked from: refused here, with
    // the names, rather than linked (symbol_check.hpp).
    std::string refused;
    try {
      const KitSymbols& kit_symbols = kit_symbols_of(lab);
      SandboxJob job;
      job.argv = {nm, "-P"};
      job.argv.insert(job.argv.end(), objects.begin(), objects.end());
      job.mounts = {{(work / "obj" / entry.lab).string(), false}};
      const std::vector<NmSymbol> symbols = parse_nm(run_nm(job));
      std::set<std::string> listed;
      for (const SymbolProblem& problem : check_submission_symbols(symbols, kit_symbols, lab.name)) {
        if (listed.size() >= 40) {
          refused += "- (and more)\n";
          break;
        }
        if (!listed.insert(problem.symbol).second) continue;
        refused += "- " + std::string(problem.defines ? "defines " : "uses ") + code_span(demangle(problem.symbol), 300) +
                   (problem.defines ? ", which the framework, the grader or a system library already defines" : "") + "\n";
      }
    } catch (const std::runtime_error& error) {
      refused += "- cannot list the symbols of the compiled files: " + code_span(error.what(), 500) + "\n";
    }
    if (!refused.empty()) {
      entry.why = "your code for this lab uses or defines functions that a submission may not while it is graded (the "
                  "lab's reference implementation, the graded tests, the grader's or the framework's own code), so it "
                  "was not linked:\n\n" +
                  refused;
      continue;
    }

    const fs::path bin = work / "bin" / entry.lab;
    fs::create_directories(bin);
    fs::permissions(bin, fs::perms(0755));
    sandbox.hand_over(bin.string());
    // The framework's archives whole and before the submission's objects, so every inline copy the
    // kit has comes first and is the one kept; the system libraries after.
    auto link = [&](const std::vector<std::string>& kit_objects, const std::string& output) {
      SandboxJob job;
      job.argv.push_back(kit.compiler);
      job.argv.insert(job.argv.end(), kit.link_flags.begin(), kit.link_flags.end());
      job.argv.insert(job.argv.end(), student_sanitizer_link_flags().begin(), student_sanitizer_link_flags().end());
      job.argv.insert(job.argv.end(), kit_objects.begin(), kit_objects.end());
      job.argv.push_back("-Wl,--whole-archive");
      for (const std::string& library : lab.libraries) {
        if (is_callable(lab, library)) job.argv.push_back(library);
      }
      job.argv.push_back("-Wl,--no-whole-archive");
      job.argv.insert(job.argv.end(), objects.begin(), objects.end());
      for (const std::string& library : lab.libraries) {
        if (!is_callable(lab, library)) job.argv.push_back(library);
      }
      job.argv.insert(job.argv.end(), {"-s", "-o", output});
      job.mounts = {{kit.binary_dir, false}, {(work / "obj" / entry.lab).string(), false}, {bin.string(), true}};
      job.working_directory = bin.string();
      job.environment = build_environment();
      SandboxLimits run_limits = limits.link;
      SandboxResult result;
      if (!budget.limits_for_run(run_limits)) {
        result.launch_error = "the budget of the whole build ran out";
        return result;
      }
      result = sandbox.run(job, run_limits);
      budget.spend(result.cpu_seconds, output);
      return result;
    };
    const std::string runner = (bin / "runner").string();
    SandboxResult result = link(lab.objects, runner);
    std::string hidden_runner;
    if (result.succeeded() && has_hidden_runner(lab)) {
      hidden_runner = (bin / "hidden-runner").string();
      result = link(lab.hidden_objects, hidden_runner);
    }
    if (!result.succeeded() && (budget.exhausted() || !result.launched)) {
      entry.why = "this lab was not built: it was not linked within the budget of the whole build (" +
                  budget.what_ran_out() + ").";
      continue;
    }
    if (!result.succeeded()) {
      entry.why = "your code for this lab does not link (the linker " + result.describe(limits.link) + "):\n\n" +
                  fenced(result.log) + (messages.empty() ? "" : "\n\n" + messages);
      continue;
    }
    entry.hidden_runner = hidden_runner.empty() ? runner : hidden_runner;
    entry.built = true;
    entry.runner = runner;
    if (!messages.empty()) summary << "\n**" << entry.lab << "**: " << messages;
    if (!cache_dir.empty()) {
      // Written under a temporary name and renamed: a concurrent judge sees all of it or nothing.
      const RunnerCacheInputs inputs = runner_cache_inputs(kit, lab, tree.string());
      const fs::path final_folder = fs::path(cache_dir) / inputs.key;
      const fs::path staging = fs::path(cache_dir) / (final_folder.filename().string() + ".part-" + std::to_string(::getpid()));
      std::error_code error;
      fs::create_directories(cache_dir, error);
      fs::remove_all(staging, error);
      copy_executable(runner, staging / "runner");
      if (!hidden_runner.empty()) copy_executable(hidden_runner, staging / "hidden-runner");
      write_file_bytes(staging / "messages.md", messages);
      write_file_bytes(staging / "inputs", inputs.manifest);
      fs::rename(staging, final_folder, error);
      if (error) fs::remove_all(staging, error);  // another judge stored the same build first
    }
  }
  build.summary = summary.str();
  build.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return build;
}

}  // namespace texel::grading
