// pcavr run: one scenario through the closed loop, with its outputs.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <optional>

#include "app/args.hpp"
#include "app/command.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/files.hpp"
#include "teleop/outputs.hpp"
#include "teleop/scenario.hpp"
#include "teleop/udp_endpoint.hpp"
#include "teleop/udp_slave.hpp"

namespace pcavr::app {
namespace {

int run_run(const std::vector<std::string>& argv) {
  const Args args(argv, {{"out", true},
                         {"set", true, true},
                         {"realtime", false},
                         {"no-plots", false},
                         {"video", true},
                         {"master", true},
                         {"master-timeout", true}});
  if (args.positional().size() != 1) throw InputError("expected one scenario file (see pcavr run --help)");
  if (!args.has("out")) throw InputError("--out DIR is required");
  const std::string file = resolve_data_path(args.positional()[0]).string();
  const teleop::Scenario sc = teleop::load_scenario(file, args.values("set"));
  const std::filesystem::path out = args.value("out");
  // A UDP master: the address is checked before anything is written or loaded further.
  std::optional<teleop::UdpAddress> master;
  teleop::UdpSlaveOptions udp;
  if (args.has("master")) master = teleop::parse_udp_url(args.value("master"));
  udp.master_timeout_s = args.number("master-timeout", udp.master_timeout_s);
  if (!(udp.master_timeout_s > 0) || udp.master_timeout_s > 3600)
    throw InputError("--master-timeout: expected seconds in (0, 3600], got " + args.value("master-timeout"));
  if (args.has("master-timeout") && !master) throw InputError("--master-timeout needs --master udp://HOST:PORT");
  make_output_dir(out);

  teleop::RunOptions opt;
  install_interrupt_handlers();
  opt.interruptible = true;
  opt.realtime = args.flag("realtime");
  opt.video_path = args.value("video");
  opt.trajectory_path = (out / "trajectory.csv").string();  // streamed: a long run's memory stays flat
  if (!opt.video_path.empty() && std::filesystem::path(opt.video_path).extension() != ".mp4")
    throw InputError("--video " + opt.video_path + ": expected a .mp4 file name");
  if (::isatty(STDERR_FILENO)) {
    opt.progress = [](double t, double total) { std::fprintf(stderr, "\r  t = %6.2f / %.0f s", t, total); };
  }
  teleop::RunResult r;
  if (master) {
    opt.realtime = true;  // the master lives in wall-clock time
    udp.bind = teleop::to_string(*master);
    teleop::UdpEndpoint endpoint(*master);
    std::fprintf(stderr, "pcavr: slave listening on udp://%s, waiting up to %g s for the master\n", udp.bind.c_str(),
                 udp.master_timeout_s);
    r = teleop::run_slave_udp(sc, endpoint, opt, udp);
  } else {
    r = teleop::run_scenario(sc, opt);
  }
  if (opt.progress) std::fprintf(stderr, "\r%40s\r", "");
  const auto plots = teleop::write_run_outputs(out, sc, r, !args.flag("no-plots"));

  std::printf("%s\n", teleop::summary_paragraph(sc, r).c_str());
  if (opt.realtime) std::printf("Real-time pacing: %ld missed haptic deadlines.\n", r.metrics.missed_deadlines);
  if (r.udp) {
    const teleop::UdpStats& d = r.udp->datagrams;
    std::printf("UDP master %s: %ld datagrams received, %ld accepted, %ld malformed, %ld out of order, %ld duplicate, "
                "%ld foreign; %ld silent intervals (longest %.3f s)%s.\n",
                r.udp->master.c_str(), d.received, d.accepted, d.malformed, d.out_of_order, d.duplicate, d.foreign,
                r.udp->silent_intervals, r.udp->silent_max_s, r.udp->master_lost ? "; the master was lost: run ended (device-loss fault)" : "");
  }
  std::printf("Wrote %s/metrics.json, %s/trajectory.csv", out.c_str(), out.c_str());
  for (const auto& p : plots) std::printf(", %s", p.c_str());
  if (!opt.video_path.empty()) std::printf(", %s", opt.video_path.c_str());
  std::printf("\n");
  return 0;
}

PCAVR_COMMAND("run", "run a scenario through the closed loop and write metrics, trajectory and plots",
              "usage: pcavr run SCENARIO.yaml --out DIR [--set key.path=value ...] [--realtime] [--no-plots]\n"
              "                 [--video FILE.mp4] [--master udp://HOST:PORT [--master-timeout S]]\n\n"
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
              "                proxy (blue), HIP (orange) and device force (red arrow) overlaid\n"
              "  --master udp://HOST:PORT\n"
              "                run only the slave side, in wall-clock time, for a master in another process:\n"
              "                listen on HOST:PORT for its commands (docs/wire-format.md; e.g.\n"
              "                scripts/udp_master.py), answer each tick with feedback. Malformed, foreign,\n"
              "                out-of-order and duplicate datagrams are counted and dropped. A master silent\n"
              "                for 0.1 s is lost (a device-loss fault: the slave holds still); after 2 s of\n"
              "                silence the run ends, complete, with the fault in metrics.json's udp block\n"
              "  --master-timeout S\n"
              "                wait at most S seconds (default 10) for the master's first valid command;\n"
              "                none: exit 3",
              run_run);

}  // namespace
}  // namespace pcavr::app
