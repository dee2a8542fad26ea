#pragma once
// Collision events between the arm (any of its links or the tool) and each environment body
// (table, obstacles, targets, plates). An event runs from first touch to separation: it opens
// on the first step with a penetrating contact and closes once the pair has been apart for
// `release_s` (hysteresis, so a grazing, chattering contact is one event, not many).
#include <string>
#include <vector>

#include "sim/world.hpp"

namespace pcavr::sim {

struct CollisionEvent {
  std::string env_body;                // environment body touched
  std::vector<std::string> arm_bodies; // arm links that touched it during the event
  double start_s = 0;
  double end_s = 0;                    // time of the last touching step (open events: latest)
  double peak_penetration_m = 0;       // max over the event of -dist (positive = overlap)
  double peak_normal_force_N = 0;      // max over the event of the summed normal force
  bool open = true;
  double duration_s() const { return end_s - start_s; }
};

struct ContactMonitorSettings {
  double release_s = 0.02;        // apart this long before an event closes
  double min_penetration_m = 0;   // contacts shallower than this are ignored
};

class ContactMonitor {
 public:
  explicit ContactMonitor(const World& world, ContactMonitorSettings s = {});

  // Reads d->contact after a step and updates the events.
  void update(const World& world);

  const std::vector<CollisionEvent>& events() const { return events_; }
  // True when the arm touches any environment body in the last update.
  bool in_contact() const { return touching_any_; }
  // Per environment body: touching in the last update.
  bool touching(int env_body) const { return touching_[static_cast<std::size_t>(env_body)]; }

 private:
  ContactMonitorSettings s_;
  std::vector<int> open_event_;  // per body: index into events_, or -1
  std::vector<bool> touching_;
  std::vector<double> force_scratch_, depth_scratch_;
  std::vector<std::vector<int>> arm_bodies_scratch_;
  std::vector<CollisionEvent> events_;
  bool touching_any_ = false;
};

// Summed normal force (N) of all contacts between the arm and `env_body` in the current data.
double arm_contact_normal_force_N(const World& world, int env_body);

// Total contact force (normal and friction) that `env_body` exerts on the arm, base frame (N).
Vec3 arm_contact_force_base_N(const World& world, int env_body);

}  // namespace pcavr::sim
