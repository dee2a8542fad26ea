// Proof that the per-sample updates do not allocate: this test binary replaces the global
// operator new with a counting one (only in this executable).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "estimation/affrls.hpp"
#include "estimation/bsls.hpp"
#include "estimation/ewrls.hpp"
#include "synthetic.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

// The replacements pair malloc with free; GCC cannot see that through the inlined
// new-expression and warns of a mismatch that is not there.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace pcavr::estimation {
namespace {

TEST(NoAllocation, EstimatorUpdatesDoNotAllocate) {
  Ewrls ew(EwrlsSettings{});
  Bsls bs(BslsSettings{});
  Affrls af(AffrlsSettings{});
  test::SyntheticSource src(1000.0, 0.05, 1);
  std::vector<test::SyntheticSample> samples;
  for (int i = 0; i < 2000; ++i) samples.push_back(src.next(Vec3(1.0, 10.0, i < 1000 ? 300.0 : 3000.0)));
  const long before = g_allocations.load();
  double sink = 0;
  for (const auto& s : samples) {
    sink += ew.update(s.phi, s.y_N);
    sink += bs.update(s.phi, s.y_N);
    sink += af.update(s.phi, s.y_N);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
  EXPECT_GT(before, 0);  // the counter works (the estimators' buffers were allocated)
}

}  // namespace
}  // namespace pcavr::estimation
