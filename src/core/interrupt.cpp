#include "core/interrupt.hpp"

#include <csignal>

namespace pcavr {

namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_signal(int sig) {
  if (g_signal != 0) {  // asked twice: stop now
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
  g_signal = sig;
}

}  // namespace

void install_interrupt_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

bool interrupted() { return g_signal != 0; }

void throw_interrupted(const std::string& where) {
  throw Interrupted(std::string(g_signal == SIGINT ? "interrupted (SIGINT)" : "terminated (SIGTERM)") + " " + where +
                    "; the run's unfinished files were removed");
}

}  // namespace pcavr
