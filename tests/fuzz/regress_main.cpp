// The regression driver: runs a fuzz target's LLVMFuzzerTestOneInput over every file it is given
// (files, or folders read recursively) under the normal compiler, so that each input a fuzzer
// ever found (tests/fuzz/regressions/<target>/) and each seed stays a CTest test. A finding
// aborts (uncaught exception, sanitizer report) and so fails the test.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    const fs::path p = argv[i];
    if (fs::is_directory(p)) {
      for (const auto& e : fs::recursive_directory_iterator(p))
        if (e.is_regular_file() && e.path().filename() != "README.md") files.push_back(e.path());
    } else if (fs::is_regular_file(p)) {
      files.push_back(p);
    } else if (!fs::exists(p)) {
      std::printf("(no %s)\n", p.c_str());  // a target without regressions yet
    }
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    std::printf("%s\n", f.c_str());
    std::fflush(stdout);  // the last name printed is the input that failed
    std::ifstream in(f, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("%zu inputs, no finding\n", files.size());
  return 0;
}
