#pragma once
// A scenario's `expect:` block: each key a metric, each value either a literal (`reached: true`,
// `collisions: 0`) or bounds (`time_to_target_s: {max: 6.0}`, `{min: .., max: ..}`).
#include <map>
#include <string>
#include <vector>

namespace pcavr::teleop {

struct CheckLine {
  std::string metric;
  bool pass = false;
  std::string measured;  // e.g. "2.31"
  std::string bound;     // e.g. "<= 6", "== true"
};

// Evaluates the expectations against metric values. An unknown metric or a malformed bound is
// an InputError naming `where` (the scenario file) and the key.
std::vector<CheckLine> check_expectations(const std::string& expect_yaml, const std::map<std::string, double>& metrics,
                                          const std::string& where);

// JUnit XML for CI systems: one testcase per scenario, its failing lines as the failure text.
struct ScenarioCheck {
  std::string name;
  std::string file;
  double seconds = 0;
  std::vector<CheckLine> lines;
  std::string error;  // set when the scenario could not run (bad input)
  bool pass() const;
};
std::string junit_xml(const std::vector<ScenarioCheck>& checks);

}  // namespace pcavr::teleop
