#include "sim/arm_settings.hpp"

#include "core/files.hpp"
#include "core/yaml.hpp"
#include "sim/arm_model.hpp"

namespace pcavr::sim {

ArmSettings load_arm_settings(const std::string& yaml_path) {
  ArmSettings s;
  config::load_into(YamlNode::load_file(yaml_path), s);
  return s;
}

JointLimits arm_joint_limits(const World& world, const ArmSettings& settings) {
  const ArmSpec spec = load_arm_urdf(resolve_data_path(settings.urdf).string());
  std::vector<double> vel;
  for (const auto& j : spec.joints) vel.push_back(j.velocity_rad_per_s);
  return joint_limits(world, vel, settings.controller.velocity_limit_scale);
}

}  // namespace pcavr::sim
