// MuJoCo's warnings read after each step: the fatal ones are a PhysicsError naming the warning
// and the simulated time.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "core/error.hpp"
#include "sim/physics_warnings.hpp"
#include "sim/world.hpp"

namespace pcavr::sim {
namespace {

// A model whose contact buffer holds one contact: four boxes on a plane overflow it.
TEST(PhysicsWarnings, AFullContactBufferStopsTheRunNamingTheWarningAndTheTime) {
  const std::string path = ::testing::TempDir() + "/contactfull.xml";
  std::ofstream(path) << R"(<mujoco><size nconmax="1"/><worldbody><geom type="plane" size="1 1 .1"/>
    <body pos="0 0 .05"><freejoint/><geom type="box" size=".05 .05 .05"/></body>
    <body pos=".3 0 .05"><freejoint/><geom type="box" size=".05 .05 .05"/></body></worldbody></mujoco>)";
  install_mujoco_handlers();  // MuJoCo's warning to stderr, not to MUJOCO_LOG.TXT
  char err[512] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, err, sizeof err);
  ASSERT_NE(m, nullptr) << err;
  mjData* d = mj_makeData(m);
  PhysicsWarnings w;
  std::string what;
  double t_fail = -1;
  try {
    for (int k = 0; k < 100; ++k) {
      mj_step(m, d);
      check_physics_warnings(d, w, d->time);
    }
  } catch (const PhysicsError& e) {
    what = e.what();
    t_fail = e.t_s;
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  EXPECT_NE(what.find("mjWARN_CONTACTFULL"), std::string::npos) << what;
  EXPECT_NE(what.find("t = "), std::string::npos);
  EXPECT_GE(t_fail, 0);
}

TEST(PhysicsWarnings, ABadAccelerationIsCountedEvenAfterMuJoCosReset) {
  mjData d{};
  PhysicsWarnings w;
  EXPECT_NO_THROW(check_physics_warnings(&d, w, 0.0));
  d.warning[mjWARN_VGEOMFULL].number = 3;  // not fatal: counted only
  EXPECT_NO_THROW(check_physics_warnings(&d, w, 0.001));
  EXPECT_EQ(w.total, 3);
  d.warning[mjWARN_BADQACC].number = 1;
  EXPECT_THROW(check_physics_warnings(&d, w, 0.002), PhysicsError);
}

}  // namespace
}  // namespace pcavr::sim
