#include "teleop/wire_format.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace pcavr::teleop::wire {
namespace {

CommandMsg sample_command() {
  CommandMsg m;
  m.t_s = 1.234;
  m.proxy_base_m = Vec3(0.15, -0.35, 0.1);
  m.hip_base_m = Vec3(0.151, -0.349, 0.0999);
  m.energy_in_J = 0.0125;
  m.wave_u = Vec3(-1e-3, 2e-4, 3.5);
  return m;
}

FeedbackMsg sample_feedback() {
  FeedbackMsg m;
  m.t_s = 2.5;
  m.ree_base_m = Vec3(0.1, -0.4, 0.05);
  m.f_wrist_base_N = Vec3(0.5, -0.25, 3.0);
  m.contact.onsets = 3;
  m.contact.z0_m = 0.0123;
  m.contact.touching = true;
  m.contact.in_contact = false;
  m.contact.theta_hat = Vec3(0.2, 5.0, 800.0);
  m.contact.f_env_base_N = Vec3(0, 0, 2.75);
  m.energy_in_J = -0.5;
  m.wave_v = Vec3(1, 2, 3);
  return m;
}

TEST(WireFormat, Crc32MatchesTheStandardCheckValue) {
  const char* s = "123456789";
  EXPECT_EQ(crc32(reinterpret_cast<const std::uint8_t*>(s), 9), 0xCBF43926u);
}

TEST(WireFormat, CommandRoundTripIsExact) {
  const CommandMsg m = sample_command();
  const auto b = encode(m, 42);
  ASSERT_EQ(b.size(), kCommandBytes);
  const auto d = decode_command(b.data(), b.size());
  ASSERT_TRUE(d) << name(*d.error);
  EXPECT_EQ(d.seq, 42u);
  EXPECT_EQ(d.msg.t_s, m.t_s);
  EXPECT_EQ(d.msg.proxy_base_m, m.proxy_base_m);
  EXPECT_EQ(d.msg.hip_base_m, m.hip_base_m);
  EXPECT_EQ(d.msg.energy_in_J, m.energy_in_J);
  EXPECT_EQ(d.msg.wave_u, m.wave_u);
}

TEST(WireFormat, FeedbackRoundTripIsExact) {
  const FeedbackMsg m = sample_feedback();
  const auto b = encode(m, 0xFFFFFFFFFFFFull);
  ASSERT_EQ(b.size(), kFeedbackBytes);
  const auto d = decode_feedback(b.data(), b.size());
  ASSERT_TRUE(d) << name(*d.error);
  EXPECT_EQ(d.seq, 0xFFFFFFFFFFFFull);
  EXPECT_EQ(d.msg.t_s, m.t_s);
  EXPECT_EQ(d.msg.ree_base_m, m.ree_base_m);
  EXPECT_EQ(d.msg.f_wrist_base_N, m.f_wrist_base_N);
  EXPECT_EQ(d.msg.contact.onsets, 3);
  EXPECT_EQ(d.msg.contact.z0_m, m.contact.z0_m);
  EXPECT_TRUE(d.msg.contact.touching);
  EXPECT_FALSE(d.msg.contact.in_contact);
  EXPECT_EQ(d.msg.contact.theta_hat, m.contact.theta_hat);
  EXPECT_EQ(d.msg.contact.f_env_base_N, m.contact.f_env_base_N);
  EXPECT_EQ(d.msg.energy_in_J, m.energy_in_J);
  EXPECT_EQ(d.msg.wave_v, m.wave_v);
}

TEST(WireFormat, LayoutIsLittleEndianWithTheDocumentedOffsets) {
  const auto b = encode(sample_command(), 0x0102030405060708ull);
  EXPECT_EQ(std::memcmp(b.data(), "PCVR", 4), 0);
  EXPECT_EQ(b[4], 1);  // version 1, little-endian u16
  EXPECT_EQ(b[5], 0);
  EXPECT_EQ(b[6], 1);  // type 1: command
  EXPECT_EQ(b[8], 0x08);
  EXPECT_EQ(b[15], 0x01);
  double t;
  std::memcpy(&t, b.data() + 16, 8);  // the test host is little-endian (x86-64, arm64)
  EXPECT_EQ(t, 1.234);
  double x;
  std::memcpy(&x, b.data() + 24, 8);
  EXPECT_EQ(x, 0.15);
}

TEST(WireFormat, EveryTruncationIsRejected) {
  const auto c = encode(sample_command(), 1);
  for (std::size_t n = 0; n < c.size(); ++n) EXPECT_FALSE(decode_command(c.data(), n)) << n << " bytes";
  const auto f = encode(sample_feedback(), 1);
  for (std::size_t n = 0; n < f.size(); ++n) EXPECT_FALSE(decode_feedback(f.data(), n)) << n << " bytes";
  EXPECT_EQ(decode_command(nullptr, 0).error, Reject::kShort);
}

TEST(WireFormat, AnAppendedByteIsRejected) {
  auto c = encode(sample_command(), 1);
  c.push_back(0);
  EXPECT_EQ(decode_command(c.data(), c.size()).error, Reject::kBadLength);
}

TEST(WireFormat, EverySingleBitFlipIsRejected) {
  const auto c = encode(sample_command(), 7);
  for (std::size_t i = 0; i < c.size() * 8; ++i) {
    auto b = c;
    b[i / 8] ^= static_cast<std::uint8_t>(1u << (i % 8));
    const auto d = decode_command(b.data(), b.size());
    ASSERT_FALSE(d) << "bit " << i;
    // Past magic, version and type the checksum is what catches it.
    if (i / 8 >= 8) {
      EXPECT_EQ(d.error, Reject::kBadChecksum) << "bit " << i;
    }
  }
  const auto f = encode(sample_feedback(), 7);
  for (std::size_t i = 0; i < f.size() * 8; ++i) {
    auto b = f;
    b[i / 8] ^= static_cast<std::uint8_t>(1u << (i % 8));
    ASSERT_FALSE(decode_feedback(b.data(), b.size())) << "bit " << i;
  }
}

// A datagram with a correct checksum after editing byte `at` to `v` (a well-formed sender's
// mistake, not noise).
std::vector<std::uint8_t> resealed(std::vector<std::uint8_t> b, std::size_t at, std::uint8_t v) {
  b[at] = v;
  const std::uint32_t crc = crc32(b.data(), b.size() - 4);
  for (int i = 0; i < 4; ++i) b[b.size() - 4 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(crc >> (8 * i));
  return b;
}

TEST(WireFormat, WrongVersionMagicAndTypeAreRejectedByName) {
  const auto c = encode(sample_command(), 1);
  EXPECT_EQ(decode_command(resealed(c, 4, 2).data(), c.size()).error, Reject::kUnsupportedVersion);
  EXPECT_EQ(decode_command(resealed(c, 0, 'X').data(), c.size()).error, Reject::kBadMagic);
  const auto f = encode(sample_feedback(), 1);
  EXPECT_EQ(decode_command(f.data(), f.size()).error, Reject::kWrongType);  // a feedback is no command
  EXPECT_EQ(decode_feedback(c.data(), c.size()).error, Reject::kWrongType);
  EXPECT_EQ(decode_command(resealed(c, 6, 9).data(), c.size()).error, Reject::kWrongType);
}

TEST(WireFormat, NonFiniteNumbersAreRejected) {
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
    CommandMsg m = sample_command();
    m.hip_base_m.y() = bad;
    auto b = encode(m, 1);
    EXPECT_EQ(decode_command(b.data(), b.size()).error, Reject::kNonFinite);
    m = sample_command();
    m.t_s = bad;
    b = encode(m, 1);
    EXPECT_EQ(decode_command(b.data(), b.size()).error, Reject::kNonFinite);
    FeedbackMsg f = sample_feedback();
    f.contact.theta_hat.z() = bad;
    b = encode(f, 1);
    EXPECT_EQ(decode_feedback(b.data(), b.size()).error, Reject::kNonFinite);
  }
}

TEST(WireFormat, UnknownFlagBitsAndReservedBytesAreRejected) {
  const auto f = encode(sample_feedback(), 1);
  EXPECT_EQ(decode_feedback(resealed(f, 88, 0x04).data(), f.size()).error, Reject::kBadField);  // flags
  EXPECT_EQ(decode_feedback(resealed(f, 92, 0x01).data(), f.size()).error, Reject::kBadField);  // reserved
  EXPECT_EQ(decode_feedback(resealed(f, 79, 0x80).data(), f.size()).error, Reject::kBadField);  // onsets < 0
}

}  // namespace
}  // namespace pcavr::teleop::wire
