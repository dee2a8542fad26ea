// The constraint engine on the synthetic Kinect's clouds of the shipped work cell (render, noise,
// marker registration, 5x5x5 median, hue segmentation, self-filter), against MuJoCo's true
// geometry: the tool sphere stays out of the obstacles it can see, guidance pushes away from them
// and pulls to the target, and the three index back-ends agree on the real cloud.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "haptics/engine.hpp"
#include "sensor/frame_pipeline.hpp"

namespace pcavr::haptics {
namespace {

// Signed distance (m) from p to a MuJoCo box or cylinder geom (negative inside).
double geom_distance(const sim::World& w, int g, const Vec3& p) {
  const mjModel* m = w.model();
  const mjData* d = w.data();
  const Vec3 c(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) R(r, k) = d->geom_xmat[9 * g + 3 * r + k];
  const Vec3 q = R.transpose() * (p - c);  // geom frame
  const Vec3 s(m->geom_size[3 * g], m->geom_size[3 * g + 1], m->geom_size[3 * g + 2]);
  if (m->geom_type[g] == mjGEOM_CYLINDER) {
    const Eigen::Vector2d e(q.head<2>().norm() - s.x(), std::abs(q.z()) - s.y());
    return std::min(std::max(e.x(), e.y()), 0.0) + e.cwiseMax(0.0).norm();
  }
  const Vec3 e = q.cwiseAbs() - s;  // box (half sizes)
  return std::min(e.maxCoeff(), 0.0) + e.cwiseMax(0.0).norm();
}

class KinectCloudEngine : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    world_ = new sim::World(sim::World::load("scenes/workcell.xml"));
    world_->reset();
    mj_forward(world_->model(), world_->data());
    sensor::PipelineSettings s = sensor::load_pipeline_settings("config/sensor/kinect_v1.yaml");
    s.touch_sigma_m = 0.0005;  // the marker touch is measured, not known
    sensor::FramePipeline pipeline(*world_, s);
    Rng rng = make_rng(11);
    frame_ = new sensor::FrameResult;
    pipeline.process(*world_, rng, *frame_);
    ASSERT_TRUE(frame_->marker_found);
    std::printf("Kinect cloud: %zu points, %zu clusters, registration error %.2f mm\n", frame_->cloud.size(),
                frame_->clusters.size(), frame_->registration_error.translation_mm);
  }
  static void TearDownTestSuite() {
    delete frame_;
    delete world_;
  }
  static int geom(const char* name) { return mj_name2id(world_->model(), mjOBJ_GEOM, name); }
  static Vec3 geom_pos(int g) { return Vec3(world_->data()->geom_xpos[3 * g], world_->data()->geom_xpos[3 * g + 1], world_->data()->geom_xpos[3 * g + 2]); }
  static Vec3 geom_size(int g) { const double* s = world_->model()->geom_size + 3 * g; return Vec3(s[0], s[1], s[2]); }

  static ConstraintModel model(const std::string& backend = "pcavr") {
    HapticsSettings s;
    s.index.backend = backend;
    ConstraintModel m(s);
    m.update_cloud(frame_->cloud, frame_->clusters);
    return m;
  }

  static sim::World* world_;
  static sensor::FrameResult* frame_;
};
sim::World* KinectCloudEngine::world_ = nullptr;
sensor::FrameResult* KinectCloudEngine::frame_ = nullptr;

