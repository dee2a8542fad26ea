#pragma once
// Camera faults on the live Kinect path: the sensing stage's camera tick with the faults of the
// schedule acting where a real camera fails. At capture (the frame captured during the fault):
// depth all invalid, NaN or out-of-range bursts, the marker hidden. At delivery (the frame due
// during the fault): dropped, frozen (the last delivered cloud delivered again) or late (held
// delay_frames camera periods; when the fault ends the held frames, older than the newest, are
// discarded). A frame without a single valid depth reading is rejected (neither delivered nor
// passed to the occlusion memory): the constraints keep the last good cloud. The first capture (t = 0) is never faulted: the loop
// needs one cloud and one registration to start.
#include <deque>
#include <optional>
#include <vector>

#include "teleop/faults.hpp"
#include "teleop/sensing.hpp"

namespace pcavr::teleop {

struct CameraFaultState {
  std::deque<double> capture_s;    // capture time of each frame in flight (oldest first)
  std::deque<SceneCloud> delayed;  // late frames held, oldest first
  std::optional<SceneCloud> last;  // the last frame sent to the master (a frozen camera sends it again)
};

// sensing_step() with the faults of `model` acting (records in `records`); returns true when a
// frame came out into s.frame, for the link to the master (the constraints re-index on it there).
bool faulted_sensing_step(const SensingModel& sensing, SensingState& s, const sim::World& world, long tick, double t_s,
                          std::uint64_t seed, const FaultsModel& model, std::vector<FaultRecord>& records,
                          CameraFaultState& cs);

}  // namespace pcavr::teleop
