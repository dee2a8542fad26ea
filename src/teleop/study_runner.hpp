#pragma once
// Runs a study's trials (study_spec.hpp): each trial is a scenario run exactly as `pcavr run`
// would do it, its row written atomically to DIR/trials/<id>.csv when it finishes (see
// study_trials.hpp); rerunning skips finished trials. Once every trial has a result the outputs
// are assembled from those files only (study_summary.hpp), so a merged sharded run equals a
// single run byte for byte.
#include <filesystem>
#include <string>
#include <vector>

#include "core/files.hpp"  // write_shared_file_atomic
#include "teleop/study_spec.hpp"
#include "teleop/study_trials.hpp"

namespace pcavr::teleop {

// The trial's result row (columns of trials_csv_header()), from one closed-loop run.
std::string run_trial(const StudySpec& study, const Trial& trial);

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

// Merges the trial results of shard directories (all of the same study) into `out` and
// assembles its outputs. Throws InputError if the directories hold different studies or trials
// are missing.
void merge_studies(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out, bool plots);

}  // namespace pcavr::teleop
