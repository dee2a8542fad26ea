#pragma once
// One error type for everything a user can get wrong (files, YAML, command line), and the exit
// codes the pcavr command line documents in `pcavr --help`.
#include <stdexcept>
#include <string>

namespace pcavr {

enum class ExitCode : int {
  kOk = 0,          // success
  kCheckFailed = 1, // `pcavr check`: at least one expectation failed
  kBadInput = 2,    // missing/malformed file, unknown key, value out of range, bad arguments
  kRuntime = 3,     // the run itself failed (e.g. no offscreen rendering context)
};

// Bad input at the boundary: the message names the file (and line/key where known) and what was
// expected. Thrown by loaders and parsers, caught once in main and turned into kBadInput.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

// A failure of the run itself, not of its input.
class RuntimeError : public std::runtime_error {
 public:
  explicit RuntimeError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace pcavr
