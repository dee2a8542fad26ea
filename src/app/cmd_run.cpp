// pcavr run: one scenario through the closed loop, with its outputs.
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "app/args.hpp"
#include "app/command.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "teleop/outputs.hpp"
#include "teleop/scenario.hpp"

namespace pcavr::app {
namespace {

int run_run(const std::vector<std::string>& argv) {
  const Args args(argv, {{"out", true}, {"set", true, true}, {"realtime", false}, {"no-plots", false}, {"video", true}});
  if (args.positional().size() != 1) throw InputError("expected one scenario file (see pcavr run --help)");
  if (!args.has("out")) throw InputError("--out DIR is required");
  const std::string file = resolve_data_path(args.positional()[0]).string();
  const teleop::Scenario sc = teleop::load_scenario(file, args.values("set"));
  const std::filesystem::path out = args.value("out");
  make_output_dir(out);

  teleop::RunOptions opt;
  opt.realtime = args.flag("realtime");
  opt.video_path = args.value("video");
  if (!opt.video_path.empty() && std::filesystem::path(opt.video_path).extension() != ".mp4")
    throw InputError("--video " + opt.video_path + ": expected a .mp4 file name");
  if (::isatty(STDERR_FILENO)) {
    opt.progress = [](double t, double total) { std::fprintf(stderr, "\r  t = %6.2f / %.0f s", t, total); };
  }
  const teleop::RunResult r = teleop::run_scenario(sc, opt);
  if (opt.progress) std::fprintf(stderr, "\r%40s\r", "");
  const auto plots = teleop::write_run_outputs(out, sc, r, !args.flag("no-plots"));

  std::printf("%s\n", teleop::summary_paragraph(sc, r).c_str());
  if (opt.realtime) std::printf("Real-time pacing: %ld missed haptic deadlines.\n", r.metrics.missed_deadlines);
  std::printf("Wrote %s/metrics.json, %s/trajectory.csv", out.c_str(), out.c_str());
  for (const auto& p : plots) std::printf(", %s", p.c_str());
  if (!opt.video_path.empty()) std::printf(", %s", opt.video_path.c_str());
  std::printf("\n");
  return 0;
}

PCAVR_COMMAND("run", "run a scenario through the closed loop and write metrics, trajectory and plots",
              "usage: pcavr run SCENARIO.yaml --out DIR [--set key.path=value ...] [--realtime] [--no-plots]\n"
              "                 [--video FILE.mp4]\n\n"
              "Runs the scenario (config/scenarios/*.yaml) in simulated time: operator -> haptic device ->\n"
              "master-slave mapping -> constraint engine -> arm controller -> MuJoCo, at 1 kHz.\n"
              "Writes DIR/metrics.json (reached, time_to_target_s, collisions, max_penetration_m,\n"
              "max_force_N, path_length_m, guidance_jitter_N, missed_deadlines, seed, versions),\n"
              "DIR/trajectory.csv (1 kHz: t, HIP, proxy, slave tool centre, regional, attractive,\n"
              "repulsive and total device force, contact force, in_contact, collision; base frame,\n"
              "metres, newtons), DIR/routes.png and DIR/forces.png, and prints a summary.\n\n"
              "  --set k=v     override any scenario key (repeatable), e.g. --set environment=I\n"
              "  --realtime    pace the loop to the wall clock and count missed 1 ms deadlines\n"
              "  --no-plots    skip the PNG plots\n"
              "  --video F.mp4 render the run headless from the scene camera (30 fps) with the cloud,\n"
              "                proxy (blue), HIP (orange) and device force (red arrow) overlaid",
              run_run);

}  // namespace
}  // namespace pcavr::app
