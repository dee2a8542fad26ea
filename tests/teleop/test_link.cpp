// The link stage in the loop: what crosses it, when, and what the scenario's link: block accepts.
#include <gtest/gtest.h>

#include <vector>

#include "core/error.hpp"
#include "teleop/loop.hpp"

namespace pcavr::teleop {
namespace {

TEST(Link, TheSlaveFollowsTheProxyItWasSentOneDelayEarlier) {
  const Scenario sc =
      load_scenario("config/scenarios/paper000_T2_env2.yaml", {"duration_s=1.0", "stop_when_done=false", "link.channel.delay_s=0.04"});
  Loop loop = make_loop(sc);
  std::vector<Vec3> proxies;
  while (!loop.state.done) {
    step(loop.model, loop.state);
    proxies.push_back(loop.state.last.proxy_m);
    const long k = loop.state.tick - 1;
    const Vec3 expected = k >= 40 ? proxies[static_cast<std::size_t>(k - 40)] : loop.model.start_m;
    ASSERT_EQ(loop.state.link.route_m, expected) << "tick " << k;
  }
  // The proxy moved: the check above compared a moving route, not a resting one.
  EXPECT_GT((proxies.back() - proxies.front()).norm(), 0.05);
}

TEST(Link, ABandwidthLimitedFrameLinkDropsFramesOfferedWhileItIsBusy) {
  LinkSettings s;
  s.frames.bandwidth_Mbit_s = 100;  // 1.536 MB frames: 123 ms each
  FrameLink link(s, 0.001, 1);
  std::vector<long> arrivals;
  for (long k = 0; k <= 1000; ++k) {
    if (k % 33 == 0) link.offer(k, SceneCloud{});
    if (link.receive(k)) arrivals.push_back(k);
  }
  // Offers at 0, 33, 66, ...: the link takes one, is busy 123 ms, takes the next offer after.
  EXPECT_EQ(arrivals, (std::vector<long>{123, 255, 387, 519, 651, 783, 915}));
  EXPECT_EQ(link.stats().offered, 31);
  EXPECT_EQ(link.stats().dropped_busy, 31 - 8);  // the last one taken (at 924) is still on its way
  EXPECT_EQ(link.stats().delivered, 7);
}

TEST(Link, AnUnknownLinkKeyIsAnErrorNamingIt) {
  try {
    load_scenario("config/scenarios/paper000_T2_env2.yaml", {"link.channel.dealy_s=0.1"});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dealy_s"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_scenario("config/scenarios/paper000_T2_env2.yaml", {"link.passivity=magic"}), InputError);
  EXPECT_THROW(load_scenario("config/scenarios/paper000_T2_env2.yaml", {"link.channel.delay_s=-0.1"}), InputError);
}

TEST(Link, AScenarioExtendsItsBaseAndReplacesItsExpectations) {
  const Scenario base = load_scenario("config/scenarios/paper001_press_env2.yaml");
  const Scenario sc = load_scenario("config/scenarios/link/press_rt200_tdpa.yaml");
  EXPECT_EQ(sc.task.kind, base.task.kind);
  EXPECT_EQ(sc.press.plate.stiffness_N_per_m, base.press.plate.stiffness_N_per_m);
  EXPECT_EQ(sc.press.feedback, PressFeedback::kForce);
  EXPECT_DOUBLE_EQ(sc.link.channel.delay_s, 0.1);
  EXPECT_EQ(sc.link.passivity, Passivity::kTdpa);
  EXPECT_EQ(sc.expect_yaml.find("k_hat"), std::string::npos);  // the base's bounds are not inherited
  EXPECT_NE(sc.expect_yaml.find("passivity_energy_min_J"), std::string::npos);
}

}  // namespace
}  // namespace pcavr::teleop
