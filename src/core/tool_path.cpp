#include "core/tool_path.hpp"

#include <algorithm>

#include "core/csv.hpp"
#include "core/error.hpp"

namespace pcavr {

Vec3 ToolPath::at(double t) const {
  if (t_s.empty()) return Vec3::Zero();
  if (t <= t_s.front()) return p_base_m.front();
  if (t >= t_s.back()) return p_base_m.back();
  const auto it = std::upper_bound(t_s.begin(), t_s.end(), t);
  const auto i = static_cast<std::size_t>(it - t_s.begin());
  const double a = (t - t_s[i - 1]) / (t_s[i] - t_s[i - 1]);
  return (1 - a) * p_base_m[i - 1] + a * p_base_m[i];
}

namespace {

ToolPath tool_path_from(const CsvTable& table, const std::string& path) {
  if (table.rows.empty()) throw InputError(path + ": no waypoints (expected rows of t, x, y, z)");
  // Columns by name when the header has them (x, y, z or hip_x, hip_y, hip_z, e.g. a run's
  // trajectory.csv), else the first four.
  int ct = table.column("t"), cx = table.column("x"), cy = table.column("y"), cz = table.column("z");
  if (cx < 0 || cy < 0 || cz < 0) cx = table.column("hip_x"), cy = table.column("hip_y"), cz = table.column("hip_z");
  if (cx < 0 || cy < 0 || cz < 0) ct = 0, cx = 1, cy = 2, cz = 3;
  if (ct < 0) ct = 0;
  const auto needed = static_cast<std::size_t>(std::max({ct, cx, cy, cz})) + 1;  // a header can name a far column
  ToolPath p;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const auto& r = table.rows[i];
    if (r.size() < needed)
      throw InputError(path + ": waypoint " + std::to_string(i + 1) + ": expected " + std::to_string(needed) +
                       " values (the header's t, x, y, z columns), got " + std::to_string(r.size()));
    const double t = r[static_cast<std::size_t>(ct)];
    if (!p.t_s.empty() && t <= p.t_s.back())
      throw InputError(path + ": waypoint " + std::to_string(i + 1) + ": time " + std::to_string(t) + " s does not increase");
    p.t_s.push_back(t);
    p.p_base_m.emplace_back(r[static_cast<std::size_t>(cx)], r[static_cast<std::size_t>(cy)], r[static_cast<std::size_t>(cz)]);
  }
  return p;
}

}  // namespace

ToolPath load_tool_path_csv(const std::string& path) { return tool_path_from(read_numeric_csv(path, 4), path); }

ToolPath parse_tool_path_csv(const std::string& text, const std::string& name) {
  return tool_path_from(parse_numeric_csv(text, name, 4), name);
}

}  // namespace pcavr
