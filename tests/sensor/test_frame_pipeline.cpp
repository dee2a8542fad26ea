// The per-frame pipeline on the shipped work cell, against MuJoCo's ground truth: marker
// registration (eq. 1), per-object segmentation IoU, the model-based self-filter.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>

#include "cloud/pcd_io.hpp"
#include "sensor/frame_pipeline.hpp"

namespace pcavr::sensor {
namespace {

class Workcell : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    world_ = new sim::World(sim::World::load("scenes/workcell.xml"));
  }
  static void TearDownTestSuite() {
    delete world_;
    world_ = nullptr;
  }
  void SetUp() override {
    world_->reset();
    mj_forward(world_->model(), world_->data());
  }
  FrameResult run(const PipelineSettings& s, std::uint64_t seed = 7) {
    FramePipeline p(*world_, s);
    Rng rng = make_rng(seed);
    FrameResult r;
    p.process(*world_, rng, r);
    return r;
  }
  static sim::World* world_;
};
sim::World* Workcell::world_ = nullptr;

TEST_F(Workcell, RegistrationWithNoiseWithin5mmAndHalfDegree) {
  PipelineSettings s;  // noise on, touch error 0.5 mm per axis
  s.touch_sigma_m = 0.0005;
  const FrameResult r = run(s);
  ASSERT_TRUE(r.marker_found);
  std::printf("noise on: %.3f mm, %.4f deg\n", r.registration_error.translation_mm, r.registration_error.rotation_deg);
  EXPECT_LE(r.registration_error.translation_mm, 5.0);
  EXPECT_LE(r.registration_error.rotation_deg, 0.5);
}

TEST_F(Workcell, WithoutGroundTruthTheCloudIsTheSameAndTheChecksAreSkipped) {
  PipelineSettings s;
  s.touch_sigma_m = 0.0005;
  const FrameResult with = run(s, 3);
  s.ground_truth = false;
  FramePipeline p(*world_, s);
  Rng rng = make_rng(3);
  FrameResult first, second;
  p.process(*world_, rng, first);
  p.process(*world_, rng, second);  // registered once: the first frame's camera pose is reused
  ASSERT_TRUE(first.marker_found && second.marker_found);
  EXPECT_EQ(first.cloud.p_m, with.cloud.p_m);
  EXPECT_EQ(first.cloud.label, with.cloud.label);
  EXPECT_TRUE(first.objects.empty());
  EXPECT_TRUE(second.T_base_cam_est.isApprox(first.T_base_cam_est, 0.0));
  EXPECT_GT(second.cloud.size(), 20000u);
  EXPECT_NE(second.cloud.p_m, first.cloud.p_m);  // new noise
  EXPECT_FALSE(with.objects.empty());
}

TEST_F(Workcell, WithoutTruthChecksTheRecordedOutputsAreTheSameAndOnlyTheChecksAreSkipped) {
  PipelineSettings s;
  const FrameResult with = run(s, 5);
  s.truth_checks = false;
  const FrameResult without = run(s, 5);
  EXPECT_EQ(without.cloud.p_m, with.cloud.p_m);
  EXPECT_EQ(without.cloud.label, with.cloud.label);
  EXPECT_EQ(without.cloud_pixel, with.cloud_pixel);
  EXPECT_EQ(without.body_id.id, with.body_id.id);
  EXPECT_EQ(without.filled_depth.z_m, with.filled_depth.z_m);
  EXPECT_EQ(without.clean.rgb.rgb, with.clean.rgb.rgb);
  EXPECT_TRUE(without.T_base_cam_est.isApprox(with.T_base_cam_est, 0.0));
  EXPECT_EQ(without.removed_self_model, with.removed_self_model);  // the applied filter
  EXPECT_GT(with.removed_self_ids, 0u);
  EXPECT_EQ(without.removed_self_ids, 0u);  // the other one's count is a check
  EXPECT_FALSE(with.objects.empty());
  EXPECT_TRUE(without.objects.empty());
}

