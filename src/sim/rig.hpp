#pragma once
// The slave site as one piece: the MuJoCo world, the arm's settings, its controller and the
// contact monitor, loaded together.
#include <memory>
#include <string>

#include "sim/arm_controller.hpp"
#include "sim/arm_settings.hpp"
#include "sim/contact_monitor.hpp"
#include "sim/world.hpp"

namespace pcavr::sim {

class Rig {
 public:
  // Loads the scene and the arm settings (InputErrors name the files).
  Rig(const std::string& scene_path, const std::string& arm_settings_path);
  Rig(const Rig&) = delete;
  Rig& operator=(const Rig&) = delete;

  World& world() { return world_; }
  const World& world() const { return world_; }
  const ArmSettings& arm() const { return arm_; }
  ArmController& controller() { return *controller_; }
  const ArmController& controller() const { return *controller_; }
  ContactMonitor& contacts() { return *contacts_; }
  const ContactMonitor& contacts() const { return *contacts_; }

  // Pre-roll: drives the tool to p_base_m with orientation q_base (at most timeout_s simulated,
  // contacts not recorded) unless it is within tol_m already; then sets the simulated time to 0,
  // restarts the controller's reference at the arm's state and starts a fresh contact monitor.
  void settle_tool_at(const Vec3& p_base_m, const Quat& q_base, double timeout_s = 6.0, double tol_m = 0.002);

 private:
  World world_;
  ArmSettings arm_;
  std::unique_ptr<ArmController> controller_;
  std::unique_ptr<ContactMonitor> contacts_;
};

}  // namespace pcavr::sim
