// The scenario reader (teleop/scenario): any text as a scenario file, constraints preset and
// params merged, expect blocks kept.
#include "fuzz_input.hpp"
#include "teleop/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pcavr::fuzz::expect_input_error_only(
      [&] { pcavr::teleop::parse_scenario(pcavr::fuzz::text_of(data, size), "fuzz.yaml"); });
}
