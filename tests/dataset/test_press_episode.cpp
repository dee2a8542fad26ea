// Press episodes (paper 001's contact task): the stored affRLS estimates, forgetting factor and
// forces are those an in-process run of the closed loop (make_loop / step / finish_run, what
// `pcavr run` does) computes on the episode's stored world with its seed and plate, tick by tick,
// and the episode's metrics are that run's; the plate is drawn within its ranges (m, b, k and its
// place on the table, the start S moved with it), into the model file, and the episode replays
// from its states.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "core/files.hpp"
#include "core/json.hpp"
#include "dataset/episode.hpp"
#include "dataset/episode_file.hpp"
#include "dataset/h5.hpp"
#include "dataset/model_dir.hpp"
#include "dataset/replay.hpp"
#include "dataset/spec.hpp"
#include "dataset/world_gen.hpp"
#include "sim/world.hpp"
#include "teleop/loop.hpp"
#include "teleop/outputs.hpp"

namespace pcavr::dataset {
namespace {

namespace fs = std::filesystem;

fs::path tmp(const std::string& name) { return fs::temp_directory_path() / ("pcavr_test_press_" + std::to_string(::getpid()) + "_" + name); }

DatasetSpec press_spec() { return load_dataset_spec("config/dataset/press.yaml", {"episodes=2", "tasks.press.duration_s=3"}); }

TEST(PressEpisode, StoredEstimatesEqualAnInProcessRunOfTheStoredWorldAndSeed) {
  const DatasetSpec spec = press_spec();
  for (int index : {0, 1}) {  // environment II and I
    const fs::path file = tmp("ep") / "demo.hdf5";
    write_episode_file(file, spec, run_episode(spec, index, tmp("work").string()));
    const H5File f = H5File::open_read(file.string());
    const std::string g = "data/" + demo_name(index);
    ASSERT_EQ(f.attr_string(g, "task"), "press");
    // The plate was moved (press.yaml draws its place): the run below uses the stored, moved one.
    EXPECT_NE(f.attr_string(g, "world_draw").find("\"offset_m\""), std::string::npos) << f.attr_string(g, "world_draw");

    // The same world (the stored MJCF and plate), scenario and seed, run as `pcavr run` runs it.
    const EpisodePlan plan = plan_episode(spec, index);
    EXPECT_EQ(static_cast<int>(f.attr_double(g, "seed")), plan.seed);
    const ModelDir dir(tmp("world"), f.attr_string(g, "model_file"), scene_textures_dir());
    teleop::Scenario sc = teleop::load_scenario(resolve_data_path(plan.scenario).string(), plan.overrides);
    sc.scene = dir.xml().string();
    sc.press.plate = {f.attr_double(g, "plate_mass_kg"), f.attr_double(g, "plate_damping_Ns_per_m"),
                      f.attr_double(g, "plate_stiffness_N_per_m")};
    teleop::Loop loop = teleop::make_loop(sc);
    std::vector<double> m_hat, b_hat, k_hat, lambda, f_true, f_rendered, rendering;
    while (!loop.state.done) {
      teleop::step(loop.model, loop.state);
      const auto c = loop.state.task->contact_signals();
      ASSERT_TRUE(c.has_value());
      m_hat.push_back(c->theta_hat.x());
      b_hat.push_back(c->theta_hat.y());
      k_hat.push_back(c->theta_hat.z());
      lambda.push_back(c->lambda);
      f_true.push_back(c->f_true_N);
      f_rendered.push_back(c->f_rendered_N);
      rendering.push_back(c->rendering ? 1 : 0);
    }
    const teleop::RunResult run = teleop::finish_run(loop.model, loop.state, 0.0);

    ASSERT_EQ(f.dims(g + "/states")[0], k_hat.size());  // decimation 1: one row per tick
    EXPECT_EQ(f.read_f64(g + "/obs/press_mass_hat_kg"), m_hat);
    EXPECT_EQ(f.read_f64(g + "/obs/press_damping_hat_Ns_per_m"), b_hat);
    EXPECT_EQ(f.read_f64(g + "/obs/press_stiffness_hat_N_per_m"), k_hat);
    EXPECT_EQ(f.read_f64(g + "/obs/press_forgetting_factor"), lambda);
    EXPECT_EQ(f.read_f64(g + "/obs/press_force_true_N"), f_true);
    EXPECT_EQ(f.read_f64(g + "/obs/press_force_rendered_N"), f_rendered);
    EXPECT_EQ(f.read_f64(g + "/obs/press_rendering"), rendering);
    EXPECT_EQ(f.attr_string(g + "/obs/press_stiffness_hat_N_per_m", "unit"), "N/m");
    EXPECT_EQ(f.attr_string(g + "/obs/press_mass_hat_kg", "unit"), "kg");
    EXPECT_EQ(f.attr_string(g + "/obs/press_force_true_N", "unit"), "N");

    // The contact happened and was identified: the estimator ran, λ within its bounds.
    double rendered_ticks = 0;
    for (double r : rendering) rendered_ticks += r;
    EXPECT_GT(rendered_ticks, 100);
    for (double l : lambda) {
      EXPECT_GE(l, sc.press.affrls.lambda_reset - 1e-12);
      EXPECT_LE(l, sc.press.affrls.lambda_max + 1e-12);
    }

    // The episode's metrics are the run's (the press task's included).
    Json expected = Json::object();
    for (const auto& [key, value] : teleop::metric_values(run.metrics))
      if (key != "missed_deadlines") expected[key] = value;  // wall-clock dependent
    EXPECT_EQ(f.attr_string(g, "metrics"), expected.dump(0));
    EXPECT_EQ(run.metrics.k_true_N_per_m, f.attr_double(g, "plate_stiffness_N_per_m"));
    EXPECT_GT(run.metrics.k_hat_N_per_m, 0.0);
    EXPECT_EQ(run.metrics.k_hat_N_per_m, k_hat[static_cast<std::size_t>(std::find(rendering.rbegin(), rendering.rend(), 1.0).base() - rendering.begin()) - 1]);

    const ReplayReport rep = replay_demo(file.string(), index);
    EXPECT_LE(rep.max_tool_pos_diff_m, 1e-9);
    EXPECT_LE(rep.max_contact_force_diff_N, 1e-6);
    fs::remove_all(tmp("ep"));
  }
}

TEST(PressEpisode, ThePlateIsDrawnWithinItsRangesIntoTheModelFile) {
  const DatasetSpec spec = press_spec();
  const Randomization& r = spec.randomize;
  const WorldDraw nominal = nominal_world(resolve_data_path("scenes/contact_cell.xml").string());
  ASSERT_TRUE(nominal.has_plate);
  EXPECT_TRUE(nominal.obstacles.empty());
  EXPECT_EQ(nominal.plate_stiffness_N_per_m, 300.0);
  int redrawn = 0;
  for (int i = 0; i < 20; ++i) {
    const WorldDraw w = draw_world(r, nominal, 1000 + static_cast<std::uint64_t>(i), 0);
    EXPECT_GE(w.plate_mass_kg, r.plate_mass_kg.min);
    EXPECT_LE(w.plate_mass_kg, r.plate_mass_kg.max);
    EXPECT_GE(w.plate_damping_Ns_per_m, r.plate_damping_Ns_per_m.min);
    EXPECT_LE(w.plate_damping_Ns_per_m, r.plate_damping_Ns_per_m.max);
    EXPECT_GE(w.plate_stiffness_N_per_m, r.plate_stiffness_N_per_m.min);
    EXPECT_LE(w.plate_stiffness_N_per_m, r.plate_stiffness_N_per_m.max);
    const std::string why = infeasibility(r, w);
    // Infeasible exactly when the start S is within 2 cm of the plate's top.
    EXPECT_EQ(!why.empty(), w.start_m.z() < nominal.plate_top_m + 0.02) << why;
    redrawn += why.empty() ? 0 : 1;
    if (why.empty()) {
      const std::string mjcf = world_mjcf(resolve_data_path("scenes/contact_cell.xml").string(), w);
      char k[64];
      std::snprintf(k, sizeof k, "stiffness=\"%.9g\"", w.plate_stiffness_N_per_m);
      EXPECT_NE(mjcf.find(k), std::string::npos);
    }
  }
  EXPECT_GT(redrawn, 0);
  EXPECT_LT(redrawn, 20);
}

// The plate's place: x and y each within plate_offset_m of the scene's, two seeds two places, the
// start S moved with it (its own offset on top), and in the model file the plate body and its
// support where drawn, the plate's top at the scene's height.
TEST(PressEpisode, ThePlateIsPlacedWithinItsRangeAndTheStartMovesWithIt) {
  const DatasetSpec spec = press_spec();
  const Randomization& r = spec.randomize;
  ASSERT_LT(r.plate_offset_m.min, r.plate_offset_m.max);
  const std::string scene = resolve_data_path("scenes/contact_cell.xml").string();
  const WorldDraw nominal = nominal_world(scene);
  EXPECT_EQ(nominal.plate_pos_m, Vec3(0.15, -0.35, 0.065));
  const WorldDraw a = draw_world(r, nominal, 1001, 0), b = draw_world(r, nominal, 1002, 0);
  EXPECT_NE(a.plate_pos_m.x(), b.plate_pos_m.x());
  EXPECT_NE(a.plate_pos_m.y(), b.plate_pos_m.y());
  for (std::uint64_t seed = 1000; seed < 1040; ++seed) {
    const WorldDraw w = draw_world(r, nominal, seed, 0);
    for (int axis = 0; axis < 2; ++axis) {
      EXPECT_GE(w.plate_offset_m[axis], r.plate_offset_m.min);
      EXPECT_LE(w.plate_offset_m[axis], r.plate_offset_m.max);
      EXPECT_DOUBLE_EQ(w.plate_pos_m[axis], nominal.plate_pos_m[axis] + w.plate_offset_m[axis]);
      const double start_offset = w.start_m[axis] - nominal.start_m[axis] - w.plate_offset_m[axis];
      EXPECT_GE(start_offset, r.start_offset_m.min - 1e-12);
      EXPECT_LE(start_offset, r.start_offset_m.max + 1e-12);
    }
    EXPECT_EQ(w.plate_offset_m.z(), 0.0);
    EXPECT_EQ(w.plate_top_m, nominal.plate_top_m);
  }
  // Into the model: plate and support where drawn, S with them.
  const GeneratedWorld g = generate_world(spec, scene, 1003, tmp("place").string());
  const ModelDir dir(tmp("placed"), g.mjcf, scene_textures_dir());
  sim::World world = sim::World::load(dir.xml().string());
  world.reset("home");
  mj_forward(world.model(), world.data());
  const mjData* d = world.data();
  const int plate = world.body_id("plate"), support = world.body_id("plate_support");
  ASSERT_GE(plate, 0);
  ASSERT_GE(support, 0);
  for (int axis = 0; axis < 2; ++axis) {
    EXPECT_NEAR(d->xpos[3 * plate + axis], g.draw.plate_pos_m[axis], 1e-9);
    EXPECT_NEAR(d->xpos[3 * support + axis], g.draw.plate_pos_m[axis], 1e-9);  // under the plate
    EXPECT_NEAR(d->site_xpos[3 * mj_name2id(world.model(), mjOBJ_SITE, "S") + axis], g.draw.start_m[axis], 1e-9);
  }
  EXPECT_NEAR(d->xpos[3 * plate + 2], 0.065, 1e-9);
}

// Without plate_offset_m (or with {0, 0}) nothing is drawn for the place and the press worlds
// are those of before: the scene's plate text, the same m, b, k, and no offset in the draw.
TEST(PressEpisode, AZeroPlateOffsetLeavesThePressWorldsAsTheyWere) {
  const DatasetSpec moved = press_spec();
  const DatasetSpec fixed = load_dataset_spec("config/dataset/press.yaml", {"randomize.plate_offset_m.min=0", "randomize.plate_offset_m.max=0"});
  const std::string scene = resolve_data_path("scenes/contact_cell.xml").string();
  const WorldDraw nominal = nominal_world(scene);
  for (std::uint64_t seed = 1000; seed < 1010; ++seed) {
    const WorldDraw w = draw_world(fixed.randomize, nominal, seed, 0), m = draw_world(moved.randomize, nominal, seed, 0);
    EXPECT_EQ(w.plate_offset_m, Vec3::Zero());
    EXPECT_EQ(w.plate_pos_m, nominal.plate_pos_m);
    EXPECT_EQ(w.plate_stiffness_N_per_m, m.plate_stiffness_N_per_m);  // the place is drawn after m, b, k
    EXPECT_EQ(w.plate_mass_kg, m.plate_mass_kg);
    EXPECT_TRUE((w.start_m - (m.start_m - m.plate_offset_m)).isZero(1e-15));  // S moved only with the plate
    EXPECT_EQ(draw_json(w).dump().find("offset_m"), std::string::npos);
    EXPECT_NE(draw_json(m).dump().find("offset_m"), std::string::npos);
    const std::string mjcf = world_mjcf(scene, w);
    EXPECT_NE(mjcf.find("<body name=\"plate\" pos=\"0.15 -0.35 0.065\">"), std::string::npos);
    EXPECT_NE(mjcf.find("<body name=\"plate_support\" pos=\"0.15 -0.35 -0.0\">"), std::string::npos);
  }
}

}  // namespace
}  // namespace pcavr::dataset
