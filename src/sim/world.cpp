#include "sim/world.hpp"

#include <cstdio>
#include <filesystem>
#include <utility>

#include "core/error.hpp"
#include "sim/collision_prefilter.hpp"

namespace pcavr::sim {

namespace {

void throw_on_mujoco_error(const char* msg) { throw RuntimeError(std::string("MuJoCo error: ") + msg); }
void print_mujoco_warning(const char* msg) { std::fprintf(stderr, "pcavr: MuJoCo warning: %s\n", msg); }

int require_id(const mjModel* m, mjtObj type, const std::string& name, const std::string& path, const char* what) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw InputError(path + ": scene has no " + what + " named '" + name + "'");
  return id;
}

ArmIndex resolve_arm(const mjModel* m, const std::string& path) {
  ArmIndex a;
  for (int i = 0; i < kArmDof; ++i) {
    const std::string n = std::to_string(i + 1);
    a.joint[i] = require_id(m, mjOBJ_JOINT, "arm_" + n + "_joint", path, "joint");
    a.qpos_adr[i] = m->jnt_qposadr[a.joint[i]];
    a.dof_adr[i] = m->jnt_dofadr[a.joint[i]];
    a.actuator[i] = require_id(m, mjOBJ_ACTUATOR, "arm_" + n + "_motor", path, "actuator");
  }
  a.tcp_site = require_id(m, mjOBJ_SITE, "tcp", path, "site");
  a.ft_site = require_id(m, mjOBJ_SITE, "ft_site", path, "site");
  a.force_sensor_adr = m->sensor_adr[require_id(m, mjOBJ_SENSOR, "wrist_force", path, "sensor")];
  a.torque_sensor_adr = m->sensor_adr[require_id(m, mjOBJ_SENSOR, "wrist_torque", path, "sensor")];
  a.base_body = require_id(m, mjOBJ_BODY, "base_link", path, "body");
  a.is_arm_body.assign(static_cast<std::size_t>(m->nbody), false);
  for (int b = 0; b < m->nbody; ++b) {
    for (int p = b; p > 0; p = m->body_parentid[p])
      if (p == a.base_body) a.is_arm_body[static_cast<std::size_t>(b)] = true;
  }
  return a;
}

}  // namespace

void install_mujoco_handlers() {
  mju_user_error = throw_on_mujoco_error;
  mju_user_warning = print_mujoco_warning;
  install_collision_prefilter();
}

World World::load(const std::string& scene_path) {
  install_mujoco_handlers();
  if (!std::filesystem::exists(scene_path)) throw InputError(scene_path + ": scene file not found");
  char err[1024] = "";
  mjModel* m = nullptr;
  std::shared_ptr<DataPool> pool;
  if (model_cache_enabled()) {
    const CachedScene cs = cached_scene(scene_path, err, sizeof err);
    if (cs.model) m = mj_copyModel(nullptr, cs.model), pool = cs.pool;
  } else {
    m = mj_loadXML(scene_path.c_str(), nullptr, err, sizeof err);
  }
  if (!m) throw InputError(scene_path + ": MuJoCo cannot load the scene: " + err);
  mjData* d = pool ? pool->acquire(m) : mj_makeData(m);
  World w(m, d, scene_path, pool);
  w.arm_ = resolve_arm(m, scene_path);
  w.contact_free_ = ContactFreeSteps(m, w.arm_);
  w.reset();
  return w;
}

World::World(mjModel* m, mjData* d, std::string path, std::shared_ptr<DataPool> pool)
    : m_(m), d_(d), pool_(std::move(pool)), path_(std::move(path)) {}

World World::clone() const {
  mjModel* m = mj_copyModel(nullptr, m_);
  mjData* d = mj_makeData(m);
  mj_copyData(d, m, d_);
  World w(m, d, path_);
  w.arm_ = arm_;
  w.contact_free_ = contact_free_;
  return w;
}

World::World(World&& o) noexcept
    : m_(std::exchange(o.m_, nullptr)),
      d_(std::exchange(o.d_, nullptr)),
      pool_(std::move(o.pool_)),
      path_(std::move(o.path_)),
      arm_(std::move(o.arm_)),
      contact_free_(std::move(o.contact_free_)) {}

