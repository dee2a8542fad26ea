#pragma once
// The slave's end of a real link: a POSIX UDP socket bound to HOST:PORT that takes the master's
// commands (teleop/wire_format.hpp) and answers with feedback. The master is whoever sends the
// first valid command; datagrams from any other address are counted and dropped, as are
// malformed ones and those whose sequence number is not above the last accepted (out of order
// or duplicate). Non-blocking: poll() drains what has arrived and returns the newest command.
#include <cstdint>
#include <optional>
#include <string>

#include "teleop/link_messages.hpp"

namespace pcavr::teleop {

struct UdpAddress {
  std::string host;
  std::uint16_t port = 0;
};

// "udp://HOST:PORT" (HOST a name or dotted IPv4 address, PORT 1-65535); InputError naming what
// is wrong otherwise.
UdpAddress parse_udp_url(const std::string& url);
std::string to_string(const UdpAddress& a);

struct UdpStats {
  long received = 0;      // datagrams read from the socket
  long accepted = 0;      // valid, from the master, newer than the last accepted
  long malformed = 0;     // rejected by the wire format (short, magic, version, type, checksum, ...)
  long out_of_order = 0;  // valid, but older than the last accepted
  long duplicate = 0;     // valid, with the last accepted sequence number again
  long foreign = 0;       // valid, from an address other than the master's
  long superseded = 0;    // accepted, but a newer one arrived before the tick used it
  long sent = 0;          // feedback datagrams sent
  long send_errors = 0;
};

class UdpEndpoint {
 public:
  // Binds (port 0: any free port); RuntimeError when the address cannot be bound (in use, not
  // local), InputError when HOST does not resolve.
  explicit UdpEndpoint(const UdpAddress& bind);
  ~UdpEndpoint();
  UdpEndpoint(const UdpEndpoint&) = delete;
  UdpEndpoint& operator=(const UdpEndpoint&) = delete;

  // Waits up to `timeout_s` for a datagram to read; true when one is waiting.
  bool wait_readable(double timeout_s) const;
  // Reads the datagrams waiting (at most 1024 per call); the newest accepted command among them.
  std::optional<CommandMsg> poll();
  // Sends the feedback to the master (nothing before the master is known).
  void send(const FeedbackMsg& msg);

  std::uint16_t port() const;  // the bound port (the one chosen when bound to port 0)
  bool has_master() const { return has_master_; }
  std::string master() const;  // "HOST:PORT" of the master, or "" before it is known
  const UdpStats& stats() const { return stats_; }

 private:
  int fd_ = -1;
  bool has_master_ = false;
  std::uint32_t master_ip_ = 0;    // network byte order
  std::uint16_t master_port_ = 0;  // network byte order
  std::uint64_t last_seq_ = 0;
  std::uint64_t next_seq_ = 0;
  UdpStats stats_;
};

}  // namespace pcavr::teleop