TEST_F(Workcell, RegistrationWithoutNoiseWithinHalfMillimetre) {
  for (bool refine : {false, true}) {
    PipelineSettings s;
    s.kinect.noise.enabled = false;
    s.refine_marker_with_depth = refine;
    const FrameResult r = run(s);
    ASSERT_TRUE(r.marker_found);
    std::printf("noise off, depth refinement %d: %.3f mm, %.4f deg\n", refine, r.registration_error.translation_mm,
                r.registration_error.rotation_deg);
    EXPECT_LE(r.registration_error.translation_mm, 0.5);
    EXPECT_LE(r.registration_error.rotation_deg, 0.05);
  }
}

TEST_F(Workcell, SegmentationIoUAtLeast0p9ForEveryObstacleAndTarget) {
  PipelineSettings s;
  const FrameResult r = run(s);
  ASSERT_EQ(r.objects.size(), 6u);
  for (const auto& o : r.objects) {
    std::printf("%-15s IoU %.3f (%zu px)\n", o.name.c_str(), o.iou, o.true_pixels);
    EXPECT_GE(o.iou, 0.9) << o.name;
    ASSERT_GE(o.cluster, 0) << o.name;
    EXPECT_EQ(r.clusters[o.cluster].is_target, o.is_target) << o.name;
    // Targets: P_pole (eq. 14) lies on the target's top face, within its radius of the axis.
    if (o.is_target) {
      const Vec3 c = r.clusters[o.cluster].centroid_m;
      EXPECT_LT((c - o.true_pos_base_m).head<2>().norm(), 0.03) << o.name;
      EXPECT_NEAR(c.z(), o.true_pos_base_m.z() + 0.015, 0.01) << o.name;
    }
  }
}

TEST_F(Workcell, ModelSelfFilterLeavesUnderHalfPercentOfRobotPointsInTenSeededPoses) {
  PipelineSettings s;  // noise on, model-based self-filter with the default margin
  const VecX home = world_->arm_q_rad();
  std::mt19937_64 gen(2024);
  std::uniform_real_distribution<double> dq(-0.6, 0.6);
  std::size_t robot = 0, left = 0, removed_ids = 0, removed_model = 0;
  FramePipeline p(*world_, s);
  for (int pose = 0; pose < 10; ++pose) {
    VecX q = home;
    for (int j = 0; j < q.size(); ++j) q[j] += dq(gen);
    world_->set_arm_q(q);
    mj_forward(world_->model(), world_->data());
    Rng rng = make_rng(100 + pose);
    FrameResult r;
    p.process(*world_, rng, r);
    robot += r.robot_points_true;
    left += r.robot_points_left;
    removed_ids += r.removed_self_ids;
    removed_model += r.removed_self_model;
    EXPECT_LT(r.robot_points_left, 0.005 * r.robot_points_true + 1) << "pose " << pose;
    EXPECT_EQ(r.removed_self_ids, r.robot_points_true);  // the exact filter removes exactly those
  }
  std::printf("robot points %zu, left %zu; removed by ids %zu, by model %zu\n", robot, left, removed_ids, removed_model);
  EXPECT_GT(robot, 10000u);
  EXPECT_LT(static_cast<double>(left), 0.005 * robot);
}

TEST_F(Workcell, PcdRoundTripOfThePipelineCloudKeepsPointsColoursAndLabels) {
  PipelineSettings s;
  const FrameResult r = run(s);
  ASSERT_GT(r.cloud.size(), 10000u);
  const std::string path = (std::filesystem::temp_directory_path() / "pcavr_pipeline.pcd").string();
  cloud::write_pcd(path, r.cloud);
  const cloud::PointCloud back = cloud::read_pcd(path);
  ASSERT_EQ(back.size(), r.cloud.size());
  EXPECT_EQ(back.p_m, r.cloud.p_m);
  EXPECT_EQ(back.rgb, r.cloud.rgb);
  EXPECT_EQ(back.label, r.cloud.label);
  for (const auto& p : back.p_m) ASSERT_TRUE(p.allFinite());
}

TEST_F(Workcell, SameSeedGivesIdenticalCloud) {
  PipelineSettings s;
  const FrameResult a = run(s, 11), b = run(s, 11);
  ASSERT_EQ(a.cloud.size(), b.cloud.size());
  EXPECT_EQ(a.cloud.p_m, b.cloud.p_m);
  EXPECT_EQ(a.cloud.label, b.cloud.label);
}

}  // namespace
}  // namespace pcavr::sensor
