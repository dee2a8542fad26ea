#pragma once
// The slave side of the loop with its master in another process, over UDP (teleop/udp_endpoint,
// docs/wire-format.md): the arm, its sensors and the task's contact measurement run as in
// step(), paced to the wall clock at the haptic tick; the master's commands replace the
// simulated channel, and each tick's feedback goes back to the master.
//
//   wait     for the first valid command, at most master_timeout_s (RuntimeError: exit 3)
//   tick     the newest command that has arrived (the last one held otherwise) -> route -> arm;
//            feedback -> master; sleep to the tick's deadline (a late tick counts as missed)
//   silence  no valid command for lost_after_s: the master is lost (a device-loss fault): the
//            slave holds its route point and the silence is recorded; a command resumes it.
//            After end_after_s of silence the run ends, complete, with the fault recorded.
//
// The scenario's link: channel is not simulated here (the network is the channel); its passivity
// setting applies as in-process. The run ends at duration_s or on the master's loss: a UDP master
// sends no "done".
#include "teleop/loop.hpp"
#include "teleop/udp_endpoint.hpp"

namespace pcavr::teleop {

struct UdpSlaveOptions {
  double master_timeout_s = 10.0;  // wait for the first valid command
  double lost_after_s = 0.1;       // silence after which the master counts as lost
  double end_after_s = 2.0;        // silence after which the run ends
  std::string bind;                // for the metrics: the address listened on
};

RunResult run_slave_udp(const Scenario& scenario, UdpEndpoint& endpoint, const RunOptions& options,
                        const UdpSlaveOptions& udp);

}  // namespace pcavr::teleop
