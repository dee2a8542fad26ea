#include "teleop/study_trials.hpp"

#include <sstream>

#include "core/error.hpp"
#include "core/files.hpp"

namespace pcavr::teleop {

std::string trials_csv_header() {
  return "trial_id,task,environment,target,operator,profile,repetition,seed,reached,time_s,slave_time_s,collisions,link_collisions,"
         "path_length_m,max_force_N,hand_effort_Ns,submovements,final_distance_m,duration_s,primary_reach_s";
}

std::filesystem::path trial_path(const std::filesystem::path& dir, const Trial& t) { return dir / "trials" / (t.id + ".csv"); }

std::string trial_file_text(const Trial& t, const std::string& row) {
  return "# pcavr study trial " + t.id + " spec " + t.spec_hash + "\n" + trials_csv_header() + "\n" + row + "\n";
}

std::string finished_row(const std::filesystem::path& file, const Trial& t) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return "";
  std::string text;
  try {
    text = read_text_file(file);
  } catch (const InputError&) {
    return "";
  }
  std::istringstream in(text);
  std::string l1, l2, l3, extra;
  if (!std::getline(in, l1) || !std::getline(in, l2) || !std::getline(in, l3) || std::getline(in, extra)) return "";
  if (l1 != "# pcavr study trial " + t.id + " spec " + t.spec_hash || l2 != trials_csv_header()) return "";
  if (l3.rfind(t.id + ",", 0) != 0) return "";
  return l3;
}

}  // namespace pcavr::teleop
