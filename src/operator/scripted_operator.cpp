#include "operator/scripted_operator.hpp"

#include "core/csv.hpp"
#include "core/error.hpp"

namespace pcavr::op {

ScriptedOperator::ScriptedOperator(sim::ToolPath path, PathFrame frame, const MasterSlaveMapping& mapping, std::string kind)
    : path_(std::move(path)), frame_(frame), mapping_(mapping), kind_(std::move(kind)) {}

OperatorAction ScriptedOperator::act(const OperatorView& view) {
  OperatorAction a;
  a.position_driven = true;
  const Vec3 p = path_.at(view.t_s);
  a.p_device_m = frame_ == PathFrame::kDevice ? p : mapping_.device_position_m(p);
  a.done = view.t_s >= path_.end_s();
  return a;
}

sim::ToolPath timed_by_speed(const std::vector<Vec3>& points, double speed, double start_s) {
  if (!(speed > 0)) throw InputError("scripted operator: speed_m_per_s must be positive");
  sim::ToolPath p;
  double t = start_s;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) {
      const double d = (points[i] - points[i - 1]).norm();
      t += std::max(d / speed, 1e-3);
    }
    p.t_s.push_back(t);
    p.p_base_m.push_back(points[i]);
  }
  return p;
}

sim::ToolPath load_replay_csv(const std::string& path) {
  const CsvTable table = read_numeric_csv(path, 4);
  int ct = table.column("t"), cx = table.column("hip_x"), cy = table.column("hip_y"), cz = table.column("hip_z");
  if (cx < 0 || cy < 0 || cz < 0) {
    ct = 0;
    cx = 1;
    cy = 2;
    cz = 3;
  }
  if (ct < 0) ct = 0;
  sim::ToolPath p;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const auto& r = table.rows[i];
    const double t = r[static_cast<std::size_t>(ct)];
    if (!p.t_s.empty() && t <= p.t_s.back())
      throw InputError(path + ": row " + std::to_string(i + 1) + ": time does not increase");
    p.t_s.push_back(t);
    p.p_base_m.emplace_back(r[static_cast<std::size_t>(cx)], r[static_cast<std::size_t>(cy)], r[static_cast<std::size_t>(cz)]);
  }
  if (p.t_s.empty()) throw InputError(path + ": no rows (expected t, x, y, z)");
  return p;
}

}  // namespace pcavr::op
