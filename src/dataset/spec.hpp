#pragma once
// A dataset spec (config/dataset/*.yaml): the base scenario, the tasks (reach targets, free tour),
// environments (named scenario overrides: I, II, PFF), operators (simulated profiles, or a
// directory of recorded HIP CSVs to replay), the domain randomisation, the control-rate
// decimation, the episode count and the seed. Episode i depends only on the spec and i
// (plan_episode): its task, environment, operator and seed never depend on run order or shard.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/math.hpp"

namespace pcavr::dataset {

// A closed interval [min, max] a drawn value lies in (min > max is an error naming the key).
struct Interval {
  double min = 0, max = 0;
  template <class V>
  void visit(V& v) {
    v("min", min, "lower bound");
    v("max", max, "upper bound");
  }
};

struct ReachTasks {
  std::vector<std::string> targets{"target_T1", "target_T2", "target_T3"};
  double duration_s = 10.0;
  template <class V>
  void visit(V& v) {
    v("targets", targets, "target bodies");
    v("duration_s", duration_s, "duration limit of an episode (s)", config::Range{0.01, 3600.0});
  }
};

struct FreeTasks {  // paper 000 Task I: a seeded random tour, scripted
  double duration_s = 10.0;
  int waypoints = 8;
  double speed_m_per_s = 0.08;
  Vec3 box_min_m{-0.40, -0.66, -0.04};
  Vec3 box_max_m{0.32, -0.28, 0.06};
  template <class V>
  void visit(V& v) {
    using config::Range;
    v("duration_s", duration_s, "fixed episode time (s)", Range{0.01, 3600.0});
    v("waypoints", waypoints, "random tour points", Range{1, 1000});
    v("speed_m_per_s", speed_m_per_s, "tour speed (m/s)", Range{1e-3, 2.0});
    v("box_min_m", box_min_m, "tour box corner (m, base frame)");
    v("box_max_m", box_max_m, "tour box corner (m, base frame)");
  }
};

struct PressTasks {  // paper 001: press the MDS plate of the contact cell, its contact identified by affRLS
  std::string scenario = "config/scenarios/paper001_press_env2.yaml";  // the press episodes' base scenario
  double duration_s = 8.0;
  template <class V>
  void visit(V& v) {
    v("scenario", scenario, "base scenario of the press episodes (a press task on a scene with the plate)");
    v("duration_s", duration_s, "fixed episode time (s)", config::Range{0.01, 3600.0});
  }
};

struct DatasetTasks {
  std::optional<ReachTasks> reach;
  std::optional<FreeTasks> free;
  std::optional<PressTasks> press;
  template <class V>
  void visit(V& v) {
    v("reach", reach, "reach a target from S");
    v("free", free, "free tour for a fixed time");
    v("press", press, "press the contact cell's plate (paper 001)");
  }
};

struct DatasetOperators {
  std::vector<std::string> profiles{"experienced", "novice"};  // simulated operators, in turn
  std::string replay_dir;  // non-empty: replay the HIP CSVs (t, x, y, z) of this directory instead
  template <class V>
  void visit(V& v) {
    v("profiles", profiles, "simulated operator profiles, used in turn");
    v("replay_dir", replay_dir, "directory of recorded HIP CSVs (t, x, y, z; base frame) to replay");
  }
};

struct DatasetEnvironment {
  std::string name;
  config::Assignments overrides;
};

// Domain randomisation of the work cell (world_gen.hpp). Offsets are uniform in [min, max].
struct Randomization {
  bool enabled = true;
  int max_redraws = 100;                        // per episode; an infeasible world is redrawn
  Interval obstacle_count{2, 3};                // of red, green, blue (hue classes kept)
  Interval obstacle_offset_m{-0.03, 0.03};      // x and y, each
  Interval obstacle_yaw_rad{-0.5, 0.5};
  Interval obstacle_size_scale{0.8, 1.2};
  double shape_change_probability = 0.3;        // an obstacle becomes a cylinder (box) of its box's (cylinder's) size
  double sphere_probability = 0.0;              // then an obstacle becomes the sphere of its footprint (0: never, no draw)
  double capsule_probability = 0.0;             // then a non-sphere becomes a standing capsule of its footprint and height (0: never, no draw)
  Interval table_texture_contrast{0.0, 0.1};    // value difference of the table's checker squares (0: plain)
  Interval hue_jitter_deg{-8, 8};               // around the class hue (0, 120, 240 deg)
  Interval saturation{0.75, 1.0};
  Interval value{0.7, 1.0};
  Interval target_offset_m{-0.03, 0.03};        // x and y, each
  Interval table_saturation{0.0, 0.3};          // low: the table stays out of the hue classes
  Interval table_value{0.35, 0.75};
  Interval table_hue_deg{0, 360};
  Interval light_offset_m{-0.3, 0.3};           // ceiling light x and y
  Interval light_diffuse{0.45, 0.9};
  Interval camera_offset_m{-0.02, 0.02};        // camera mount x, y, z
  Interval camera_rot_rad{-0.02, 0.02};         // camera tilt and pan (about its own x and y axes)
  Interval start_offset_m{-0.03, 0.03};         // start site S x, y, z (the arm's start posture)
  Interval kinect_noise_scale{0.8, 1.25};       // scales the Kinect's depth noise
  Interval plate_mass_kg{0.5, 2.0};             // press scenes: the plate's m, b, k (paper 001 eq. 14)
  Interval plate_damping_Ns_per_m{5.0, 20.0};
  Interval plate_stiffness_N_per_m{150.0, 600.0};
  Interval plate_offset_m{0.0, 0.0};            // press scenes: plate (with S) x and y, each ({0, 0}: not moved, no draw)
  double min_gap_m = 0.03;                      // between obstacle footprints, and target to obstacle
  double max_reach_m = 0.72;                    // horizontal distance of a target from the base
  template <class V>
  void visit(V& v) {
    using config::Range;
    v("enabled", enabled, "randomise the world of each episode");
    v("max_redraws", max_redraws, "redraws of an infeasible world before the episode fails", Range{0, 100000});
    v("obstacle_count", obstacle_count, "obstacles kept of red, green, blue");
    v("obstacle_offset_m", obstacle_offset_m, "obstacle x/y offset (m)");
    v("obstacle_yaw_rad", obstacle_yaw_rad, "obstacle yaw (rad)");
    v("obstacle_size_scale", obstacle_size_scale, "obstacle size factor");
    v("shape_change_probability", shape_change_probability, "probability that an obstacle swaps box and cylinder", Range{0.0, 1.0});
    v("sphere_probability", sphere_probability, "probability that an obstacle becomes a sphere (after the swap)", Range{0.0, 1.0});
    v("capsule_probability", capsule_probability, "probability that an obstacle (not a sphere) becomes a standing capsule", Range{0.0, 1.0});
    v("table_texture_contrast", table_texture_contrast, "value difference of the table's checker squares");
    v("hue_jitter_deg", hue_jitter_deg, "obstacle hue offset from its class (deg)");
    v("saturation", saturation, "obstacle colour saturation");
    v("value", value, "obstacle colour value");
    v("target_offset_m", target_offset_m, "target x/y offset (m)");
    v("table_saturation", table_saturation, "table colour saturation");
    v("table_value", table_value, "table colour value");
    v("table_hue_deg", table_hue_deg, "table colour hue (deg)");
    v("light_offset_m", light_offset_m, "ceiling light x/y offset (m)");
    v("light_diffuse", light_diffuse, "ceiling light diffuse intensity");
    v("camera_offset_m", camera_offset_m, "camera mount x/y/z offset (m)");
    v("camera_rot_rad", camera_rot_rad, "camera tilt and pan about its own x and y axes (rad)");
    v("start_offset_m", start_offset_m, "start site x/y/z offset (m)");
    v("kinect_noise_scale", kinect_noise_scale, "Kinect depth noise factor");
    v("plate_mass_kg", plate_mass_kg, "press plate mass (kg)");
    v("plate_damping_Ns_per_m", plate_damping_Ns_per_m, "press plate damping (N s/m)");
    v("plate_stiffness_N_per_m", plate_stiffness_N_per_m, "press plate stiffness (N/m)");
    v("plate_offset_m", plate_offset_m, "press plate x/y offset on the table, the start site with it (m)");
    v("min_gap_m", min_gap_m, "clearance between objects (m)", Range{0.0, 1.0});
    v("max_reach_m", max_reach_m, "largest horizontal target distance from the base (m)", Range{0.1, 2.0});
  }
};

struct CameraRecordSettings {
  bool enabled = false;        // record the synthetic Kinect at rate_hz
  double rate_hz = 30.0;
  bool cloud = true;           // also the filtered, registered, labelled cloud of each frame
  bool true_labels = true;     // true body per pixel and per-frame marker registration (slower)
  std::string config = "config/sensor/kinect_v1.yaml";  // pipeline settings (noise scaled per episode)
  bool preview_mp4 = false;    // DIR/previews/demo_<i>.mp4 of the RGB frames (OpenCV)
  bool tum = false;            // DIR/tum/demo_<i>/: the frames also in the TUM RGB-D layout (--layout tum)
  int gzip = 1;                // compression level of the images (0: none; 4 gave 3 % smaller files for 7 ms a frame)
  // The cloud's float32 points hold the sensor's noise: gzip shrinks them only 1.45x, at about
  // 30 MB/s (some 35 ms of a 30 Hz frame's 33), so by default they are stored uncompressed.
  int cloud_gzip = 0;
  // The codec of those levels: gzip, or LZF (h5py reads it; about 4x faster than gzip 1 on the
  // images, 1.4x their size: 8 ms of a ~50 ms frame, files 7 % larger with the cloud).
  std::string compression = "gzip";
  template <class V>
  void visit(V& v) {
    using config::Range;
    v("enabled", enabled, "record camera-rate observations");
    v("rate_hz", rate_hz, "camera frame rate (Hz)", Range{0.1, 1000.0});
    v("cloud", cloud, "record each frame's cloud (points, labels, pixels)");
    v("true_labels", true_labels, "record the true body per pixel and re-register the camera every frame");
    v("config", config, "Kinect pipeline settings");
    v("preview_mp4", preview_mp4, "write an MP4 preview of each episode's RGB frames");
    v("tum", tum, "also write each episode's frames in the TUM RGB-D layout of pcavr capture");
    v("gzip", gzip, "gzip level of the camera datasets", Range{0, 9});
    v("cloud_gzip", cloud_gzip, "gzip level of the cloud's float32 points (0: none)", Range{0, 9});
    v("compression", compression, "codec of the camera datasets: gzip (at gzip, cloud_gzip), or lzf (h5py's filter; where those levels are > 0)",
      config::Choices{{"gzip", "lzf"}});
  }
};

struct RecordSettings {
  int decimation = 10;  // control-rate rows every this many 1 ms ticks
  CameraRecordSettings camera;
  template <class V>
  void visit(V& v) {
    v("decimation", decimation, "physics ticks per control-rate row", config::Range{1, 1000});
    v("camera", camera, "camera-rate observations");
  }
};

struct DatasetSpec {
  std::string file;   // for messages
  std::string text;   // the spec as run (YAML after --set), kept as DIR/dataset.yaml
  std::string name = "dataset";
  std::uint64_t seed = 1;
  int episodes = 10;
  std::string scenario = "config/scenarios/paper000_T2_env2.yaml";
  config::Assignments set;
  DatasetTasks tasks{ReachTasks{}, std::nullopt, std::nullopt};
  std::vector<DatasetEnvironment> environments;
  DatasetOperators operators;
  Randomization randomize;
  RecordSettings record;

