#pragma once
// Tasks as strategies: reach (paper 000 Task II: S to a target), free tour (Task I: move for the
// duration) and press (paper 001: press a plate whose contact is identified and rendered). A
// task owns its goal, its success rule and dwell, whether it renders a contact in place of the
// constraints' force, and the metrics only it has; the loop asks it and never tests its kind.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "haptics/engine.hpp"
#include "teleop/link_messages.hpp"
#include "sim/world.hpp"
#include "teleop/scenario.hpp"

namespace pcavr::teleop {

struct RunMetrics;

// A contact task's signals of the latest tick, for readers outside the loop (datasets): what the
// slave's estimator holds and what the master rendered. Contact units: N along the press axis,
// pressing positive.
struct ContactSignals {
  Vec3 theta_hat = Vec3::Zero();  // affRLS's [m b k] (kg, N s/m, N/m), paper 001 eq. 14
  double lambda = 0;              // affRLS's forgetting factor (paper 001 eq. 18's algorithm)
  bool touching = false;          // the slave's onset detector holds contact
  bool in_contact = false;        // ... and the conditioned force is above release (the estimator updates)
  bool rendering = false;         // the master rendered the contact in place of the constraints' force
  double f_true_N = 0;            // exact tool-plate force (MuJoCo)
  double f_measured_N = 0;        // conditioned wrist F/T force the estimator was given (0 out of contact)
  double f_rendered_N = 0;        // force rendered to the operator before the device scale
};

// "Within tolerance for the dwell time": the entry time once the dwell is complete.
struct DwellDetector {
  double tolerance_m = 0, dwell_s = 0;
  double entered_s = -1;
  double reached_s = -1;
  void update(double t_s, double distance_m);
};

class Task {
 public:
  virtual ~Task() = default;

  // The point the operator aims at (base frame, m).
  const Vec3& goal_m() const { return goal_m_; }
  // Whether the target's points are a forbidden region (by default they are, paper 000's
  // targets); the press task's plate is not, since the tool must touch it. This is the one rule
  // both cloud sources follow: the scene source leaves the body out (unforbidden_bodies()), the
  // camera's target cluster is left unforbidden by the constraints stage.
  virtual bool target_forbidden() const { return true; }
  // Bodies whose points are no forbidden region (left out of the scene cloud): the target when
  // it is not forbidden.
  std::vector<std::string> unforbidden_bodies() const;

  // Slave side, after World::begin_step(): what the task measures of a contact, sent to the
  // master (by default: nothing).
  virtual ContactFeedback sense(sim::World&) { return {}; }
  // Master side, with this tick's HIP and the latest feedback received over the link: a task that
  // renders a contact replaces the constraints' forces in `out` with it and returns true while it
  // does (by default: none). `f_reflected_base_N`: the force the link returns for direct reflection.
  virtual bool render_contact(const ContactFeedback&, const Vec3& /*hip_base_m*/, const Vec3& /*f_reflected_base_N*/,
                              haptics::TickOutput& /*out*/) {
    return false;
  }
  // Success bookkeeping at the end of a tick: slave tool, proxy, and whether a contact was rendered.
  void observe(double t_s, const Vec3& ree_base_m, const Vec3& proxy_base_m, bool rendering);
  double reached_s() const { return slave_.reached_s; }        // slave tool dwelt at the goal (-1: not yet)
  double proxy_reached_s() const { return proxy_.reached_s; }  // the same for the proxy
  // The run may end: the task's success rule and the operator's own judgement (by default: the
  // slave tool dwelt at the goal and the operator is done).
  virtual bool finished(bool operator_done) const { return reached_s() >= 0 && operator_done; }
  // Writes the metrics only this task has.
  virtual void finish(RunMetrics&) const {}
  // The latest tick's contact signals of a task that identifies and renders a contact (press);
  // none for the others.
  virtual std::optional<ContactSignals> contact_signals() const { return std::nullopt; }

 protected:
  Task(const Vec3& goal_m, const TaskSettings& s)
      : goal_m_(goal_m), target_(s.target.body), slave_{s.tolerance_m, s.dwell_s}, proxy_{s.tolerance_m, s.dwell_s} {}
  // Distance of the slave tool from success (m).
  virtual double slave_distance_m(const Vec3& ree_base_m, bool rendering) const = 0;

 private:
  Vec3 goal_m_;
  std::string target_;  // the target body
  DwellDetector slave_, proxy_;
};

// The goal point of a reach task: the target's top face centre, raised by the tool radius plus
// 2 mm (where the probe rests on it). Throws InputError naming the scenario if the body is
// missing from the scene.
Vec3 goal_point(const sim::World& world, const std::string& target_body, double tool_radius_m, const std::string& where);

// The scenario's task; `target_goal_m` is goal_point() of its target on the scene as loaded.
std::unique_ptr<Task> make_task(const Scenario& sc, sim::World& world, const Vec3& target_goal_m, double device_peak_force_N);

}  // namespace pcavr::teleop
