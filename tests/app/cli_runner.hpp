#pragma once
// Runs the pcavr executable in a shell and captures its exit code and output, for CLI tests.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace pcavr::test {

struct CliResult {
  int exit_code = -1;
  std::string out;  // stdout and stderr together
};

inline CliResult run_pcavr(const std::string& args) {
  const std::string cmd = std::string(PCAVR_EXE) + " " + args + " 2>&1";
  CliResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) r.out += buf.data();
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace pcavr::test
