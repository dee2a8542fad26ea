#include "teleop/task.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "teleop/metrics.hpp"
#include "teleop/press_contact.hpp"

namespace pcavr::teleop {

void DwellDetector::update(double t_s, double distance_m) {
  if (reached_s >= 0) return;
  if (distance_m < tolerance_m) {
    if (entered_s < 0) entered_s = t_s;
    if (t_s - entered_s >= dwell_s) reached_s = entered_s;
  } else {
    entered_s = -1;
  }
}

void Task::observe(double t_s, const Vec3& ree_base_m, const Vec3& proxy_base_m, bool rendering) {
  slave_.update(t_s, slave_distance_m(ree_base_m, rendering));
  proxy_.update(t_s, (proxy_base_m - goal_m_).norm());
}

std::vector<std::string> Task::unforbidden_bodies() const {
  if (target_forbidden()) return {};
  return {target_};
}

Vec3 goal_point(const sim::World& world, const std::string& target_body, double tool_radius_m, const std::string& where) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const int body = world.body_id(target_body);
  if (body < 0) throw InputError(where + ": task.target: the scene has no body named '" + target_body + "'");
  double top = -1e9;
  Vec3 centre = Vec3::Zero();
  bool found = false;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != body) continue;
    const Vec3 c(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
    double half = m->geom_size[3 * g + (m->geom_type[g] == mjGEOM_CYLINDER ? 1 : 2)];
    if (m->geom_type[g] == mjGEOM_SPHERE) half = m->geom_size[3 * g];
    if (m->geom_type[g] == mjGEOM_CAPSULE) half = m->geom_size[3 * g + 1] + m->geom_size[3 * g];  // standing
    if (c.z() + half > top) {
      top = c.z() + half;
      centre = c;
      found = true;
    }
  }
  if (!found) throw InputError(where + ": task.target: body '" + target_body + "' has no geometry");
  return Vec3(centre.x(), centre.y(), top + tool_radius_m + 0.002);
}

namespace {

// Paper 000 Task II: reached once the slave tool has dwelt within tolerance of the goal, and the
// operator is done.
class ReachTask : public Task {
 public:
  ReachTask(const Vec3& goal_m, const TaskSettings& s) : Task(goal_m, s) {}

 protected:
  double slave_distance_m(const Vec3& ree_base_m, bool) const override { return (ree_base_m - goal_m()).norm(); }
};

// Paper 000 Task I: free motion, over when the operator is.
class FreeTask : public ReachTask {
 public:
  using ReachTask::ReachTask;
  bool finished(bool operator_done) const override { return operator_done; }
};

// Paper 001's contact task: the plate's contact is identified and rendered instead of the
// virtual fixtures; success is pressing it for the dwell.
class PressTask : public Task {
 public:
  PressTask(const Vec3& goal_m, const Scenario& sc, sim::World& world, double device_peak_force_N)
      : Task(goal_m, sc.task),
        slave_(world, sc.press, static_cast<std::uint64_t>(sc.seed), world.timestep_s()),
        master_(sc.press, device_peak_force_N, world.timestep_s()) {}

  bool target_forbidden() const override { return false; }  // the tool presses it

  ContactFeedback sense(sim::World& world) override {
    sensed_ = slave_.step(world);
    return sensed_;
  }

  bool render_contact(const ContactFeedback& fb, const Vec3& hip_base_m, const Vec3& f_reflected_base_N,
                      haptics::TickOutput& out) override {
    const PressRender pr = master_.step(fb, hip_base_m, f_reflected_base_N);
    rendered_ = pr;
    if (!pr.rendering) return false;
    out.f_device_N = pr.f_device_base_N;  // rendered contact replaces the virtual fixtures
    out.f_regional_N = out.f_attractive_N = out.f_repulsive_N = Vec3::Zero();
    // What the operator is given against what the slave's tool feels now (across a delayed
    // link the two differ by the delay).
    const double e_N = pr.f_rendered_N - slave_.f_true_N();
    error_sq_N2_ += e_N * e_N;
    ++rendered_ticks_;
    k_hat_N_per_m_ = fb.theta_hat.z();
    return true;
  }

  void finish(RunMetrics& m) const override {
    m.contact_onset_s = slave_.onset_s();
    m.rendered_force_rms_error_N = rendered_ticks_ ? std::sqrt(error_sq_N2_ / static_cast<double>(rendered_ticks_)) : 0.0;
    m.k_hat_N_per_m = k_hat_N_per_m_;
    m.k_true_N_per_m = slave_.cell().plate().stiffness_N_per_m;
  }

  std::optional<ContactSignals> contact_signals() const override {
    ContactSignals c;
    c.theta_hat = sensed_.theta_hat;
    c.lambda = slave_.lambda();
    c.touching = sensed_.touching;
    c.in_contact = sensed_.in_contact;
    c.rendering = rendered_.rendering;
    c.f_true_N = slave_.f_true_N();
    c.f_measured_N = sensed_.f_env_base_N.z();
    c.f_rendered_N = rendered_.f_rendered_N;
    return c;
  }

 protected:
  double slave_distance_m(const Vec3&, bool rendering) const override { return rendering ? 0.0 : 1e9; }

 private:
  PressSlave slave_;
  PressMaster master_;
  ContactFeedback sensed_;  // the slave's latest measurement (this tick's)
  PressRender rendered_;    // the master's latest rendering (this tick's)
  double error_sq_N2_ = 0;
  long rendered_ticks_ = 0;
  double k_hat_N_per_m_ = 0;
};

}  // namespace

std::unique_ptr<Task> make_task(const Scenario& sc, sim::World& world, const Vec3& target_goal_m, double device_peak_force_N) {
  switch (sc.task.kind) {
    case TaskKind::kReach:
      return std::make_unique<ReachTask>(target_goal_m, sc.task);
    case TaskKind::kFree:
      return std::make_unique<FreeTask>(target_goal_m, sc.task);
    case TaskKind::kPress: {
      // The operator aims below the plate's surface.
      const Vec3 goal = target_goal_m - Vec3(0, 0, sc.press.press_depth_m + 0.002);
      return std::make_unique<PressTask>(goal, sc, world, device_peak_force_N);
    }
  }
  throw InputError(sc.file + ": task.kind: unknown task");
}

}  // namespace pcavr::teleop
