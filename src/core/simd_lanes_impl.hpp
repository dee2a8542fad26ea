// Native float vectors of the kernel file that includes this, placed inside the file's own
// namespace: their width follows the file's instruction set (SSE2 4, AVX2 8, AVX-512 16 lanes),
// so each kernel build must see its own copy. No include guard: one inclusion per kernel
// namespace, by design. The includer provides <cstdint> and <cstring>.
#if defined(__AVX512F__)
constexpr int kW = 16;
#elif defined(__AVX__)
constexpr int kW = 8;
#else
constexpr int kW = 4;
#endif
using V = float __attribute__((vector_size(4 * kW)));
using M = std::int32_t __attribute__((vector_size(4 * kW)));

[[gnu::always_inline]] inline V splat(float x) { return V{} + x; }

template <class T>
[[gnu::always_inline]] inline T load(const void* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <class T>
[[gnu::always_inline]] inline void store(void* p, const T& v) {
  std::memcpy(p, &v, sizeof v);
}
