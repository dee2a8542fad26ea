#pragma once
// A user study with simulated operators (paper 000, section "User study", Fig. 16-17; paper 001,
// section 5): a study file (config/study/*.yaml) names a base scenario, tasks (reach = paper
// 000's Task II, S to each target; free = Task I, a seeded random tour through the workspace
// that does not try to avoid objects), operators (each with a profile and its own seed),
// environments (named sets of scenario overrides: I, II, constraint variants) and repetitions.
// Every trial is a scenario run exactly as `pcavr run` would do it.
//
// Trials are independent and deterministic: a trial's seed derives from the study seed, the
// operator and the repetition only (never from run order), so a trial gives the same row
// whether it runs alone, in a shard or in a whole study. Each trial's result is written
// atomically to DIR/trials/<id>.csv when it finishes; rerunning skips finished trials, and the
// study outputs (trials.csv, summary.csv, summary.md, comparison.csv, plots) are assembled from
// those files only, so a merged sharded run equals a single run byte for byte.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/math.hpp"

namespace pcavr::teleop {

struct StudyEnvironment {
  std::string name;                    // I, II, PFF, ... (letters, digits, _ and +)
  std::vector<std::string> overrides;  // key.path=value, applied to the base scenario
};

struct FreeTaskSettings {              // paper 000 Task I
  bool enabled = false;
  double duration_s = 15.0;            // fixed time of free motion
  int waypoints = 12;                  // random tour points after S
  double speed_m_per_s = 0.08;         // scripted tour speed (world frame)
  Vec3 box_min_m{-0.40, -0.66, -0.07}; // tour box in the base frame: the obstacles and targets
                                       // (tops 0.10 .. -0.07 m), above the table (-0.10 m)
  Vec3 box_max_m{0.32, -0.28, 0.06};
  Vec3 start_m{0.15, -0.35, 0.10};     // the tour's first point: the scene's start site S
};

struct StudySpec {
  std::string file;                    // study file (messages)
  std::string text;                    // the study as run (YAML after --set), kept as DIR/study.yaml
  std::string name = "study";
  std::string scenario;                // base scenario every trial starts from
  std::vector<std::string> set;        // overrides applied to every trial
  std::uint64_t seed = 1;
  int operators = 10;
  std::vector<std::string> profiles{"experienced", "novice"};  // operator k: profiles[k * P / count]
  int repetitions = 10;
  bool reach = true;                   // paper 000 Task II
  std::vector<std::string> targets{"target_T1", "target_T2", "target_T3"};
  double reach_duration_s = 30.0;
  FreeTaskSettings free;
  std::vector<StudyEnvironment> environments;
  std::string baseline = "I";          // reductions are relative to this environment
  std::string expect_yaml;             // expect: block on summary metrics (pcavr check --study)
};

// One trial of the study, in enumeration order (task, environment, target, operator, repetition).
struct Trial {
  std::size_t index = 0;               // position in the study's enumeration
  std::string id;                      // reach-II-T1-op03-r07 / free-I-op01-r02 (file-name safe)
  std::string task;                    // reach | free
  std::string environment;
  std::string target;                  // short name (T1) for reach; "-" for free
  int operator_index = 0;              // 0-based
  std::string operator_name;           // op01 ...
  std::string profile;
  int repetition = 0;                  // 1-based
  int seed = 0;                        // scenario seed
  std::vector<std::string> overrides;  // everything applied to the base scenario, in order
  std::string spec_hash;               // hash of base scenario text + overrides (resume check)
};

// Loads a study file with `--set` overrides (key.path=value, as for scenarios). Unknown keys,
// wrong types, bad names and ranges are InputErrors naming the file, line and key.
StudySpec load_study(const std::string& path, const std::vector<std::string>& overrides = {});
// The same, from the text of a study (DIR/study.yaml); `name` stands for the file in messages.
StudySpec parse_study(const std::string& text, const std::string& name);

// Every trial of the study in enumeration order.
std::vector<Trial> enumerate_trials(const StudySpec& study);

// The seed of operator `op` (0-based) in repetition `rep` (1-based): depends on nothing else.
int trial_seed(std::uint64_t study_seed, int op, int rep);

// The trial's result row (columns of trials_csv_header()), from one closed-loop run.
std::string run_trial(const StudySpec& study, const Trial& trial);
std::string trials_csv_header();

struct StudyRunOptions {
  int jobs = 1;                        // worker processes (1: run in this process)
  int shard_k = 1, shard_n = 1;        // run trials with index % n == k - 1
  std::string only;                    // run just this trial id
  bool plots = true;
  bool progress = true;                // one line per finished trial on stderr
};

struct StudyRunReport {
  std::size_t selected = 0;            // trials of this invocation (shard / only)
  std::size_t skipped = 0;             // already finished (resumed)
  std::size_t ran = 0;
  std::size_t complete = 0;            // trials of the whole study with a result in DIR
  std::size_t total = 0;
  bool assembled = false;              // every trial present: outputs written
  double wall_s = 0;
};

// Runs (the selected part of) the study into `dir` and assembles the outputs when every trial
// has a result. Writes DIR/study.yaml first.
StudyRunReport run_study(const StudySpec& study, const std::filesystem::path& dir, const StudyRunOptions& options);

// Reads DIR/study.yaml.
StudySpec load_study_dir(const std::filesystem::path& dir);

// Merges the trial results of shard directories (all of the same study) into `out` and
// assembles its outputs. Throws InputError if the directories hold different studies or trials
// are missing.
void merge_studies(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out, bool plots);

// The command line that runs one trial (for --list and GNU parallel).
std::string trial_command(const std::string& exe, const std::string& study_file, const std::vector<std::string>& set,
                          const std::filesystem::path& dir, const Trial& trial);

// Writes trials.csv, summary.csv, summary.md and comparison.csv (and plots) from DIR/trials/.
// Throws InputError naming the missing trials if any has no result.
void assemble_study(const StudySpec& study, const std::filesystem::path& dir, bool plots);

// Writes `content` to `path` via a temporary file unique to this process (several processes
// may write the same identical file, e.g. study.yaml, at once).
void write_shared_file_atomic(const std::filesystem::path& path, const std::string& content);

}  // namespace pcavr::teleop
