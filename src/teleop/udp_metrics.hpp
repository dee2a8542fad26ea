#pragma once
// What a run over UDP records beyond a simulated one (metrics.json's `udp` block): the
// datagrams, the master's silences (device-loss faults) and how the run ended.
#include <string>

#include "teleop/udp_endpoint.hpp"

namespace pcavr::teleop {

struct UdpRunMetrics {
  std::string bind;                 // HOST:PORT the slave listened on
  std::string master;               // HOST:PORT of the master (its first valid datagram)
  UdpStats datagrams;
  long held_ticks = 0;              // ticks with no new command (the last one held)
  long silent_intervals = 0;        // times the master fell silent for longer than lost_after_s
  double silent_total_s = 0;        // wall-clock time in those intervals
  double silent_max_s = 0;
  double first_silent_s = -1;       // run time the first silence began (-1: none)
  bool master_lost = false;         // the run ended because the master stayed silent for end_after_s
  double lost_after_s = 0, end_after_s = 0;  // the timeouts in force
};

}  // namespace pcavr::teleop
