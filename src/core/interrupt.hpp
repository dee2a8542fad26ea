#pragma once
// Ctrl-C and SIGTERM as a clean stop: the handler only sets a flag, and the Interrupted error a
// loop throws when it sees it unwinds through the
// destructors that remove the files not yet finished (AtomicFileStream, the video), so an
// interrupted `pcavr run` leaves no half-written output. A long loop asks interrupted() between
// steps and calls throw_interrupted(). Exit code ExitCode::kInterrupted.
#include <string>

#include "core/error.hpp"

namespace pcavr {

class Interrupted : public RuntimeError {
 public:
  explicit Interrupted(const std::string& what) : RuntimeError(what) {}
};

// SIGINT and SIGTERM set the flag (a second signal of either ends the process at once).
void install_interrupt_handlers();
bool interrupted();
// Throws Interrupted naming the signal and `where` (e.g. "at t = 12.3 s").
[[noreturn]] void throw_interrupted(const std::string& where);

}  // namespace pcavr
