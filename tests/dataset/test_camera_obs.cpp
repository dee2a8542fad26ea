// The camera episode's depth in millimetres against its definition, lround(z * 1000) capped.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "dataset/camera_obs.hpp"

namespace pcavr::dataset {
namespace {

// Capped before lround: a product past a long's range (z > 9e15 m) has no lround.
std::uint16_t reference_mm(float zf) {
  const double z = zf;
  if (!(z > 0 && std::isfinite(z))) return 0;
  return static_cast<std::uint16_t>(std::lround(std::min(z * 1000.0, 65535.0)));
}

void expect_all_match(const std::vector<float>& z) {
  for (std::size_t n = 0; n <= std::min<std::size_t>(z.size(), 9); ++n) {  // every tail length of the four lanes
    std::vector<std::uint16_t> mm(n + 1, 0xBEEF);
    depth_to_mm(z.data(), n, mm.data());
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(mm[i], reference_mm(z[i])) << "z = " << z[i] << " at " << i << " of " << n;
    EXPECT_EQ(mm[n], 0xBEEF) << "wrote past n = " << n;
  }
  std::vector<std::uint16_t> mm(z.size());
  depth_to_mm(z.data(), z.size(), mm.data());
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < z.size(); ++i) wrong += mm[i] != reference_mm(z[i]);
  EXPECT_EQ(wrong, 0u);
}

TEST(DepthToMm, NoReadingsAndLimitsAreZeroOrCapped) {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<float> z{0.0f, -0.0f, -1.0f, nan, -nan, inf, -inf, std::numeric_limits<float>::denorm_min(),
                             std::numeric_limits<float>::min(), 0.0004999f, 0.0005f, 0.0015f, 65.534f, 65.5345f, 65.535f,
                             65.5355f, 70.0f, 1e9f, std::numeric_limits<float>::max(), 1.0f, 2.5f, 0.8f};
  expect_all_match(z);
  std::vector<std::uint16_t> mm(z.size());
  depth_to_mm(z.data(), z.size(), mm.data());
  EXPECT_EQ(mm[3], 0);
  EXPECT_EQ(mm[5], 0);
  EXPECT_EQ(mm[18], 65535);
  EXPECT_EQ(mm[19], 1000);
}

// Near every half millimetre the product's rounding decides: each float from 0.4 m to 4 m in
// steps of about 0.37 mm, and the floats either side of every half millimetre up to 20 m.
TEST(DepthToMm, EqualsLroundOfTheDoubleProductNearEveryHalfMillimetre) {
  std::vector<float> z;
  for (float x = 0.4f; x < 4.0f; x = std::nextafter(x + 0.00037f, 5.0f)) z.push_back(x);
  for (int k = 0; k < 20000; ++k) {
    const float h = static_cast<float>((k + 0.5) / 1000.0);
    z.push_back(std::nextafter(h, 0.0f));
    z.push_back(h);
    z.push_back(std::nextafter(h, 100.0f));
  }
  std::mt19937 g(3);
  std::uniform_real_distribution<float> u(-1.0f, 80.0f);
  for (int i = 0; i < 100000; ++i) z.push_back(u(g));
  expect_all_match(z);
}

}  // namespace
}  // namespace pcavr::dataset
