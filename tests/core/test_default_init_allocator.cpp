// UninitVector: a vector like any other where values are given (push_back, insert, assign,
// resize with a value), default-initialised elements on a bare resize (non-trivial types are
// still constructed), and it moves and keeps its capacity like std::vector.
#include <gtest/gtest.h>

#include <string>

#include "core/default_init_allocator.hpp"

namespace pcavr {
namespace {

TEST(UninitVector, GivenValuesAreStoredAsInAStdVector) {
  UninitVector<std::uint16_t> v;
  v.push_back(7);
  v.insert(v.end(), {1, 2, 3});
  v.resize(6, 9);
  EXPECT_EQ(std::vector<std::uint16_t>(v.begin(), v.end()), (std::vector<std::uint16_t>{7, 1, 2, 3, 9, 9}));
  v.assign(3, 4);
  EXPECT_EQ(std::vector<std::uint16_t>(v.begin(), v.end()), (std::vector<std::uint16_t>{4, 4, 4}));
}

TEST(UninitVector, BareResizeStillConstructsNonTrivialElements) {
  UninitVector<std::string> v;
  v.resize(3);
  for (const std::string& s : v) EXPECT_TRUE(s.empty());
}

TEST(UninitVector, WrittenElementsSurviveGrowthAndAMoveKeepsTheCapacity) {
  UninitVector<float> v;
  v.reserve(1000);
  for (int k = 0; k < 10; ++k) {
    const std::size_t base = v.size();
    v.resize(base + 100);
    for (std::size_t i = 0; i < 100; ++i) v[base + i] = static_cast<float>(base + i);
  }
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_EQ(v[i], static_cast<float>(i));
  UninitVector<float> w = std::move(v);
  w.clear();
  EXPECT_GE(w.capacity(), 1000u);
}

}  // namespace
}  // namespace pcavr
