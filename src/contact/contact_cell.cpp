#include "contact/contact_cell.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace pcavr::contact {

namespace {
int require(const mjModel* m, mjtObj type, const char* name, const std::string& scene) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) throw InputError(scene + ": the contact cell needs a " + std::string(name) + " (see scenes/contact_cell.xml)");
  return id;
}
}  // namespace

ContactCell::ContactCell(sim::World& world) : world_(world) {
  const mjModel* m = world.model();
  plate_body_ = require(m, mjOBJ_BODY, "plate", world.scene_path());
  plate_joint_ = require(m, mjOBJ_JOINT, "plate_joint", world.scene_path());
  plate_geom_ = require(m, mjOBJ_GEOM, "plate", world.scene_path());
  if (m->jnt_type[plate_joint_] != mjJNT_SLIDE) throw InputError(world.scene_path() + ": plate_joint must be a slide joint");
  qadr_ = m->jnt_qposadr[plate_joint_];
  dadr_ = m->jnt_dofadr[plate_joint_];
  // Tip (sphere around the tool centre point) touches the plate's top face at q = 0.
  const int tip = require(m, mjOBJ_GEOM, "tool_link_g1", world.scene_path());
  const double plate_top = m->body_pos[3 * plate_body_ + 2] + m->geom_pos[3 * plate_geom_ + 2] + m->geom_size[3 * plate_geom_ + 2];
  contact_height_m_ = plate_top + m->geom_size[3 * tip];
  plate_ = PlateSettings{m->body_mass[plate_body_], m->dof_damping[dadr_], m->jnt_stiffness[plate_joint_]};
  fk_ = mj_makeData(m);
}

ContactCell::~ContactCell() {
  if (fk_) mj_deleteData(fk_);
}

void ContactCell::set_plate(const PlateSettings& p) {
  mjModel* m = const_cast<mjModel*>(world_.model());  // the scenario's events edit model fields
  const bool mass_changed = m->body_mass[plate_body_] != p.mass_kg;
  m->body_mass[plate_body_] = p.mass_kg;
  m->dof_damping[dadr_] = p.damping_Ns_per_m;
  m->jnt_stiffness[plate_joint_] = p.stiffness_N_per_m;
  // MuJoCo 2.2.2 keeps the joint-space inertia of a body from its compile-time mass until the
  // model's constants are recomputed (measured: qM stayed 1 kg after body_mass = 3 while gravity
  // used 3 kg). mj_setConst recomputes them; it runs on the scratch data so the simulation state
  // is untouched. It also resets qpos_spring, which is therefore set after it.
  if (mass_changed) mj_setConst(m, fk_);
  const double g = -m->opt.gravity[2];
  m->qpos_spring[qadr_] = p.mass_kg * g / p.stiffness_N_per_m;
  plate_ = p;
}

double ContactCell::x_m() const { return -world_.data()->qpos[qadr_]; }
double ContactCell::xd_m_per_s() const { return -world_.data()->qvel[dadr_]; }

double ContactCell::contact_force_down_N() const {
  const mjModel* m = world_.model();
  const mjData* d = world_.data();
  double fz_on_plate = 0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.geom1 != plate_geom_ && c.geom2 != plate_geom_) continue;
    mjtNum f[6];
    mj_contactForce(m, d, i, f);
    // Contact-frame force (normal first) to world: f_world = frameᵀ f. It acts on geom2 along
    // the normal (which points from geom1 to geom2) and on geom1 opposite.
    double fz = 0;
    for (int r = 0; r < 3; ++r) fz += c.frame[3 * r + 2] * f[r];
    fz_on_plate += (c.geom2 == plate_geom_) ? fz : -fz;
  }
  return -fz_on_plate;
}

double ContactCell::penetration_m() const {
  const mjData* d = world_.data();
  double p = 0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.geom1 == plate_geom_ || c.geom2 == plate_geom_) p = std::max(p, -c.dist);
  }
  return p;
}

double ContactCell::encoder_tcp_z_m(double counts_per_rev) {
  const mjModel* m = world_.model();
  const mjData* d = world_.data();
  const double step = 2 * std::numbers::pi / counts_per_rev;
  for (int i = 0; i < m->nq; ++i) fk_->qpos[i] = d->qpos[i];
  for (int j = 0; j < sim::kArmDof; ++j) {
    const int a = world_.arm().qpos_adr[j];
    fk_->qpos[a] = step * std::round(d->qpos[a] / step);
  }
  mj_kinematics(m, fk_);
  return fk_->site_xpos[3 * world_.arm().tcp_site + 2];
}

}  // namespace pcavr::contact
