#pragma once
// The slave site as one piece: the MuJoCo world, the arm's settings, its controller and the
// contact monitor, loaded together. Every simulation entry point (the closed loop, the contact
// cell, `pcavr sim`, `pcavr capture`) starts from one, so they set the arm up the same way.
#include <memory>
#include <string>

#include "core/math.hpp"
#include "core/tool_path.hpp"
#include "sim/arm_controller.hpp"
#include "sim/arm_settings.hpp"
#include "sim/contact_monitor.hpp"
#include "sim/tracking.hpp"
#include "sim/world.hpp"

namespace pcavr::sim {

class Rig {
 public:
  // Loads the scene, then the arm settings; the controller starts at the scene's home pose.
  // Paths are used as given (callers resolve them with resolve_data_path). A missing or bad file
  // throws InputError naming it (World::load, load_arm_settings).
  Rig(const std::string& scene_path, const std::string& arm_settings_path);
  Rig(Rig&&) noexcept = default;
  Rig& operator=(Rig&&) noexcept = default;
  Rig(const Rig&) = delete;
  Rig& operator=(const Rig&) = delete;
  ~Rig() = default;

  World& world() { return world_; }
  const World& world() const { return world_; }
  const ArmSettings& arm() const { return arm_; }
  ArmController& controller() { return *controller_; }
  const ArmController& controller() const { return *controller_; }
  ContactMonitor& contacts() { return contacts_; }
  const ContactMonitor& contacts() const { return contacts_; }

  // Pre-roll: drives the tool to p_base_m with orientation q_base (at most timeout_s simulated,
  // contacts on the way not recorded) unless it is already within tol_m; then sets the simulated
  // time to 0, restarts the controller's reference at the arm's state and starts a fresh contact
  // monitor, so a run begins at t = 0 with no events.
  void settle_tool_at(const Vec3& p_base_m, const Quat& q_base, double timeout_s = 6.0, double tol_m = 0.002);

 private:
  World world_;
  ArmSettings arm_;
  // Behind a pointer: the controller is not movable, the rig is.
  std::unique_ptr<ArmController> controller_;
  ContactMonitor contacts_;
};

// run_tracking on the rig's world, controller and contact monitor.
TrackingStats run_tracking(Rig& rig, const ToolPath* path, double duration_s);

}  // namespace pcavr::sim
