#include "teleop/recording.hpp"

#include <cmath>
#include <cstdio>

#include "core/files.hpp"
#include "sim/contact_monitor.hpp"
#include "teleop/video.hpp"

namespace pcavr::teleop {

RecordingState::RecordingState() = default;
RecordingState::RecordingState(RecordingState&&) noexcept = default;
RecordingState& RecordingState::operator=(RecordingState&&) noexcept = default;
RecordingState::~RecordingState() = default;

namespace {

constexpr std::size_t kFlushBytes = 1 << 18;  // formatted rows written to the file in pieces of this size

void put(std::string& s, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, ",%.6f", v);
  s += buf;
}
void put3(std::string& s, const Vec3& v) {
  put(s, v.x());
  put(s, v.y());
  put(s, v.z());
}

}  // namespace

std::string trajectory_csv_header() {
  return "t,hip_x,hip_y,hip_z,proxy_x,proxy_y,proxy_z,ree_x,ree_y,ree_z,"
         "f_regional_x,f_regional_y,f_regional_z,f_attractive_x,f_attractive_y,f_attractive_z,"
         "f_repulsive_x,f_repulsive_y,f_repulsive_z,f_total_x,f_total_y,f_total_z,"
         "f_contact_x,f_contact_y,f_contact_z,in_contact,collision\n";
}

void append_trajectory_row(std::string& s, const TickRecord& row) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", row.t_s);
  s += buf;
  put3(s, row.hip_m);
  put3(s, row.proxy_m);
  put3(s, row.ree_m);
  put3(s, row.f_regional_N);
  put3(s, row.f_attractive_N);
  put3(s, row.f_repulsive_N);
  put3(s, row.f_device_N);
  put3(s, row.f_contact_N);
  s += row.in_contact ? ",1" : ",0";
  s += row.collision ? ",1\n" : ",0\n";
}

RecordingModel make_recording_model(bool trajectory, int target_body, double dt_s) {
  return RecordingModel{trajectory, std::max(1L, std::lround(1.0 / (30.0 * dt_s))), target_body};
}

RecordingState make_recording_state(const RecordingModel& model, const sim::World& world, const std::string& video_path,
                                    const std::string& trajectory_path, long ticks) {
  RecordingState s;
  if (model.trajectory && !trajectory_path.empty()) {
    s.file = std::make_unique<AtomicFileStream>(trajectory_path);
    s.pending = trajectory_csv_header();
    s.pending.reserve(kFlushBytes + 512);
  } else if (model.trajectory) {
    s.trajectory.reserve(static_cast<std::size_t>(std::max(0L, ticks)));
  }
  if (!video_path.empty()) s.video = std::make_unique<RunVideo>(world, video_path);
  return s;
}

void record_step(const RecordingModel& model, RecordingState& s, sim::World& world, const TickRecord& row,
                 const cloud::PointCloud& cloud, long tick) {
  if (s.video && tick % model.video_every_ticks == 0)
    s.video->frame(world, cloud, row.hip_m, row.proxy_m, row.f_device_N, row.t_s);
  if (!model.trajectory) return;
  TickRecord kept = row;
  if (model.target_body >= 0) kept.f_contact_N = sim::arm_contact_force_base_N(world, model.target_body);
  if (!s.file) {
    s.trajectory.push_back(kept);
    return;
  }
  append_trajectory_row(s.pending, kept);
  if (s.pending.size() >= kFlushBytes) {
    s.file->write(s.pending);
    s.pending.clear();
  }
}

void finish_recording(RecordingState& s) {
  if (s.video) s.video->finish();
  if (s.file) {
    s.file->write(s.pending);
    s.pending.clear();
    s.file->commit();
    s.file.reset();
  }
}

}  // namespace pcavr::teleop
