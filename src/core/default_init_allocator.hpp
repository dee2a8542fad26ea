#pragma once
// An allocator whose value-less construct() default-initialises: resize() of a vector of a
// trivial type then leaves the new elements unwritten instead of zeroing them, for arrays written
// in full right after they grow (a camera episode's frames: zeroing them first was a second
// pass over hundreds of megabytes, about 1 ms a frame).
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace pcavr {

template <class T, class A = std::allocator<T>>
class DefaultInitAllocator : public A {
  using Traits = std::allocator_traits<A>;

 public:
  template <class U>
  struct rebind {
    using other = DefaultInitAllocator<U, typename Traits::template rebind_alloc<U>>;
  };
  using A::A;

  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    Traits::construct(static_cast<A&>(*this), p, std::forward<Args>(args)...);
  }
};

// A vector whose resize() does not initialise trivial elements: write every new element.
template <class T>
using UninitVector = std::vector<T, DefaultInitAllocator<T>>;

}  // namespace pcavr
