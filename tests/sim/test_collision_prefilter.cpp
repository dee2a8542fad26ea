#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

#include "sim/collision_prefilter.hpp"
#include "sim/world.hpp"

namespace pcavr::sim {
namespace {

// Every field of the contacts, byte for byte.
std::vector<unsigned char> contact_bytes(const mjData* d) {
  std::vector<unsigned char> out(sizeof(mjContact) * static_cast<std::size_t>(d->ncon));
  if (d->ncon) std::memcpy(out.data(), d->contact, out.size());
  return out;
}

// Random arm poses near and into the obstacles and the table (seeded), the contacts with the
// pre-filter on and off: identical, and the pre-filter did answer most narrow-phase calls.
TEST(CollisionPrefilter, ContactsAreIdenticalWithAndWithoutIt) {
  World w = World::load("scenes/workcell.xml");
  std::mt19937_64 rng(14);
  const mjModel* m = w.model();
  std::vector<double> lo(kArmDof), hi(kArmDof);
  for (int i = 0; i < kArmDof; ++i) lo[i] = m->jnt_range[2 * w.arm().joint[i]], hi[i] = m->jnt_range[2 * w.arm().joint[i] + 1];
  const PrefilterCounts before = prefilter_counts();
  int with_contacts = 0;
  for (int k = 0; k < 800; ++k) {
    VecX q(kArmDof);
    for (int i = 0; i < kArmDof; ++i) q[i] = std::uniform_real_distribution<double>(lo[i], hi[i])(rng);
    set_collision_prefilter(false);
    w.set_arm_q(q);
    const int ncon_off = w.data()->ncon;
    const std::vector<unsigned char> off = contact_bytes(w.data());
    set_collision_prefilter(true);
    w.set_arm_q(q);
    ASSERT_EQ(w.data()->ncon, ncon_off) << "pose " << k;
    ASSERT_EQ(contact_bytes(w.data()), off) << "pose " << k;
    with_contacts += ncon_off > 0;
  }
  const PrefilterCounts after = prefilter_counts();
  EXPECT_GE(with_contacts, 30);  // the poses do reach into the cell
  EXPECT_GT(after.skipped - before.skipped, 4 * (after.passed - before.passed));
}

// The gap on the pre-filter's axes: about 0 for geoms that touch, positive and below the centre
// distance for geoms apart.
TEST(CollisionPrefilter, GapIsTheSeparationAlongTheBestAxis) {
  World w = World::load("scenes/workcell.xml");
  const mjModel* m = w.model();
  const int table = mj_name2id(m, mjOBJ_GEOM, "table_top");
  const int red = mj_name2id(m, mjOBJ_GEOM, "obstacle_red");
  const int green = mj_name2id(m, mjOBJ_GEOM, "obstacle_green");
  ASSERT_GE(table, 0);
  // The obstacles stand on the table: their projections touch along z (gap about 0).
  EXPECT_NEAR(prefilter_gap_m(m, w.data(), red, table), 0.0, 1e-6);
  // Red box and green cylinder stand apart on the table.
  const double g = prefilter_gap_m(m, w.data(), green, red);
  const mjtNum* a = w.data()->geom_xpos + 3 * green;
  const mjtNum* b = w.data()->geom_xpos + 3 * red;
  const double centres = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
  EXPECT_GT(g, 0.0);
  EXPECT_LT(g, centres - 0.04 - 0.045);  // at least each one's smallest half-size inside
}

// Compiles MJCF text through a temporary file (mj_loadXML reads files); null with `error` set on failure.
mjModel* load_mjcf_text(const std::string& stem, const char* text, std::string& error) {
  const std::filesystem::path xml =
      std::filesystem::temp_directory_path() / ("pcavr_prefilter_" + stem + "_" + std::to_string(::getpid()) + ".xml");
  std::ofstream(xml) << text;
  char err[500] = "";
  mjModel* m = mj_loadXML(xml.string().c_str(), nullptr, err, sizeof err);
  std::filesystem::remove(xml);
  error = err;
  return m;
}

// A capsule (a dataset's capsule obstacle) and a cylinder (an arm link) on free joints, posed at
// random near and into each other (seeded): MuJoCo's contacts with the pre-filter on and off are
// identical, the pre-filter answered many of the capsule-cylinder calls, and whenever its gap is
// above the slack MuJoCo's own narrow phase finds no contact.
TEST(CollisionPrefilter, CapsuleCylinderContactsAreIdenticalWithAndWithoutIt) {
  std::string err;
  mjModel* m = load_mjcf_text("capsule", R"(<mujoco>
  <worldbody>
    <body name="a"><freejoint/><geom name="capsule" type="capsule" size="0.04 0.05" margin="0.002"/></body>
    <body name="b"><freejoint/><geom name="cylinder" type="cylinder" size="0.03 0.06"/></body>
  </worldbody>
</mujoco>)", err);
  ASSERT_NE(m, nullptr) << err;
  mjData* d = mj_makeData(m);
  const int capsule = mj_name2id(m, mjOBJ_GEOM, "capsule"), cylinder = mj_name2id(m, mjOBJ_GEOM, "cylinder");
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const PrefilterCounts before = prefilter_counts();
  int touching = 0, separated = 0;
  for (int k = 0; k < 2000; ++k) {
    std::vector<mjtNum> qpos(14);
    for (int body = 0; body < 2; ++body) {
      mjtNum* q = qpos.data() + 7 * body;
      for (int i = 0; i < 3; ++i) q[i] = 0.09 * u(rng);
      for (int i = 3; i < 7; ++i) q[i] = u(rng);
      mju_normalize4(q + 3);
    }
    // The same state each time: mj_forward renormalises the free joints' quaternions in qpos in
    // place (an ulp), which moves MPR's contact by as much.
    const auto pose = [&] {
      mj_resetData(m, d);
      std::copy(qpos.begin(), qpos.end(), d->qpos);
      mj_forward(m, d);
    };
    set_collision_prefilter(false);
    pose();
    const std::vector<unsigned char> off = contact_bytes(d);
    const int ncon_off = d->ncon;
    set_collision_prefilter(true);
    pose();
    ASSERT_EQ(d->ncon, ncon_off) << "pose " << k;
    ASSERT_EQ(contact_bytes(d), off) << "pose " << k;
    const double gap = prefilter_gap_m(m, d, capsule, cylinder);
    if (gap > 0.002 + kPrefilterSlack_m) {
      EXPECT_EQ(ncon_off, 0) << "pose " << k << ": gap " << gap;
      ++separated;
    }
    touching += ncon_off > 0;
  }
  const PrefilterCounts after = prefilter_counts();
  EXPECT_GE(touching, 200);
  EXPECT_GE(separated, 200);
  EXPECT_GE(after.skipped - before.skipped, 100);  // separated pairs past the broad phase
  mj_deleteData(d);
  mj_deleteModel(m);
}

// The gap of a capsule is that of its axis segment grown by the radius: standing apart along x,
// and end to end along its axis.
TEST(CollisionPrefilter, CapsuleGapIsItsSegmentGrownByTheRadius) {
  std::string err;
  mjModel* m = load_mjcf_text("gap", R"(<mujoco>
  <worldbody>
    <geom name="capsule" type="capsule" size="0.04 0.05"/>
    <geom name="beside" type="cylinder" size="0.03 0.06" pos="0.1 0 0"/>
    <geom name="above" type="cylinder" size="0.03 0.06" pos="0 0 0.2"/>
  </worldbody>
</mujoco>)", err);
  ASSERT_NE(m, nullptr) << err;
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  const int capsule = mj_name2id(m, mjOBJ_GEOM, "capsule");
  EXPECT_NEAR(prefilter_gap_m(m, d, capsule, mj_name2id(m, mjOBJ_GEOM, "beside")), 0.1 - 0.04 - 0.03, 1e-12);
  EXPECT_NEAR(prefilter_gap_m(m, d, capsule, mj_name2id(m, mjOBJ_GEOM, "above")), 0.2 - 0.05 - 0.04 - 0.06, 1e-12);
  mj_deleteData(d);
  mj_deleteModel(m);
}

}  // namespace
}  // namespace pcavr::sim
