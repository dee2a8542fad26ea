#include "teleop/study_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/json.hpp"
#include "core/yaml.hpp"
#include "teleop/study_trials.hpp"

namespace pcavr::teleop {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

double number(const std::string& s, const std::string& where, const std::string& column) {
  if (s.empty()) return kNaN;
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (*end != '\0') throw InputError(where + ": column " + column + ": expected a number, got '" + s + "'");
  return x;
}

// Sample mean and standard deviation (n - 1); NaN for an empty sample, sd 0 for one value.
void mean_sd(const std::vector<double>& x, double& mean, double& sd) {
  if (x.empty()) {
    mean = sd = kNaN;
    return;
  }
  double s = 0;
  for (double v : x) s += v;
  mean = s / static_cast<double>(x.size());
  double q = 0;
  for (double v : x) q += (v - mean) * (v - mean);
  sd = x.size() > 1 ? std::sqrt(q / static_cast<double>(x.size() - 1)) : 0.0;
}

double mean_of(const std::vector<double>& x) {
  double m, sd;
  mean_sd(x, m, sd);
  return m;
}

// The sample median; NaN for an empty sample.
double median_of(std::vector<double> x) {
  if (x.empty()) return kNaN;
  std::sort(x.begin(), x.end());
  const std::size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

// Reduction in % of `value` against `base` (paper 000 Fig. 17: (I - II) / I).
double reduction_pct(double base, double value) {
  if (!std::isfinite(base) || !std::isfinite(value) || base <= 0) return kNaN;
  return 100.0 * (base - value) / base;
}

std::string cell(double x) { return std::isfinite(x) ? format_double(x) : ""; }

std::string fixed(double x, int digits) {
  if (!std::isfinite(x)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

std::string pm(double m, double sd, int digits) {
  if (!std::isfinite(m)) return "–";
  return fixed(m, digits) + " ± " + fixed(sd, digits);
}

std::string pct(double x) { return std::isfinite(x) ? fixed(x, 0) + " %" : "–"; }

// The papers' published means (human subjects).
struct Published {
  const char* target;
  double p000_without_s, p000_with_s;  // paper 000 Fig. 17 (Environment I / II)
  double p001_without_s, p001_with_s;  // paper 001 Fig. 11 (without / with virtual fixtures)
};
constexpr Published kPublished[] = {
    {"T1", 11.29, 2.03, 5.04, 1.14},
    {"T2", 21.87, 5.09, 4.96, 2.96},
    {"T3", 25.1, 10.2, 7.96, 4.34},
};
constexpr double kP001CollisionsWithout = 4.0;  // paper 001 section 5: "The average number of collisions was 4"

const SummaryRow* find(const std::vector<SummaryRow>& rows, TaskKind task, const std::string& env,
                       const std::string& target, const std::string& profile) {
  for (const auto& r : rows)
    if (r.task == task && r.environment == env && r.target == target && r.profile == profile) return &r;
  return nullptr;
}

}  // namespace

int TextTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

TextTable parse_text_csv(const std::string& text, const std::string& where) {
  TextTable t;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    auto fields = split(line);
    if (t.header.empty()) {
      t.header = std::move(fields);
      continue;
    }
    if (fields.size() != t.header.size())
      throw InputError(where + ":" + std::to_string(n) + ": expected " + std::to_string(t.header.size()) + " fields, got " +
                       std::to_string(fields.size()));
    t.rows.push_back(std::move(fields));
  }
  if (t.header.empty()) throw InputError(where + ": empty table (expected a header row)");
  return t;
}

std::vector<TrialRow> parse_trials(const std::string& text, const std::string& where) {
  const TextTable t = parse_text_csv(text, where);
  auto col = [&](const char* name) {
    const int c = t.column(name);
    if (c < 0) throw InputError(where + ": no column '" + name + "'");
    return static_cast<std::size_t>(c);
  };
  const std::size_t c_id = col("trial_id"), c_task = col("task"), c_env = col("environment"), c_target = col("target"),
                    c_op = col("operator"), c_prof = col("profile"), c_rep = col("repetition"), c_seed = col("seed"),
                    c_reached = col("reached"), c_time = col("time_s"), c_slave = col("slave_time_s"), c_coll = col("collisions"),
                    c_link = col("link_collisions"), c_path = col("path_length_m"), c_force = col("max_force_N"),
                    c_effort = col("hand_effort_Ns"), c_sub = col("submovements"), c_final = col("final_distance_m"),
                    c_dur = col("duration_s"), c_primary = col("primary_reach_s");
  std::vector<TrialRow> out;
  for (const auto& r : t.rows) {
    TrialRow x;
    x.id = r[c_id];
    if (!config::parse_enum(r[c_task], x.task) || x.task == TaskKind::kPress)
      throw InputError(where + ": trial " + r[c_id] + ": task '" + r[c_task] + "' is not one of: reach, free");
    x.environment = r[c_env];
    x.target = r[c_target];
    x.operator_name = r[c_op];
    x.profile = r[c_prof];
    x.repetition = static_cast<int>(number(r[c_rep], where, "repetition"));
    x.seed = static_cast<long>(number(r[c_seed], where, "seed"));
    x.reached = number(r[c_reached], where, "reached") > 0.5;
    x.time_s = number(r[c_time], where, "time_s");
    x.slave_time_s = number(r[c_slave], where, "slave_time_s");
    x.collisions = number(r[c_coll], where, "collisions");
    x.link_collisions = number(r[c_link], where, "link_collisions");
    x.path_length_m = number(r[c_path], where, "path_length_m");
    x.max_force_N = number(r[c_force], where, "max_force_N");
    x.hand_effort_Ns = number(r[c_effort], where, "hand_effort_Ns");
    x.submovements = number(r[c_sub], where, "submovements");
    x.final_distance_m = number(r[c_final], where, "final_distance_m");
    x.duration_s = number(r[c_dur], where, "duration_s");
    x.primary_reach_s = number(r[c_primary], where, "primary_reach_s");
    out.push_back(std::move(x));
  }
  return out;
}

std::vector<SummaryRow> summarise(const StudySpec& study, const std::vector<TrialRow>& trials) {
  const std::vector<TaskKind> tasks = study_tasks(study);
  std::vector<std::string> profiles{"all"};
  for (const auto& p : study.operators.profiles)
    if (std::find(profiles.begin(), profiles.end(), p) == profiles.end()) profiles.push_back(p);
  std::vector<std::string> reach_targets;
  if (study.tasks.reach)
    for (const auto& t : study.tasks.reach->targets) reach_targets.push_back(short_target(t));

  std::vector<SummaryRow> rows;
  for (const TaskKind task : tasks) {
    const std::vector<std::string> targets = task == TaskKind::kReach ? reach_targets : std::vector<std::string>{"-"};
    for (const auto& env : study.environments)
      for (const auto& target : targets)
        for (const auto& profile : profiles) {
          SummaryRow s;
          s.task = task;
          s.environment = env.name;
          s.target = target;
          s.profile = profile;
          std::vector<double> time, slave_time, coll, link, path, force, effort, sub, primary, corrections;
          for (const auto& t : trials) {
            if (t.task != task || t.environment != env.name || t.target != target) continue;
            if (profile != "all" && t.profile != profile) continue;
            ++s.trials;
            if (t.reached) ++s.reached;
            if (std::isfinite(t.time_s)) time.push_back(t.time_s);
            if (std::isfinite(t.time_s) && std::isfinite(t.primary_reach_s)) {
              primary.push_back(t.primary_reach_s);
              corrections.push_back(t.time_s - t.primary_reach_s);
            }
            if (std::isfinite(t.slave_time_s)) slave_time.push_back(t.slave_time_s);
            coll.push_back(t.collisions);
            link.push_back(t.link_collisions);
            path.push_back(t.path_length_m);
            force.push_back(t.max_force_N);
            effort.push_back(t.hand_effort_Ns);
            sub.push_back(t.submovements);
          }
          if (s.trials == 0) continue;  // a profile no operator has
          mean_sd(time, s.time_mean_s, s.time_sd_s);
          s.time_median_s = median_of(time);
          s.primary_reach_mean_s = mean_of(primary);  // NaN when empty
          s.corrections_mean_s = mean_of(corrections);
          s.slave_time_mean_s = mean_of(slave_time);
          mean_sd(coll, s.collisions_mean, s.collisions_sd);
          s.link_collisions_mean = mean_of(link);
          s.path_length_mean_m = mean_of(path);
          s.max_force_mean_N = mean_of(force);
          s.hand_effort_mean_Ns = mean_of(effort);
          s.submovements_mean = mean_of(sub);
          rows.push_back(s);
        }
  }
  for (auto& r : rows) {
    const SummaryRow* b = find(rows, r.task, study.baseline, r.target, r.profile);
    const bool is_base = r.environment == study.baseline;
    r.time_reduction_pct = (!b || is_base || r.task != TaskKind::kReach) ? kNaN : reduction_pct(b->time_mean_s, r.time_mean_s);
    r.collisions_reduction_pct = (!b || is_base) ? kNaN : reduction_pct(b->collisions_mean, r.collisions_mean);
  }
  return rows;
}

namespace {

// Which operator parameters were fitted, and on what.
std::string fit_paragraph(const StudySpec& study) {
  const op::OperatorFit fit = study.operators.fit.empty() ? op::OperatorFit{} : load_operator_fit(study.operators.fit);
  return "The operators' free parameters were fitted to paper 000's Environment I times only (pcavr study calibrate): "
         "caution_gain " + format_double(fit.caution_gain) + ", depth_sd_scale " + format_double(fit.depth_sd_scale) +
         ", width_fraction " + format_double(fit.width_fraction) + " (" +
         (study.operators.fit.empty() ? std::string("the defaults") : study.operators.fit) +
         "). Every other environment, and paper 001, is a prediction.\n\n";
}

// Each simulated cell against paper 000's subjects, with what the trials measure of where the
// time goes: the primary reach along the planned route and the corrections after it, the median
// against the mean (a tail of slow trials), and the two profiles.
void where_the_time_goes(std::ostringstream& o, const StudySpec& study, const std::vector<SummaryRow>& rows) {
  o << "\n## Where the time goes, and each difference from paper 000 (measured)\n\n"
       "Over the reached trials: the primary reach ends when the operator has followed its planned route to "
       "where it believes the target is; the corrections are the rest of the operator's time (look, correct, "
       "dwell). Paper 000's subjects: Environment I for the baseline, Environment II for every other.\n\n";
  o << "| target | environment | time (s) | median (s) | primary reach (s) | corrections (s) | submovements |";
  for (const auto& p : study.operators.profiles) o << " " << p << " (s) |";
  o << " paper 000 (s) | difference |\n|---|---|---:|---:|---:|---:|---:|";
  for (std::size_t i = 0; i < study.operators.profiles.size(); ++i) o << "---:|";
  o << "---:|---:|\n";
  std::ostringstream why;
  for (const auto& pub : kPublished)
    for (const auto& e : study.environments) {
      const SummaryRow* r = find(rows, TaskKind::kReach, e.name, pub.target, "all");
      if (!r) continue;
      const bool base = e.name == study.baseline;
      const double paper = base ? pub.p000_without_s : pub.p000_with_s;
      const double diff_pct = 100.0 * (r->time_mean_s - paper) / paper;
      o << "| " << pub.target << " | " << e.name << " | " << fixed(r->time_mean_s, 2) << " | " << fixed(r->time_median_s, 2) << " | "
        << fixed(r->primary_reach_mean_s, 2) << " | " << fixed(r->corrections_mean_s, 2) << " | " << fixed(r->submovements_mean, 1) << " |";
      for (const auto& p : study.operators.profiles) {
        const SummaryRow* q = find(rows, TaskKind::kReach, e.name, pub.target, p);
        o << " " << (q ? fixed(q->time_mean_s, 2) : "–") << " |";
      }
      o << " " << fixed(paper, 2) << " | " << (diff_pct >= 0 ? "+" : "") << fixed(diff_pct, 0) << " % |\n";
      if (!std::isfinite(r->time_mean_s)) continue;
      why << "- " << pub.target << ", " << e.name << (base ? " (fitted)" : " (predicted)") << ": " << fixed(r->time_mean_s, 2)
          << " s against " << fixed(paper, 2) << " s. ";
      if (std::isfinite(r->primary_reach_mean_s)) {
        if (r->corrections_mean_s < 0)
          why << "The virtual robot is at the target " << fixed(-r->corrections_mean_s, 2)
              << " s before the operator ends its primary reach (at " << fixed(r->primary_reach_mean_s, 2)
              << " s): the constraints draw it in while the hand still follows its route, so the time is the reach's. ";
        else
          why << (r->corrections_mean_s > r->primary_reach_mean_s ? "Most of it comes after the primary reach ("
                                                                   : "Most of it is the primary reach (")
              << fixed(r->primary_reach_mean_s, 2) << " s, then " << fixed(r->corrections_mean_s, 2) << " s of corrections). ";
      }
      if (!base) {
        if (r->time_mean_s <= paper)
          why << "Faster than the subjects; the median trial takes " << fixed(r->time_median_s, 2) << " s.";
        else if (r->time_median_s <= 1.1 * paper)  // within a tenth counts as at it: the papers give means only
          why << "The median trial (" << fixed(r->time_median_s, 2)
              << " s) is at the subjects' mean (within 10 %): the difference is a tail of slow trials.";
        else
          why << "Even the median trial (" << fixed(r->time_median_s, 2) << " s) is "
              << fixed(100.0 * (r->time_median_s - paper) / paper, 0) << " % slower than the subjects' mean.";
      }
      why << "\n";
    }
  o << "\n" << why.str();
}

}  // namespace

std::string summary_csv(const std::vector<SummaryRow>& rows) {
  std::string o =
      "task,environment,target,profile,trials,reached,time_mean_s,time_sd_s,slave_time_mean_s,collisions_mean,collisions_sd,"
      "link_collisions_mean,path_length_mean_m,max_force_mean_N,hand_effort_mean_Ns,submovements_mean,"
      "time_reduction_pct,collisions_reduction_pct,time_median_s,primary_reach_mean_s,corrections_mean_s\n";
  for (const auto& r : rows) {
    o += std::string(config::name_of(r.task)) + "," + r.environment + "," + r.target + "," + r.profile + "," + std::to_string(r.trials) + "," +
         std::to_string(r.reached) + "," + cell(r.time_mean_s) + "," + cell(r.time_sd_s) + "," + cell(r.slave_time_mean_s) + "," +
         cell(r.collisions_mean) + "," + cell(r.collisions_sd) + "," + cell(r.link_collisions_mean) + "," + cell(r.path_length_mean_m) + "," +
         cell(r.max_force_mean_N) + "," + cell(r.hand_effort_mean_Ns) + "," + cell(r.submovements_mean) + "," +
         cell(r.time_reduction_pct) + "," + cell(r.collisions_reduction_pct) + "," + cell(r.time_median_s) + "," +
         cell(r.primary_reach_mean_s) + "," + cell(r.corrections_mean_s) + "\n";
  }
  return o;
}

std::string summary_md(const StudySpec& study, const std::vector<SummaryRow>& rows) {
  std::ostringstream o;
  std::size_t n_trials = 0;
  for (const auto& r : rows)
    if (r.profile == "all") n_trials += static_cast<std::size_t>(r.trials);
  o << "# Study " << study.name << "\n\n";
  o << "Simulated operators: " << study.operators.count << " (profiles";
  for (const auto& p : study.operators.profiles) o << " " << p;
  o << ", split evenly in order), " << study.repetitions << " repetitions, " << n_trials
    << " trials. Base scenario " << study.scenario << "; environments";
  for (const auto& e : study.environments) o << " " << e.name;
  o << "; reductions against " << study.baseline << ". Times are over the trials that reached the target (mean ± sample sd) and are the operator's, as in the papers: "
       "the virtual robot it controls (the proxy) at the target for the dwell; the slave arm's arrival is beside it.\n\n";

  auto table = [&](TaskKind task, bool per_profile) {
    o << "| target | environment | operators | trials | reached | time (s) | slave arrival (s) | tool collisions | link collisions | hand effort (N s) "
         "| submovements | time reduction | collision reduction |\n";
    o << "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& r : rows) {
      if (r.task != task || (per_profile != (r.profile != "all"))) continue;
      o << "| " << r.target << " | " << r.environment << " | " << r.profile << " | " << r.trials << " | " << r.reached << " | "
        << pm(r.time_mean_s, r.time_sd_s, 2) << " | " << fixed(r.slave_time_mean_s, 2) << " | " << pm(r.collisions_mean, r.collisions_sd, 2) << " | "
        << fixed(r.link_collisions_mean, 2) << " | " << fixed(r.hand_effort_mean_Ns, 2) << " | " << fixed(r.submovements_mean, 1)
        << " | " << pct(r.time_reduction_pct) << " | " << pct(r.collisions_reduction_pct) << " |\n";
    }
    o << "\n";
  };
  if (study.tasks.reach) {
    o << "## Task II: reach T1, T2, T3 from S (paper 000 Fig. 16, 17)\n\n";
    table(TaskKind::kReach, false);
    o << "By operator profile:\n\n";
    table(TaskKind::kReach, true);
  }
  if (study.tasks.free) {
    o << "## Task I: move freely for " << format_double(study.tasks.free->duration_s)
      << " s without avoiding objects (a seeded random tour, scripted)\n\n";
    table(TaskKind::kFree, false);
  }
  if (study.tasks.reach) {
    o << "## Against the papers: simulated operators (this study) vs human subjects (published)\n\n";
    o << fit_paragraph(study);
    o << "Mean time to target in s (reduction). Paper 000: Fig. 17, Environment I (visual only) → II (regional + LAFF "
         "guidance), 10 subjects × 10 repetitions. Paper 001: Fig. 11, without → with virtual fixtures (FRVF + PFF "
         "guidance), 10 subjects.\n\n";
    o << "| target | paper 000 (humans) | paper 001 (humans) |";
    for (const auto& e : study.environments)
      if (e.name != study.baseline) o << " simulated " << study.baseline << " → " << e.name << " |";
    o << "\n|---|---|---|";
    for (const auto& e : study.environments)
      if (e.name != study.baseline) o << "---|";
    o << "\n";
    for (const auto& p : kPublished) {
      if (std::find_if(rows.begin(), rows.end(), [&](const SummaryRow& r) { return r.target == p.target; }) == rows.end())
        continue;
      o << "| " << p.target << " | " << fixed(p.p000_without_s, 2) << " → " << fixed(p.p000_with_s, 2) << " ("
        << pct(reduction_pct(p.p000_without_s, p.p000_with_s)) << ") | " << fixed(p.p001_without_s, 2) << " → "
        << fixed(p.p001_with_s, 2) << " (" << pct(reduction_pct(p.p001_without_s, p.p001_with_s)) << ") |";
      const SummaryRow* b = find(rows, TaskKind::kReach, study.baseline, p.target, "all");
      for (const auto& e : study.environments) {
        if (e.name == study.baseline) continue;
        const SummaryRow* r = find(rows, TaskKind::kReach, e.name, p.target, "all");
        o << " " << (b ? fixed(b->time_mean_s, 2) : "–") << " → " << (r ? fixed(r->time_mean_s, 2) : "–") << " ("
          << (r ? pct(r->time_reduction_pct) : "–") << ") |";
      }
      o << "\n";
    }
    o << "\nTool collisions per Task II trial: paper 000 Fig. 16 shows far more in Environment I than in II (bar chart, "
         "no values in the text); paper 001 reports about "
      << format_double(kP001CollisionsWithout) << " per unassisted task and few with assistance. Simulated:";
    for (const auto& e : study.environments) {
      std::vector<double> c;
      for (const auto& r : rows)
        if (r.task == TaskKind::kReach && r.environment == e.name && r.profile == "all") c.push_back(r.collisions_mean);
      o << " " << e.name << " " << fixed(mean_of(c), 2) << ";";
    }
    o << " (mean over targets).\n";
    where_the_time_goes(o, study, rows);
  }
  return o.str();
}

std::string comparison_csv(const StudySpec& study, const std::vector<SummaryRow>& rows) {
  std::string o = "source,target,environment,time_mean_s,time_sd_s,collisions_mean\n";
  for (const auto& p : kPublished) {
    o += std::string("paper000,") + p.target + ",without," + format_double(p.p000_without_s) + ",,\n";
    o += std::string("paper000,") + p.target + ",with," + format_double(p.p000_with_s) + ",,\n";
    o += std::string("paper001,") + p.target + ",without," + format_double(p.p001_without_s) + ",," +
         format_double(kP001CollisionsWithout) + "\n";
    o += std::string("paper001,") + p.target + ",with," + format_double(p.p001_with_s) + ",,\n";
  }
  for (const auto& r : rows)
    if (r.task == TaskKind::kReach && r.profile == "all")
      o += "simulated," + r.target + "," + r.environment + "," + cell(r.time_mean_s) + "," + cell(r.time_sd_s) + "," +
           cell(r.collisions_mean) + "\n";
  (void)study;
  return o;
}

std::map<std::string, double> summary_metrics(const std::string& text, const std::string& where) {
  const TextTable t = parse_text_csv(text, where);
  const int c_task = t.column("task"), c_env = t.column("environment"), c_target = t.column("target"),
            c_prof = t.column("profile");
  if (c_task < 0 || c_env < 0 || c_target < 0 || c_prof < 0)
    throw InputError(where + ": not a study summary (expected columns task, environment, target, profile)");
  std::map<std::string, double> m;
  for (const auto& r : t.rows) {
    std::string key = r[static_cast<std::size_t>(c_task)] + "." + r[static_cast<std::size_t>(c_env)];
    if (r[static_cast<std::size_t>(c_target)] != "-") key += "." + r[static_cast<std::size_t>(c_target)];
    if (r[static_cast<std::size_t>(c_prof)] != "all") key += "." + r[static_cast<std::size_t>(c_prof)];
    for (std::size_t c = 0; c < t.header.size(); ++c) {
      if (static_cast<int>(c) == c_task || static_cast<int>(c) == c_env || static_cast<int>(c) == c_target ||
          static_cast<int>(c) == c_prof)
        continue;
      m[key + "." + t.header[c]] = number(r[c], where, t.header[c]);
    }
  }
  return m;
}

ScenarioCheck check_study(const std::filesystem::path& dir, const std::string& expect_file) {
  ScenarioCheck c;
  c.file = (dir / "summary.csv").string();
  c.name = "study " + dir.filename().string();
  try {
    const StudySpec study = load_study_dir(dir);
    c.name = "study " + study.name + " (" + dir.string() + ")";
    std::string expect = study.expect.yaml, where = study.file;
    if (!expect_file.empty()) {
      // Any YAML file with an expect: mapping (a study file, or bounds kept on their own).
      const YamlNode doc = YamlNode::load_file(expect_file);
      if (!doc.is_map() || !doc.has("expect")) doc.fail("expected a mapping with an expect: block");
      const YamlNode e = doc.at("expect");
      if (!e.is_map()) e.fail("expected a mapping of summary metric: bound");
      YAML::Emitter out;
      out << e.raw();
      expect = out.c_str();
      where = expect_file;
    }
    const auto summary = dir / "summary.csv";
    if (!std::filesystem::exists(summary))
      throw InputError(summary.string() + ": no summary (has the study finished? pcavr study ... --out " + dir.string() + ")");
    if (expect.empty()) throw InputError(where + ": no expect: block to check the study against");
    c.lines = check_expectations(expect, summary_metrics(read_text_file(summary), summary.string()), where);
  } catch (const InputError& e) {
    c.error = e.what();
  }
  return c;
}

void assemble_study(const StudySpec& study, const std::filesystem::path& dir, bool plots) {
  const std::vector<Trial> trials = enumerate_trials(study);
  std::string csv = trials_csv_header() + "\n";
  std::vector<std::string> missing;
  for (const auto& t : trials) {
    const std::string row = finished_row(trial_path(dir, t), t);
    if (row.empty()) missing.push_back(t.id);
    else csv += row + "\n";
  }
  if (!missing.empty()) {
    std::string some;
    for (std::size_t i = 0; i < missing.size() && i < 5; ++i) some += (i ? ", " : "") + missing[i];
    throw InputError(dir.string() + ": " + std::to_string(missing.size()) + " of " + std::to_string(trials.size()) +
                     " trials have no result (" + some + (missing.size() > 5 ? ", ..." : "") + ")");
  }
  write_shared_file_atomic(dir / "trials.csv", csv);
  const auto rows = summarise(study, parse_trials(csv, (dir / "trials.csv").string()));
  write_shared_file_atomic(dir / "summary.csv", summary_csv(rows));
  write_shared_file_atomic(dir / "summary.md", summary_md(study, rows));
  write_shared_file_atomic(dir / "comparison.csv", comparison_csv(study, rows));
  if (!plots) return;
  const auto script = source_root() / "scripts" / "plot_study.py";
  const std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + dir.string() + "' >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0)
    std::fprintf(stderr, "pcavr study: warning: plots not written (%s failed; is python3-matplotlib installed?)\n",
                 script.c_str());
}

}  // namespace pcavr::teleop
