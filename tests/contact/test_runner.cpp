#include "contact/runner.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "contact/contact_cell.hpp"
#include "core/files.hpp"

namespace pcavr::contact {
namespace {

const char* kShipped = "config/contact/contact_soft_to_stiff.yaml";

// The whole shipped scenario (14 s simulated, about 0.4 s in Release).
const ContactRun& shipped_run() {
  static const ContactRun run = run_contact_scenario(load_contact_scenario(kShipped));
  return run;
}

// The shipped scenario with its stiffness step moved from 6 s to 4 s and cut off 0.8 s after it
// (the damping event dropped), for the properties that do not need the whole run: keeps the
// sanitizer build's test time short.
ContactRun shortened_run(const char* path = kShipped, std::vector<std::string> overrides = {}) {
  overrides.insert(overrides.begin(), {"duration_s=4.8", "events=[{t_s: 4.0, stiffness_N_per_m: 3000.0}]"});
  return run_contact_scenario(load_contact_scenario(path, overrides));
}
const ContactRun& short_run() {
  static const ContactRun run = shortened_run();
  return run;
}

TEST(ContactCell, PlateRestsAtZeroForAnyMassAndStiffness) {
  sim::World world = sim::World::load("scenes/contact_cell.xml");
  world.reset("home");
  ContactCell cell(world);
  for (const PlateSettings& p : {PlateSettings{1.0, 10, 300}, PlateSettings{3.0, 5, 3000}, PlateSettings{0.2, 1, 50}}) {
    cell.set_plate(p);
    EXPECT_DOUBLE_EQ(world.model()->jnt_stiffness[mj_name2id(world.model(), mjOBJ_JOINT, "plate_joint")], p.stiffness_N_per_m);
    world.reset("home");
    const VecX q_home = world.arm_q_rad();
    for (int i = 0; i < 300; ++i) {  // the arm held at home, 20 mm above the plate
      world.set_arm_q(q_home);
      world.step();
    }
    EXPECT_NEAR(cell.x_m(), 0.0, 1e-9) << "m " << p.mass_kg << " k " << p.stiffness_N_per_m;
  }
}

TEST(ContactRun, MujocoContactForceObeysTheMdsModelExactly) {
  // Ground truth check: the tool-plate contact force equals m ẍ + b ẋ + k x of the plate joint.
  EXPECT_LT(short_run().truth_model_rms_N, 1e-9);
}

TEST(ContactRun, ToolAndPlateMoveTogether) {
  const ContactRun& run = short_run();
  EXPECT_LT(run.max_penetration_m, 3e-4);  // < 0.3 mm at up to ~36 N
  for (const Row& r : run.rows)
    if (r.in_contact && r.t_s > run.onset_s + 0.05) {
      ASSERT_GT(r.f_true_N, 0.0) << "contact lost at " << r.t_s;
    }
}

TEST(ContactRun, OnsetDetectedSoonAfterTrueTouchAndDisplacementReferenced) {
  const ContactRun& run = short_run();
  ASSERT_GE(run.true_touch_s, 0);
  EXPECT_GE(run.onset_s, run.true_touch_s);
  EXPECT_LT(run.onset_s - run.true_touch_s, 0.4);
  double max_dx = 0;
  for (const Row& r : run.rows)
    if (r.in_contact && r.t_s < 4.0) max_dx = std::max(max_dx, std::abs(r.x_meas_m - r.x_true_m));
  EXPECT_LT(max_dx, 2e-4);  // encoder-based x within 0.2 mm of the plate's true displacement
}

TEST(ContactRun, EveryMethodHasFiniteForceErrorAndAffrlsHasLowestMaxErrorAfterTheChange) {
  const ContactRun& run = shipped_run();
  for (int m = 0; m < kMethods; ++m) {
    EXPECT_TRUE(std::isfinite(run.metrics[m].rms_error_N)) << kMethodNames[m];
    EXPECT_GT(run.metrics[m].rms_error_N, 0.0) << kMethodNames[m];
    ASSERT_GE(run.metrics[m].segments.size(), 2u);
  }
  const double aff = run.metrics[kAffrls].segments[1].max_error_N;
  EXPECT_LT(aff, run.metrics[kEwrls].segments[1].max_error_N);
  EXPECT_LT(aff, run.metrics[kBsls].segments[1].max_error_N);
  EXPECT_GE(run.affrls_change_events, 1);
}

TEST(ContactRun, AffrlsReconvergesAfterTheStiffnessStepFasterThanEwrls) {
  const ContactRun& run = short_run();
  const double aff = run.metrics[kAffrls].segments[1].convergence_s;
  const double ew = run.metrics[kEwrls].segments[1].convergence_s;
  ASSERT_GE(aff, 0.0);
  EXPECT_TRUE(ew < 0 || aff < ew) << "affRLS " << aff << " s, EWRLS " << ew << " s";
  // k̂ within 5 % of 3000 N/m over the segment's second half, for every method.
  for (int m = 0; m < kMethods; ++m) EXPECT_LT(run.metrics[m].segments[1].param_rel_error[2], 0.05) << kMethodNames[m];
}

TEST(ContactRun, MassChangeEventChangesMujocoDynamicsToo) {
  // m from 1 to 3 kg in contact (stiff-to-soft scenario's mass event, moved to 2.5 s): the truth
  // must follow the model field.
  const ContactRun run = run_contact_scenario(load_contact_scenario(
      "config/contact/contact_stiff_to_soft.yaml", {"duration_s=3.5", "events=[{t_s: 2.5, mass_kg: 3.0}]"}));
  EXPECT_LT(run.truth_model_rms_N, 1e-9);
  ASSERT_GT(run.rows.back().theta_true[0], 2.9);
}

TEST(ContactRun, RestingToolKeepsEstimatesFiniteWithGuardsActing) {
  // Poor excitation on the simulated system: no multi-sine, the tool rests pressed for seconds.
  const ContactRun run = shortened_run("config/contact/contact_resting_tool.yaml");
  EXPECT_GT(run.ewrls_guard_steps, run.estimator_updates / 4);
  EXPECT_GT(run.affrls_guard_steps, run.estimator_updates / 4);
  for (const Row& r : run.rows)
    for (const auto& ms : r.m) ASSERT_TRUE(ms.theta.allFinite() && std::isfinite(ms.f_pred_N)) << r.t_s;
  for (int m = 0; m < kMethods; ++m) EXPECT_TRUE(std::isfinite(run.metrics[m].rms_error_N));
}

TEST(ContactRun, SameScenarioAndSeedGiveIdenticalOutputs) {
  EXPECT_EQ(estimates_csv(shortened_run()), estimates_csv(short_run()));
}

}  // namespace
}  // namespace pcavr::contact
