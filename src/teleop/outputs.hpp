#pragma once
// What `pcavr run` writes: trajectory.csv (1 kHz), metrics.json, plots (PNG, by
// scripts/plot_run.py) and the one-paragraph summary.
#include <filesystem>
#include <map>
#include <string>

#include "core/json.hpp"
#include "teleop/loop.hpp"

namespace pcavr::teleop {

// The trajectory as CSV text with a header row (fixed formatting: identical runs give
// identical bytes).
std::string trajectory_csv(const RunResult& r);

Json metrics_json(const Scenario& sc, const RunResult& r);

// Metric values by name for `expect:` checks (booleans as 0/1).
std::map<std::string, double> metric_values(const RunMetrics& m);

std::string summary_paragraph(const Scenario& sc, const RunResult& r);

// Writes trajectory.csv (unless the run streamed it, RunResult::trajectory_file) and
// metrics.json atomically into `dir`, then runs the plot script
// (a missing Python/matplotlib gives a warning, not a failure). Returns the plot files written.
std::vector<std::filesystem::path> write_run_outputs(const std::filesystem::path& dir, const Scenario& sc,
                                                     const RunResult& r, bool plots = true);

}  // namespace pcavr::teleop
