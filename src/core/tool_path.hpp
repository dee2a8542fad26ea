#pragma once
// A scripted tool path: waypoints (t, p) in the base frame, linearly interpolated, held at the
// last waypoint after its time.
#include <string>
#include <vector>

#include "core/math.hpp"

namespace pcavr {

struct ToolPath {
  std::vector<double> t_s;
  std::vector<Vec3> p_base_m;

  Vec3 at(double t_s) const;
  double end_s() const { return t_s.empty() ? 0.0 : t_s.back(); }
};

// Reads `t, x, y, z` rows (header optional; a header naming t with x, y, z or hip_x, hip_y, hip_z
// picks those columns, so a run's trajectory.csv replays as it is); times must increase strictly.
// Errors name the file and the row.
ToolPath load_tool_path_csv(const std::string& path);
// The same, from the text of a path file; `name` stands for the file in messages.
ToolPath parse_tool_path_csv(const std::string& text, const std::string& name);

}  // namespace pcavr
