#pragma once
// What crosses the master-slave link, one message per send in each direction (the UDP wire
// format encodes exactly these; teleop/wire_format.hpp). Base frame, SI units.
#include <cstdint>

#include "core/math.hpp"

namespace pcavr::teleop {

// The slave's knowledge of a press contact (paper 001): onset, identified m b k, measured force.
struct ContactFeedback {
  long onsets = 0;                    // onsets detected so far (a new one re-zeroes the master's depth)
  double z0_m = 0;                    // tool height at the latest onset
  bool touching = false;              // the onset detector holds contact
  bool in_contact = false;            // ... and the conditioned force is above release
  Vec3 theta_hat = Vec3::Zero();      // affRLS's [m b k] (kg, N s/m, N/m)
  Vec3 f_env_base_N = Vec3::Zero();   // conditioned contact force on the tool, in contact
};

// Master -> slave.
struct CommandMsg {
  double t_s = 0;                     // master time at sending
  Vec3 proxy_base_m = Vec3::Zero();   // the slave tool's route point
  Vec3 hip_base_m = Vec3::Zero();     // the operator's hand, mapped
  double energy_in_J = 0;             // TDPA: energy that entered the network at the master port so far
  Vec3 wave_u = Vec3::Zero();         // wave variables: the forward wave (sqrt(W))
};

// Slave -> master.
struct FeedbackMsg {
  double t_s = 0;                     // slave time at sending
  Vec3 ree_base_m = Vec3::Zero();     // slave tool centre
  Vec3 f_wrist_base_N = Vec3::Zero(); // wrist F/T contact force on the tool (when the sensor is on)
  ContactFeedback contact;
  double energy_in_J = 0;             // TDPA: energy that entered the network at the slave port so far
  Vec3 wave_v = Vec3::Zero();         // wave variables: the returning wave (sqrt(W))
};

}  // namespace pcavr::teleop
