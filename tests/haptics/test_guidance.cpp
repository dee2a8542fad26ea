// Guidance: the papers' sigmoid, attraction and gain functions, LAFF (paper 000) and the
// robot-centred PFF (paper 001).
#include <gtest/gtest.h>

#include "haptics/engine.hpp"
#include "haptics/guidance_math.hpp"
#include "haptics/procedural_cloud.hpp"

namespace pcavr::haptics {
namespace {

TEST(GuidanceMath, SigmoidValuesAndGradientMatchFiniteDifferences) {
  const double g = 100.0;
  EXPECT_DOUBLE_EQ(sigmoid_potential(0.0, g), 0.5);
  EXPECT_DOUBLE_EQ(sigmoid_gradient_magnitude(0.0, g), g / 4);
  for (double iso = 0.001; iso < 0.1; iso += 0.003) {
    const double h = 1e-7;
    const double fd = (sigmoid_potential(iso - h, g) - sigmoid_potential(iso + h, g)) / (2 * h);
    EXPECT_NEAR(sigmoid_gradient_magnitude(iso, g), fd, 1e-5 * g) << iso;
  }
  EXPECT_LT(sigmoid_gradient_magnitude(1e6, g), 1e-200);  // no overflow far away
  EXPECT_TRUE(std::isfinite(sigmoid_gradient_magnitude(1e6, g)));
  EXPECT_TRUE(std::isfinite(sigmoid_potential(1e6, g)));
}

TEST(GuidanceMath, PredictionWeightAttractionAndGainAreTheEquations) {
  EXPECT_DOUBLE_EQ(prediction_weight(Vec3::Zero(), Vec3(0.05, 0, 0)), std::exp(-0.1));
  const Vec3 att = attraction(Vec3(1, 2, 3), Vec3(0, 0, 0), 30.0);
  EXPECT_EQ(att, Vec3(30, 60, 90));
  EXPECT_EQ(guidance_force(0.04, Vec3(1, 0, 0), Vec3(0, 2, 0)), Vec3(0.04, 0.08, 0));
}

TEST(GuidanceMath, RegionalDampingOpposesMotionIntoTheSurfaceOnly) {
  const Vec3 n = Vec3::UnitZ();
  const Vec3 into = regional_force(Vec3(0, 0, 0.011), Vec3(0, 0, 0.010), Vec3(0, 0, -0.1), n, 800, 2);
  EXPECT_NEAR(into.z(), 0.8 + 0.2, 1e-12);  // spring plus damping against the motion
  const Vec3 out = regional_force(Vec3(0, 0, 0.011), Vec3(0, 0, 0.010), Vec3(0.1, 0, 0.1), n, 800, 2);
  EXPECT_NEAR(out.z(), 0.8, 1e-12);
  EXPECT_NEAR(out.x(), 0.0, 1e-12);
}

std::unique_ptr<cloud::SpatialIndex> index_of(const cloud::PointCloud& c) {
  auto index = cloud::make_spatial_index(cloud::IndexBackend::kPcavr, 0.02);
  index->build(c.p_m, {});
  return index;
}

TEST(Laff, RepulsionPushesAwayOnlyWhileApproaching) {
  auto index = index_of(testing::plane_cloud(0.0025, 0.15));
  const GuidanceSettings g;
  const Vec3 p(0.0, 0.0, 0.02);
  int pred = -1;
  const Vec3 towards = laff_repulsion(*index, 1u, g, p, Vec3(0.01, 0, -0.05), &pred);
  EXPECT_GT(towards.z(), 0.0);
  EXPECT_NEAR(towards.z(), sigmoid_gradient_magnitude(0.02, g.gamma_per_m), 1e-6 * g.gamma_per_m);
  // Straight off the plane: no tangential part beyond the float rounding of the guidance sums
  // (SumPrecision::kFast, ~1e-7 relative).
  EXPECT_LT(towards.head<2>().norm(), 1e-6 * towards.norm());
  EXPECT_EQ(pred, 0);  // nothing ahead of a single plane
  EXPECT_EQ(laff_repulsion(*index, 1u, g, p, Vec3::Zero(), &pred), Vec3::Zero());            // standing still
  EXPECT_EQ(laff_repulsion(*index, 1u, g, p, Vec3(0.05, 0.0, 0.05), &pred), Vec3::Zero());   // moving away
  EXPECT_EQ(laff_repulsion(*index, 1u, g, p, Vec3(0.05, 0.0, 0.0), &pred), Vec3::Zero());    // parallel
  EXPECT_EQ(laff_repulsion(*index, 1u, g, Vec3(0, 0, 0.2), Vec3(0, 0, -1), &pred), Vec3::Zero());  // out of R_l
}

TEST(Laff, PredictionAddsTermsOnlyWhenAnotherSurfaceLiesAhead) {
  // A corridor: floor z = 0 and ceiling z = 0.09. At z = 0.02, the step of R_l = 5 cm along the
  // floor's repulsion lands 2 cm under the ceiling: one predicted term, pointing back down. The
  // next step lands behind the ceiling, which ends the prediction.
  auto floor_only = testing::plane_cloud(0.0025, 0.15, 0.0);
  auto corridor = testing::merge({testing::plane_cloud(0.0025, 0.15, 0.0), testing::plane_cloud(0.0025, 0.15, 0.09)});
  const GuidanceSettings g;
  const Vec3 p(0.0, 0.0, 0.02), v(0, 0, -0.05);
  int pred_floor = -1, pred_corridor = -1;
  auto i1 = index_of(floor_only);
  auto i2 = index_of(corridor);
  const Vec3 f1 = laff_repulsion(*i1, 1u, g, p, v, &pred_floor);
  const Vec3 f2 = laff_repulsion(*i2, 1u, g, p, v, &pred_corridor);
  EXPECT_EQ(pred_floor, 0);
  EXPECT_EQ(pred_corridor, 1);
  // eq. (12)-(13): the predicted term is the ceiling's repulsion at ES_1 weighted by exp(-2*0.05)
  const double expected = sigmoid_gradient_magnitude(0.02, g.gamma_per_m) -
                          std::exp(-0.1) * sigmoid_gradient_magnitude(0.02, g.gamma_per_m);
  EXPECT_NEAR(f2.z(), expected, 1e-6 * g.gamma_per_m);
  EXPECT_LT(f2.z(), f1.z());
  GuidanceSettings none = g;
  none.prediction_steps = 0;
  EXPECT_NEAR(laff_repulsion(*i2, 1u, none, p, v, &pred_corridor).z(), f1.z(), 1e-9);
}

TEST(Laff, OneTermPerObstacleCluster) {
  // A wall x = -0.02 (cluster slot 0) and a floor z = -0.03 (slot 1), approached together: eq.
  // (13) sums one sigmoid term per cluster, each along its own normal.
  auto wall = testing::plane_cloud(0.0025, 0.1, 0.0);
  for (auto& p : wall.p_m) p = Eigen::Vector3f(-0.02f, p.x(), p.y());
  auto floor = testing::plane_cloud(0.0025, 0.1, -0.03);
  // An L-shaped corner: neither extends behind the other.
  std::erase_if(wall.p_m, [](const Eigen::Vector3f& p) { return p.z() < -0.03f; });
  std::erase_if(floor.p_m, [](const Eigen::Vector3f& p) { return p.x() < -0.02f; });
  std::vector<Eigen::Vector3f> pts = wall.p_m;
  pts.insert(pts.end(), floor.p_m.begin(), floor.p_m.end());
  std::vector<std::uint8_t> slot(wall.size(), 0);
  slot.resize(pts.size(), 1);
  auto index = cloud::make_spatial_index(cloud::IndexBackend::kPcavr);
  index->build(pts, slot);
  const GuidanceSettings g;
  int pred = -1;
  const Vec3 both = laff_repulsion(*index, 3u, g, Vec3::Zero(), Vec3(-0.1, 0, -0.1), &pred);
  // The corner truncates each local patch a little, tilting its normal: 1% tolerance.
  const double tol = 0.01 * sigmoid_gradient_magnitude(0.02, g.gamma_per_m);
  EXPECT_NEAR(both.x(), sigmoid_gradient_magnitude(0.02, g.gamma_per_m), tol);
  EXPECT_NEAR(both.z(), sigmoid_gradient_magnitude(0.03, g.gamma_per_m), tol);
  EXPECT_NEAR(both.y(), 0.0, tol);
  EXPECT_EQ(pred, 0);
  // Approaching the wall only: the floor's term is gated off.
  const Vec3 wall_only = laff_repulsion(*index, 3u, g, Vec3::Zero(), Vec3(-0.1, 0, 0.05), &pred);
  EXPECT_NEAR(wall_only.x(), sigmoid_gradient_magnitude(0.02, g.gamma_per_m), tol);
  EXPECT_NEAR(wall_only.z(), 0.0, tol);
}

TEST(Pff, SinglePlaneGivesTheSameForceAsOneLocalSurface) {
  auto index = index_of(testing::plane_cloud(0.0025, 0.15));
  const GuidanceSettings g;
  const Vec3 p(0.0, 0.0, 0.012), v(0, 0, -0.05);
  // All three shells see the plane at the same iso: weights summing to 1 give one surface's force.
  const Vec3 f = pff_repulsion(*index, 1u, g, p, v);
  EXPECT_NEAR(f.z(), sigmoid_gradient_magnitude(0.012, g.gamma_per_m), 1e-6 * g.gamma_per_m);
  EXPECT_EQ(pff_repulsion(*index, 1u, g, p, Vec3(0, 0, 0.05)), Vec3::Zero());
  EXPECT_EQ(pff_repulsion(*index, 1u, g, p, Vec3::Zero()), Vec3::Zero());
  // Far from the plane only the outer shell reaches it: a third of the force.
  const Vec3 far = pff_repulsion(*index, 1u, g, Vec3(0, 0, 0.04), v);
  EXPECT_NEAR(far.z(), sigmoid_gradient_magnitude(0.04, g.gamma_per_m) / 3, 1e-6 * g.gamma_per_m);
}

TEST(Engine, AttractionPointsAtTheTargetAndGuidanceIsSelectable) {
  for (const GuidanceMethod method : {GuidanceMethod::kLaff, GuidanceMethod::kPff, GuidanceMethod::kNone}) {
    HapticsSettings s;
    s.guidance.method = method;
    s.device.smoothing = false;
    ConstraintModel model(s);
    model.set_target(Vec3(0.3, 0.1, 0.2));
    model.update_cloud(testing::plane_cloud(0.003, 0.1));
    ConstraintState st;
    TickOutput out;
    tick(model, st, Vec3(0.0, 0.0, 0.1), out);
    if (method == GuidanceMethod::kNone) {
      EXPECT_EQ(out.f_attractive_N, Vec3::Zero());
      continue;
    }
    const Vec3 to_target = Vec3(0.3, 0.1, 0.2) - out.proxy_m;
    EXPECT_NEAR(out.f_attractive_N.normalized().dot(to_target.normalized()), 1.0, 1e-12) << config::name_of(method);
    EXPECT_NEAR(out.f_attractive_N.norm(), s.guidance.gain_N_m * s.guidance.lambda_per_m2 * to_target.norm(), 1e-12);
    EXPECT_EQ(out.f_repulsive_N, Vec3::Zero()) << config::name_of(method);  // standing still
  }
}

}  // namespace
}  // namespace pcavr::haptics
