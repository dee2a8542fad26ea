#pragma once
// One error type for everything a user can get wrong (files, YAML, command line), and the exit
// codes the pcavr command line documents in `pcavr --help`.
#include <stdexcept>
#include <string>

namespace pcavr {

enum class ExitCode : int {
  kOk = 0,          // success
  kCheckFailed = 1, // `pcavr check`: at least one expectation failed
  kBadInput = 2,    // missing/malformed file, unknown key, value out of range, bad arguments
  kRuntime = 3,     // the run itself failed (e.g. no offscreen rendering context)
  kPhysics = 4,     // the physics failed: a MuJoCo warning (buffer full, bad qpos/qvel/qacc/ctrl)
  kInterrupted = 130,  // pcavr run stopped by SIGINT or SIGTERM (128 + SIGINT, the shell's convention)
};

// Bad input at the boundary: the message names the file (and line/key where known) and what was
// expected. Thrown by loaders and parsers, caught once in main and turned into kBadInput.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

// A failure of the run itself, not of its input.
class RuntimeError : public std::runtime_error {
 public:
  explicit RuntimeError(const std::string& what) : std::runtime_error(what) {}
};

// The physics simulation went bad (a MuJoCo warning: contact or constraint buffer full, a
// non-finite or huge state, acceleration or control): the run is stopped rather than continued
// on garbage. The message names the warning and the simulated time; exit code kPhysics.
class PhysicsError : public RuntimeError {
 public:
  PhysicsError(const std::string& what, double t_s) : RuntimeError(what), t_s(t_s) {}
  double t_s;  // simulated time of the tick that raised it
};

}  // namespace pcavr
