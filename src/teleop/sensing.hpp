#pragma once
// Sensing stage: where the constraints' cloud comes from. `scene`: the exact surfaces sampled
// from MuJoCo once. `kinect`: the synthetic Kinect's pipeline, captured once (the papers' static
// cloud) or live at rate_hz; a live frame is processed on its own worker while the loop runs on
// and reaches the constraints latency_frames camera periods after its capture.
#include <memory>
#include <string>
#include <vector>

#include "sim/world.hpp"
#include "teleop/kinect_cloud.hpp"
#include "teleop/scenario.hpp"
#include "teleop/scene_cloud.hpp"

namespace pcavr::teleop {

struct SensingModel {
  long frame_every_ticks = 0;  // live camera: ticks per frame (0: the cloud is captured once)
  int latency_frames = 2;      // camera periods from a frame's capture to its delivery
  Vec3 goal_base_m = Vec3::Zero();  // the operator's target: designates the target cluster
};

struct SensingState {
  std::unique_ptr<KinectCloud> camera;  // kinect source only
  SceneCloud cloud;                     // the master's cloud: the latest frame the link delivered (base frame)
  SceneCloud frame;                     // the newest frame out of the pipeline (slave side), before the link
  long frames = 0;                      // live frames that reached the master after the first
};

SensingModel make_sensing_model(const Scenario& sc, double dt_s, const Vec3& goal_base_m);
// The first cloud, of the world's current state; `unforbidden` bodies are left out of a scene
// cloud (a press task's plate).
SensingState make_sensing_state(const Scenario& sc, const SensingModel& model, sim::World& world,
                                const std::vector<std::string>& unforbidden);

// Camera tick `tick` (after World::begin_step()): the frame captured latency_frames periods ago
// comes out of the pipeline into state.frame and the next capture starts -- first, so that the
// caller's re-index overlaps it. Returns true when a new frame came out.
bool sensing_step(const SensingModel& model, SensingState& state, const sim::World& world, long tick);

}  // namespace pcavr::teleop
