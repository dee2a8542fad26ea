#include "teleop/sensing.hpp"

#include <cmath>
#include <cstdio>

#include "core/files.hpp"

namespace pcavr::teleop {

SensingModel make_sensing_model(const Scenario& sc, double dt_s, const Vec3& goal_base_m) {
  SensingModel m;
  const bool live = sc.cloud.source == CloudSource::kKinect && !sc.cloud.static_cloud;
  m.frame_every_ticks = live ? std::max(1L, std::lround(1.0 / (sc.cloud.rate_hz * dt_s))) : 0;
  m.latency_frames = sc.cloud.latency_frames;
  m.goal_base_m = goal_base_m;
  return m;
}

SensingState make_sensing_state(const Scenario& sc, const SensingModel& model, sim::World& world,
                                const std::vector<std::string>& unforbidden) {
  SensingState s;
  switch (sc.cloud.source) {
    case CloudSource::kScene:
      s.cloud = sample_scene_cloud(world, sc.cloud.scene, sc.task.target.body, unforbidden);
      break;
    case CloudSource::kKinect: {
      s.camera = std::make_unique<KinectCloud>(world, resolve_data_path(sc.cloud.kinect_config).string(),
                                               static_cast<std::uint64_t>(sc.seed), sc.cloud.latency_frames, sc.cloud.concurrent);
      mj_forward(world.model(), world.data());  // kinematics of the start state for the render
      const std::string warning = s.camera->capture(world, model.goal_base_m, s.cloud);
      if (!warning.empty()) std::fprintf(stderr, "pcavr: camera: %s\n", warning.c_str());
      break;
    }
  }
  return s;
}

bool sensing_step(const SensingModel& model, SensingState& s, const sim::World& world, long tick) {
  if (model.frame_every_ticks <= 0 || tick == 0 || tick % model.frame_every_ticks != 0) return false;
  const bool arrived = s.camera->in_flight() >= static_cast<std::size_t>(model.latency_frames);
  if (arrived) s.camera->collect(s.frame);
  s.camera->begin(world, model.goal_base_m);
  return arrived;
}

}  // namespace pcavr::teleop
