#pragma once
// Shared by the fuzz targets: the loaders read files, so each input is written to a file in
// a directory private to this process (made once, on tmpfs where there is one).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace texel::fuzz {

inline const std::string& private_directory() {
  static const std::string directory = [] {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(access("/dev/shm", W_OK) == 0 ? "/dev/shm" : (base ? base : "/tmp")) +
                          "/texel-fuzz-XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) {
      std::perror("texel fuzz: mkdtemp");
      std::abort();
    }
    return pattern;
  }();
  return directory;
}

// Writes the input to `name` in the private directory and returns the file's path.
inline std::string write_input(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = private_directory() + "/" + name;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr || (size > 0 && std::fwrite(data, 1, size, file) != size) || std::fclose(file) != 0) {
    std::perror("texel fuzz: writing the input");
    std::abort();
  }
  return path;
}

}  // namespace texel::fuzz
