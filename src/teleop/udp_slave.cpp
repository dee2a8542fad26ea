#include "teleop/udp_slave.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>

#include "core/error.hpp"
#include "core/interrupt.hpp"

namespace pcavr::teleop {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The first valid command, polled until `timeout_s` has passed.
CommandMsg wait_for_master(UdpEndpoint& ep, const UdpSlaveOptions& u) {
  const auto t0 = Clock::now();
  for (;;) {
    const double left_s = u.master_timeout_s - seconds_since(t0);
    if (left_s <= 0) break;
    if (!ep.wait_readable(std::min(left_s, 0.1))) continue;
    if (std::optional<CommandMsg> c = ep.poll()) return *c;
  }
  std::ostringstream msg;
  msg << "udp://" << u.bind << ": no master: no valid command within " << u.master_timeout_s << " s ("
      << ep.stats().received << " datagrams received, " << ep.stats().malformed << " malformed)";
  throw RuntimeError(msg.str());
}

void close_silence(UdpRunMetrics& um, bool& silent, double quiet_s) {
  silent = false;
  um.silent_total_s += quiet_s;
  um.silent_max_s = std::max(um.silent_max_s, quiet_s);
  std::fprintf(stderr, "pcavr: master back after %.3f s of silence\n", quiet_s);
}

// The master's silences: opens an interval once it exceeds lost_after_s, closes it when a
// command arrives; true when the silence has lasted end_after_s (the run ends).
// `quiet_s`: wall-clock time since the last command before this tick's poll.
bool book_silence(UdpRunMetrics& um, bool& silent, double quiet_s, double t_s, bool arrived) {
  if (arrived && silent) close_silence(um, silent, quiet_s);
  if (arrived) return false;
  if (!silent && quiet_s > um.lost_after_s) {
    silent = true;
    ++um.silent_intervals;
    if (um.first_silent_s < 0) um.first_silent_s = t_s - quiet_s;
    std::fprintf(stderr, "pcavr: master silent for %.0f ms at t = %.3f s: holding the slave (device-loss fault)\n",
                 quiet_s * 1e3, t_s);
  }
  return quiet_s > um.end_after_s;
}

// One tick of the slave on the command held: step()'s slave halves, the feedback sent after.
void udp_slave_step(const LoopModel& m, LoopState& s, UdpEndpoint& ep) {
  const SlaveSensed sensed = slave_sense(m, s, false);  // no master screen to send frames to
  const FeedbackMsg fb = slave_feedback(m.link, s.link, s.tick, sensed.ree_base_m, sensed.f_wrist_base_N, sensed.contact);
  const SlaveOutput slave = slave_end(m.slave, s.slave, slave_route_held(m.link, s.link, s.tick, sensed.contact));
  haptics::TickOutput out;  // the master's forces are its own: only the proxy is known here
  out.proxy_m = s.link.at_slave.proxy_base_m;
  end_tick(m, s, {s.link.at_slave.hip_base_m, out, sensed.ree_base_m, slave, false, false});
  ep.send(fb);
}

}  // namespace

RunResult run_slave_udp(const Scenario& sc, UdpEndpoint& ep, const RunOptions& opt, const UdpSlaveOptions& u) {
  Loop loop = make_loop(sc, opt);
  LoopState& s = loop.state;
  UdpRunMetrics um;
  um.bind = u.bind;
  um.lost_after_s = u.lost_after_s;
  um.end_after_s = u.end_after_s;
  slave_accept(s.link, 0, wait_for_master(ep, u));
  um.master = ep.master();
  const auto wall0 = Clock::now();
  auto last_command = wall0;
  bool silent = false;
  double quiet_s = 0;
  while (!s.done) {
    const double t_s = static_cast<double>(s.tick) * loop.model.dt_s;
    if (opt.interruptible && interrupted()) throw_interrupted("at t = " + std::to_string(t_s) + " s");
    const std::optional<CommandMsg> c = ep.poll();
    quiet_s = seconds_since(last_command);
    if (c) {
      slave_accept(s.link, s.tick, *c);
      last_command = Clock::now();
    } else if (s.tick > 0) {
      ++um.held_ticks;
    }
    if (book_silence(um, silent, quiet_s, t_s, c.has_value())) {
      um.master_lost = true;
      std::fprintf(stderr, "pcavr: master lost: no valid command for %.1f s; the run ends at t = %.3f s\n", quiet_s, t_s);
      break;
    }
    udp_slave_step(loop.model, s, ep);
    if (missed_deadline(wall0, s.tick, loop.model.dt_s)) ++s.metrics.m.missed_deadlines;
    if (opt.progress && (s.tick - 1) % 100 == 0) opt.progress(s.last.t_s, sc.duration_s);
  }
  if (silent) close_silence(um, silent, quiet_s);
  RunResult r = finish_run(loop.model, s, seconds_since(wall0));
  um.datagrams = ep.stats();
  r.udp = um;
  return r;
}

}  // namespace pcavr::teleop