  template <class V>
  void visit(V& v) {
    v("name", name, "dataset name");
    v("seed", seed, "dataset seed: every episode's draws derive from it and the episode index");
    v("episodes", episodes, "number of episodes", config::Range{1, 10000000});
    v("scenario", scenario, "base scenario every episode starts from");
    v("set", set, "scenario overrides applied to every episode");
    v("tasks", tasks, "tasks (reach and/or free)", config::Fresh{});
    v("environments", environments, "environment name to scenario overrides",
      config::Keyed{&DatasetEnvironment::name, &DatasetEnvironment::overrides});
    v("operators", operators, "operators");
    v("randomize", randomize, "domain randomisation");
    v("record", record, "what to record and at which rate");
  }
};

// Loads a spec with --set overrides. Unknown keys, wrong types, ranges with min > max, an empty
// task or environment list and a missing replay directory are InputErrors naming file and key.
DatasetSpec load_dataset_spec(const std::string& path, const std::vector<std::string>& overrides = {});
DatasetSpec parse_dataset_spec(const std::string& text, const std::string& name);

// What episode i is: its task, target, environment, operator and the scenario overrides.
struct EpisodePlan {
  int index = 0;
  std::string task;         // reach | free | press
  std::string scenario;     // the base scenario (the spec's, or the press tasks')
  std::string target;       // target body ("" for free)
  std::string environment;  // environment name
  std::string profile;      // simulated profile, "scripted" or "replay"
  std::string replay_file;  // replayed HIP CSV
  int seed = 0;             // scenario seed
  std::uint64_t world_seed = 0;
  std::vector<std::string> overrides;  // applied to the base scenario, in order
};

EpisodePlan plan_episode(const DatasetSpec& spec, int index);

// Stable short hash of the spec text (the dataset's identity in DIR/dataset.yaml and each file).
std::string spec_hash(const DatasetSpec& spec);

}  // namespace pcavr::dataset
