#pragma once
// (a) Scripted operator: waypoints with times, or with a speed from which the times follow, in
// device coordinates or in world (robot base) coordinates — world waypoints go through the
// inverse of the master-slave mapping, so they land where the script says on the robot side.
// (b) Replay operator: a recorded HIP trajectory (rows t, x, y, z in the base frame, as
// trajectory.csv records it, or in the device frame), replayed rigidly.
#include <string>
#include <vector>

#include "core/config.hpp"
#include "operator/mapping.hpp"
#include "operator/operator.hpp"
#include "core/tool_path.hpp"

namespace pcavr::op {

enum class PathFrame { kDevice, kWorld };
inline constexpr config::EnumNames<PathFrame, 2> kPathFrameNames{{{PathFrame::kWorld, "world"}, {PathFrame::kDevice, "device"}}};
constexpr const auto& enum_names(PathFrame) { return kPathFrameNames; }

class ScriptedOperator : public Operator {
 public:
  // `path` in `frame`; world paths are mapped through `mapping` (which must stay indexed as it
  // was at the start: scripted operators do not clutch).
  ScriptedOperator(ToolPath path, PathFrame frame, const MasterSlaveMapping& mapping, std::string kind = "scripted");
  OperatorAction act(const OperatorView& view) override;
  std::string kind() const override { return kind_; }
  double end_s() const { return path_.end_s(); }

 private:
  ToolPath path_;
  PathFrame frame_;
  const MasterSlaveMapping& mapping_;
  std::string kind_;
};

// Waypoints at a constant speed: times follow from the distances (the first at t = start_s).
ToolPath timed_by_speed(const std::vector<Vec3>& points, double speed_m_per_s, double start_s = 0.0);

}  // namespace pcavr::op
