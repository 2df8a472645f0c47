// The pristine tree a submission is laid over, and the key of the runner cache.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "grading/submission_build.hpp"
#include "texel_build_paths.hpp"  // this build tree's paths (cmake/build_paths.cmake)

namespace texel::grading {
namespace {

namespace fs = std::filesystem;

fs::path temporary_folder() {
  char pattern[] = "/tmp/texel-pristine-test-XXXXXX";
  if (::mkdtemp(pattern) == nullptr) throw std::runtime_error("mkdtemp");
  return pattern;
}

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

std::vector<std::string> files_in(const fs::path& root) {
  std::vector<std::string> files;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_directory()) files.push_back(fs::relative(entry.path(), root).generic_string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(PristineTree, TakesSourcesAndHeadersOnlyAndNeverEntersABuildFolder) {
  const fs::path source = temporary_folder();
  write(source / "framework/core/types.hpp", "// types\n");
  write(source / "framework/core/types.cpp", "// body\n");
  write(source / "framework/core/notes.txt", "not C++\n");
  write(source / "framework/build/CMakeCache.txt", "# a build folder inside the tree\n");
  write(source / "framework/build/generated.hpp", "#error never copied\n");
  write(source / "framework/objdir/CMakeCache.txt", "# a build folder by its cache, whatever its name\n");
  write(source / "framework/objdir/CMakeFiles/x.cpp", "#error never copied\n");
  write(source / "framework/.cache/clangd.hpp", "#error never copied\n");
  write(source / "framework/build-debug/generated.hpp", "#error never copied\n");
  write(source / "framework/builders/builder.hpp", "// a source folder whose name starts like build\n");
  write(source / "labs/01_uv_mapping/student/uv_mapping.cpp", "// stub\n");
  write(source / "labs/01_uv_mapping/uv_mapping_steps.def", "// contract\n");
  fs::create_symlink("/etc/passwd", source / "framework/core/link.hpp");
  fs::create_directory_symlink(source / "framework/build", source / "framework/core/linked_folder");
  ASSERT_EQ(::mkfifo((source / "framework/core/pipe.hpp").c_str(), 0600), 0);
  write(source / "reference/01_uv_mapping/uv_mapping.cpp", "// never copied: not a visible folder\n");

  const fs::path destination = temporary_folder();
  const std::size_t copied = copy_pristine_tree(source.string(), {"framework", "labs"}, destination.string());
  EXPECT_EQ(copied, 5u);
  EXPECT_EQ(files_in(destination),
            (std::vector<std::string>{"framework/builders/builder.hpp", "framework/core/types.cpp", "framework/core/types.hpp",
                                      "labs/01_uv_mapping/student/uv_mapping.cpp",
                                      "labs/01_uv_mapping/uv_mapping_steps.def"}));
  fs::remove_all(source);
  fs::remove_all(destination);
}

TEST(PristineTree, AMissingFolderIsAnErrorThatNamesIt) {
  const fs::path source = temporary_folder();
  write(source / "framework/a.hpp", "\n");
  const fs::path destination = temporary_folder();
  try {
    copy_pristine_tree(source.string(), {"framework", "labs"}, destination.string());
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find((source / "labs").string()), std::string::npos) << error.what();
  }
  fs::remove_all(source);
  fs::remove_all(destination);
}

TEST(PristineTree, WorksOnThisTreeWithItsBuildFolders) {
  // The instructors' tree has build/ folders (and maybe more inside framework/ or labs/); the
  // copy has exactly the C++ files of framework/ and labs/ outside them.
  const fs::path destination = temporary_folder();
  const std::size_t copied = copy_pristine_tree(TEXEL_SOURCE_DIR, {"framework", "labs"}, destination.string());
  EXPECT_GT(copied, 20u);
  EXPECT_TRUE(fs::exists(destination / "labs/01_uv_mapping/student/uv_mapping.cpp"));
  EXPECT_TRUE(fs::exists(destination / "framework/core/error.hpp"));
  EXPECT_FALSE(fs::exists(destination / "build"));
  EXPECT_FALSE(fs::exists(destination / "reference"));
  EXPECT_FALSE(fs::exists(destination / "tests"));
  for (const std::string& file : files_in(destination)) {
    EXPECT_EQ(file.find("CMakeFiles"), std::string::npos) << file;
  }
  fs::remove_all(destination);
}

TEST(RunnerCache, TheKeyChangesWithAnyByteOfTheTreeAndNothingElse) {
  const fs::path folder = temporary_folder();
  write(folder / "kit.json", "{}\n");
  write(folder / "objects/a.o", "object");
  RunnerKit kit;
  kit.path = (folder / "kit.json").string();
  kit.compiler = "/usr/bin/c++";
  kit.compile_flags = {"-O3"};
  KitLab lab;
  lab.name = "uv_mapping";
  lab.objects = {(folder / "objects/a.o").string()};
  const fs::path tree = folder / "tree";
  write(tree / "labs/01_uv_mapping/student/uv_mapping.cpp", "int f() { return 1; }\n");
  const std::string key = runner_cache_key(kit, lab, tree.string());
  EXPECT_EQ(runner_cache_key(kit, lab, tree.string()), key);
  EXPECT_EQ(key.rfind("uv_mapping-", 0), 0u);

  write(tree / "labs/01_uv_mapping/student/uv_mapping.cpp", "int f() { return 2; }\n");
  const std::string changed_source = runner_cache_key(kit, lab, tree.string());
  EXPECT_NE(changed_source, key);
  write(tree / "labs/01_uv_mapping/student/uv_mapping.cpp", "int f() { return 1; }\n");
  EXPECT_EQ(runner_cache_key(kit, lab, tree.string()), key);  // the content counts, not the time

  write(tree / "labs/01_uv_mapping/student/extra.hpp", "\n");
  EXPECT_NE(runner_cache_key(kit, lab, tree.string()), key);
  fs::remove(tree / "labs/01_uv_mapping/student/extra.hpp");

  kit.compile_flags = {"-O2"};
  EXPECT_NE(runner_cache_key(kit, lab, tree.string()), key);
  kit.compile_flags = {"-O3"};
  // A rebuilt prebuilt object (another size or time) is another runner.
  write(folder / "objects/a.o", "object, rebuilt");
  EXPECT_NE(runner_cache_key(kit, lab, tree.string()), key);
  fs::remove_all(folder);
}


TEST(RunnerCache, NoContentCanReadAsAFieldBoundary) {
  // Under the old key (names and contents joined by NUL bytes) these two trees were one: a file
  // whose content holds a NUL, a name and another content, and the same as two files.
  const fs::path folder = temporary_folder();
  write(folder / "kit.json", "{}\n");
  RunnerKit kit;
  kit.path = (folder / "kit.json").string();
  kit.compiler = "/usr/bin/c++";
  KitLab lab;
  lab.name = "uv_mapping";
  const std::string student = "labs/01_uv_mapping/student/";
  const fs::path two_files = folder / "two";
  write(two_files / (student + "uv_mapping.cpp"), "int f() { return 1; }\n");
  write(two_files / (student + "uv_mapping.cpp.hpp"), "// notes\n");
  const fs::path one_file = folder / "one";
  write(one_file / (student + "uv_mapping.cpp"),
        std::string("int f() { return 1; }\n") + '\0' + student + "uv_mapping.cpp.hpp" + '\0' + "// notes\n");
  const RunnerCacheInputs a = runner_cache_inputs(kit, lab, two_files.string());
  const RunnerCacheInputs b = runner_cache_inputs(kit, lab, one_file.string());
  EXPECT_NE(a.key, b.key);
  EXPECT_NE(a.manifest, b.manifest);
  // The key is the lab and a SHA-256 (64 hex digits).
  EXPECT_EQ(a.key.size(), std::string("uv_mapping-").size() + 64) << a.key;
  EXPECT_EQ(runner_cache_inputs(kit, lab, two_files.string()).manifest, a.manifest);
  fs::remove_all(folder);
}

}  // namespace
}  // namespace texel::grading
