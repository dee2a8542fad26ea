#pragma once
// The simulated slave site: a MuJoCo model and its data, with the arm's indices resolved once.
// The robot base frame is MuJoCo's world frame (the base sits at the origin), so every position
// read here is in the base frame, in metres.
#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/math.hpp"
#include "sim/contact_free_steps.hpp"
#include "sim/model_cache.hpp"

namespace pcavr::sim {

inline constexpr int kArmDof = 7;

// Indices of the arm in the MuJoCo model, found by name (arm_1_joint.., arm_1_motor.., tcp,
// ft_site, wrist_force, wrist_torque).
struct ArmIndex {
  std::array<int, kArmDof> joint{};     // joint ids
  std::array<int, kArmDof> qpos_adr{};  // qpos addresses
  std::array<int, kArmDof> dof_adr{};   // qvel / dof addresses
  std::array<int, kArmDof> actuator{};  // motor actuator ids
  int tcp_site = -1;
  int ft_site = -1;
  int force_sensor_adr = -1;   // sensordata address of wrist_force (3, site frame, N)
  int torque_sensor_adr = -1;  // sensordata address of wrist_torque (3, site frame, N m)
  int base_body = -1;          // base_link
  std::vector<bool> is_arm_body;  // per body: part of the arm (base_link and its subtree)
};

// Full simulation state, for exact save/restore.
struct WorldState {
  double time = 0;
  std::vector<double> qpos, qvel, act, ctrl, qacc_warmstart;
};

class World {
 public:
  // Loads an MJCF scene. A missing or malformed file, or a scene without the arm's named parts,
  // throws InputError naming the file, with MuJoCo's own message. With the model cache on
  // (model_cache.hpp) the scene is compiled once per process and its data reused.
  static World load(const std::string& scene_path);
  // An independent copy of the model and its current data (e.g. for a camera thread that renders
  // a snapshot while the physics steps on).
  World clone() const;

  World(World&& other) noexcept;
  World& operator=(World&& other) noexcept;
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  ~World();

  const mjModel* model() const { return m_; }
  mjModel* mutable_model() { return m_; }  // this world's own copy (injected faults change limits)
  mjData* data() { return d_; }
  const mjData* data() const { return d_; }
  const ArmIndex& arm() const { return arm_; }
  // A further mjData for this world's model (e.g. a controller's scratch), in mj_makeData's state;
  // give it back with free_data(), while the pool it came from (pool()) is alive.
  mjData* make_data() const { return pool_ ? pool_->acquire(m_) : mj_makeData(m_); }
  void free_data(mjData* d) const { free_data(pool_, d); }
  static void free_data(const std::shared_ptr<DataPool>& pool, mjData* d) {
    if (!d) return;
    if (pool) pool->release(d);
    else mj_deleteData(d);
  }
  const std::shared_ptr<DataPool>& pool() const { return pool_; }
  const std::string& scene_path() const { return path_; }

  // Resets to a keyframe by name (falls back to the model's qpos0 when the scene has none).
  void reset(const std::string& keyframe = "home");

  // One physics step, split so a controller can act on fresh dynamics in between:
  // begin_step() computes positions, velocities, mass matrix, bias forces and contacts at the
  // current state; the controller writes data()->ctrl; end_step() integrates. A step on which the
  // arm cannot touch anything skips MuJoCo's collision detection (contact_free_steps.hpp).
  void begin_step();
  const ContactFreeSteps& contact_free_steps() const { return contact_free_; }
  void end_step() { mj_step2(m_, d_); }
  void step() { begin_step(); end_step(); }

  // Sensors on (the default) or off (mjDSBL_SENSOR on this world's own model: sensordata is left
  // as it is; nothing else in the dynamics depends on it). Off saves the wrist F/T sensor's
  // post-constraint pass (mj_rnePostConstraint, about a tenth of a closed-loop tick) where nothing
  // reads it; reading the sensor then throws (ft_sensor.hpp).
  void set_sensors(bool on);
  bool sensors_on() const { return !(m_->opt.disableflags & mjDSBL_SENSOR); }

  double time_s() const { return d_->time; }
  double timestep_s() const { return m_->opt.timestep; }

  VecX arm_q_rad() const;
  VecX arm_qd_rad_per_s() const;
  void set_arm_q(const VecX& q_rad);  // sets positions, zero velocities, recomputes kinematics

  Vec3 tcp_position_m() const;   // tool centre point, base frame (m)
  Mat3 tcp_rotation() const;     // tool frame orientation in the base frame

  WorldState state() const;
  void set_state(const WorldState& s);

  int body_id(const std::string& name) const { return mj_name2id(m_, mjOBJ_BODY, name.c_str()); }
  std::string body_name(int id) const;

 private:
  World(mjModel* m, mjData* d, std::string path, std::shared_ptr<DataPool> pool = nullptr);
  void release();

  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  std::shared_ptr<DataPool> pool_;  // where d_ came from (model cache on), else null
  std::string path_;
  ArmIndex arm_;
  ContactFreeSteps contact_free_;
};

// Installs MuJoCo error/warning handlers that throw RuntimeError instead of exiting the process
// (MuJoCo's default). Called by World::load; idempotent.
void install_mujoco_handlers();

}  // namespace pcavr::sim
