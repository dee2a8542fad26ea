// The closed loop end to end (issue: >= 20x real time without camera updates). One iteration
// is a whole 5 s scenario run (simulated operator, LAFF guidance, regional constraints, arm,
// physics), set-up included. Counter x_realtime = simulated seconds per wall-clock second.
#include <benchmark/benchmark.h>

#include "bench/bench_main.hpp"

#include <string>
#include <vector>

#include "core/files.hpp"
#include "sim/collision_prefilter.hpp"
#include "teleop/loop.hpp"

namespace {

using namespace pcavr;

void BM_ClosedLoop(benchmark::State& state, const char* scenario, bool live_camera, bool concurrent = true) {
  std::vector<std::string> set{"duration_s=5", "stop_when_done=false"};
  if (live_camera) set.insert(set.end(), {"cloud.source=kinect", "cloud.static_cloud=false", "cloud.rate_hz=30"});
  if (!concurrent) set.push_back("cloud.concurrent=false");
  const teleop::Scenario sc = teleop::load_scenario(resolve_data_path(scenario).string(), set);
  double simulated = 0;
  for (auto _ : state) {
    teleop::RunOptions opt;
    opt.record = false;
    const teleop::RunResult r = teleop::run_scenario(sc, opt);
    simulated += r.metrics.duration_s;
    benchmark::DoNotOptimize(r.metrics.path_length_m);
  }
  state.counters["x_realtime"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
// Each run is one repetition; the median of 3 is reported (x_realtime_median).
BENCHMARK_CAPTURE(BM_ClosedLoop, T2_env2_laff_scene_cloud, "config/scenarios/paper000_T2_env2.yaml", false)
    ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->UseRealTime();
BENCHMARK_CAPTURE(BM_ClosedLoop, T2_env1_scene_cloud, "config/scenarios/paper000_T2_env1.yaml", false)
    ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->UseRealTime();
// With the synthetic Kinect at 30 Hz: render, noise, filters, segmentation, self-filter and a new
// index for every frame (issue: >= 1x real time); frames on the camera's thread, and inline.
BENCHMARK_CAPTURE(BM_ClosedLoop, T2_env2_laff_kinect_30Hz, "config/scenarios/paper000_T2_env2.yaml", true)
    ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->UseRealTime();
BENCHMARK_CAPTURE(BM_ClosedLoop, T2_env2_laff_kinect_30Hz_inline, "config/scenarios/paper000_T2_env2.yaml", true, false)
    ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->UseRealTime();

// The set-up of a run alone (world, rig, the camera's workers and their renderers, the first
// frame, the operator's plan): the part of BM_ClosedLoop that does not scale with the run.
void BM_LoopSetup(benchmark::State& state, const char* scenario, bool live_camera) {
  std::vector<std::string> set{"duration_s=5", "stop_when_done=false"};
  if (live_camera) set.insert(set.end(), {"cloud.source=kinect", "cloud.static_cloud=false", "cloud.rate_hz=30"});
  const teleop::Scenario sc = teleop::load_scenario(resolve_data_path(scenario).string(), set);
  for (auto _ : state) {
    teleop::RunOptions opt;
    opt.record = false;
    teleop::Loop loop = teleop::make_loop(sc, opt);
    benchmark::DoNotOptimize(loop.state.tick);
  }
}
BENCHMARK_CAPTURE(BM_LoopSetup, T2_env2_laff_kinect_30Hz, "config/scenarios/paper000_T2_env2.yaml", true)
    ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->UseRealTime();
BENCHMARK_CAPTURE(BM_LoopSetup, T2_env2_laff_scene_cloud, "config/scenarios/paper000_T2_env2.yaml", false)
    ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->UseRealTime();

// Issue 14, point 4: the ticks alone (set-up outside the timing), 20 s simulated without
// stopping at the target. `baseline` puts back what the loop did before issue 14's changes to
// the tick (MuJoCo's own narrow phase for every pair, the wrist sensor's pass every step), in the
// same binary and run; the trajectories are the same either way.
void BM_LoopTicks(benchmark::State& state, const char* scenario, bool baseline) {
  const teleop::Scenario sc =
      teleop::load_scenario(resolve_data_path(scenario).string(), {"duration_s=20", "stop_when_done=false"});
  double simulated = 0;
  for (auto _ : state) {
    state.PauseTiming();
    teleop::RunOptions opt;
    opt.record = false;
    teleop::Loop loop = teleop::make_loop(sc, opt);
    sim::set_collision_prefilter(!baseline);
    if (baseline) loop.state.slave.rig->world().set_sensors(true);
    state.ResumeTiming();
    while (!loop.state.done) teleop::step(loop.model, loop.state);
    state.PauseTiming();
    simulated += static_cast<double>(loop.state.tick) * loop.model.dt_s;
    sim::set_collision_prefilter(true);
    state.ResumeTiming();
  }
  state.counters["x_realtime"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_LoopTicks, T2_env2_laff_scene_cloud, "config/scenarios/paper000_T2_env2.yaml", false)
    ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5);
BENCHMARK_CAPTURE(BM_LoopTicks, T2_env2_laff_scene_cloud_baseline, "config/scenarios/paper000_T2_env2.yaml", true)
    ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5);
BENCHMARK_CAPTURE(BM_LoopTicks, T2_env1_scene_cloud, "config/scenarios/paper000_T2_env1.yaml", false)
    ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5);
BENCHMARK_CAPTURE(BM_LoopTicks, T2_env1_scene_cloud_baseline, "config/scenarios/paper000_T2_env1.yaml", true)
    ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5);

}  // namespace

PCAVR_BENCHMARK_MAIN()