// Straight HIP paths into every obstacle through the faces the camera sees (top, and the side
// towards the camera), slow (0.2 mm per tick) and fast (5 mm per tick), 4 cm past the surface.
TEST_F(KinectCloudEngine, ToolSphereStaysOutOfTheObstaclesItSees) {
  const ConstraintModel m = model();
  const double r_tool = m.settings().regional.tool_radius_m;
  for (const char* name : {"obstacle_red", "obstacle_green", "obstacle_blue"}) {
    const int g = geom(name);
    const Vec3 c = geom_pos(g), size = geom_size(g);
    const double top = c.z() + (world_->model()->geom_type[g] == mjGEOM_CYLINDER ? size.y() : size.z());
    const double front = c.y() - (world_->model()->geom_type[g] == mjGEOM_CYLINDER ? size.x() : size.y());
    struct Approach {
      Vec3 from, to;
    };
    const Approach approaches[] = {{Vec3(c.x(), c.y(), top + 0.04), Vec3(c.x(), c.y(), top - 0.04)},       // down onto the top
                                   {Vec3(c.x(), front - 0.04, c.z()), Vec3(c.x(), front + 0.04, c.z())}};  // the camera side
    for (const Approach& a : approaches)
      for (const double step_m : {0.0002, 0.005}) {
        ConstraintState st;
        TickOutput out;
        double worst = -1, min_cloud_gap = 1;
        const int ticks = static_cast<int>((a.to - a.from).norm() / step_m) + 200;  // then rest pressing
        int contacts = 0;
        for (int k = 0; k <= ticks; ++k) {
          const double s = std::min(1.0, k * step_m / (a.to - a.from).norm());
          tick(m, st, a.from + s * (a.to - a.from), out);
          ASSERT_TRUE(out.proxy_m.allFinite() && out.f_device_N.allFinite());
          contacts += out.in_contact;
          worst = std::max(worst, r_tool - geom_distance(*world_, g, out.proxy_m));
          min_cloud_gap = std::min(min_cloud_gap, nearest_distance(m.index(), m.forbidden_mask(), out.proxy_m, 0.05));
        }
        std::printf("%-15s %s %.1f mm/tick: tool surface %+.2f mm into the true solid (negative: outside), cloud point %.2f mm from the centre\n",
                    name, a.from.z() > a.to.z() ? "top " : "side", step_m * 1e3, 1e3 * worst, 1e3 * min_cloud_gap);
        EXPECT_GT(contacts, 100) << name;  // the path was stopped by the cloud
        // The cloud's surface lies within the sensor's error of the true one (registration by
        // the marker, Kinect noise after the median): never deeper than 4 mm into the true solid,
        // and the tool was held close to it (pressed within 5 mm of the true surface).
        EXPECT_LT(worst, 0.004) << name;
        EXPECT_GT(worst, -0.005) << name;
        // And against the cloud itself the proxy keeps the tool radius (plus clearance, less 1 um).
        EXPECT_GT(min_cloud_gap, r_tool + m.settings().regional.clearance_m - 1e-6) << name;
      }
  }
}

TEST_F(KinectCloudEngine, GuidancePushesAwayFromObstaclesAndPullsToTheTarget) {
  const ConstraintModel m = model();
  ASSERT_TRUE(m.has_target());
  ASSERT_GE(m.obstacle_count(), 3);
  // The pole is a target cluster's centroid (eq. 14), the mean of the target's visible points:
  // on or inside one of the target cylinders, within the sensor's error (5 mm).
  double best = 1;
  for (const char* t : {"target_T1", "target_T2", "target_T3"}) best = std::min(best, geom_distance(*world_, geom(t), m.target_m()));
  EXPECT_LT(best, 0.005);
  for (const char* name : {"obstacle_red", "obstacle_green", "obstacle_blue"}) {
    const int g = geom(name);
    const double half_h = world_->model()->geom_type[g] == mjGEOM_CYLINDER ? geom_size(g).y() : geom_size(g).z();
    const Vec3 above = geom_pos(g) + Vec3(0, 0, half_h + 0.02);  // 2 cm over the top face
    int pred = 0;
    const Vec3 down = laff_repulsion(m.index(), m.obstacle_mask(), m.settings().guidance, above, Vec3(0, 0, -0.1), &pred);
    ASSERT_GT(down.norm(), 0) << name;
    EXPECT_GT(down.normalized().z(), 0.95) << name << ": repulsion " << down.transpose();
    EXPECT_EQ(laff_repulsion(m.index(), m.obstacle_mask(), m.settings().guidance, above, Vec3(0, 0, 0.1), &pred), Vec3::Zero()) << name;
  }
}

TEST_F(KinectCloudEngine, TheThreeBackEndsAgreeOnTheKinectCloud) {
  const int g = geom("obstacle_red");
  const Vec3 c = geom_pos(g);
  const double top = c.z() + geom_size(g).z();
  std::vector<std::vector<TickOutput>> runs;
  for (const char* backend : {"pcavr", "pcl_kdtree", "pcl_octree"}) {
    const ConstraintModel m = model(backend);
    ConstraintState st;
    std::vector<TickOutput> outs(600);
    for (int k = 0; k < 600; ++k) {
      // Down onto the top, then sideways across it and off its edge.
      const Vec3 hip = k < 300 ? Vec3(c.x(), c.y(), top + 0.03 - 0.0002 * k) : Vec3(c.x() + 0.0003 * (k - 300), c.y(), top - 0.03);
      tick(m, st, hip, outs[static_cast<std::size_t>(k)]);
    }
    runs.push_back(outs);
  }
  int contacts = 0;
  for (std::size_t k = 0; k < runs[0].size(); ++k) {
    contacts += runs[0][k].in_contact;
    for (std::size_t b = 1; b < runs.size(); ++b) {
      ASSERT_LT((runs[0][k].f_device_N - runs[b][k].f_device_N).norm(), 1e-6) << "back-end " << b << " tick " << k;
      ASSERT_LT((runs[0][k].f_repulsive_N - runs[b][k].f_repulsive_N).norm(), 1e-6) << "back-end " << b << " tick " << k;
    }
  }
  EXPECT_GT(contacts, 200);
}

}  // namespace
}  // namespace pcavr::haptics
