// The CSV path readers (core/csv, core/tool_path): any text as a tool path file (t, x, y, z rows,
// header optional), and the path it gives sampled over its time span.
#include <cmath>

#include "core/tool_path.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pcavr::fuzz::expect_input_error_only([&] {
    const pcavr::ToolPath p = pcavr::parse_tool_path_csv(pcavr::fuzz::text_of(data, size), "path.csv");
    const double t0 = p.t_s.front(), t1 = p.end_s();
    for (int i = -1; i <= 11; ++i) p.at(t0 + (t1 - t0) * i / 10.0);
  });
}
