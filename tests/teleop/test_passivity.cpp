// Passivity control: TDPA's observer and controllers, wave variables' energy balance.
#include <gtest/gtest.h>

#include <deque>

#include "teleop/passivity.hpp"

namespace pcavr::teleop {
namespace {

TEST(Tdpa, PowerIsBookedAsInputOrOutputBySign) {
  PortEnergy e;
  book_power(e, 2.0, 0.001);
  book_power(e, -3.0, 0.001);
  EXPECT_DOUBLE_EQ(e.in_J, 0.002);
  EXPECT_DOUBLE_EQ(e.out_J, 0.003);
}

TEST(Tdpa, TheImpedanceControllerDissipatesExactlyTheDeficitInOneTick) {
  const double dt = 0.001, e_obs = -0.004;
  const Vec3 v(0.05, -0.02, 0.1);
  const double alpha = pc_damping_Ns_per_m(e_obs, v, dt);
  EXPECT_GT(alpha, 0);
  EXPECT_NEAR(alpha * v.squaredNorm() * dt, -e_obs, 1e-15);  // f' = f - alpha v absorbs |E_obs|
  EXPECT_EQ(pc_damping_Ns_per_m(+0.001, v, dt), 0.0);        // a passive network is left alone
  EXPECT_EQ(pc_damping_Ns_per_m(e_obs, Vec3::Zero(), dt), 0.0);  // nothing to damp at rest
}

TEST(Tdpa, TheAdmittanceControllerYieldsAlongTheForceByTheDeficit) {
  const Vec3 f(0, 0, 4.0);
  const Vec3 dx = pc_yield_m(-0.002, f);
  EXPECT_NEAR(f.dot(dx), 0.002, 1e-15);  // the extra motion along f takes back |E_obs|
  EXPECT_NEAR(dx.x(), 0.0, 1e-15);
  EXPECT_EQ(pc_yield_m(0.001, f), Vec3::Zero());
}

// Wave variables over a constant delay: whatever the two sides do, the energy the channel has
// delivered never exceeds what it was given (Niemeyer & Slotine: the channel stores the rest).
TEST(Wave, TheDelayedWaveChannelNeverGeneratesEnergy) {
  const double b = 30.0, dt = 0.001;
  const int delay = 80;
  std::deque<Vec3> fwd(delay, Vec3::Zero()), back(delay, Vec3::Zero());
  double e_channel = 0, e_min = 0;
  for (int k = 0; k < 5000; ++k) {
    const double t = k * dt;
    const Vec3 xdot_m(0.1 * std::sin(7 * t), 0, 0.05 * std::cos(3 * t));
    const Vec3 v_m = back.front();
    back.pop_front();
    const Vec3 F_m = wave_master_force_N(b, xdot_m, v_m);
    const Vec3 u_m = wave_u(b, xdot_m, F_m);
    fwd.push_back(u_m);
    const Vec3 u_s = fwd.front();
    fwd.pop_front();
    const Vec3 F_s(0, 0, 200.0 * std::max(0.0, std::sin(2 * t)));  // a pushing environment
    const Vec3 xdot_s = wave_slave_velocity(b, u_s, F_s);
    back.push_back(wave_slave_return(b, F_s));
    // Power into the channel: F_m . xdot_m at the master, minus what leaves at the slave. The
    // matching damper b at the slave is part of the channel's termination: it only absorbs.
    e_channel += (F_m.dot(xdot_m) - F_s.dot(xdot_s)) * dt;
    e_min = std::min(e_min, e_channel);
  }
  EXPECT_GE(e_min, -1e-9);
}

}  // namespace
}  // namespace pcavr::teleop
