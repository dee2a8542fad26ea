#include "teleop/wire_format.hpp"

#include <array>
#include <cmath>
#include <cstring>

namespace pcavr::teleop::wire {

namespace {

constexpr std::uint32_t kTouching = 1u << 0, kInContact = 1u << 1;
constexpr std::uint32_t kKnownFlags = kTouching | kInContact;

// Little-endian writer into a buffer sized for its message (bytes shifted explicitly: the layout
// does not depend on the host's byte order).
class Writer {
 public:
  explicit Writer(std::size_t size) : b_(size, 0) {}
  void u16(std::uint16_t v) { uint(v, 2); }
  void u32(std::uint32_t v) { uint(v, 4); }
  void u64(std::uint64_t v) { uint(v, 8); }
  void i64(std::int64_t v) { uint(static_cast<std::uint64_t>(v), 8); }
  void f64(double v) {
    std::uint64_t u;
    std::memcpy(&u, &v, sizeof u);
    uint(u, 8);
  }
  void vec3(const Vec3& v) {
    for (int i = 0; i < 3; ++i) f64(v[i]);
  }
  void header(MsgType type, std::uint64_t seq, double t_s) {
    for (std::uint8_t c : kMagic) b_[at_++] = c;
    u16(kVersion);
    u16(static_cast<std::uint16_t>(type));
    u64(seq);
    f64(t_s);
  }
  std::vector<std::uint8_t> finish() {
    u32(crc32(b_.data(), at_));
    return std::move(b_);
  }

 private:
  void uint(std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) b_[at_++] = static_cast<std::uint8_t>(v >> (8 * i));
  }
  std::vector<std::uint8_t> b_;
  std::size_t at_ = 0;
};

// Little-endian reader over a datagram whose size has been checked against its layout; a
// non-finite number marks the read as failed.
class Reader {
 public:
  explicit Reader(const std::uint8_t* d) : d_(d) {}
  std::uint64_t uint(int bytes) {
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= static_cast<std::uint64_t>(d_[at_++]) << (8 * i);
    return v;
  }
  double f64() {
    const std::uint64_t u = uint(8);
    double v;
    std::memcpy(&v, &u, sizeof v);
    if (!std::isfinite(v)) finite_ = false;
    return v;
  }
  Vec3 vec3() {
    const double x = f64(), y = f64(), z = f64();
    return Vec3(x, y, z);
  }
  void skip(std::size_t n) { at_ += n; }
  bool finite() const { return finite_; }

 private:
  const std::uint8_t* d_;
  std::size_t at_ = 0;
  bool finite_ = true;
};

// The checks every message shares, in order; on success `r` is past the header.
template <class Msg>
bool check_frame(const std::uint8_t* d, std::size_t size, MsgType type, std::size_t expected, Decoded<Msg>& out, Reader& r) {
  if (d == nullptr || size < kHeaderBytes + 4) {
    out.error = Reject::kShort;
    return false;
  }
  if (std::memcmp(d, kMagic, 4) != 0) {
    out.error = Reject::kBadMagic;
    return false;
  }
  r.skip(4);
  if (r.uint(2) != kVersion) {
    out.error = Reject::kUnsupportedVersion;
    return false;
  }
  if (r.uint(2) != static_cast<std::uint16_t>(type)) {
    out.error = Reject::kWrongType;
    return false;
  }
  if (size != expected) {
    out.error = Reject::kBadLength;
    return false;
  }
  Reader tail(d + size - 4);
  if (tail.uint(4) != crc32(d, size - 4)) {
    out.error = Reject::kBadChecksum;
    return false;
  }
  out.seq = r.uint(8);
  out.msg.t_s = r.f64();
  return true;
}

}  // namespace

std::string name(Reject r) {
  switch (r) {
    case Reject::kShort: return "short";
    case Reject::kBadMagic: return "bad magic";
    case Reject::kUnsupportedVersion: return "unsupported version";
    case Reject::kWrongType: return "wrong type";
    case Reject::kBadLength: return "bad length";
    case Reject::kBadChecksum: return "bad checksum";
    case Reject::kNonFinite: return "non-finite field";
    case Reject::kBadField: return "bad field";
  }
  return "?";
}

std::uint32_t crc32(const std::uint8_t* data, std::size_t size) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) c = table[(c ^ data[i]) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

std::vector<std::uint8_t> encode(const CommandMsg& m, std::uint64_t seq) {
  Writer w(kCommandBytes);
  w.header(MsgType::kCommand, seq, m.t_s);
  w.vec3(m.proxy_base_m);
  w.vec3(m.hip_base_m);
  w.f64(m.energy_in_J);
  w.vec3(m.wave_u);
  return w.finish();
}

std::vector<std::uint8_t> encode(const FeedbackMsg& m, std::uint64_t seq) {
  Writer w(kFeedbackBytes);
  w.header(MsgType::kFeedback, seq, m.t_s);
  w.vec3(m.ree_base_m);
  w.vec3(m.f_wrist_base_N);
  w.i64(m.contact.onsets);
  w.f64(m.contact.z0_m);
  w.u32((m.contact.touching ? kTouching : 0u) | (m.contact.in_contact ? kInContact : 0u));
  w.u32(0);  // reserved
  w.vec3(m.contact.theta_hat);
  w.vec3(m.contact.f_env_base_N);
  w.f64(m.energy_in_J);
  w.vec3(m.wave_v);
  return w.finish();
}

Decoded<CommandMsg> decode_command(const std::uint8_t* d, std::size_t size) {
  Decoded<CommandMsg> out;
  Reader r(d);
  if (!check_frame(d, size, MsgType::kCommand, kCommandBytes, out, r)) return out;
  out.msg.proxy_base_m = r.vec3();
  out.msg.hip_base_m = r.vec3();
  out.msg.energy_in_J = r.f64();
  out.msg.wave_u = r.vec3();
  if (!r.finite()) out.error = Reject::kNonFinite;
  return out;
}

Decoded<FeedbackMsg> decode_feedback(const std::uint8_t* d, std::size_t size) {
  Decoded<FeedbackMsg> out;
  Reader r(d);
  if (!check_frame(d, size, MsgType::kFeedback, kFeedbackBytes, out, r)) return out;
  FeedbackMsg& m = out.msg;
  m.ree_base_m = r.vec3();
  m.f_wrist_base_N = r.vec3();
  const auto onsets = static_cast<std::int64_t>(r.uint(8));
  m.contact.onsets = static_cast<long>(onsets);
  m.contact.z0_m = r.f64();
  const auto flags = static_cast<std::uint32_t>(r.uint(4));
  const auto reserved = r.uint(4);
  m.contact.touching = (flags & kTouching) != 0;
  m.contact.in_contact = (flags & kInContact) != 0;
  m.contact.theta_hat = r.vec3();
  m.contact.f_env_base_N = r.vec3();
  m.energy_in_J = r.f64();
  m.wave_v = r.vec3();
  if (!r.finite()) out.error = Reject::kNonFinite;
  else if ((flags & ~kKnownFlags) != 0 || reserved != 0 || onsets < 0) out.error = Reject::kBadField;
  return out;
}

}  // namespace pcavr::teleop::wire
