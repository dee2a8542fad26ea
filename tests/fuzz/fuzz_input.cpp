#include "fuzz_input.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace pcavr::fuzz {

std::string write_temp_file(const std::string& bytes, const std::string& suffix) {
  static std::string path;
  if (path.empty()) {
    path = (std::filesystem::temp_directory_path() / ("pcavr-fuzz-" + std::to_string(::getpid()) + suffix)).string();
    std::atexit([] { std::remove(path.c_str()); });
  }
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

}  // namespace pcavr::fuzz
