// The whole tick: back-ends agree, edge cases stay finite, smoothing removes guidance jitter
// without delaying the regional constraint.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "haptics/engine.hpp"
#include "haptics/procedural_cloud.hpp"

namespace pcavr::haptics {
namespace {

// Past obstacle 2's side wall (x = 0.05) and over its top (z = 0.10), 1-4 cm away, pressing
// into the top at the end.
Vec3 path_point(int k) {
  const double s = k / 1000.0;
  if (s < 0.5) return Vec3(0.02 + 0.03 * s, -0.08 + 0.1 * s, 0.05);
  return Vec3(0.045 + 0.1 * (s - 0.5), -0.03, 0.13 - 0.06 * (s - 0.5));
}

TEST(Engine, TheThreeBackEndsGiveTheSameProxyAndForcesWithin1e6N) {
  const auto cloud = testing::kinect_table_cloud(320, 240, true, 9);
  std::vector<std::vector<TickOutput>> runs;
  for (const char* backend : {"pcavr", "pcl_kdtree", "pcl_octree"}) {
    HapticsSettings s;
    s.index.backend = backend;
    ConstraintModel model(s);
    model.set_target_labels({4});
    model.update_cloud(cloud);
    ConstraintState st;
    std::vector<TickOutput> outs(1000);
    for (int k = 0; k < 1000; ++k) tick(model, st, path_point(k), outs[static_cast<std::size_t>(k)]);
    runs.push_back(outs);
  }
  int contacts = 0, repelled = 0;
  for (std::size_t k = 0; k < runs[0].size(); ++k) {
    const TickOutput& a = runs[0][k];
    contacts += a.in_contact;
    repelled += a.f_repulsive_N.norm() > 1e-3;
    for (std::size_t b = 1; b < runs.size(); ++b) {
      const TickOutput& o = runs[b][k];
      ASSERT_LT((a.proxy_m - o.proxy_m).norm(), 1e-9) << "back-end " << b << " tick " << k;
      ASSERT_LT((a.f_regional_N - o.f_regional_N).norm(), 1e-6) << k;
      ASSERT_LT((a.f_repulsive_N - o.f_repulsive_N).norm(), 1e-6) << k;
      ASSERT_LT((a.f_attractive_N - o.f_attractive_N).norm(), 1e-6) << k;
      ASSERT_LT((a.f_device_N - o.f_device_N).norm(), 1e-6) << k;
    }
  }
  EXPECT_GT(contacts, 50);   // the path does touch
  EXPECT_GT(repelled, 100);  // and is repelled
}

void run_ticks(const cloud::PointCloud& c, const std::vector<Vec3>& hips) {
  for (const GuidanceMethod method : {GuidanceMethod::kLaff, GuidanceMethod::kPff}) {
    HapticsSettings s;
    s.guidance.method = method;
    ConstraintModel model(s);
    model.set_target(Vec3(0.1, 0.1, 0.1));
    model.update_cloud(c);
    ConstraintState st;
    TickOutput out;
    for (const Vec3& h : hips) {
      tick(model, st, h, out);
      ASSERT_TRUE(out.proxy_m.allFinite()) << config::name_of(method);
      ASSERT_TRUE(out.f_device_N.allFinite()) << config::name_of(method);
      ASSERT_TRUE(out.f_regional_N.allFinite()) << config::name_of(method);
      ASSERT_TRUE(out.f_repulsive_N.allFinite()) << config::name_of(method);
    }
  }
}

std::vector<Vec3> through(const Vec3& p) {
  std::vector<Vec3> h;
  for (int k = -20; k <= 20; ++k) h.push_back(p + Vec3(0.0003 * k, 0.0001 * k, -0.001 * k));
  for (int k = 0; k < 10; ++k) h.push_back(p);  // exactly on the point
  return h;
}

TEST(Engine, EdgeCasesGiveFiniteForces) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cloud::PointCloud empty;
  run_ticks(empty, through(Vec3(0, 0, 0)));
  cloud::PointCloud single;
  single.p_m = {{0.01f, 0.02f, 0.03f}};
  run_ticks(single, through(Vec3(0.01, 0.02, 0.03)));
  cloud::PointCloud coincident;
  coincident.p_m.assign(100, Eigen::Vector3f(0.01f, 0.02f, 0.03f));
  run_ticks(coincident, through(Vec3(0.01, 0.02, 0.03)));
  cloud::PointCloud with_nan = testing::plane_cloud(0.003, 0.05);
  for (std::size_t i = 0; i < with_nan.size(); i += 3) with_nan.p_m[i] = Eigen::Vector3f(nan, nan, nan);
  run_ticks(with_nan, through(Vec3(0.003, 0.003, 0.0)));
  // HIP exactly on a point of a dense plane, and a NaN HIP.
  auto plane = testing::plane_cloud(0.003, 0.05);
  auto hips = through(Vec3(0.003, 0.003, 0.0));
  hips.push_back(Vec3(std::nan(""), 0, 0));
  hips.push_back(Vec3(0.003, 0.003, 0.0));
  run_ticks(plane, hips);
}

TEST(Engine, SmoothingRemovesGuidanceJitterWithoutDelayingTheRegionalConstraint) {
  // A live noisy cloud (new Kinect noise every 33 ms frame); the HIP glides 2-3 cm from
  // obstacle 2's wall towards it, then presses on its top.
  double jitter[2] = {0, 0};
  std::vector<Vec3> regional[2];
  for (int smooth = 0; smooth < 2; ++smooth) {
    HapticsSettings s;
    s.device.smoothing = smooth == 1;
    ConstraintModel model(s);
    model.set_target_labels({4});
    ConstraintState st;
    TickOutput out;
    Vec3 prev_g = Vec3::Zero();
    double sum = 0;
    int n = 0;
    for (int k = 0; k < 1000; ++k) {
      if (k % 33 == 0) model.update_cloud(testing::kinect_table_cloud(320, 240, true, 100 + static_cast<std::uint64_t>(k / 33)));
      const double t = k / 1000.0;
      const Vec3 hip = t < 0.7 ? Vec3(0.02 + 0.01 * t, -0.08 + 0.1 * t, 0.05) : Vec3(0.1, -0.04, 0.115 - 0.05 * (t - 0.7));
      tick(model, st, hip, out);
      const Vec3 g = out.f_device_N - out.f_regional_N;  // the guidance part of the output
      if (k > 0 && t < 0.7) {
        sum += (g - prev_g).squaredNorm();
        ++n;
      }
      prev_g = g;
      regional[smooth].push_back(out.f_regional_N);
    }
    jitter[smooth] = std::sqrt(sum / n);
  }
  RecordProperty("guidance_jitter_raw_N", std::to_string(jitter[0]));
  RecordProperty("guidance_jitter_smoothed_N", std::to_string(jitter[1]));
  std::printf("guidance jitter (rms tick-to-tick change): raw %.5f N, smoothed %.5f N\n", jitter[0], jitter[1]);
  EXPECT_GT(jitter[0], 1e-3);               // the raw repulsion does jitter on a live noisy cloud
  EXPECT_LT(jitter[1], jitter[0] / 5);      // smoothing removes most of it
  int contacts = 0;
  for (std::size_t k = 0; k < regional[0].size(); ++k) {
    ASSERT_EQ(regional[0][k], regional[1][k]) << k;  // the regional constraint is not delayed
    contacts += regional[0][k].norm() > 0;
  }
  EXPECT_GT(contacts, 10);
}

}  // namespace
}  // namespace pcavr::haptics
