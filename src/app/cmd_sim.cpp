// pcavr sim: step the work cell, optionally with the tool tracking a scripted path.
#include <cstdio>
#include <memory>

#include "app/args.hpp"
#include "app/command.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "core/tool_path.hpp"
#include "sim/rig.hpp"

namespace pcavr::app {
namespace {

int run_sim(const std::vector<std::string>& argv) {
  const Args args(argv, {{"duration", true}, {"path", true}, {"arm", true}});
  if (args.positional().size() != 1) throw InputError("expected one scene file (see pcavr sim --help)");
  const double duration = args.number("duration", 5.0);
  if (!(duration > 0 && duration <= 86400)) throw InputError("--duration: expected seconds in (0, 86400]");

  const std::string scene = resolve_data_path(args.positional()[0]).string();
  const std::string arm_yaml = resolve_data_path(args.value("arm", "config/arm.yaml")).string();
  std::unique_ptr<ToolPath> path;
  if (args.has("path")) path = std::make_unique<ToolPath>(load_tool_path_csv(resolve_data_path(args.value("path")).string()));

  sim::Rig rig(scene, arm_yaml);
  const sim::TrackingStats st = sim::run_tracking(rig, path.get(), duration);
  const sim::World& world = rig.world();

  std::printf("scene          %s\n", scene.c_str());
  std::printf("steps          %ld (%.3f s simulated, timestep %.4f s)\n", st.steps, st.sim_s, world.timestep_s());
  std::printf("speed          %.1f simulated s per wall s\n", st.wall_s > 0 ? st.sim_s / st.wall_s : 0.0);
  if (path) {
    std::printf("tracking       rms %.2f mm, max %.2f mm, final %.2f mm (tool centre vs path)\n",
                1e3 * st.rms_error_m, 1e3 * st.max_error_m, 1e3 * st.final_error_m);
  }
  std::printf("joint limits   peak speed %.0f%% of limit, position limit excess %.4f rad\n",
              100 * st.max_velocity_ratio, st.max_limit_excess_rad);
  const auto& events = rig.contacts().events();
  std::printf("collisions     %zu event%s\n", events.size(), events.size() == 1 ? "" : "s");
  for (const auto& e : events) {
    std::string arms;
    for (const auto& a : e.arm_bodies) arms += (arms.empty() ? "" : ",") + a;
    std::printf("  %-14s t %.3f-%.3f s (%.3f s), peak penetration %.2f mm, peak normal force %.1f N, by %s\n",
                e.env_body.c_str(), e.start_s, e.end_s, e.duration_s(), 1e3 * e.peak_penetration_m,
                e.peak_normal_force_N, arms.c_str());
  }
  return 0;
}

PCAVR_COMMAND("sim", "step a scene with the arm holding its pose or tracking a scripted tool path",
              "usage: pcavr sim SCENE.xml [--duration SECONDS] [--path PATH.csv] [--arm ARM.yaml]\n\n"
              "Steps the MuJoCo scene and prints the number of steps, simulated seconds per wall\n"
              "second, tool tracking error and every collision event between the arm and the\n"
              "environment (bodies, duration, peak penetration, peak normal force).\n\n"
              "  --duration S   simulated seconds to run (default 5)\n"
              "  --path FILE    tool path: rows 't, x, y, z' (s, m, robot base frame), linearly\n"
              "                 interpolated; without it the arm holds its start pose\n"
              "  --arm FILE     arm settings (default config/arm.yaml: the real LWA 4D limits;\n"
              "                 config/arm_fast.yaml is a faster preset)",
              run_sim);

}  // namespace
}  // namespace pcavr::app
