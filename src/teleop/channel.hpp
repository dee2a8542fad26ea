#pragma once
// A simulated network channel in one direction, ticked with the loop: a message sent at a tick
// is lost or arrives some ticks later (delay plus seeded jitter), so messages can overtake each
// other; the receiver takes the newest that has arrived and drops an older one that arrives after
// it (counted, never used), as the UDP master does with sequence numbers.
#include <cstdint>
#include <optional>
#include <queue>
#include <vector>

#include "core/rng.hpp"
#include "teleop/link_settings.hpp"

namespace pcavr::teleop {

struct ChannelStats {
  long sent = 0;       // messages handed to the channel
  long lost = 0;       // dropped by the loss model
  long delivered = 0;  // taken by the receiver
  long stale = 0;      // arrived after a newer one: dropped
  double max_delay_s = 0;
  double sum_delay_s = 0;  // over delivered messages
};

// The random fate of each packet: whether it is sent this tick (rate), lost, and when it arrives.
class PacketFate {
 public:
  PacketFate(const ChannelSettings& s, double dt_s, std::uint64_t seed, std::uint64_t stream);
  bool sends_at(long tick) const { return every_ticks_ <= 1 || tick % every_ticks_ == 0; }
  // The arrival tick of a packet sent at `tick`; nullopt when it is lost.
  std::optional<long> arrival(long tick);
  double dt_s() const { return dt_s_; }

 private:
  ChannelSettings s_;
  double dt_s_;
  long every_ticks_;
  Rng rng_;
  bool bad_ = false;  // Gilbert-Elliott state
};

template <class Msg>
class Channel {
 public:
  Channel(const ChannelSettings& s, double dt_s, std::uint64_t seed, std::uint64_t stream) : fate_(s, dt_s, seed, stream) {}

  // Offers this tick's message; the channel sends it if its rate has a slot now.
  void send(long tick, const Msg& msg) {
    if (!fate_.sends_at(tick)) return;
    const std::uint64_t seq = next_seq_++;
    ++stats_.sent;
    const std::optional<long> at = fate_.arrival(tick);
    if (!at) {
      ++stats_.lost;
      return;
    }
    queue_.push(Packet{*at, seq, tick, msg});
  }

  // The newest message arrived by `tick` and not yet taken; nullopt when none did.
  std::optional<Msg> receive(long tick) {
    std::optional<Msg> out;
    while (!queue_.empty() && queue_.top().arrival_tick <= tick) {
      const Packet& p = queue_.top();
      if (have_ && p.seq < last_seq_) {
        ++stats_.stale;
      } else {
        last_seq_ = p.seq;
        have_ = true;
        out = p.msg;
        ++stats_.delivered;
        const double delay_s = static_cast<double>(p.arrival_tick - p.sent_tick) * fate_.dt_s();
        stats_.sum_delay_s += delay_s;
        stats_.max_delay_s = std::max(stats_.max_delay_s, delay_s);
      }
      queue_.pop();
    }
    return out;
  }

  const ChannelStats& stats() const { return stats_; }
  std::size_t in_flight() const { return queue_.size(); }

 private:
  struct Packet {
    long arrival_tick;
    std::uint64_t seq;
    long sent_tick;
    Msg msg;
  };
  struct Later {  // min-heap on arrival, then sequence: deterministic order
    bool operator()(const Packet& a, const Packet& b) const {
      return a.arrival_tick != b.arrival_tick ? a.arrival_tick > b.arrival_tick : a.seq > b.seq;
    }
  };
  PacketFate fate_;
  std::priority_queue<Packet, std::vector<Packet>, Later> queue_;
  std::uint64_t next_seq_ = 0;
  std::uint64_t last_seq_ = 0;
  bool have_ = false;
  ChannelStats stats_;
};

}  // namespace pcavr::teleop
