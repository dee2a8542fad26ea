// The settings readers built on core/config: any text as a haptics settings file and as a Kinect
// settings file (each with its cross-field checks).
#include "fuzz_input.hpp"
#include "haptics/settings.hpp"
#include "sensor/kinect_settings.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = pcavr::fuzz::text_of(data, size);
  pcavr::fuzz::expect_input_error_only([&] { pcavr::haptics::parse_haptics_settings(text, "haptics.yaml"); });
  return pcavr::fuzz::expect_input_error_only([&] { pcavr::sensor::parse_kinect_settings(text, "kinect.yaml"); });
}
