#include "teleop/udp_endpoint.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "core/error.hpp"
#include "teleop/wire_format.hpp"

namespace pcavr::teleop {

namespace {

// HOST resolved to one IPv4 address (a name through the resolver: /etc/hosts for localhost).
sockaddr_in resolve(const UdpAddress& a) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* res = nullptr;
  const int rc = ::getaddrinfo(a.host.c_str(), nullptr, &hints, &res);
  if (rc != 0 || res == nullptr) throw InputError("udp://" + to_string(a) + ": cannot resolve host '" + a.host + "': " + ::gai_strerror(rc));
  sockaddr_in sa{};
  std::memcpy(&sa, res->ai_addr, sizeof sa);
  ::freeaddrinfo(res);
  sa.sin_port = htons(a.port);
  return sa;
}

}  // namespace

UdpAddress parse_udp_url(const std::string& url) {
  const std::string scheme = "udp://";
  const auto fail = [&](const std::string& why) { return InputError("--master " + url + ": " + why + " (expected udp://HOST:PORT)"); };
  if (url.rfind(scheme, 0) != 0) throw fail("not a udp:// address");
  const std::string rest = url.substr(scheme.size());
  const auto colon = rest.rfind(':');
  if (colon == std::string::npos) throw fail("no port");
  UdpAddress a;
  a.host = rest.substr(0, colon);
  const std::string port = rest.substr(colon + 1);
  if (a.host.empty()) throw fail("no host");
  if (a.host.find_first_of("/:@ ") != std::string::npos) throw fail("host '" + a.host + "' is not a name or IPv4 address");
  if (port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos)
    throw fail("port '" + port + "' is not a number");
  const long p = std::stol(port);
  if (p < 1 || p > 65535) throw fail("port " + port + " is out of range 1-65535");
  a.port = static_cast<std::uint16_t>(p);
  return a;
}

std::string to_string(const UdpAddress& a) { return a.host + ":" + std::to_string(a.port); }

UdpEndpoint::UdpEndpoint(const UdpAddress& bind) {
  const sockaddr_in sa = resolve(bind);
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw RuntimeError(std::string("udp: socket: ") + std::strerror(errno));
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&sa), sizeof sa) != 0) {
    const int e = errno;
    ::close(fd_);
    throw RuntimeError("udp://" + to_string(bind) + ": cannot bind: " + std::strerror(e));
  }
}

UdpEndpoint::~UdpEndpoint() {
  if (fd_ >= 0) ::close(fd_);
}

bool UdpEndpoint::wait_readable(double timeout_s) const {
  pollfd p{fd_, POLLIN, 0};
  const int ms = static_cast<int>(std::ceil(std::max(0.0, timeout_s) * 1e3));
  return ::poll(&p, 1, ms) > 0 && (p.revents & POLLIN);
}

std::optional<CommandMsg> UdpEndpoint::poll() {
  std::optional<CommandMsg> newest;
  std::uint8_t buf[wire::kMaxDatagramBytes];
  // Bounded: a sender flooding the port delays the tick by at most this many reads; the rest
  // waits for the next tick (or is dropped by the kernel when the socket's buffer is full).
  constexpr int kMaxReadsPerPoll = 1024;
  for (int reads = 0; reads < kMaxReadsPerPoll; ++reads) {
    sockaddr_in from{};
    socklen_t from_len = sizeof from;
    const ssize_t n = ::recvfrom(fd_, buf, sizeof buf, MSG_TRUNC, reinterpret_cast<sockaddr*>(&from), &from_len);
    if (n < 0) break;  // EAGAIN: nothing more has arrived (or a transient error: try next tick)
    ++stats_.received;
    // MSG_TRUNC: n is the datagram's real size; one larger than the buffer is malformed anyway.
    const auto d = wire::decode_command(buf, static_cast<std::size_t>(n) > sizeof buf ? sizeof buf + 1 : static_cast<std::size_t>(n));
    if (!d) {
      ++stats_.malformed;
      continue;
    }
    if (has_master_ && (from.sin_addr.s_addr != master_ip_ || from.sin_port != master_port_)) {
      ++stats_.foreign;
      continue;
    }
    if (has_master_ && d.seq <= last_seq_) {
      ++(d.seq == last_seq_ ? stats_.duplicate : stats_.out_of_order);
      continue;
    }
    if (!has_master_) {
      has_master_ = true;
      master_ip_ = from.sin_addr.s_addr;
      master_port_ = from.sin_port;
    }
    if (newest) ++stats_.superseded;
    last_seq_ = d.seq;
    ++stats_.accepted;
    newest = d.msg;
  }
  return newest;
}

void UdpEndpoint::send(const FeedbackMsg& msg) {
  if (!has_master_) return;
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_addr.s_addr = master_ip_;
  to.sin_port = master_port_;
  const std::vector<std::uint8_t> b = wire::encode(msg, next_seq_++);
  if (::sendto(fd_, b.data(), b.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to) == static_cast<ssize_t>(b.size()))
    ++stats_.sent;
  else
    ++stats_.send_errors;  // the master's socket is gone or its buffer full: feedback is best effort
}

std::uint16_t UdpEndpoint::port() const {
  sockaddr_in sa{};
  socklen_t len = sizeof sa;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&sa), &len) != 0) return 0;
  return ntohs(sa.sin_port);
}

std::string UdpEndpoint::master() const {
  if (!has_master_) return "";
  char ip[INET_ADDRSTRLEN] = {};
  in_addr a{};
  a.s_addr = master_ip_;
  ::inet_ntop(AF_INET, &a, ip, sizeof ip);
  return std::string(ip) + ":" + std::to_string(ntohs(master_port_));
}

}  // namespace pcavr::teleop
