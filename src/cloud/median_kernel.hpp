#pragma once
// Internal to the cloud module: the 5x5x5 median of one image row, built once per x86-64
// instruction-set level (median_kernel_*.cpp) and picked at run time by median_filter_5x5x5().
// It uses only exact operations (compare, min, max, 0.5 (a + b)), so every build gives the
// same bits as the others and as the scalar rank version.
#include <cstdint>

namespace pcavr::cloud::detail {

// For the pixels u in [0, W) of a row of a padded depth image (NaN for holes and the border;
// `c` points at pixel 0 of the row, rows P floats apart, and at least 16 readable floats past
// pixel W - 1 on every row of the 5x5 window): n[u] = how many of the 25 window depths lie within
// `half` of the centre depth, median[u] = their median (the mean of the two middle ones for even
// n). Pixels whose centre is NaN get n = 0.
using MedianRowFn = void (*)(const float* c, int P, int W, float half, float* median, std::int32_t* n);

MedianRowFn median_row_baseline();
MedianRowFn median_row_avx2();    // nullptr when not built for this target
MedianRowFn median_row_avx512();  // nullptr when not built for this target

}  // namespace pcavr::cloud::detail
