#pragma once
// Settings of the simulated arm: its URDF (for limits the MuJoCo model does not keep) and its
// controller. Loaded from config/arm.yaml (the real LWA 4D limits) or a preset such as
// config/arm_fast.yaml.
#include <string>

#include "sim/arm_controller.hpp"

namespace pcavr::sim {

struct ArmSettings {
  std::string urdf = "models/lwa4d.urdf";
  ArmControllerSettings controller;

  template <class V>
  void visit(V& v) {
    v("urdf", urdf, "arm URDF (for the joint velocity limits)");
    v("controller", controller, "tool tracking controller");
  }
};

ArmSettings load_arm_settings(const std::string& yaml_path);

// Joint limits for `world`: positions and efforts from the scene, velocities from the URDF.
JointLimits arm_joint_limits(const World& world, const ArmSettings& settings);

}  // namespace pcavr::sim
