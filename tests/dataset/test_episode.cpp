// One episode end to end in this process: run, write, read back. The file has the documented
// groups, datasets, shapes, dtypes and attributes; the same index gives the same bytes; the
// states replay in the stored world to the recorded tool pose and contact force; the camera's
// depth back-projected with the stored intrinsics and extrinsics lands on the stored cloud.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "dataset/episode.hpp"
#include "dataset/episode_file.hpp"
#include "dataset/h5.hpp"
#include "dataset/replay.hpp"
#include "dataset/spec.hpp"

namespace pcavr::dataset {
namespace {

namespace fs = std::filesystem;

fs::path tmp(const std::string& name) { return fs::temp_directory_path() / ("pcavr_test_episode_" + std::to_string(::getpid()) + "_" + name); }

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

DatasetSpec short_spec(std::vector<std::string> extra = {}) {
  std::vector<std::string> o{"episodes=4", "tasks.reach.duration_s=1.2", "tasks.free.duration_s=1.2", "record.decimation=7"};
  o.insert(o.end(), extra.begin(), extra.end());
  return load_dataset_spec("config/dataset/example.yaml", o);
}

TEST(Episode, FileHasTheDocumentedLayout) {
  const DatasetSpec spec = short_spec();
  const EpisodeData e = run_episode(spec, 3, tmp("w3").string());  // the free tour: fixed duration
  ASSERT_EQ(e.plan.task, "free");
  EXPECT_EQ(e.rows, 172u);  // ceil(1200 ticks / 7)
  const fs::path p = tmp("layout") / "episodes" / "demo_000003.hdf5";
  write_episode_file(p, spec, e);
  const H5File f = H5File::open_read(p.string());
  EXPECT_EQ(f.children("data"), (std::vector<std::string>{"demo_3"}));
  EXPECT_DOUBLE_EQ(f.attr_double("data", "total"), 172);
  EXPECT_NE(f.attr_string("data", "env_args").find("\"env_name\":\"pcavr_workcell\""), std::string::npos);
  EXPECT_EQ(f.attr_string("data", "pcavr_spec_hash"), spec_hash(spec));
  const std::string g = "data/demo_3";
  EXPECT_EQ(f.children(g), (std::vector<std::string>{"actions", "collision_events", "dones", "obs", "rewards", "states"}));
  EXPECT_NE(f.attr_string(g, "model_file").find("<mujoco model=\"pcavr_workcell\""), std::string::npos);
  EXPECT_EQ(f.attr_string(g, "model_file").find("<include"), std::string::npos);
  EXPECT_EQ(f.attr_string(g, "task"), "free");
  EXPECT_EQ(f.attr_string(g, "environment"), "I");
  EXPECT_EQ(f.attr_string(g, "operator_profile"), "scripted");
  EXPECT_DOUBLE_EQ(f.attr_double(g, "decimation"), 7);
  EXPECT_NEAR(f.attr_double(g, "control_rate_hz"), 1000.0 / 7, 1e-9);
  for (const char* a : {"seed", "world_seed", "world_redraws", "world_draw", "success", "metrics", "physics_dt_s", "goal_pos_m"})
    EXPECT_TRUE(f.has_attr(g, a)) << a;
  EXPECT_EQ(f.dims(g + "/states"), (std::vector<std::size_t>{172, 15}));
  EXPECT_EQ(f.dims(g + "/actions"), (std::vector<std::size_t>{172, 6}));
  EXPECT_EQ(f.dims(g + "/rewards"), (std::vector<std::size_t>{172}));
  EXPECT_EQ(f.dtype(g + "/dones"), "uint8");
  EXPECT_EQ(f.read_f64(g + "/dones").back(), 1.0);
  const std::vector<double> states = f.read_f64(g + "/states");
  for (std::size_t r = 0; r < 172; ++r) ASSERT_NEAR(states[r * 15], 0.007 * static_cast<double>(r), 1e-9) << "row " << r;
  struct Want {
    const char* name;
    std::size_t cols;
    const char* dtype;
    const char* unit;
    const char* frame;
  };
  const Want want[] = {{"joint_pos_rad", 7, "float64", "rad", "joint"},        {"joint_vel_rad_per_s", 7, "float64", "rad/s", "joint"},
                       {"joint_torque_Nm", 7, "float64", "N m", "joint"},     {"tool_pos_m", 3, "float64", "m", "base"},
                       {"tool_quat_wxyz", 4, "float64", "1", "base"},         {"hip_pos_m", 3, "float64", "m", "base"},
                       {"proxy_pos_m", 3, "float64", "m", "base"},            {"force_regional_N", 3, "float64", "N", "base"},
                       {"force_attractive_N", 3, "float64", "N", "base"},     {"force_repulsive_N", 3, "float64", "N", "base"},
                       {"force_device_N", 3, "float64", "N", "base"},         {"wrist_force_N", 3, "float64", "N", "sensor"},
                       {"wrist_torque_Nm", 3, "float64", "N m", "sensor"},    {"contact_force_N", 3, "float64", "N", "base"},
                       {"proxy_in_contact", 0, "int8", "1", "-"},             {"arm_in_contact", 0, "int8", "1", "-"},
                       {"collision", 0, "int8", "1", "-"}};
  EXPECT_EQ(f.children(g + "/obs").size(), std::size(want));
  for (const Want& w : want) {
    const std::string n = g + "/obs/" + w.name;
    ASSERT_TRUE(f.exists(n)) << n;
    const std::vector<std::size_t> shape = w.cols ? std::vector<std::size_t>{172, w.cols} : std::vector<std::size_t>{172};
    EXPECT_EQ(f.dims(n), shape) << n;
    EXPECT_EQ(f.dtype(n), w.dtype) << n;
    EXPECT_EQ(f.attr_string(n, "unit"), w.unit) << n;
    EXPECT_EQ(f.attr_string(n, "frame"), w.frame) << n;
  }
  // qpos in states is obs/joint_pos_rad; the tool quaternion is a unit quaternion.
  const std::vector<double> q = f.read_f64(g + "/obs/joint_pos_rad"), quat = f.read_f64(g + "/obs/tool_quat_wxyz");
  for (std::size_t r = 0; r < 172; r += 17) {
    for (std::size_t j = 0; j < 7; ++j) EXPECT_EQ(states[r * 15 + 1 + j], q[r * 7 + j]);
    EXPECT_NEAR(std::hypot(std::hypot(quat[4 * r], quat[4 * r + 1]), std::hypot(quat[4 * r + 2], quat[4 * r + 3])), 1.0, 1e-12);
  }
  fs::remove_all(tmp("layout"));
}

TEST(Episode, SameIndexGivesTheSameBytesAndReplaysExactly) {
  const DatasetSpec spec = short_spec();
  const fs::path a = tmp("a") / "demo_000001.hdf5", b = tmp("b") / "demo_000001.hdf5";
  write_episode_file(a, spec, run_episode(spec, 1, tmp("w1a").string()));
  write_episode_file(b, spec, run_episode(spec, 1, tmp("w1b").string()));
  EXPECT_EQ(bytes(a), bytes(b));
  const ReplayReport r = replay_demo(a.string(), 1);
  EXPECT_GT(r.rows, 100u);
  EXPECT_LE(r.max_tool_pos_diff_m, 1e-9);
  EXPECT_LE(r.max_tool_rot_diff_rad, 1e-9);
  EXPECT_LE(r.max_contact_force_diff_N, 1e-6);
  EXPECT_LE(r.max_wrist_force_diff_N, 1e-6);
  EXPECT_NE(dataset_info(a.string()).find("demo_1"), std::string::npos);
  fs::remove_all(tmp("a"));
  fs::remove_all(tmp("b"));
}

// Worlds with capsule obstacles (randomize.capsule_probability 0.5): every episode replays from
// its states in its stored world (MuJoCo's capsule collisions, the pre-filter's capsule pairs).
TEST(Episode, CapsuleWorldEpisodesReplayExactly) {
  const DatasetSpec spec = short_spec({"randomize.capsule_probability=0.5"});
  int capsules = 0;
  for (int index = 0; index < 4; ++index) {
    const fs::path file = tmp("caps") / "demo.hdf5";
    const EpisodeData e = run_episode(spec, index, tmp("wcaps").string());
    for (const auto& o : e.world.draw.obstacles) capsules += o.kept && o.type == "capsule" ? 1 : 0;
    write_episode_file(file, spec, e);
    const ReplayReport r = replay_demo(file.string(), index);
    EXPECT_GT(r.rows, 100u) << index;
    EXPECT_LE(r.max_tool_pos_diff_m, 1e-9) << index;
    EXPECT_LE(r.max_tool_rot_diff_rad, 1e-9) << index;
    EXPECT_LE(r.max_contact_force_diff_N, 1e-6) << index;
    EXPECT_LE(r.max_wrist_force_diff_N, 1e-6) << index;
    fs::remove_all(tmp("caps"));
  }
  EXPECT_GT(capsules, 0);
}

TEST(Episode, ReplayOfAnotherDemoOrFileIsAnInputError) {
  const DatasetSpec spec = short_spec();
  const fs::path a = tmp("c") / "demo_000000.hdf5";
  write_episode_file(a, spec, run_episode(spec, 0, tmp("w0").string()));
  EXPECT_THROW(replay_demo(a.string(), 5), InputError);
  EXPECT_THROW(replay_demo(tmp("missing.hdf5").string(), 0), InputError);
  fs::remove_all(tmp("c"));
}

TEST(Episode, CameraFramesBackProjectOntoTheStoredCloud) {
  const DatasetSpec spec = short_spec({"record.camera.enabled=true", "record.camera.rate_hz=5", "tasks.reach.duration_s=0.5"});
  const EpisodeData e = run_episode(spec, 0, tmp("wc").string());
  ASSERT_TRUE(e.has_camera);
  const CameraData& c = e.camera;
  ASSERT_GE(c.frames, 2u);
  EXPECT_EQ(c.tick[0], 0);
  EXPECT_EQ(c.tick[1], 200);  // 5 Hz
  const std::size_t W = static_cast<std::size_t>(c.width), N = W * static_cast<std::size_t>(c.height);
  EXPECT_EQ(c.rgb.size(), c.frames * N * 3);
  EXPECT_EQ(c.labels.size(), c.frames * N);
  double worst = 0;
  std::size_t checked = 0;
  for (std::size_t f = 0; f < c.frames; ++f) {
    Eigen::Matrix4d T;
    for (int i = 0; i < 16; ++i) T(i / 4, i % 4) = c.T_base_cam_est[f * 16 + static_cast<std::size_t>(i)];
    for (long long k = c.cloud_offsets[f]; k < c.cloud_offsets[f + 1]; k += 7) {
      const std::size_t kk = static_cast<std::size_t>(k), pix = c.cloud_pixel[kk];
      const double z = c.cloud_depth_mm[f * N + pix] / 1000.0;
      const double u = static_cast<double>(pix % W), v = static_cast<double>(pix / W);
      const Eigen::Vector4d p_cam((u - c.cx_px) / c.fx_px * z, (v - c.cy_px) / c.fy_px * z, z, 1.0);
      const Eigen::Vector3d p = (T * p_cam).head<3>();
      const Eigen::Vector3d stored(c.cloud_points_m[3 * kk], c.cloud_points_m[3 * kk + 1], c.cloud_points_m[3 * kk + 2]);
      worst = std::max(worst, (p - stored).norm());
      ++checked;
    }
    // The estimated extrinsics are the marker's registration: within a centimetre of the truth.
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(c.T_base_cam_est[f * 16 + 4 * static_cast<std::size_t>(i) + 3], c.T_base_cam_true[f * 16 + 4 * static_cast<std::size_t>(i) + 3], 0.01);
  }
  EXPECT_GT(checked, 1000u);
  EXPECT_LT(worst, 1e-3);
}

}  // namespace
}  // namespace pcavr::dataset
