#pragma once
// Recording stage: the 1 kHz trajectory (trajectory.csv) and, on request, a 30 fps video of the
// run with the cloud, proxy, HIP and device force overlaid.
#include <memory>
#include <string>
#include <vector>

#include "cloud/point_cloud.hpp"
#include "core/math.hpp"
#include "sim/world.hpp"

namespace pcavr::teleop {

class RunVideo;
}  // namespace pcavr::teleop
namespace pcavr {
class AtomicFileStream;
}
namespace pcavr::teleop {

// One row of trajectory.csv (base frame, metres, newtons).
struct TickRecord {
  double t_s = 0;
  Vec3 hip_m = Vec3::Zero(), proxy_m = Vec3::Zero(), ree_m = Vec3::Zero();
  Vec3 f_regional_N = Vec3::Zero(), f_attractive_N = Vec3::Zero(), f_repulsive_N = Vec3::Zero();
  Vec3 f_device_N = Vec3::Zero();   // what the device renders
  Vec3 f_contact_N = Vec3::Zero();  // the task target's contact force on the arm
  bool in_contact = false;  // the constraint engine holds the proxy on a surface
  bool collision = false;   // the slave arm touches the environment (MuJoCo contact)
};

struct RecordingModel {
  bool trajectory = true;     // keep the 1 kHz rows
  long video_every_ticks = 1;
  int target_body = -1;       // f_contact_N: the target's contact force on the arm
};

// trajectory.csv's header row and one row (fixed formatting: identical runs give identical bytes).
std::string trajectory_csv_header();
void append_trajectory_row(std::string& csv, const TickRecord& row);

struct RecordingState {
  std::vector<TickRecord> trajectory;          // the rows kept in memory (no trajectory file)
  std::unique_ptr<AtomicFileStream> file;      // or streamed to trajectory.csv as they come
  std::string pending;                         // rows formatted and not yet written to `file`
  std::unique_ptr<RunVideo> video;
  RecordingState();
  RecordingState(RecordingState&&) noexcept;
  RecordingState& operator=(RecordingState&&) noexcept;
  ~RecordingState();
};

RecordingModel make_recording_model(bool trajectory, int target_body, double dt_s);
// `video_path` empty: no video. `trajectory_path` empty: the rows are kept in memory; else they
// are streamed to that CSV (a long run's memory stays flat) and it is moved into place by
// finish_recording (removed if the run fails before).
RecordingState make_recording_state(const RecordingModel& model, const sim::World& world, const std::string& video_path,
                                    const std::string& trajectory_path, long ticks);

// Tick `tick`'s row (its f_contact_N is read from the world here) and, every video_every_ticks,
// a video frame of the world's current state.
void record_step(const RecordingModel& model, RecordingState& state, sim::World& world, const TickRecord& row,
                 const cloud::PointCloud& cloud, long tick);
// Closes the video and trajectory files (moves them into place).
void finish_recording(RecordingState& state);

}  // namespace pcavr::teleop
