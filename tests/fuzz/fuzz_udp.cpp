// The UDP wire format's decoders (teleop/wire_format): any bytes as a datagram. A decoder never
// reads past `size` (the sanitizers see it), and what it accepts is canonical: encoding the
// decoded message again gives the same bytes, every number finite.
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "teleop/wire_format.hpp"

namespace {

template <class Decoded>
void check_canonical(const Decoded& d, const std::uint8_t* data, std::size_t size) {
  if (!d) return;
  const std::vector<std::uint8_t> again = pcavr::teleop::wire::encode(d.msg, d.seq);
  if (again.size() != size || std::memcmp(again.data(), data, size) != 0) std::abort();
  if (!std::isfinite(d.msg.t_s)) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pcavr::teleop::wire;
  check_canonical(decode_command(data, size), data, size);
  check_canonical(decode_feedback(data, size), data, size);
  return 0;
}
