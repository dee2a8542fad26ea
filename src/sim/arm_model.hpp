#pragma once
// The arm as its URDF describes it, read with urdfdom: the revolute chain from the base to the
// tool centre point, each joint's limits, and forward kinematics over that chain (an oracle that
// does not go through MuJoCo).
#include <string>
#include <vector>

#include "core/math.hpp"

namespace pcavr::sim {

struct JointSpec {
  std::string name;
  double lower_rad = 0;
  double upper_rad = 0;
  double velocity_rad_per_s = 0;
  double effort_Nm = 0;
  Iso3 origin;          // joint frame relative to the previous joint frame (or the base)
  Vec3 axis{0, 0, 1};   // in the joint frame
};

struct ArmSpec {
  std::string name;
  std::string base_link;
  std::string tool_link;          // the tool centre point frame
  std::vector<JointSpec> joints;  // revolute joints, base to tool
  Iso3 tool_offset;               // last joint frame -> tool centre point (fixed joints folded)
  double tool_radius_m = 0;       // radius of the spherical probe at the tool centre point
};

// Parses the URDF and extracts the chain base_link -> tool_link. Throws InputError naming the
// file if it is missing, malformed or lacks the chain.
ArmSpec load_arm_urdf(const std::string& path, const std::string& base_link = "base_link",
                      const std::string& tool_link = "tcp_link");

// Tool centre point pose in the base frame for joint angles q (rad).
Iso3 forward_kinematics(const ArmSpec& arm, const VecX& q_rad);

}  // namespace pcavr::sim
