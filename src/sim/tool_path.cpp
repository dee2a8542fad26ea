#include "sim/tool_path.hpp"

#include <algorithm>

#include "core/csv.hpp"
#include "core/error.hpp"

namespace pcavr::sim {

Vec3 ToolPath::at(double t) const {
  if (t_s.empty()) return Vec3::Zero();
  if (t <= t_s.front()) return p_base_m.front();
  if (t >= t_s.back()) return p_base_m.back();
  const auto it = std::upper_bound(t_s.begin(), t_s.end(), t);
  const auto i = static_cast<std::size_t>(it - t_s.begin());
  const double a = (t - t_s[i - 1]) / (t_s[i] - t_s[i - 1]);
  return (1 - a) * p_base_m[i - 1] + a * p_base_m[i];
}

ToolPath load_tool_path_csv(const std::string& path) {
  const CsvTable table = read_numeric_csv(path, 4);
  if (table.rows.empty()) throw InputError(path + ": no waypoints (expected rows of t, x, y, z)");
  ToolPath p;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const auto& r = table.rows[i];
    if (!p.t_s.empty() && r[0] <= p.t_s.back())
      throw InputError(path + ": waypoint " + std::to_string(i + 1) + ": time " + std::to_string(r[0]) +
                       " s does not increase");
    p.t_s.push_back(r[0]);
    p.p_base_m.emplace_back(r[1], r[2], r[3]);
  }
  return p;
}

}  // namespace pcavr::sim
