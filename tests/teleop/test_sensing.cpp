// Sensing stage: the cloud sources and the live camera's delivery times.
#include <gtest/gtest.h>

#include "sim/rig.hpp"
#include "teleop/sensing.hpp"

namespace pcavr::teleop {
namespace {

TEST(SensingStep, TheSceneCloudIsCapturedOnceAndNeverReplaced) {
  const Scenario sc = load_scenario("config/scenarios/paper000_T1_env2.yaml");
  sim::Rig rig("scenes/workcell.xml", "config/arm_fast.yaml");
  const SensingModel model = make_sensing_model(sc, 0.001, Vec3::Zero());
  EXPECT_EQ(model.frame_every_ticks, 0);
  SensingState s = make_sensing_state(sc, model, rig.world(), {});
  EXPECT_GT(s.cloud.cloud.size(), 10000u);
  EXPECT_EQ(s.cloud.clusters.size(), 6u);  // three obstacles, three targets
  for (long k = 0; k < 200; ++k) EXPECT_FALSE(sensing_step(model, s, rig.world(), k));
}

TEST(SensingStep, AnUnforbiddenBodyIsLeftOutOfTheSceneCloud) {
  const Scenario sc = load_scenario("config/scenarios/paper000_T1_env2.yaml");
  sim::Rig rig("scenes/workcell.xml", "config/arm_fast.yaml");
  const SensingModel model = make_sensing_model(sc, 0.001, Vec3::Zero());
  const std::size_t all = make_sensing_state(sc, model, rig.world(), {}).cloud.cloud.size();
  const std::size_t without = make_sensing_state(sc, model, rig.world(), {"obstacle_red"}).cloud.cloud.size();
  EXPECT_LT(without, all);
  EXPECT_GT(without, all / 2);
}

TEST(SensingStep, ALiveFrameArrivesLatencyPeriodsAfterItsCapture) {
  const Scenario sc = load_scenario("config/scenarios/paper000_T1_env2.yaml",
                                    {"cloud.source=kinect", "cloud.static_cloud=false", "cloud.rate_hz=30",
                                     "cloud.latency_frames=2", "cloud.concurrent=false"});
  sim::Rig rig("scenes/workcell.xml", "config/arm_fast.yaml");
  const SensingModel model = make_sensing_model(sc, 0.001, Vec3(-0.2, -0.5, 0));
  EXPECT_EQ(model.frame_every_ticks, 33);
  SensingState s = make_sensing_state(sc, model, rig.world(), {});
  EXPECT_GT(s.cloud.cloud.size(), 20000u);  // the first capture, at once
  std::vector<long> delivered;
  for (long k = 0; k <= 132; ++k) {
    rig.world().begin_step();
    if (sensing_step(model, s, rig.world(), k)) delivered.push_back(k);
    rig.world().end_step();
  }
  // Captures at 33, 66, 99, 132 ms; the one of 33 ms is delivered two periods later.
  EXPECT_EQ(delivered, (std::vector<long>{99, 132}));
  EXPECT_GT(s.frame.cloud.size(), 20000u);  // the newest frame out of the pipeline, for the link
  EXPECT_EQ(s.camera->in_flight(), 2u);
}

}  // namespace
}  // namespace pcavr::teleop
