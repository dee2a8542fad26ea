// Master stage: operator -> device -> mapping -> HIP, and the commanded force back to the device.
#include <gtest/gtest.h>

#include "operator/scripted_operator.hpp"
#include "teleop/master.hpp"

namespace pcavr::teleop {
namespace {

struct Master {
  MasterModel model{op::device_preset("geomagic_touch"), 0.001};
  MasterState state;
  explicit Master(const Vec3& start_base_m) {
    state.mapping = std::make_unique<op::MasterSlaveMapping>(op::MappingSettings{});
    state.mapping->index(Vec3::Zero(), start_base_m);
  }
};

TEST(MasterStep, TheHipIsTheMappedEncoderReadingOfWhereTheScriptHoldsTheStylus) {
  Master m(Vec3(0.1, -0.4, 0.1));
  const Vec3 p_device(0.0123456, -0.0045678, 0.0031);
  m.state.oper = std::make_unique<op::ScriptedOperator>(op::timed_by_speed({p_device}, 0.1), op::PathFrame::kDevice,
                                                        *m.state.mapping);
  const MasterOutput out = master_step(m.model, m.state, {0.0, Vec3::Zero(), Vec3::Zero()});
  // Paper 000 eq. 2 by hand on the encoder reading (quantised to the resolution).
  const double res = m.model.device.position_resolution_m;
  const Vec3 p_enc = (p_device / res).array().round().matrix() * res;
  const op::MappingSettings ms;
  const Vec3 expected = Vec3(0.1, -0.4, 0.1) + ms.gain * (op::rotation_from_rpy(ms.rpy_device_to_base_rad) * p_enc);
  EXPECT_LT((out.hip_base_m - expected).norm(), 1e-12);
  EXPECT_EQ(m.state.device.p_device_m, p_device);
}

TEST(MasterStep, TheCommandedForceReachesTheDeviceOnTheNextStepInTheDeviceFrame) {
  Master m(Vec3::Zero());
  m.state.oper = std::make_unique<op::ScriptedOperator>(op::timed_by_speed({Vec3::Zero()}, 0.1), op::PathFrame::kDevice,
                                                        *m.state.mapping);
  const Vec3 f_base(0.0, 0.0, 1.5);  // up in the base frame
  EXPECT_LT((command_force(m.model, m.state, f_base) - f_base).norm(), 1e-12);
  master_step(m.model, m.state, {0.0, Vec3::Zero(), Vec3::Zero()});
  // Base z is the device's y (up) under the default mapping.
  EXPECT_LT((m.state.device.f_rendered_device_N - Vec3(0, 1.5, 0)).norm(), 1e-12);
}

TEST(MasterStep, NoMoreThanThePeakForceIsRenderedAndRecorded) {
  Master m(Vec3::Zero());
  m.state.oper = std::make_unique<op::ScriptedOperator>(op::timed_by_speed({Vec3::Zero()}, 0.1), op::PathFrame::kDevice,
                                                        *m.state.mapping);
  const Vec3 rendered = command_force(m.model, m.state, Vec3(0, 0, 50.0));
  EXPECT_NEAR(rendered.norm(), m.model.device.peak_force_N, 1e-12);
  EXPECT_NEAR(rendered.normalized().z(), 1.0, 1e-12);
  EXPECT_NEAR(m.state.device.f_rendered_device_N.norm(), m.model.device.peak_force_N, 1e-12);
}

}  // namespace
}  // namespace pcavr::teleop
