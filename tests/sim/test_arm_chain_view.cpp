#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "core/rng.hpp"
#include "sim/arm_chain_view.hpp"
#include "sim/world.hpp"

namespace pcavr::sim {
namespace {

// Bitwise equality of n doubles (a NaN equals itself; -0 differs from +0).
bool same_bits(const mjtNum* a, const mjtNum* b, int n) { return std::memcmp(a, b, sizeof(mjtNum) * n) == 0; }

TEST(ArmChainView, HoldsOnlyTheWorldAndTheArmsTreeNoGeomsAndTheSitesUpToTheTcp) {
  const World w = World::load("scenes/workcell.xml");
  const std::optional<mjModel> v = arm_chain_view(w.model(), w.arm());
  ASSERT_TRUE(v.has_value());
  EXPECT_LT(v->nbody, w.model()->nbody);  // the work cell's static bodies are left out
  for (int b = 1; b < w.model()->nbody; ++b) EXPECT_EQ(b < v->nbody, static_cast<bool>(w.arm().is_arm_body[b])) << b;
  EXPECT_EQ(v->ngeom, 0);
  EXPECT_EQ(v->nsite, w.arm().tcp_site + 1);
  EXPECT_EQ(v->nv, w.model()->nv);
}

// Over random postures: the view's kinematics give the whole model's arm bodies, TCP site and
// TCP Jacobian bit for bit (what ArmController reads).
TEST(ArmChainView, GivesTheWholeModelsArmPosesTcpAndJacobianBitForBitOverRandomPostures) {
  const World w = World::load("scenes/workcell.xml");
  const mjModel* m = w.model();
  const ArmIndex& arm = w.arm();
  const std::optional<mjModel> v = arm_chain_view(m, arm);
  ASSERT_TRUE(v.has_value());
  mjData* full = mj_makeData(m);
  mjData* chain = mj_makeData(m);
  Rng rng = make_rng(7);
  std::vector<mjtNum> jp_full(3 * m->nv), jr_full(3 * m->nv), jp_chain(3 * m->nv), jr_chain(3 * m->nv);
  const int root = m->body_rootid[arm.base_body];
  for (int trial = 0; trial < 200; ++trial) {
    for (int i = 0; i < kArmDof; ++i) {
      const int j = arm.joint[i];
      std::uniform_real_distribution<double> u(m->jnt_range[2 * j], m->jnt_range[2 * j + 1]);
      full->qpos[arm.qpos_adr[i]] = chain->qpos[arm.qpos_adr[i]] = u(rng);
    }
    mj_kinematics(m, full);
    mj_comPos(m, full);
    mj_kinematics(&*v, chain);
    mj_comPos(&*v, chain);
    for (int b = 1; b < v->nbody; ++b) {
      ASSERT_TRUE(same_bits(full->xpos + 3 * b, chain->xpos + 3 * b, 3)) << "body " << b << " posture " << trial;
      ASSERT_TRUE(same_bits(full->xmat + 9 * b, chain->xmat + 9 * b, 9)) << "body " << b << " posture " << trial;
    }
    ASSERT_TRUE(same_bits(full->subtree_com + 3 * root, chain->subtree_com + 3 * root, 3)) << "posture " << trial;
    ASSERT_TRUE(same_bits(full->cdof, chain->cdof, 6 * m->nv)) << "posture " << trial;
    ASSERT_TRUE(same_bits(full->site_xpos + 3 * arm.tcp_site, chain->site_xpos + 3 * arm.tcp_site, 3)) << "posture " << trial;
    ASSERT_TRUE(same_bits(full->site_xmat + 9 * arm.tcp_site, chain->site_xmat + 9 * arm.tcp_site, 9)) << "posture " << trial;
    mj_jacSite(m, full, jp_full.data(), jr_full.data(), arm.tcp_site);
    mj_jacSite(m, chain, jp_chain.data(), jr_chain.data(), arm.tcp_site);
    ASSERT_TRUE(same_bits(jp_full.data(), jp_chain.data(), 3 * m->nv)) << "posture " << trial;
    ASSERT_TRUE(same_bits(jr_full.data(), jr_chain.data(), 3 * m->nv)) << "posture " << trial;
  }
  mj_deleteData(full);
  mj_deleteData(chain);
}

}  // namespace
}  // namespace pcavr::sim
