// Injected faults (issue 16): the faults: block's validation, the device link's force ramp, the
// camera faults on live frames, the arm faults' bounded gap and an unstable step as a failure.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>

#include "core/error.hpp"
#include "sensor/depth_faults.hpp"
#include "sim/rig.hpp"
#include "teleop/fault_camera.hpp"
#include "teleop/fault_device.hpp"
#include "teleop/faults.hpp"
#include "teleop/loop.hpp"

namespace pcavr::teleop {
namespace {

FaultsModel parse(const std::string& yaml, bool live = true) {
  return parse_faults(YamlNode::parse(yaml, "test.yaml"), live);
}

std::string error_of(const std::string& yaml, bool live = true) {
  try {
    parse(yaml, live);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FaultsBlock, AValidListFillsInTheDefaults) {
  const FaultsModel m = parse("- {kind: camera_late, start_s: 1, duration_s: 2}\n- {kind: depth_nan, start_s: 0, duration_s: 1, fraction: 0.5}");
  ASSERT_EQ(m.faults.size(), 2u);
  EXPECT_EQ(m.faults[0].kind, FaultKind::kCameraLate);
  EXPECT_EQ(m.faults[0].params.at("delay_frames"), 3);
  EXPECT_EQ(m.faults[1].params.at("fraction"), 0.5);
  EXPECT_TRUE(fault_active(m.faults[0], 1.0));
  EXPECT_TRUE(fault_active(m.faults[0], 2.999));
  EXPECT_FALSE(fault_active(m.faults[0], 3.0));
}

TEST(FaultsBlock, MalformedEntriesGiveOneClearMessageNamingTheKey) {
  EXPECT_NE(error_of("- {kind: camera_drop, start_s: 1, duration_s: 1, fraction: 0.5}").find("unknown key 'fraction'"), std::string::npos);
  EXPECT_NE(error_of("- {kind: camera_drop, start_s: 1, duration_s: 1, fraction: 0.5}").find("[0].fraction"), std::string::npos);
  EXPECT_NE(error_of("- {kind: smoke, start_s: 1, duration_s: 1}").find("'smoke' is not one of"), std::string::npos);
  EXPECT_NE(error_of("- {start_s: 1, duration_s: 1}").find("missing kind"), std::string::npos);
  EXPECT_NE(error_of("- {kind: camera_drop, start_s: 1}").find("missing duration_s"), std::string::npos);
  EXPECT_NE(error_of("- {kind: camera_drop, start_s: -1, duration_s: 1}").find("start_s"), std::string::npos);
  EXPECT_NE(error_of("- {kind: joint_torque_limit, start_s: 1, duration_s: 1, joint: 8}").find("joint"), std::string::npos);
  EXPECT_NE(error_of("- {kind: depth_nan, start_s: 1, duration_s: 1, fraction: 1.5}").find("expected a value in"), std::string::npos);
  EXPECT_NE(error_of("{kind: camera_drop}").find("expected a list"), std::string::npos);
  EXPECT_NE(error_of("- {kind: camera_freeze, start_s: 1, duration_s: 1}", false).find("needs cloud.source: kinect"), std::string::npos);
  EXPECT_EQ(error_of("- {kind: device_packet_loss, start_s: 1, duration_s: 1}", false), "");
}

TEST(FaultsBlock, AScenarioNamesTheFileInItsMessage) {
  const std::string path = ::testing::TempDir() + "/bad_faults.yaml";
  std::ifstream in("config/scenarios/faults/device_packet_loss.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("duration_s: 0.3}"), 16, "duration_s: 0.3, ramp_s: 2}");
  std::ofstream(path) << text;
  try {
    load_scenario(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_faults.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ramp_s"), std::string::npos) << e.what();
  }
}

TEST(DevicePacketLoss, TheForceDecaysToZeroWithinTheRampWithoutJumps) {
  const double peak = 3.3, dt = 0.001, max_step = peak * dt / kPacketLossRamp_s * (1 + 1e-9);
  DeviceLinkState s;
  Vec3 f(2.5, -2.0, 0.8);  // above the peak: the worst start there is (norm 3.3)
  f *= peak / f.norm();
  const Vec3 cmd = f;
  int ticks_to_zero = -1;
  for (int k = 0; k < 200; ++k) {
    const Vec3 next = device_link_force(true, s, cmd, f, peak, dt);
    EXPECT_LE((next - f).norm(), max_step * (1 + 1e-12));
    f = next;
    if (ticks_to_zero < 0 && f.norm() == 0) ticks_to_zero = k + 1;
  }
  EXPECT_GT(ticks_to_zero, 0);
  EXPECT_LE(ticks_to_zero * dt, kPacketLossRamp_s + 1e-9);
  // Packets back: the force slews to the command at the same rate, then follows it.
  for (int k = 0; k < 60; ++k) {
    const Vec3 next = device_link_force(false, s, cmd, f, peak, dt);
    EXPECT_LE((next - f).norm(), max_step * (1 + 1e-12));
    f = next;
  }
  EXPECT_TRUE(f.isApprox(cmd));
  EXPECT_FALSE(s.recovering);
  const Vec3 other(0.1, 0.2, 0.3);
  EXPECT_EQ(device_link_force(false, s, other, f, peak, dt), other);
}

TEST(DevicePacketLoss, TheHipHoldsItsLastReading) {
  DeviceLinkState s;
  EXPECT_EQ(device_link_hip(false, s, Vec3(1, 2, 3)), Vec3(1, 2, 3));
  EXPECT_EQ(device_link_hip(true, s, Vec3(4, 5, 6)), Vec3(1, 2, 3));
  EXPECT_EQ(device_link_hip(false, s, Vec3(4, 5, 6)), Vec3(4, 5, 6));
}

TEST(DepthFaults, OutOfRangeAndNonFiniteReadingsBecomeHoles) {
  cloud::DepthImage d;
  d.width = 6;
  d.height = 1;
  d.z_m = {0.0f, 1.0f, std::nanf(""), 20.0f, -1.0f, 0.5f};
  EXPECT_EQ(sensor::reject_out_of_range(d, 0.8, 4.0), 4u);
  EXPECT_EQ(d.z_m, (std::vector<float>{0, 1, 0, 0, 0, 0}));
}

// Against the definition (a reading outside [min, max], or not finite, becomes 0), on the limits,
// the infinities, signed zeros and random values.
TEST(DepthFaults, RejectionIsTheRangeAndFinitenessTestOnEveryValue) {
  const float inf = std::numeric_limits<float>::infinity();
  cloud::DepthImage d;
  d.z_m = {0.8f, 4.0f, std::nextafter(0.8f, 0.0f), std::nextafter(4.0f, 5.0f), inf, -inf, -0.0f, 0.0f, std::nanf(""),
           std::numeric_limits<float>::max(), std::numeric_limits<float>::denorm_min()};
  std::mt19937 g(5);
  std::uniform_real_distribution<float> u(-2.0f, 8.0f);
  for (int i = 0; i < 10000; ++i) d.z_m.push_back(u(g));
  d.width = static_cast<int>(d.z_m.size());
  d.height = 1;
  std::vector<float> expect = d.z_m;
  std::size_t n = 0;
  for (float& z : expect)
    if (z != 0.0f && !(std::isfinite(z) && z >= 0.8f && z <= 4.0f)) {
      z = 0.0f;
      ++n;
    }
  EXPECT_EQ(sensor::reject_out_of_range(d, 0.8, 4.0), n);
  ASSERT_EQ(d.z_m.size(), expect.size());
  for (std::size_t i = 0; i < expect.size(); ++i)
    EXPECT_EQ(std::memcmp(&d.z_m[i], &expect[i], sizeof(float)), 0) << i << ": " << d.z_m[i] << " vs " << expect[i];
  EXPECT_EQ(d.z_m[0], 0.8f);
  EXPECT_EQ(d.z_m[4], 0.0f);
  EXPECT_TRUE(std::signbit(d.z_m[6]));  // -0 is no reading: left as it is
}

TEST(DepthFaults, ABurstHitsTheSeededShareOfThePixels) {
  cloud::DepthImage d;
  d.width = 100;
  d.height = 100;
  d.z_m.assign(10000, 1.5f);
  sensor::FrameFaults f;
  f.depth = sensor::FrameFaults::Depth::kNan;
  f.fraction = 0.3;
  f.seed = 7;
  cloud::DepthImage d2 = d;
  const std::size_t n = sensor::corrupt_depth(d, f);
  EXPECT_NEAR(static_cast<double>(n), 3000, 200);
  EXPECT_EQ(sensor::corrupt_depth(d2, f), n);  // the same pixels again
  f.depth = sensor::FrameFaults::Depth::kAllInvalid;
  EXPECT_EQ(sensor::corrupt_depth(d2, f), 10000u);  // NaN pixels are changed too
  EXPECT_EQ(sensor::corrupt_depth(d2, f), 0u);
}

// The loop with faults, on the scene cloud (device, arm, physics).
RunResult run_fault(const std::string& file, const std::vector<std::string>& set = {}) {
  return run_scenario(load_scenario(file, set), RunOptions{});
}

TEST(FaultsInTheLoop, PacketLossRampsTheRenderedForceToZeroAndRecordsIt) {
  const RunResult r = run_fault("config/scenarios/faults/device_packet_loss.yaml");
  const double peak = 3.3, step = peak * 0.001 / kPacketLossRamp_s * (1 + 1e-9);
  bool zero = false;
  for (std::size_t k = 1; k < r.trajectory.size(); ++k) {
    const auto& row = r.trajectory[k];
    ASSERT_TRUE(row.f_device_N.allFinite());
    EXPECT_LE(row.f_device_N.norm(), peak + 1e-9);
    if (row.t_s >= 2.2 - 1e-9 && row.t_s < 2.5 - 1e-9) {
      EXPECT_LE((row.f_device_N - r.trajectory[k - 1].f_device_N).norm(), step * (1 + 1e-9)) << row.t_s;
      if (row.t_s >= 2.2 + kPacketLossRamp_s - 1e-9) {
        EXPECT_EQ(row.f_device_N.norm(), 0.0) << row.t_s;
      }
      if (row.f_device_N.norm() == 0) zero = true;
    }
  }
  EXPECT_TRUE(zero);
  ASSERT_EQ(r.fault_records.size(), 1u);
  EXPECT_EQ(r.fault_records[0].ticks_active, 300);
  EXPECT_EQ(r.fault_records[0].effects.at("device_ticks_lost"), 300);
  EXPECT_EQ(r.force_health.nonfinite, 0);
}

TEST(FaultsInTheLoop, ATorqueLimitOrAStallKeepsTheGapBoundedAndReportsIt) {
  for (const char* f : {"config/scenarios/faults/joint_torque_limit.yaml", "config/scenarios/faults/arm_stall.yaml"}) {
    const RunResult r = run_fault(f);
    ASSERT_EQ(r.fault_records.size(), 1u);
    const auto& e = r.fault_records[0].effects;
    EXPECT_GT(e.at("max_proxy_slave_gap_m"), 0.0) << f;
    EXPECT_LT(e.at("max_proxy_slave_gap_m"), 0.3) << f;
    EXPECT_LE(e.at("max_following_error_m"), kMaxFollowingError_m + 0.01) << f;
    EXPECT_LE(r.force_health.max_force_N, 3.3 + 1e-9);
  }
}

TEST(FaultsInTheLoop, AnUnstablePhysicsStepIsAPhysicsErrorNotGarbage) {
  try {
    run_fault("config/scenarios/faults/physics_instability.yaml");
    FAIL() << "the run went on";
  } catch (const PhysicsError& e) {
    EXPECT_NE(std::string(e.what()).find("mjWARN_BADQACC"), std::string::npos) << e.what();
    EXPECT_NEAR(e.t_s, 1.0, 0.01);
  }
}

TEST(FaultsInTheLoop, WithoutAFaultsBlockNothingIsRecorded) {
  const RunResult r = run_fault("config/scenarios/scripted_through_red_env2.yaml", {"duration_s=0.5"});
  EXPECT_TRUE(r.faults.empty());
  EXPECT_TRUE(r.fault_records.empty());
  EXPECT_GT(r.force_health.max_force_N, -1.0);
}

// Camera faults on live frames (inline, 30 Hz, latency 2).
struct LiveCamera {
  Scenario sc;
  sim::Rig rig{"scenes/workcell.xml", "config/arm_fast.yaml"};
  SensingModel model;
  SensingState s;
  std::vector<FaultRecord> records;
  CameraFaultState cs;
  explicit LiveCamera(const std::string& faults)
      : sc(load_scenario("config/scenarios/paper000_T1_env2.yaml", {"cloud.source=kinect", "cloud.static_cloud=false", "cloud.rate_hz=30",
                                                                     "cloud.latency_frames=2", "cloud.concurrent=false"})) {
    sc.faults = parse_faults(YamlNode::parse(faults, "test.yaml"), true);
    model = make_sensing_model(sc, 0.001, Vec3(-0.2, -0.5, 0));
    s = make_sensing_state(sc, model, rig.world(), {});
    records.resize(sc.faults.faults.size());
  }
  bool step(long k) {
    rig.world().begin_step();
    const bool d = faulted_sensing_step(model, s, rig.world(), k, 0.001 * static_cast<double>(k), 1, sc.faults, records, cs);
    rig.world().end_step();
    return d;
  }
};

TEST(CameraFaults, FrozenFramesDeliverIdenticalClouds) {
  LiveCamera cam("- {kind: camera_freeze, start_s: 0.05, duration_s: 1}");
  std::vector<cloud::PointCloud> clouds;
  for (long k = 0; k <= 231; ++k)
    if (cam.step(k)) clouds.push_back(cam.s.cloud.cloud);
  ASSERT_GE(clouds.size(), 4u);  // deliveries at 99, 132, ... all frozen
  for (const auto& c : clouds) {
    ASSERT_EQ(c.size(), clouds[0].size());
    EXPECT_EQ(c.p_m, clouds[0].p_m);
  }
  EXPECT_EQ(cam.records[0].effects.at("frames_frozen"), static_cast<double>(clouds.size()));
}

TEST(CameraFaults, DroppedFramesAreNotDeliveredAndLateOnesComeDelayFramesLater) {
  LiveCamera drop("- {kind: camera_drop, start_s: 0.05, duration_s: 0.1}");
  std::vector<long> delivered;
  for (long k = 0; k <= 231; ++k)
    if (drop.step(k)) delivered.push_back(k);
  EXPECT_EQ(delivered, (std::vector<long>{165, 198, 231}));  // 99 and 132 were due in the fault
  EXPECT_EQ(drop.records[0].effects.at("frames_dropped"), 2);
  LiveCamera late("- {kind: camera_late, start_s: 0.05, duration_s: 0.2, delay_frames: 2}");
  delivered.clear();
  for (long k = 0; k <= 297; ++k)
    if (late.step(k)) delivered.push_back(k);
  // Due at 99, 132, 165, 198, 231 (in the fault): the first two held, each then two periods late;
  // at 264 the fault is over: the newest frame delivered, the held ones discarded.
  EXPECT_EQ(delivered, (std::vector<long>{165, 198, 231, 264, 297}));
  EXPECT_EQ(late.records[0].effects.at("frames_delayed"), 5);
  EXPECT_EQ(late.records[0].effects.at("frames_skipped"), 2);
}

TEST(CameraFaults, MarkerLossKeepsTheLastRegistrationAndFlagsTheFrames) {
  LiveCamera cam("- {kind: marker_lost, start_s: 0.01, duration_s: 1}");
  const Iso3 before = cam.s.cloud.view.T_cloud_cam;
  int delivered = 0;
  for (long k = 0; k <= 165; ++k)
    if (cam.step(k)) {
      ++delivered;
      EXPECT_TRUE(cam.s.cloud.view.T_cloud_cam.isApprox(before, 0.0));
    }
  EXPECT_EQ(delivered, 3);
  EXPECT_EQ(cam.records[0].effects.at("registrations_held"), 3);
}

TEST(CameraFaults, AnAllInvalidFrameIsRejectedAndTheLastCloudKept) {
  LiveCamera cam("- {kind: camera_invalid, start_s: 0.01, duration_s: 1}");
  const std::size_t n = cam.s.cloud.cloud.size();
  for (long k = 0; k <= 165; ++k) EXPECT_FALSE(cam.step(k));
  EXPECT_EQ(cam.s.cloud.cloud.size(), n);
  EXPECT_EQ(cam.records[0].effects.at("frames_rejected"), 3);
}

TEST(CameraFaults, ANanBurstLeavesForcesFiniteAndTheToolOutsideTheCloud) {
  const RunResult r = run_fault("config/scenarios/faults/depth_nan.yaml");
  EXPECT_EQ(r.force_health.nonfinite, 0);
  EXPECT_LE(r.force_health.max_force_N, 3.3 + 1e-9);
  EXPECT_EQ(r.metrics.collisions, 0);
  EXPECT_GT(r.fault_records[0].effects.at("readings_rejected"), 0);
  for (const auto& row : r.trajectory) ASSERT_TRUE(row.f_device_N.allFinite() && row.proxy_m.allFinite());
}

}  // namespace
}  // namespace pcavr::teleop
