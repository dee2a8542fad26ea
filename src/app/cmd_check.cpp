// pcavr check: run scenarios and hold them to their expect: blocks.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "app/args.hpp"
#include "app/command.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "teleop/expect.hpp"
#include "teleop/loop.hpp"
#include "teleop/outputs.hpp"
#include "teleop/study_summary.hpp"

namespace pcavr::app {
namespace {

std::vector<std::string> scenario_files(const std::vector<std::string>& inputs) {
  std::vector<std::string> files;
  for (const auto& in : inputs) {
    const auto p = resolve_data_path(in);
    if (std::filesystem::is_directory(p)) {
      std::vector<std::string> dir;
      for (const auto& e : std::filesystem::directory_iterator(p))
        if (e.path().extension() == ".yaml") dir.push_back(e.path().string());
      std::sort(dir.begin(), dir.end());
      files.insert(files.end(), dir.begin(), dir.end());
    } else if (std::filesystem::exists(p)) {
      files.push_back(p.string());
    } else {
      throw InputError(in + ": no such scenario file or directory");
    }
  }
  return files;
}

int run_check(const std::vector<std::string>& argv) {
  const Args args(argv, {{"junit", true}, {"set", true, true}, {"study", true, true}, {"expect", true}});
  std::vector<std::string> inputs = args.positional();
  const auto studies = args.values("study");
  if (inputs.empty() && studies.empty()) inputs.push_back("config/scenarios");
  const auto files = scenario_files(inputs);
  if (files.empty() && studies.empty()) throw InputError("no scenario files found");
  std::vector<teleop::ScenarioCheck> checks;
  bool bad_input = false;
  // Finished studies: DIR/summary.csv against the expect: block of DIR/study.yaml.
  for (const auto& dir : studies) {
    const auto t0 = std::chrono::steady_clock::now();
    teleop::ScenarioCheck c = teleop::check_study(dir, args.value("expect"));
    c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    bad_input = bad_input || !c.error.empty();
    std::string text;
    for (const auto& l : c.lines)
      text += (text.empty() ? "" : "; ") + l.metric + " " + l.measured + " " + l.bound + (l.pass ? "" : " FAILED");
    if (!c.error.empty()) text = "error: " + c.error;
    std::printf("%s %s: %s\n", c.pass() ? "PASS" : "FAIL", c.name.c_str(), text.c_str());
    checks.push_back(c);
  }
  for (const auto& f : files) {
    teleop::ScenarioCheck c;
    c.file = f;
    c.name = std::filesystem::path(f).stem().string();
    const auto t0 = std::chrono::steady_clock::now();
    teleop::Scenario sc;
    try {
      sc = teleop::load_scenario(f, args.values("set"));
      teleop::RunOptions opt;
      opt.record = false;
      const teleop::RunResult r = teleop::run_scenario(sc, opt);
      auto values = teleop::metric_values(r.metrics);
      if (!sc.faults.empty()) {  // a faults: block's figures, and no physics failure
        values.merge(teleop::fault_metric_values(r.faults, r.fault_records, r.force_health));
        values["physics_failure"] = 0;
      }
      c.lines = teleop::check_expectations(sc.expect_yaml, values, f);
    } catch (const InputError& e) {
      c.error = e.what();
      bad_input = true;
    } catch (const PhysicsError& e) {
      // Passes only a scenario whose expect: block asks for it (physics_failure: true).
      if (sc.faults.empty() || sc.expect_yaml.find("physics_failure") == std::string::npos) c.error = e.what();
      else
        c.lines = teleop::check_expectations(sc.expect_yaml, {{"physics_failure", 1.0}, {"physics_failure_s", e.t_s}}, f);
      std::printf("%s: %s\n", c.name.c_str(), e.what());
    }
    c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::string text;
    for (const auto& l : c.lines)
      text += (text.empty() ? "" : "; ") + l.metric + " " + l.measured + " " + l.bound + (l.pass ? "" : " FAILED");
    if (!c.error.empty()) text = "error: " + c.error;
    if (c.lines.empty() && c.error.empty()) text = "no expectations";
    std::printf("%s %s: %s\n", c.pass() ? "PASS" : "FAIL", c.name.c_str(), text.c_str());
    std::fflush(stdout);
    checks.push_back(c);
  }
  if (args.has("junit")) write_file_atomic(args.value("junit"), teleop::junit_xml(checks));
  const auto failed = std::count_if(checks.begin(), checks.end(), [](const auto& c) { return !c.pass(); });
  std::printf("%zu passed, %ld failed\n", checks.size() - static_cast<std::size_t>(failed), static_cast<long>(failed));
  if (bad_input) return static_cast<int>(ExitCode::kBadInput);
  return failed ? static_cast<int>(ExitCode::kCheckFailed) : 0;
}

PCAVR_COMMAND("check", "run scenarios and check their expect: blocks (pass/fail, JUnit XML)",
              "usage: pcavr check [SCENARIO.yaml|DIR ...] [--study STUDY_DIR ... [--expect FILE]] [--junit FILE] [--set key.path=value ...]\n\n"
              "Runs every scenario (default: config/scenarios) and prints one line per scenario, PASS\n"
              "or FAIL, with each measured metric against its bound. Exit code 1 when any expectation\n"
              "fails, 2 when a scenario file is bad. --junit writes JUnit XML for CI systems.\n"
              "--study DIR (repeatable) holds a finished study's DIR/summary.csv to the expect: block of its\n"
              "study file (DIR/study.yaml, as run), or of FILE with --expect, e.g.\n"
              "reach.II.T1.time_reduction_pct: {min: 50}; with only --study given, no scenarios run.",
              run_check);

}  // namespace
}  // namespace pcavr::app
