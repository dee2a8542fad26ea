// The dataset spec reader (dataset/spec): any text as a dataset spec file.
#include "dataset/spec.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pcavr::fuzz::expect_input_error_only(
      [&] { pcavr::dataset::parse_dataset_spec(pcavr::fuzz::text_of(data, size), "dataset.yaml"); });
}
