// Physics plus arm controller at the work cell's 1 ms step (issue: >= 50x faster than real
// time). The tool follows a moving target, so the controller's IK and computed torque do real
// work every step. Counter "x_realtime" = simulated seconds per wall-clock second.
// /1: steps on which the arm cannot touch anything skip MuJoCo's collision detection (the default,
// contact_free_steps.hpp); /0: the detector on every step, for the ratio in the same run.
#include <benchmark/benchmark.h>

#include "bench/bench_main.hpp"

#include <cmath>

#include "core/files.hpp"
#include "sim/arm_settings.hpp"
#include "sim/contact_free_steps.hpp"
#include "sim/contact_monitor.hpp"

namespace {

using namespace pcavr;
using namespace pcavr::sim;

void BM_PhysicsControllerStep(benchmark::State& state) {
  set_contact_free_steps(state.range(0) != 0);
  World w = World::load(resolve_data_path("scenes/workcell.xml").string());
  const ArmSettings s = load_arm_settings(resolve_data_path("config/arm.yaml").string());
  ArmController c(w, s.controller, arm_joint_limits(w, s));
  ContactMonitor cm(w);
  const Vec3 centre(0.05, -0.42, 0.15);
  for (auto _ : state) {
    const double t = w.time_s();
    c.set_target(centre + Vec3(0.12 * std::cos(0.8 * t), 0.08 * std::sin(0.8 * t), 0.03 * std::sin(1.3 * t)));
    w.begin_step();
    c.update(w);
    w.end_step();
    cm.update(w);
  }
  state.counters["x_realtime"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * w.timestep_s(), benchmark::Counter::kIsRate);
  state.counters["skipped_detection"] =
      static_cast<double>(w.contact_free_steps().steps_without_detection()) / static_cast<double>(state.iterations());
  set_contact_free_steps(true);
}
BENCHMARK(BM_PhysicsControllerStep)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond)->MinTime(2.0);

}  // namespace

PCAVR_BENCHMARK_MAIN()
