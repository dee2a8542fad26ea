#pragma once
// What every fuzz target shares: the input as text, the one outcome bad input may have (an
// InputError, which main turns into exit code 2) and a temporary file for readers that take a path.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"

namespace pcavr::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Runs `read` on one input: an InputError is the documented answer to bad input and ends the run
// normally; anything else (another exception, a crash, a sanitizer report) escapes to libFuzzer
// (or the regression driver) as a finding.
template <class F>
int expect_input_error_only(F&& read) {
  try {
    read();
  } catch (const InputError&) {
  }
  return 0;
}

// A file holding `bytes`, one per process (for readers that only take a path); rewritten per input.
std::string write_temp_file(const std::string& bytes, const std::string& suffix);

}  // namespace pcavr::fuzz
