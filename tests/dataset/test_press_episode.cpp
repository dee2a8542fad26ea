// Press episodes (paper 001's contact task): the stored affRLS estimates, forgetting factor and
// forces are those an in-process run of the closed loop (make_loop / step / finish_run, what
// `pcavr run` does) computes on the episode's stored world with its seed and plate, tick by tick,
// and the episode's metrics are that run's; the plate is drawn within its ranges, into the model
// file, and the episode replays from its states.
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

}  // namespace
}  // namespace pcavr::dataset
