#pragma once
// The pcavr subcommands. Each lives in its own cmd_<name>.cpp and registers itself with
// PCAVR_COMMAND; main() dispatches by name and turns errors into the documented exit codes.
#include <string>
#include <vector>

namespace pcavr::app {

struct Command {
  std::string name;
  std::string summary;  // one line for `pcavr --help`
  std::string usage;    // full text for `pcavr NAME --help`
  int (*run)(const std::vector<std::string>& args);
};

std::vector<Command>& commands();

struct RegisterCommand {
  explicit RegisterCommand(Command c) { commands().push_back(std::move(c)); }
};

}  // namespace pcavr::app

#define PCAVR_COMMAND_CAT2(a, b) a##b
#define PCAVR_COMMAND_CAT(a, b) PCAVR_COMMAND_CAT2(a, b)
#define PCAVR_COMMAND(...) \
  static const ::pcavr::app::RegisterCommand PCAVR_COMMAND_CAT(pcavr_command_, __LINE__){::pcavr::app::Command{__VA_ARGS__}}
