#include "teleop/udp_endpoint.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>

#include "core/error.hpp"
#include "teleop/wire_format.hpp"

namespace pcavr::teleop {
namespace {

TEST(UdpUrl, ParsesHostAndPort) {
  const UdpAddress a = parse_udp_url("udp://127.0.0.1:47000");
  EXPECT_EQ(a.host, "127.0.0.1");
  EXPECT_EQ(a.port, 47000);
  EXPECT_EQ(parse_udp_url("udp://localhost:1").port, 1);
  EXPECT_EQ(to_string(a), "127.0.0.1:47000");
}

TEST(UdpUrl, BadUrlsAreInputErrorsNamingTheProblem) {
  const auto message = [](const std::string& url) {
    try {
      parse_udp_url(url);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("tcp://127.0.0.1:5000").find("not a udp:// address"), std::string::npos);
  EXPECT_NE(message("udp://127.0.0.1").find("no port"), std::string::npos);
  EXPECT_NE(message("udp://:5000").find("no host"), std::string::npos);
  EXPECT_NE(message("udp://127.0.0.1:").find("is not a number"), std::string::npos);
  EXPECT_NE(message("udp://127.0.0.1:-1").find("is not a number"), std::string::npos);
  EXPECT_NE(message("udp://127.0.0.1:65536").find("out of range"), std::string::npos);
  EXPECT_NE(message("udp://127.0.0.1:0").find("out of range"), std::string::npos);
  EXPECT_NE(message("udp://a/b:5000").find("not a name"), std::string::npos);
}

// A master's socket on loopback, sending to the endpoint.
class Peer {
 public:
  explicit Peer(std::uint16_t to_port) {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    to_.sin_family = AF_INET;
    to_.sin_port = htons(to_port);
    to_.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    timeval tv{2, 0};  // bounded receive
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }
  ~Peer() { ::close(fd_); }
  void send(const std::vector<std::uint8_t>& b) const {
    ::sendto(fd_, b.data(), b.size(), 0, reinterpret_cast<const sockaddr*>(&to_), sizeof to_);
  }
  void command(std::uint64_t seq, double x) const {
    CommandMsg m;
    m.t_s = static_cast<double>(seq) * 1e-3;
    m.proxy_base_m = m.hip_base_m = Vec3(x, 0, 0);
    send(wire::encode(m, seq));
  }
  std::vector<std::uint8_t> receive() const {
    std::vector<std::uint8_t> b(wire::kMaxDatagramBytes);
    const ssize_t n = ::recv(fd_, b.data(), b.size(), 0);
    b.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
    return b;
  }

 private:
  int fd_;
  sockaddr_in to_{};
};

// Polls until `n` datagrams have been read (loopback delivers at once; bounded anyway).
std::optional<CommandMsg> poll_until(UdpEndpoint& ep, long n) {
  std::optional<CommandMsg> newest;
  const auto t0 = std::chrono::steady_clock::now();
  while (ep.stats().received < n && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(2)) {
    ep.wait_readable(0.05);
    if (auto c = ep.poll()) newest = c;
  }
  return newest;
}

TEST(UdpEndpoint, CountsAndDropsBadDatagramsAndTakesTheNewestCommand) {
  UdpEndpoint ep(UdpAddress{"127.0.0.1", 0});
  ASSERT_GT(ep.port(), 0);
  EXPECT_FALSE(ep.has_master());
  Peer master(ep.port()), other(ep.port());
  master.send({1, 2, 3});               // garbage: malformed, and no master learned from it
  master.command(5, 0.5);               // the first valid one: the master
  auto c = poll_until(ep, 2);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->proxy_base_m.x(), 0.5);
  EXPECT_TRUE(ep.has_master());
  master.command(3, 0.3);               // older: out of order
  master.command(5, 0.5);               // again: duplicate
  other.command(6, 0.6);                // someone else: foreign
  auto v2 = wire::encode(CommandMsg{}, 9);
  v2[4] = 2;                            // a future version: malformed
  master.send(v2);
  master.command(7, 0.7);
  master.command(8, 0.8);               // the newest of this poll; 7 is superseded
  c = poll_until(ep, 8);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->proxy_base_m.x(), 0.8);
  const UdpStats& s = ep.stats();
  EXPECT_EQ(s.received, 8);
  EXPECT_EQ(s.accepted, 3);
  EXPECT_EQ(s.malformed, 2);
  EXPECT_EQ(s.out_of_order, 1);
  EXPECT_EQ(s.duplicate, 1);
  EXPECT_EQ(s.foreign, 1);
  EXPECT_EQ(s.superseded, 1);
}

TEST(UdpEndpoint, FeedbackGoesToTheMasterWithRisingSequenceNumbers) {
  UdpEndpoint ep(UdpAddress{"127.0.0.1", 0});
  Peer master(ep.port());
  FeedbackMsg fb;
  fb.ree_base_m = Vec3(0.1, 0.2, 0.3);
  ep.send(fb);  // no master yet: nothing sent
  EXPECT_EQ(ep.stats().sent, 0);
  master.command(0, 0.1);
  ASSERT_TRUE(poll_until(ep, 1));
  for (int i = 0; i < 2; ++i) {
    fb.t_s = i * 1e-3;
    ep.send(fb);
  }
  const auto a = master.receive(), b = master.receive();
  const auto da = wire::decode_feedback(a.data(), a.size()), db = wire::decode_feedback(b.data(), b.size());
  ASSERT_TRUE(da);
  ASSERT_TRUE(db);
  EXPECT_EQ(da.msg.ree_base_m, fb.ree_base_m);
  EXPECT_LT(da.seq, db.seq);
  EXPECT_EQ(db.msg.t_s, 1e-3);
  EXPECT_EQ(ep.stats().sent, 2);
}

TEST(UdpEndpoint, AnAddressInUseIsARuntimeError) {
  UdpEndpoint a(UdpAddress{"127.0.0.1", 0});
  EXPECT_THROW(UdpEndpoint(UdpAddress{"127.0.0.1", a.port()}), RuntimeError);
}

}  // namespace
}  // namespace pcavr::teleop
