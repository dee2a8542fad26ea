#pragma once
// A study's statistics: per task, environment, target and operator profile ("all" pools the
// profiles), the mean and sample standard deviation of the time to target (reached trials
// only) and of the tool collisions, the workload measures (hand effort, corrective
// submovements), and the reduction in % against the baseline environment — the quantities of
// paper 000 Fig. 16 (collisions) and Fig. 17 (time per target), and paper 001 section 5.
// Everything is computed from trials.csv text, so a summary can always be recomputed from it.
// Depends on the specification and the trial files only, never on the runner.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "teleop/expect.hpp"
#include "teleop/study_spec.hpp"

namespace pcavr::teleop {

// A comma-separated text table (our own files: no quoting, no commas inside fields).
struct TextTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int column(const std::string& name) const;  // -1 if absent
};
// Throws InputError naming `where` and the line on a row of the wrong width.
TextTable parse_text_csv(const std::string& text, const std::string& where);

struct TrialRow {
  std::string id;
  TaskKind task = TaskKind::kReach;
  std::string operator_name, profile, target, environment;
  int repetition = 0;
  long seed = 0;
  bool reached = false;
  double time_s = 0;        // the operator's: the virtual robot (proxy) at the target; NaN when not reached (or free tasks)
  double slave_time_s = 0;  // the slave tool's arrival; NaN likewise
  double collisions = 0;    // tool collision events
  double link_collisions = 0;
  double path_length_m = 0;
  double max_force_N = 0;
  double hand_effort_Ns = 0;
  double submovements = 0;
  double final_distance_m = 0;
  double duration_s = 0;
  double primary_reach_s = 0;  // when the simulated operator's primary reach ended; NaN for other operators
};
std::vector<TrialRow> parse_trials(const std::string& trials_csv_text, const std::string& where);

struct SummaryRow {
  TaskKind task = TaskKind::kReach;
  std::string environment, target, profile;
  int trials = 0, reached = 0;
  double time_mean_s = 0, time_sd_s = 0;  // operator's time; NaN when no trial reached
  double time_median_s = 0;
  // Where the operator's time goes, over the reached trials of a simulated operator: the primary
  // reach along its planned route, then the corrections after it (time - primary reach).
  double primary_reach_mean_s = 0, corrections_mean_s = 0;
  double slave_time_mean_s = 0;            // the slave's arrival
  double collisions_mean = 0, collisions_sd = 0;
  double link_collisions_mean = 0;
  double path_length_mean_m = 0;
  double max_force_mean_N = 0;
  double hand_effort_mean_Ns = 0;
  double submovements_mean = 0;
  double time_reduction_pct = 0;          // vs the baseline environment; NaN for the baseline itself
  double collisions_reduction_pct = 0;    // NaN when the baseline has no collisions
};

// Rows in the order task, environment (study order), target (study order), profile ("all" first).
std::vector<SummaryRow> summarise(const StudySpec& study, const std::vector<TrialRow>& trials);

std::string summary_csv(const std::vector<SummaryRow>& rows);
// Markdown: the summary table and the side-by-side table against the papers' published numbers.
std::string summary_md(const StudySpec& study, const std::vector<SummaryRow>& rows);
// Long-format table for plots: source (paper000 | paper001 | simulated), target, environment
// (without | with constraints for the papers; the study's names for simulated), time, sd, collisions.
std::string comparison_csv(const StudySpec& study, const std::vector<SummaryRow>& rows);

// Writes trials.csv, summary.csv, summary.md and comparison.csv (and plots) from DIR/trials/.
// Throws InputError naming the missing trials if any has no result.
void assemble_study(const StudySpec& study, const std::filesystem::path& dir, bool plots);

// Metric values of a summary.csv for `expect:` checks: "<task>.<env>.<target>.<column>" for
// the pooled rows (reach.II.T1.time_reduction_pct), "<task>.<env>.<target>.<profile>.<column>"
// per profile; free-task rows leave out the target (free.I.collisions_mean). Empty cells are NaN
// (they fail every bound).
std::map<std::string, double> summary_metrics(const std::string& summary_csv_text, const std::string& where);

// `pcavr check --study DIR [--expect FILE]`: DIR/summary.csv held to the expect: block of
// FILE when given (any YAML mapping with an expect: key), else of DIR/study.yaml (the study as
// run). A missing or malformed summary, or an expectation on an unknown metric, sets `error`.
ScenarioCheck check_study(const std::filesystem::path& dir, const std::string& expect_file = "");

}  // namespace pcavr::teleop
