#include "teleop/recording.hpp"

#include <cmath>

#include "sim/contact_monitor.hpp"
#include "teleop/video.hpp"

namespace pcavr::teleop {

RecordingState::RecordingState() = default;
RecordingState::RecordingState(RecordingState&&) noexcept = default;
RecordingState& RecordingState::operator=(RecordingState&&) noexcept = default;
RecordingState::~RecordingState() = default;

RecordingModel make_recording_model(bool trajectory, int target_body, double dt_s) {
  return RecordingModel{trajectory, std::max(1L, std::lround(1.0 / (30.0 * dt_s))), target_body};
}

RecordingState make_recording_state(const RecordingModel& model, const sim::World& world, const std::string& video_path,
                                    long ticks) {
  RecordingState s;
  if (model.trajectory) s.trajectory.reserve(static_cast<std::size_t>(std::max(0L, ticks)));
  if (!video_path.empty()) s.video = std::make_unique<RunVideo>(world, video_path);
  return s;
}

void record_step(const RecordingModel& model, RecordingState& s, sim::World& world, const TickRecord& row,
                 const cloud::PointCloud& cloud, long tick) {
  if (s.video && tick % model.video_every_ticks == 0)
    s.video->frame(world, cloud, row.hip_m, row.proxy_m, row.f_device_N, row.t_s);
  if (!model.trajectory) return;
  s.trajectory.push_back(row);
  if (model.target_body >= 0) s.trajectory.back().f_contact_N = sim::arm_contact_force_base_N(world, model.target_body);
}

void finish_recording(RecordingState& s) {
  if (s.video) s.video->finish();
}

}  // namespace pcavr::teleop
