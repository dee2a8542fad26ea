// The PCD reader (cloud/pcd_io): any bytes as a .pcd file, read with the grid of an organised
// cloud as `pcavr probe` reads it.
#include "cloud/pcd_io.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = pcavr::fuzz::write_temp_file(pcavr::fuzz::text_of(data, size), ".pcd");
  return pcavr::fuzz::expect_input_error_only([&] {
    std::size_t dropped = 0;
    pcavr::cloud::PcdGrid grid;
    const auto cloud = pcavr::cloud::read_pcd(path, &dropped, &grid);
    // What callers rely on: one colour/label per point, a grid of width x height pixels.
    if ((cloud.has_rgb() && cloud.rgb.size() != cloud.size()) || (cloud.has_labels() && cloud.label.size() != cloud.size()))
      __builtin_trap();
    if (grid.width > 0 && grid.p_m.size() != static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height))
      __builtin_trap();
  });
}
