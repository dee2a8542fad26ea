#pragma once
// The link's messages (teleop/link_messages.hpp) as UDP datagrams: a fixed little-endian layout,
// versioned, with the sender's sequence number and timestamp and a CRC-32 over everything
// before it. docs/wire-format.md has the byte offsets; scripts/udp_master.py implements the
// same layout. Pure functions: no sockets, no state.
//
// decode() trusts nothing: it checks the length before reading, the magic, the version, the
// type, the exact size of that type, the checksum, and that every number is finite and every
// flag bit known; a datagram that fails any of these is rejected with the reason.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "teleop/link_messages.hpp"

namespace pcavr::teleop::wire {

inline constexpr std::uint8_t kMagic[4] = {'P', 'C', 'V', 'R'};
inline constexpr std::uint16_t kVersion = 1;
enum class MsgType : std::uint16_t { kCommand = 1, kFeedback = 2 };

inline constexpr std::size_t kHeaderBytes = 24;    // magic, version, type, sequence, timestamp
inline constexpr std::size_t kCommandBytes = 108;  // header, 10 f64, CRC-32
inline constexpr std::size_t kFeedbackBytes = 180; // header, 18 f64, 1 i64, flags, reserved, CRC-32
inline constexpr std::size_t kMaxDatagramBytes = 512;  // larger than any message: a receive buffer

// Why a datagram was rejected.
enum class Reject {
  kShort,               // fewer bytes than a header and a checksum
  kBadMagic,
  kUnsupportedVersion,
  kWrongType,           // a type this receiver does not take (or an unknown one)
  kBadLength,           // not the exact size of its type
  kBadChecksum,
  kNonFinite,           // a NaN or infinity in a number field
  kBadField,            // an unknown flag bit, a non-zero reserved field, a negative count
};
std::string name(Reject r);

// A decoded datagram: the header's sequence number and the message (its t_s is the header's
// timestamp), or why it was rejected.
template <class Msg>
struct Decoded {
  std::uint64_t seq = 0;
  Msg msg;
  std::optional<Reject> error;  // set: `seq` and `msg` are meaningless
  explicit operator bool() const { return !error; }
};

std::vector<std::uint8_t> encode(const CommandMsg& msg, std::uint64_t seq);
std::vector<std::uint8_t> encode(const FeedbackMsg& msg, std::uint64_t seq);
Decoded<CommandMsg> decode_command(const std::uint8_t* data, std::size_t size);
Decoded<FeedbackMsg> decode_feedback(const std::uint8_t* data, std::size_t size);

// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, as zlib's crc32).
std::uint32_t crc32(const std::uint8_t* data, std::size_t size);

}  // namespace pcavr::teleop::wire
