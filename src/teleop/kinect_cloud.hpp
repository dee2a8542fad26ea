#pragma once
// The synthetic Kinect as the loop's cloud source: each capture runs the papers' pipeline
// (sensor::FramePipeline: render, noise, marker registration by eq. 1, pass-through, 5x5x5
// median, hue segmentation, self-filter) and hands the constraint engine the labelled base-frame
// cloud. Of the target-coloured clusters, the one nearest the task's goal is the target (the
// operator designates it); the others are obstacles like any object.
//
// Live frames go through begin() / collect(): begin() snapshots the world's state into a
// worker's own copy of the world and processes it (on its own thread when concurrent, else at
// once); collect() hands over the oldest frame in flight. `workers` frames can be in flight at
// once, each with its own copy of the world and renderer and its own long-lived thread. Every frame's noise stream is drawn
// in begin()'s order and the loop delivers each frame a fixed number of camera periods after its
// capture, so the result does not depend on the threads' timing: concurrent and inline runs give
// identical outputs.
#include <deque>
#include <future>
#include <memory>
#include <vector>

#include "core/rng.hpp"
#include "core/worker_thread.hpp"
#include "sensor/depth_faults.hpp"
#include "teleop/occlusion_memory.hpp"
#include "teleop/scene_cloud.hpp"

namespace pcavr::sensor {
class FramePipeline;
struct FrameResult;
}

namespace pcavr::teleop {

// What an injected fault did to one frame (FrameResult's counts), for the fault records.
struct FrameStats {
  std::size_t points_valid = 0;      // pixels with a depth reading after the faults
  std::size_t pixels_corrupted = 0;  // pixels a depth fault changed
  std::size_t readings_rejected = 0;  // not finite or out of range: made holes
  bool marker_hidden = false;        // registration held from the last good frame
};

class KinectCloud {
 public:
  // The pipeline runs without its per-frame ground-truth checks (the loop uses only the cloud).
  KinectCloud(const sim::World& world, const std::string& settings_yaml, std::uint64_t seed, int workers = 1,
              bool concurrent = true);
  ~KinectCloud();  // waits for the frames in flight
  // Processes the world's current state (kinematics up to date) into `out`, now; the first
  // capture measures the marker and registers the camera for every worker. Returns the frame's
  // warning ("" when none).
  std::string capture(sim::World& world, const Vec3& goal_base_m, SceneCloud& out);
  // Starts a frame of the world's current state (kinematics up to date); at most `workers` in flight.
  // `faults` (optional): what is injected into this frame (depth_faults.hpp).
  void begin(const sim::World& world, const Vec3& goal_base_m, const sensor::FrameFaults* faults = nullptr);
  std::size_t in_flight() const { return in_flight_.size(); }
  // Waits for the oldest frame in flight and moves it into `out`; returns its warning.
  std::string collect(SceneCloud& out, FrameStats* stats = nullptr);
  // collect() for a frame with at least one valid depth reading; a frame without one (a failed
  // sensor, not an observation) is dropped without touching `out` or the occlusion memory, and
  // false returned.
  bool collect_valid(SceneCloud& out, FrameStats* stats = nullptr);
  // Waits for the oldest frame in flight and drops it: it never reaches the loop (nor the
  // occlusion memory).
  void discard(FrameStats* stats = nullptr);

 private:
  struct Frame {
    SceneCloud cloud;
    std::vector<std::uint32_t> pixel;  // of each cloud point
    std::string warning;
    FrameStats stats;
  };
  struct Worker {
    std::unique_ptr<sim::World> snapshot;  // the worker's copy of the world
    std::unique_ptr<sensor::FramePipeline> pipeline;
    // Reused frame after frame: the images it keeps are allocated once (what the loop takes, the
    // cloud, clusters, view and pixels, is moved out).
    std::unique_ptr<sensor::FrameResult> result;
    std::unique_ptr<WorkerThread> thread;  // concurrent: the thread its frames run on
  };
  Frame process(Worker& w, std::uint64_t frame_seed, const Vec3& goal_base_m, const sensor::FrameFaults& faults);

  std::vector<Worker> workers_;
  Rng rng_;  // draws one seed per frame, in capture order
  bool concurrent_;
  std::size_t next_ = 0;                 // worker of the next begin()
  std::deque<std::future<Frame>> in_flight_;
  bool registered_ = false;
  OcclusionMemory memory_;  // what the arm hides, from earlier frames (applied in delivery order)
};

}  // namespace pcavr::teleop