World& World::operator=(World&& o) noexcept {
  if (this != &o) {
    release();
    m_ = std::exchange(o.m_, nullptr);
    d_ = std::exchange(o.d_, nullptr);
    pool_ = std::move(o.pool_);
    path_ = std::move(o.path_);
    arm_ = std::move(o.arm_);
    contact_free_ = std::move(o.contact_free_);
  }
  return *this;
}

World::~World() { release(); }

void World::release() {
  free_data(pool_, d_);
  if (m_) mj_deleteModel(m_);
  pool_.reset();
  d_ = nullptr;
  m_ = nullptr;
}

void World::reset(const std::string& keyframe) {
  const int key = mj_name2id(m_, mjOBJ_KEY, keyframe.c_str());
  if (key >= 0) mj_resetDataKeyframe(m_, d_, key);
  else mj_resetData(m_, d_);
  mj_forward(m_, d_);
}

void World::begin_step() {
  if (!contact_free_.before_step(m_, d_)) {
    mj_step1(m_, d_);
    contact_free_.after_detection(m_, d_);
    return;
  }
  // MuJoCo's collision detection would find no contact: the step runs without it (the flag is put
  // back even when a MuJoCo warning throws).
  struct Restore {
    mjModel* m;
    int flags;
    ~Restore() { m->opt.disableflags = flags; }
  } restore{m_, m_->opt.disableflags};
  m_->opt.disableflags |= mjDSBL_CONTACT;
  mj_step1(m_, d_);
}

void World::set_sensors(bool on) {
  if (on) m_->opt.disableflags &= ~mjDSBL_SENSOR;
  else m_->opt.disableflags |= mjDSBL_SENSOR;
}

VecX World::arm_q_rad() const {
  VecX q(kArmDof);
  for (int i = 0; i < kArmDof; ++i) q[i] = d_->qpos[arm_.qpos_adr[i]];
  return q;
}

VecX World::arm_qd_rad_per_s() const {
  VecX qd(kArmDof);
  for (int i = 0; i < kArmDof; ++i) qd[i] = d_->qvel[arm_.dof_adr[i]];
  return qd;
}

void World::set_arm_q(const VecX& q_rad) {
  for (int i = 0; i < kArmDof; ++i) {
    d_->qpos[arm_.qpos_adr[i]] = q_rad[i];
    d_->qvel[arm_.dof_adr[i]] = 0;
  }
  mj_forward(m_, d_);
}

Vec3 World::tcp_position_m() const {
  const mjtNum* p = d_->site_xpos + 3 * arm_.tcp_site;
  return Vec3(p[0], p[1], p[2]);
}

Mat3 World::tcp_rotation() const {
  const mjtNum* r = d_->site_xmat + 9 * arm_.tcp_site;
  Mat3 out;
  out << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
  return out;
}

WorldState World::state() const {
  WorldState s;
  s.time = d_->time;
  s.qpos.assign(d_->qpos, d_->qpos + m_->nq);
  s.qvel.assign(d_->qvel, d_->qvel + m_->nv);
  s.act.assign(d_->act, d_->act + m_->na);
  s.ctrl.assign(d_->ctrl, d_->ctrl + m_->nu);
  s.qacc_warmstart.assign(d_->qacc_warmstart, d_->qacc_warmstart + m_->nv);
  return s;
}

void World::set_state(const WorldState& s) {
  d_->time = s.time;
  std::copy(s.qpos.begin(), s.qpos.end(), d_->qpos);
  std::copy(s.qvel.begin(), s.qvel.end(), d_->qvel);
  std::copy(s.act.begin(), s.act.end(), d_->act);
  std::copy(s.ctrl.begin(), s.ctrl.end(), d_->ctrl);
  std::copy(s.qacc_warmstart.begin(), s.qacc_warmstart.end(), d_->qacc_warmstart);
  mj_forward(m_, d_);
}

std::string World::body_name(int id) const {
  const char* n = mj_id2name(m_, mjOBJ_BODY, id);
  return n ? n : ("body" + std::to_string(id));
}

}  // namespace pcavr::sim
