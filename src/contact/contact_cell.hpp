#pragma once
// The contact cell (scenes/contact_cell.xml) around a sim::World: the MDS plate's parameters as
// MuJoCo model fields, its exact state and the exact tool-plate contact force (ground truth), and
// the encoder-based forward kinematics a real controller would use.
#include <mujoco/mujoco.h>

#include "contact/scenario.hpp"
#include "estimation/mds.hpp"
#include "sim/world.hpp"

namespace pcavr::contact {

class ContactCell {
 public:
  // Resolves `plate`, `plate_joint` and the plate geom; throws InputError naming the scene if absent.
  explicit ContactCell(sim::World& world);
  ContactCell(const ContactCell&) = delete;
  ContactCell& operator=(const ContactCell&) = delete;
  ~ContactCell();

  // Writes m, b, k into body_mass, dof_damping, jnt_stiffness and moves the spring reference to
  // m g / k so the plate's gravity-loaded rest position stays at q = 0.
  void set_plate(const PlateSettings& p);
  const PlateSettings& plate() const { return plate_; }

  // Exact plate state, x = −q (m, positive down into the plate), ẋ (m/s).
  double x_m() const;
  double xd_m_per_s() const;
  // Exact force the tool exerts on the plate along −z (N, positive pressing), summed over the
  // tool-plate contacts (mj_contactForce). Valid after World::begin_step() (or mj_forward).
  double contact_force_down_N() const;
  // Deepest tool-plate penetration (m, >= 0).
  double penetration_m() const;
  // Nominal tool centre point height at which the tip touches the resting plate (m, base frame).
  double contact_height_m() const { return contact_height_m_; }

  // Tool centre point height from joint angles quantised to 2π/counts_per_rev (forward kinematics
  // on a scratch mjData; no allocation).
  double encoder_tcp_z_m(double counts_per_rev);

 private:
  sim::World& world_;
  int plate_body_ = -1, plate_joint_ = -1, plate_geom_ = -1, qadr_ = -1, dadr_ = -1;
  double contact_height_m_ = 0;
  PlateSettings plate_;
  mjData* fk_ = nullptr;
};

}  // namespace pcavr::contact
