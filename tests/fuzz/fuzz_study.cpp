// The study spec reader (teleop/study_spec): any text as a study file, with its cross-field checks.
#include "fuzz_input.hpp"
#include "teleop/study_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pcavr::fuzz::expect_input_error_only(
      [&] { pcavr::teleop::parse_study(pcavr::fuzz::text_of(data, size), "study.yaml"); });
}
