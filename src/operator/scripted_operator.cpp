#include "operator/scripted_operator.hpp"

#include "core/error.hpp"

namespace pcavr::op {

ScriptedOperator::ScriptedOperator(ToolPath path, PathFrame frame, const MasterSlaveMapping& mapping, std::string kind)
    : path_(std::move(path)), frame_(frame), mapping_(mapping), kind_(std::move(kind)) {}

OperatorAction ScriptedOperator::act(const OperatorView& view) {
  OperatorAction a;
  a.position_driven = true;
  const Vec3 p = path_.at(view.t_s);
  a.p_device_m = frame_ == PathFrame::kDevice ? p : mapping_.device_position_m(p);
  a.done = view.t_s >= path_.end_s();
  return a;
}

ToolPath timed_by_speed(const std::vector<Vec3>& points, double speed, double start_s) {
  if (!(speed > 0)) throw InputError("scripted operator: speed_m_per_s must be positive");
  ToolPath p;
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

}  // namespace pcavr::op
