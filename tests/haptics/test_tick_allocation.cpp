// The 1 kHz tick never touches the heap: this binary replaces the global operator new and
// counts calls made while a guard is active (Drake's limit_malloc idea).
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "haptics/engine.hpp"
#include "haptics/procedural_cloud.hpp"

namespace {
thread_local bool g_guard = false;
thread_local long g_allocations = 0;
}  // namespace

// The replacements pair malloc with free; GCC cannot see that through the inlined
// new-expression and warns of a mismatch that is not there.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  if (g_guard) ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace pcavr::haptics {
namespace {

struct AllocationGuard {
  AllocationGuard() { g_allocations = 0, g_guard = true; }
  ~AllocationGuard() { g_guard = false; }
};

TEST(TickAllocation, TheGuardCountsAllocations) {
  long n;
  {
    AllocationGuard guard;
    auto* v = new std::vector<int>(100);
    delete v;
    n = g_allocations;
  }
  EXPECT_GE(n, 2);
}

TEST(TickAllocation, ATickAllocatesNothingWithLaffOrPff) {
  const auto cloud = testing::kinect_table_cloud(320, 240, true, 5);
  for (const GuidanceMethod method : {GuidanceMethod::kLaff, GuidanceMethod::kPff}) {
    HapticsSettings s;
    s.guidance.method = method;
    ConstraintModel model(s);
    model.set_target_labels({4});
    model.update_cloud(cloud);
    ConstraintState st;
    TickOutput out;
    long allocations, contacts = 0, repelled = 0;
    {
      AllocationGuard guard;
      for (int k = 0; k < 2000; ++k) {
        const double t = k / 1000.0;
        // Towards obstacle 2's wall, along it, onto its top and pressing in.
        const Vec3 hip = t < 1 ? Vec3(0.0 + 0.06 * t, -0.05, 0.05) : Vec3(0.06 + 0.05 * (t - 1), -0.05, 0.12 - 0.04 * (t - 1));
        tick(model, st, hip, out);
        contacts += out.in_contact;
        repelled += out.f_repulsive_N.norm() > 1e-3;
      }
      allocations = g_allocations;
    }
    EXPECT_EQ(allocations, 0) << config::name_of(method);
    EXPECT_GT(contacts, 100) << config::name_of(method);  // the path exercised the proxy's sweep and slide
    EXPECT_GT(repelled, 100) << config::name_of(method);  // and the guidance
  }
}

}  // namespace
}  // namespace pcavr::haptics
