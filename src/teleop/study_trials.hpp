#pragma once
// A finished trial's result file, DIR/trials/<id>.csv: a first line naming the trial and the hash
// of its specification, the trials.csv header and the trial's row. Written atomically when the
// trial finishes; a file that is missing, half-written or of another specification counts as not
// finished, so a rerun of the study redoes exactly the trials without a valid result.
#include <filesystem>
#include <string>

#include "teleop/study_spec.hpp"

namespace pcavr::teleop {

// Columns of a trial's row (and of DIR/trials.csv).
std::string trials_csv_header();

std::filesystem::path trial_path(const std::filesystem::path& dir, const Trial& t);
// The text of a trial's result file holding `row`.
std::string trial_file_text(const Trial& t, const std::string& row);
// The result row of a finished trial, or "" when the file is missing, half-written or stale.
std::string finished_row(const std::filesystem::path& file, const Trial& t);

}  // namespace pcavr::teleop
