// The simulated network channel: delay, rate, loss (independent and bursty), reordering.
#include <gtest/gtest.h>

#include "teleop/channel.hpp"

namespace pcavr::teleop {
namespace {

ChannelSettings delayed(double delay_s) {
  ChannelSettings c;
  c.delay_s = delay_s;
  return c;
}

TEST(Channel, TheIdealChannelDeliversEachMessageInTheTickItWasSent) {
  Channel<int> ch(ChannelSettings{}, 0.001, 1, 0);
  for (long k = 0; k < 100; ++k) {
    ch.send(k, static_cast<int>(k));
    const std::optional<int> r = ch.receive(k);
    ASSERT_TRUE(r.has_value());
    EXPECT_EQ(*r, k);
  }
  EXPECT_EQ(ch.stats().delivered, 100);
  EXPECT_EQ(ch.stats().max_delay_s, 0.0);
}

TEST(Channel, AFixedDelayShiftsEveryMessageByTheSameNumberOfTicks) {
  Channel<int> ch(delayed(0.05), 0.001, 1, 0);
  for (long k = 0; k < 200; ++k) {
    ch.send(k, static_cast<int>(k));
    const std::optional<int> r = ch.receive(k);
    if (k < 50) EXPECT_FALSE(r.has_value());
    else ASSERT_EQ(r.value(), k - 50);
  }
  EXPECT_NEAR(ch.stats().max_delay_s, 0.05, 1e-12);
}

TEST(Channel, TheSendRateSendsOnlyInItsSlots) {
  ChannelSettings c;
  c.rate_hz = 100;
  Channel<int> ch(c, 0.001, 1, 0);
  long received = 0;
  for (long k = 0; k < 1000; ++k) {
    ch.send(k, 0);
    received += ch.receive(k).has_value();
  }
  EXPECT_EQ(ch.stats().sent, 100);
  EXPECT_EQ(received, 100);
}

TEST(Channel, IndependentLossDropsTheStatedFraction) {
  ChannelSettings c;
  c.loss.model = LossModel::kIndependent;
  c.loss.p = 0.2;
  Channel<int> ch(c, 0.001, 7, 0);
  for (long k = 0; k < 20000; ++k) {
    ch.send(k, 0);
    ch.receive(k);
  }
  const double frac = static_cast<double>(ch.stats().lost) / static_cast<double>(ch.stats().sent);
  EXPECT_NEAR(frac, 0.2, 0.01);  // 3.5 sigma of a binomial of 20000
}

TEST(Channel, GilbertElliottLossComesInBurstsOfTheStatedMeanLength) {
  ChannelSettings c;
  c.loss.model = LossModel::kGilbertElliott;
  c.loss.p_good_to_bad = 0.01;
  c.loss.p_bad_to_good = 0.25;  // mean burst 4 packets
  Channel<int> ch(c, 0.001, 3, 0);
  long bursts = 0, lost = 0;
  bool prev_lost = false;
  for (long k = 0; k < 200000; ++k) {
    const long before = ch.stats().lost;
    ch.send(k, 0);
    const bool now_lost = ch.stats().lost > before;
    lost += now_lost;
    bursts += now_lost && !prev_lost;
    prev_lost = now_lost;
    ch.receive(k);
  }
  EXPECT_NEAR(static_cast<double>(lost) / static_cast<double>(bursts), 4.0, 0.3);
  // Stationary share of the bad state: p_gb / (p_gb + p_bg) = 0.0385.
  EXPECT_NEAR(static_cast<double>(lost) / 200000.0, 0.01 / 0.26, 0.004);
}

TEST(Channel, JitterReordersAndTheReceiverNeverGoesBackInSequence) {
  ChannelSettings c = delayed(0.02);
  c.jitter_s = 0.01;
  Channel<int> ch(c, 0.001, 5, 0);
  int last = -1;
  for (long k = 0; k < 5000; ++k) {
    ch.send(k, static_cast<int>(k));
    if (const std::optional<int> r = ch.receive(k)) {
      EXPECT_GT(*r, last);
      last = *r;
    }
  }
  EXPECT_GT(ch.stats().stale, 0);  // overtaken messages were dropped, not used
  EXPECT_EQ(ch.stats().delivered + ch.stats().stale + static_cast<long>(ch.in_flight()), ch.stats().sent);
}

TEST(Channel, TheSameSeedGivesTheSameFates) {
  ChannelSettings c = delayed(0.01);
  c.jitter_s = 0.005;
  c.loss.model = LossModel::kIndependent;
  c.loss.p = 0.3;
  PacketFate a(c, 0.001, 11, 2), b(c, 0.001, 11, 2), other(c, 0.001, 12, 2);
  bool differs = false;
  for (long k = 0; k < 1000; ++k) {
    const auto x = a.arrival(k), y = b.arrival(k), z = other.arrival(k);
    EXPECT_EQ(x, y);
    differs |= x != z;
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace pcavr::teleop
