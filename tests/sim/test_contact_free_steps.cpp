#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "sim/contact_free_steps.hpp"
#include "sim/world.hpp"

namespace pcavr::sim {
namespace {

// Random reference postures over the joints' ranges, each moved by up to 0.2 rad per joint: a
// posture the budgets taken at the reference certify has no contact by MuJoCo's own detector.
TEST(ContactFreeSteps, APostureItCertifiesHasNoContactByMuJoCosDetector) {
  World w = World::load("scenes/workcell.xml");
  const mjModel* m = w.model();
  std::mt19937_64 rng(15);
  std::vector<double> lo(kArmDof), hi(kArmDof);
  for (int i = 0; i < kArmDof; ++i) lo[i] = m->jnt_range[2 * w.arm().joint[i]], hi[i] = m->jnt_range[2 * w.arm().joint[i] + 1];
  int certified = 0, refused_in_contact = 0, refused_free = 0;
  for (int k = 0; k < 300; ++k) {
    VecX q_ref(kArmDof);
    for (int i = 0; i < kArmDof; ++i) q_ref[i] = std::uniform_real_distribution<double>(lo[i], hi[i])(rng);
    const double scale = std::pow(10.0, std::uniform_real_distribution<double>(-4.0, std::log10(0.2))(rng));
    for (int trial = 0; trial < 6; ++trial) {
      ContactFreeSteps steps(m, w.arm());
      ASSERT_TRUE(steps.enabled());
      w.set_arm_q(q_ref);  // mj_forward: the poses at q_ref
      steps.after_detection(m, w.data());
      VecX q = q_ref;
      for (int i = 0; i < kArmDof; ++i) q[i] += scale * std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
      for (int i = 0; i < kArmDof; ++i) w.data()->qpos[w.arm().qpos_adr[i]] = q[i];
      const bool free = steps.before_step(m, w.data());
      w.set_arm_q(q);  // MuJoCo's detector at q
      if (free) {
        ++certified;
        ASSERT_EQ(w.data()->ncon, 0) << "reference " << k << ", scale " << scale;
      } else {
        (w.data()->ncon > 0 ? refused_in_contact : refused_free)++;
      }
    }
  }
  // Not vacuous: it certified many postures, and refused ones that are in contact.
  EXPECT_GT(certified, 300);
  EXPECT_GT(refused_in_contact, 50);
  EXPECT_GT(refused_free, 0);
}

// A joint-space PD sweep that swings the arm through the table and the obstacles, stepped with
// and without the contact-free steps: positions, velocities and contacts identical at every step.
std::vector<std::vector<unsigned char>> sweep(bool contact_free, long* skipped, int* contact_steps) {
  set_contact_free_steps(contact_free);
  World w = World::load("scenes/workcell.xml");
  mjData* d = w.data();
  const VecX home = w.arm_q_rad();
  std::vector<std::vector<unsigned char>> out;
  *contact_steps = 0;
  for (int t = 0; t < 6000; ++t) {
    const double s = 1e-3 * t;
    w.begin_step();
    for (int i = 0; i < kArmDof; ++i) {
      const double target = home[i] + (i == 1 || i == 3 ? 0.6 : 0.3) * std::sin(1.3 * s + i);
      const int a = w.arm().dof_adr[i];
      d->ctrl[w.arm().actuator[i]] = 80.0 * (target - d->qpos[w.arm().qpos_adr[i]]) - 8.0 * d->qvel[a] + d->qfrc_bias[a];
    }
    w.end_step();
    if (d->ncon > 0) ++*contact_steps;
    std::vector<unsigned char> bytes(sizeof(double) * static_cast<std::size_t>(w.model()->nq + w.model()->nv) +
                                     sizeof(mjContact) * static_cast<std::size_t>(d->ncon));
    std::memcpy(bytes.data(), d->qpos, sizeof(double) * static_cast<std::size_t>(w.model()->nq));
    std::memcpy(bytes.data() + sizeof(double) * static_cast<std::size_t>(w.model()->nq), d->qvel,
                sizeof(double) * static_cast<std::size_t>(w.model()->nv));
    if (d->ncon)
      std::memcpy(bytes.data() + sizeof(double) * static_cast<std::size_t>(w.model()->nq + w.model()->nv), d->contact,
                  sizeof(mjContact) * static_cast<std::size_t>(d->ncon));
    out.push_back(std::move(bytes));
  }
  *skipped = w.contact_free_steps().steps_without_detection();
  set_contact_free_steps(true);
  return out;
}

TEST(ContactFreeSteps, TheArmMovesBitForBitAsWithTheDetectorOnEveryStep) {
  long skipped_on = 0, skipped_off = 0;
  int contacts_on = 0, contacts_off = 0;
  const auto on = sweep(true, &skipped_on, &contacts_on);
  const auto off = sweep(false, &skipped_off, &contacts_off);
  ASSERT_EQ(on.size(), off.size());
  for (std::size_t t = 0; t < on.size(); ++t) ASSERT_EQ(on[t], off[t]) << "step " << t;
  EXPECT_EQ(skipped_off, 0);
  EXPECT_GT(skipped_on, 1000);   // it skipped the detector on many steps
  EXPECT_GT(contacts_on, 100);   // and the sweep does touch things
}

// Scenes where something else moves (the press's plate on its spring) keep the detector on.
TEST(ContactFreeSteps, IsOffWhereSomethingBesidesTheArmMoves) {
  World w = World::load("scenes/contact_cell.xml");
  EXPECT_FALSE(w.contact_free_steps().enabled());
  EXPECT_TRUE(World::load("scenes/workcell.xml").contact_free_steps().enabled());
}

}  // namespace
}  // namespace pcavr::sim
