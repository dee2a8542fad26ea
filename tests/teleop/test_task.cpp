// Tasks as strategies: goals, dwell and success rules, the press task's contact switch.
#include <gtest/gtest.h>

#include "sim/rig.hpp"
#include "teleop/metrics.hpp"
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
  const Vec3 goal = goal_point(rig.world(), sc.task.target, sc.haptics.regional.tool_radius_m, sc.file);
  auto task = make_task(sc, rig.world(), goal, 3.3);
  EXPECT_EQ(task->goal_m(), goal);
  EXPECT_TRUE(task->unforbidden_bodies().empty());
  for (int k = 0; k <= 400; ++k) task->observe(0.001 * k, goal + Vec3(0.005, 0, 0), goal, false);
  EXPECT_DOUBLE_EQ(task->reached_s(), 0.0);
  EXPECT_DOUBLE_EQ(task->proxy_reached_s(), 0.0);
  EXPECT_FALSE(task->finished(false));
  EXPECT_TRUE(task->finished(true));
  haptics::TickOutput out;
  out.f_device_N = Vec3(1, 2, 3);
  EXPECT_FALSE(task->render_contact(rig.world(), goal, out));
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
  const Vec3 top = goal_point(rig.world(), sc.task.target, sc.haptics.regional.tool_radius_m, sc.file);
  auto task = make_task(sc, rig.world(), top, 3.3);
  EXPECT_NEAR((top - task->goal_m()).z(), sc.press.press_depth_m + 0.002, 1e-15);
  EXPECT_EQ(task->unforbidden_bodies(), std::vector<std::string>{sc.task.target});
  // Not pressing: far from success whatever the distance.
  task->observe(0.0, task->goal_m(), task->goal_m(), false);
  for (int k = 1; k < 2000; ++k) task->observe(0.001 * k, task->goal_m(), task->goal_m(), false);
  EXPECT_LT(task->reached_s(), 0);
  RunMetrics m;
  task->finish(m);
  EXPECT_LT(m.contact_onset_s, 0);
  EXPECT_DOUBLE_EQ(m.k_true_N_per_m, sc.press.plate.stiffness_N_per_m);
}

}  // namespace
}  // namespace pcavr::teleop
