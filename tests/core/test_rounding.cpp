// The inline rounding functions equal std::round, std::lround and std::nearbyint bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "core/rounding.hpp"

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::vector<double> probes() {
  std::vector<double> v{0.0, -0.0, 0.5, -0.5, 1.5, -1.5, 2.5, -2.5, 0.49999999999999994, -0.49999999999999994,
                        0.3, -0.3, 1e-300, -1e-300, 4503599627370495.5, -4503599627370495.5, 4503599627370496.0,
                        9007199254740993.0, 1e300, -1e300, std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::denorm_min()};
  for (double k = -20; k <= 20; k += 0.25) v.push_back(k);
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> u(-5000.0, 5000.0);
  for (int i = 0; i < 100000; ++i) v.push_back(u(g));
  for (int i = 0; i < 1000; ++i) v.push_back(std::nextafter(std::floor(u(g)) + 0.5, i % 2 ? 1e9 : -1e9));
  return v;
}

TEST(Rounding, RoundHalfAwayEqualsStdRoundBitForBit) {
  for (double x : probes()) EXPECT_TRUE(same_bits(pcavr::round_half_away(x), std::round(x))) << x;
  EXPECT_TRUE(std::isnan(pcavr::round_half_away(std::numeric_limits<double>::quiet_NaN())));
}

TEST(Rounding, LroundHalfAwayEqualsStdLround) {
  for (double x : probes())
    if (std::abs(x) < 1e18) EXPECT_EQ(pcavr::lround_half_away(x), std::lround(x)) << x;
}

TEST(Rounding, NearbyintToIntEqualsStdNearbyint) {
  std::vector<float> v{0.0f, -0.0f, 0.5f, -0.5f, 1.5f, -1.5f, 2.5f, -2.5f, 3e9f, -3e9f, 2147483520.0f};
  std::mt19937 g(3);
  std::normal_distribution<float> n(0.0f, 2.0f);
  for (int i = 0; i < 100000; ++i) v.push_back(n(g));
  for (float k = -10; k <= 10; k += 0.5f) v.push_back(k);
  for (float x : v)
    if (std::abs(x) < 2e9f) EXPECT_EQ(pcavr::nearbyint_to_int(x), static_cast<int>(std::nearbyint(x))) << x;
}

}  // namespace
