// pcavr: the command line of the testbed. Dispatches to the registered subcommands and maps
// errors to the exit codes documented in `pcavr --help`.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "app/command.hpp"
#include "core/error.hpp"
#include "core/heap_reuse.hpp"
#include "core/interrupt.hpp"

namespace pcavr::app {

std::vector<Command>& commands() {
  static std::vector<Command> all;
  return all;
}

namespace {

void print_help() {
  auto& cmds = commands();
  std::sort(cmds.begin(), cmds.end(), [](const Command& a, const Command& b) { return a.name < b.name; });
  std::printf(
      "pcavr %s: a physics-simulator-backed testbed for haptic-constraint teleoperation\n\n"
      "usage: pcavr COMMAND [ARGS...]     (pcavr COMMAND --help for a command's options)\n\ncommands:\n",
      PCAVR_VERSION);
  for (const auto& c : cmds) std::printf("  %-12s %s\n", c.name.c_str(), c.summary.c_str());
  std::printf(
      "\nexit codes:\n"
      "  0  success\n"
      "  1  a check failed (pcavr check: at least one expectation not met)\n"
      "  2  bad input: missing or malformed file (scene, URDF, YAML, CSV, PCD), unknown key or\n"
      "     option, value out of range; the message names the file, line or key\n"
      "  3  the run itself failed (for instance no offscreen rendering context)\n"
      "  4  the physics failed: a MuJoCo warning (contact or constraint buffer full, bad\n"
      "     qpos/qvel/qacc/ctrl); the message names the warning and the simulated time\n"
      "  130 pcavr run interrupted (SIGINT or SIGTERM): its unfinished outputs are removed\n"
      "\nPaths to shipped files (models/, scenes/, config/) may be given relative to the source tree.\n");
}

}  // namespace
}  // namespace pcavr::app

int main(int argc, char** argv) {
  using namespace pcavr;
  using namespace pcavr::app;
  keep_freed_memory_for_reuse();
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_help();
    return args.empty() ? static_cast<int>(ExitCode::kBadInput) : 0;
  }
  if (args[0] == "--version") {
    std::printf("pcavr %s\n", PCAVR_VERSION);
    return 0;
  }
  const auto& cmds = commands();
  const auto it = std::find_if(cmds.begin(), cmds.end(), [&](const Command& c) { return c.name == args[0]; });
  if (it == cmds.end()) {
    std::fprintf(stderr, "pcavr: unknown command '%s' (see pcavr --help)\n", args[0].c_str());
    return static_cast<int>(ExitCode::kBadInput);
  }
  std::vector<std::string> rest(args.begin() + 1, args.end());
  if (std::find(rest.begin(), rest.end(), "--help") != rest.end() || std::find(rest.begin(), rest.end(), "-h") != rest.end()) {
    std::printf("%s\n", it->usage.c_str());
    return 0;
  }
  try {
    return it->run(rest);
  } catch (const InputError& e) {
    std::fprintf(stderr, "pcavr %s: error: %s\n", it->name.c_str(), e.what());
    return static_cast<int>(ExitCode::kBadInput);
  } catch (const Interrupted& e) {
    std::fprintf(stderr, "pcavr %s: %s\n", it->name.c_str(), e.what());
    return static_cast<int>(ExitCode::kInterrupted);
  } catch (const PhysicsError& e) {
    std::fprintf(stderr, "pcavr %s: physics failed: %s\n", it->name.c_str(), e.what());
    return static_cast<int>(ExitCode::kPhysics);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pcavr %s: failed: %s\n", it->name.c_str(), e.what());
    return static_cast<int>(ExitCode::kRuntime);
  }
}
