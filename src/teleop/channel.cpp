#include "teleop/channel.hpp"

#include <algorithm>
#include <cmath>

namespace pcavr::teleop {

PacketFate::PacketFate(const ChannelSettings& s, double dt_s, std::uint64_t seed, std::uint64_t stream)
    : s_(s), dt_s_(dt_s), every_ticks_(std::max(1L, std::lround(1.0 / (s.rate_hz * dt_s)))), rng_(make_rng(seed, stream)) {}

std::optional<long> PacketFate::arrival(long tick) {
  // Three draws per packet whatever the settings, so that the stream stays aligned when one
  // setting changes (a loss sweep keeps the same jitter draws).
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  const double u_state = u(rng_), u_loss = u(rng_), z = n(rng_);
  bool lost = false;
  switch (s_.loss.model) {
    case LossModel::kNone:
      break;
    case LossModel::kIndependent:
      lost = u_loss < s_.loss.p;
      break;
    case LossModel::kGilbertElliott:  // transition first, then the state's loss probability
      bad_ = bad_ ? !(u_state < s_.loss.p_bad_to_good) : u_state < s_.loss.p_good_to_bad;
      lost = u_loss < (bad_ ? s_.loss.loss_bad : s_.loss.loss_good);
      break;
  }
  if (lost) return std::nullopt;
  const double delay_s = std::max(0.0, s_.delay_s + s_.jitter_s * z);
  return tick + std::lround(delay_s / dt_s_);
}

}  // namespace pcavr::teleop
