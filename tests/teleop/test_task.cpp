// Tasks as strategies: goals, dwell and success rules, the press task's contact switch.
#include <gtest/gtest.h>

#include "sim/rig.hpp"
#include "teleop/constraints.hpp"
#include "teleop/metrics.hpp"
#include "teleop/sensing.hpp"
#include "teleop/task.hpp"

namespace pcavr::teleop {
namespace {

TEST(Dwell, ReachedAtTheEntryTimeOnceTheDwellIsCompleteAndLeavingRestarts) {
  DwellDetector d{0.02, 0.3};
  d.update(0.0, 0.05);
  d.update(0.1, 0.01);  // in
  d.update(0.3, 0.03);  // out again before the dwell
  d.update(0.5, 0.01);  // in
  d.update(0.79, 0.01);
  EXPECT_LT(d.reached_s, 0);
  d.update(0.8, 0.015);
  EXPECT_DOUBLE_EQ(d.reached_s, 0.5);
  d.update(0.9, 1.0);
  EXPECT_DOUBLE_EQ(d.reached_s, 0.5);  // stays reached
}

TEST(Task, ReachAimsAtTheTargetTopAndSucceedsOnlyWhenTheOperatorIsDoneToo) {
  const Scenario sc = load_scenario("config/scenarios/paper000_T1_env2.yaml");
  sim::Rig rig(sc.scene, sc.arm);
  const Vec3 goal = goal_point(rig.world(), sc.task.target.body, sc.haptics.regional.tool_radius_m, sc.file);
  auto task = make_task(sc, rig.world(), goal, 3.3);
  EXPECT_EQ(task->goal_m(), goal);
  EXPECT_TRUE(task->target_forbidden());
  EXPECT_TRUE(task->unforbidden_bodies().empty());
  for (int k = 0; k <= 400; ++k) task->observe(0.001 * k, goal + Vec3(0.005, 0, 0), goal, false);
  EXPECT_DOUBLE_EQ(task->reached_s(), 0.0);
  EXPECT_DOUBLE_EQ(task->proxy_reached_s(), 0.0);
  EXPECT_FALSE(task->finished(false));
  EXPECT_TRUE(task->finished(true));
  haptics::TickOutput out;
  out.f_device_N = Vec3(1, 2, 3);
  EXPECT_FALSE(task->render_contact(task->sense(rig.world()), goal, Vec3(0, 0, 5), out));
  EXPECT_EQ(out.f_device_N, Vec3(1, 2, 3));  // a reach renders no contact of its own
}

TEST(Task, AFreeTourEndsWhenTheOperatorIsDoneWhereverTheToolIs) {
  const Scenario sc = load_scenario("config/scenarios/scripted_through_red_env2.yaml");
  sim::Rig rig(sc.scene, sc.arm);
  auto task = make_task(sc, rig.world(), Vec3::Zero(), 3.3);
  task->observe(0.0, Vec3(1, 1, 1), Vec3(1, 1, 1), false);
  EXPECT_LT(task->reached_s(), 0);
  EXPECT_TRUE(task->finished(true));
}

TEST(Task, PressAimsBelowThePlateLeavesItUnforbiddenAndReportsItsEstimate) {
  const Scenario sc = load_scenario("config/scenarios/paper001_press_env2.yaml");
  sim::Rig rig(sc.scene, sc.arm);
  const Vec3 top = goal_point(rig.world(), sc.task.target.body, sc.haptics.regional.tool_radius_m, sc.file);
  auto task = make_task(sc, rig.world(), top, 3.3);
  EXPECT_NEAR((top - task->goal_m()).z(), sc.press.press_depth_m + 0.002, 1e-15);
  EXPECT_FALSE(task->target_forbidden());
  EXPECT_EQ(task->unforbidden_bodies(), std::vector<std::string>{sc.task.target.body});
  // Not pressing: far from success whatever the distance.
  task->observe(0.0, task->goal_m(), task->goal_m(), false);
  for (int k = 1; k < 2000; ++k) task->observe(0.001 * k, task->goal_m(), task->goal_m(), false);
  EXPECT_LT(task->reached_s(), 0);
  RunMetrics m;
  task->finish(m);
  EXPECT_LT(m.contact_onset_s, 0);
  EXPECT_DOUBLE_EQ(m.k_true_N_per_m, sc.press.plate.stiffness_N_per_m);
}

// The proxy's height after the HIP went straight down from 3 cm above the plate's top centre to
// `depth_m` below it, on the press scenario's static Kinect capture, with the target cluster
// forbidden or as the task says.
struct PressOnKinect {
  double plate_top_z_m = 0;
  double proxy_z_m = 0;
  Vec3 target_centroid_m = Vec3::Zero();
};
PressOnKinect press_on_kinect(bool as_the_task_says, double depth_m) {
  const Scenario sc = load_scenario("config/scenarios/paper001_press_env2.yaml",
                                    {"cloud.source=kinect", "cloud.concurrent=false", "constraints.method=none"});
  sim::Rig rig(sc.scene, sc.arm);
  const Vec3 top = goal_point(rig.world(), sc.task.target.body, sc.haptics.regional.tool_radius_m, sc.file);
  auto task = make_task(sc, rig.world(), top, 3.3);
  const SensingModel model = make_sensing_model(sc, 0.001, task->goal_m());
  const SensingState sensing = make_sensing_state(sc, model, rig.world(), task->unforbidden_bodies());
  PressOnKinect r;
  for (const auto& cl : sensing.cloud.clusters)
    if (cl.is_target) r.target_centroid_m = cl.centroid_m;
  ConstraintsState c = make_constraints_state(sc, sensing.cloud, as_the_task_says ? task->target_forbidden() : true);
  const ConstraintsModel cm = make_constraints_model(sc);
  r.plate_top_z_m = top.z() - sc.haptics.regional.tool_radius_m - 0.002;
  const Vec3 from = Vec3(top.x(), top.y(), r.plate_top_z_m + 0.03), to = Vec3(top.x(), top.y(), r.plate_top_z_m - depth_m);
  haptics::TickOutput out;
  for (int k = 0; k <= 1000; ++k) out = constraints_step(cm, c, from + (to - from) * std::min(1.0, k / 800.0));
  r.proxy_z_m = out.proxy_m.z();
  return r;
}

TEST(Task, APressOnTheKinectCloudLeavesThePlateUnforbiddenAndTheProxyReachesItsTop) {
  // The HIP ends 5 mm below the plate's top: the tool sphere is then 15 mm inside it.
  const PressOnKinect pressed = press_on_kinect(true, 0.005);
  // The target cluster is the yellow plate (its top face and the sides the camera sees).
  EXPECT_NEAR(pressed.target_centroid_m.x(), 0.15, 0.02);
  EXPECT_NEAR(pressed.target_centroid_m.y(), -0.35, 0.02);
  EXPECT_NEAR(pressed.target_centroid_m.z(), pressed.plate_top_z_m, 0.01);
  // Neither the plate's points nor the space the camera did not see behind it hold the proxy:
  // it follows the HIP into the plate (the contact is the task's to render).
  EXPECT_NEAR(pressed.proxy_z_m, pressed.plate_top_z_m - 0.005, 1e-3);
  // With the target forbidden (a reach task's rule) the same HIP leaves the proxy above the
  // plate's points, at the tool radius and more.
  const PressOnKinect held = press_on_kinect(false, 0.005);
  EXPECT_GT(held.proxy_z_m, held.plate_top_z_m + 0.008);
}

}  // namespace
}  // namespace pcavr::teleop
