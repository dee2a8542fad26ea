#include "teleop/fault_camera.hpp"

namespace pcavr::teleop {

namespace {

// The first fault of `kind` active at t (its index), -1 none.
int active_index(const FaultsModel& m, FaultKind kind, double t) {
  for (std::size_t i = 0; i < m.faults.size(); ++i)
    if (m.faults[i].kind == kind && fault_active(m.faults[i], t)) return static_cast<int>(i);
  return -1;
}

// What the faults active at capture time t inject into the frame (all invalid wins over bursts).
sensor::FrameFaults capture_faults(const FaultsModel& m, double t, std::uint64_t seed) {
  sensor::FrameFaults f;
  f.seed = seed;
  int i;
  if ((i = active_index(m, FaultKind::kDepthOutOfRange, t)) >= 0) {
    f.depth = sensor::FrameFaults::Depth::kValue;
    f.fraction = m.faults[i].params.at("fraction");
    f.value_m = static_cast<float>(m.faults[i].params.at("value_m"));
  }
  if ((i = active_index(m, FaultKind::kDepthNan, t)) >= 0) {
    f.depth = sensor::FrameFaults::Depth::kNan;
    f.fraction = m.faults[i].params.at("fraction");
  }
  if (active_index(m, FaultKind::kCameraInvalid, t) >= 0) f.depth = sensor::FrameFaults::Depth::kAllInvalid;
  f.marker_hidden = active_index(m, FaultKind::kMarkerLost, t) >= 0;
  return f;
}

// Credits a delivered or dropped frame's injected effects to the capture-time faults.
void record_capture(const FaultsModel& m, std::vector<FaultRecord>& r, double t_capture, const FrameStats& st) {
  for (std::size_t i = 0; i < m.faults.size(); ++i) {
    if (!fault_active(m.faults[i], t_capture)) continue;
    switch (m.faults[i].kind) {
      case FaultKind::kCameraInvalid:
      case FaultKind::kDepthNan:
      case FaultKind::kDepthOutOfRange:
        r[i].add("frames_corrupted");
        r[i].add("pixels_corrupted", static_cast<double>(st.pixels_corrupted));
        r[i].add("readings_rejected", static_cast<double>(st.readings_rejected));
        break;
      case FaultKind::kMarkerLost:
        if (st.marker_hidden) r[i].add("registrations_held");
        break;
      default: break;
    }
  }
}

void credit(std::vector<FaultRecord>& r, int i, const char* effect) {
  if (i >= 0) r[static_cast<std::size_t>(i)].add(effect);
}

}  // namespace

bool faulted_sensing_step(const SensingModel& model, SensingState& s, const sim::World& world, long tick, double t,
                          std::uint64_t seed, const FaultsModel& m, std::vector<FaultRecord>& r, CameraFaultState& cs) {
  if (model.frame_every_ticks <= 0 || tick == 0 || tick % model.frame_every_ticks != 0) return false;
  bool delivered = false;
  if (s.camera->in_flight() >= static_cast<std::size_t>(model.latency_frames)) {
    const double t_capture = cs.capture_s.front();
    cs.capture_s.pop_front();
    FrameStats st;
    const int drop = active_index(m, FaultKind::kCameraDrop, t), freeze = active_index(m, FaultKind::kCameraFreeze, t);
    if (drop >= 0 || freeze >= 0) {
      s.camera->discard(&st);
      record_capture(m, r, t_capture, st);
      credit(r, drop, "frames_dropped");
      if (drop < 0) {  // frozen: the last frame sent (at first, the start's capture), again
        credit(r, freeze, "frames_frozen");
        s.frame = cs.last ? *cs.last : s.cloud;
        delivered = true;
      }
    } else {
      SceneCloud frame;
      const bool valid = s.camera->collect_valid(frame, &st);
      record_capture(m, r, t_capture, st);
      const int late = active_index(m, FaultKind::kCameraLate, t);
      if (!valid) {
        // Not an observation of the world: the constraints keep the last good cloud.
        for (std::size_t i = 0; i < m.faults.size(); ++i)
          if (m.faults[i].kind == FaultKind::kCameraInvalid && fault_active(m.faults[i], t_capture)) r[i].add("frames_rejected");
      } else if (late >= 0) {
        cs.delayed.push_back(std::move(frame));
        credit(r, late, "frames_delayed");
        if (cs.delayed.size() > static_cast<std::size_t>(m.faults[static_cast<std::size_t>(late)].params.at("delay_frames"))) {
          frame = std::move(cs.delayed.front());
          cs.delayed.pop_front();
          delivered = true;
        }
      } else {
        // The fault is over: held frames are older than this one and are discarded.
        for (std::size_t i = m.faults.size(); i-- > 0 && !cs.delayed.empty();)
          if (m.faults[i].kind == FaultKind::kCameraLate && t >= m.faults[i].start_s) {
            r[i].add("frames_skipped", static_cast<double>(cs.delayed.size()));
            break;
          }
        cs.delayed.clear();
        delivered = true;
      }
      if (delivered) {
        cs.last = frame;
        s.frame = std::move(frame);
      }
    }
  }
  const sensor::FrameFaults f = capture_faults(m, t, seed ^ static_cast<std::uint64_t>(tick));
  s.camera->begin(world, model.goal_base_m, &f);
  cs.capture_s.push_back(t);
  return delivered;
}

}  // namespace pcavr::teleop
