// pcavr study: a 2-operator, 1-repetition study (tests/teleop/data/study_small.yaml, 8 trials)
// run once with two worker processes is the reference; its summary is recomputed from
// trials.csv here, shards merged must equal it byte for byte, and a study killed mid-run and
// rerun must complete with every trial exactly once and the same bytes.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "core/error.hpp"
#include "core/files.hpp"
#include "teleop/study_runner.hpp"
#include "teleop/study_spec.hpp"
#include "teleop/study_summary.hpp"

namespace pcavr::teleop {
namespace {

namespace fs = std::filesystem;

const char* kStudy = "tests/teleop/data/study_small.yaml";
const char* kOutputs[] = {"trials.csv", "summary.csv", "summary.md", "comparison.csv", "study.yaml"};

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("pcavr_study_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

StudyRunOptions quiet(int jobs = 1) {
  StudyRunOptions o;
  o.jobs = jobs;
  o.plots = false;
  o.progress = false;
  return o;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

class StudyTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ref_ = new fs::path(temp_dir("reference"));
    const StudySpec s = load_study(kStudy);
    report_ = run_study(s, *ref_, quiet(2));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*ref_);
    delete ref_;
  }
  static fs::path* ref_;
  static StudyRunReport report_;
};
fs::path* StudyTest::ref_ = nullptr;
StudyRunReport StudyTest::report_;

TEST_F(StudyTest, RunsEveryTrialOnceAndAssemblesTheOutputs) {
  EXPECT_EQ(report_.total, 8u);
  EXPECT_EQ(report_.ran, 8u);
  EXPECT_TRUE(report_.assembled);
  for (const char* f : kOutputs) EXPECT_TRUE(fs::exists(*ref_ / f)) << f;
  const auto rows = lines(read_text_file(*ref_ / "trials.csv"));
  ASSERT_EQ(rows.size(), 9u);  // header + 8 trials
  EXPECT_EQ(rows[0], trials_csv_header());
  std::set<std::string> ids;
  for (std::size_t i = 1; i < rows.size(); ++i) ids.insert(fields(rows[i])[0]);
  EXPECT_EQ(ids.size(), 8u);
  // Enumeration order: task, environment, target, operator, repetition.
  EXPECT_EQ(fields(rows[1])[0], "reach-I-T1-op01-r01");
  EXPECT_EQ(fields(rows[8])[0], "free-II-op02-r01");
}

TEST_F(StudyTest, SummaryEqualsStatisticsRecomputedFromTrialsCsv) {
  const auto trials = lines(read_text_file(*ref_ / "trials.csv"));
  const auto head = fields(trials[0]);
  auto col = [&](const std::string& n) { return static_cast<std::size_t>(std::find(head.begin(), head.end(), n) - head.begin()); };
  // Recompute the pooled ("all" profiles) mean and sample sd of time and collisions by hand.
  struct Acc {
    std::vector<double> time, coll;
  };
  std::map<std::string, Acc> acc;
  for (std::size_t i = 1; i < trials.size(); ++i) {
    const auto f = fields(trials[i]);
    Acc& a = acc[f[col("task")] + "." + f[col("environment")] + "." + f[col("target")]];
    if (!f[col("time_s")].empty()) a.time.push_back(std::stod(f[col("time_s")]));
    a.coll.push_back(std::stod(f[col("collisions")]));
  }
  auto mean = [](const std::vector<double>& x) {
    double s = 0;
    for (double v : x) s += v;
    return s / static_cast<double>(x.size());
  };
  auto sd = [&](const std::vector<double>& x) {
    if (x.size() < 2) return 0.0;
    const double m = mean(x);
    double q = 0;
    for (double v : x) q += (v - m) * (v - m);
    return std::sqrt(q / static_cast<double>(x.size() - 1));
  };
  const auto summary = lines(read_text_file(*ref_ / "summary.csv"));
  const auto sh = fields(summary[0]);
  auto scol = [&](const std::string& n) { return static_cast<std::size_t>(std::find(sh.begin(), sh.end(), n) - sh.begin()); };
  int checked = 0;
  std::map<std::string, double> base_time, base_coll;
  for (std::size_t i = 1; i < summary.size(); ++i) {
    const auto f = fields(summary[i]);
    if (f[scol("profile")] != "all") continue;
    const std::string key = f[scol("task")] + "." + f[scol("environment")] + "." + f[scol("target")];
    ASSERT_TRUE(acc.count(key)) << key;
    const Acc& a = acc[key];
    EXPECT_EQ(std::stoi(f[scol("trials")]), static_cast<int>(a.coll.size())) << key;
    EXPECT_NEAR(std::stod(f[scol("collisions_mean")]), mean(a.coll), 1e-12) << key;
    EXPECT_NEAR(std::stod(f[scol("collisions_sd")]), sd(a.coll), 1e-12) << key;
    if (!a.time.empty()) {
      EXPECT_NEAR(std::stod(f[scol("time_mean_s")]), mean(a.time), 1e-12) << key;
      EXPECT_NEAR(std::stod(f[scol("time_sd_s")]), sd(a.time), 1e-12) << key;
    } else {
      EXPECT_TRUE(f[scol("time_mean_s")].empty()) << key;
    }
    if (f[scol("environment")] == "I" && !a.time.empty()) base_time[f[scol("task")] + f[scol("target")]] = mean(a.time);
    if (f[scol("environment")] == "II" && f[scol("task")] == "reach" && !a.time.empty()) {
      const double b = base_time[f[scol("task")] + f[scol("target")]];
      ASSERT_GT(b, 0);
      EXPECT_NEAR(std::stod(f[scol("time_reduction_pct")]), 100.0 * (b - mean(a.time)) / b, 1e-9) << key;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 4);  // reach I/II T1, free I/II
}

TEST_F(StudyTest, ShardedInThreeAndMergedEqualsTheSingleRunByteForByte) {
  const StudySpec s = load_study(kStudy);
  std::vector<fs::path> shards;
  for (int k = 1; k <= 3; ++k) {
    shards.push_back(temp_dir("shard" + std::to_string(k)));
    StudyRunOptions o = quiet(1);
    o.shard_k = k;
    o.shard_n = 3;
    const StudyRunReport r = run_study(s, shards.back(), o);
    EXPECT_FALSE(r.assembled) << "a shard alone is not the whole study";
    EXPECT_EQ(r.ran, k == 3 ? 2u : 3u);  // trials 0..7 modulo 3
  }
  const fs::path merged = temp_dir("merged");
  merge_studies(shards, merged, false);
  for (const char* f : kOutputs)
    EXPECT_EQ(read_text_file(merged / f), read_text_file(*ref_ / f)) << f << " differs from the single run";
  for (const auto& d : shards) fs::remove_all(d);
  fs::remove_all(merged);
}

TEST_F(StudyTest, KilledMidRunThenRerunCompletesWithEveryTrialExactlyOnce) {
  const StudySpec s = load_study(kStudy);
  const fs::path dir = temp_dir("killed");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      run_study(s, dir, quiet(1));
    } catch (...) {
    }
    ::_exit(0);
  }
  // Kill the study as soon as its first trial result is on disk.
  auto finished = [&] {
    std::size_t n = 0;
    std::error_code ec;
    if (!fs::exists(dir / "trials", ec)) return n;
    for (const auto& e : fs::directory_iterator(dir / "trials", ec))
      if (e.path().extension() == ".csv") ++n;
    return n;
  };
  const auto t0 = std::chrono::steady_clock::now();
  while (finished() < 1 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  const std::size_t before = finished();
  ASSERT_GE(before, 1u);
  ASSERT_LT(before, 8u) << "the study finished before it could be killed";
  EXPECT_FALSE(fs::exists(dir / "trials.csv"));
  // What a kill during a write could leave: a temporary file, and a result file cut short.
  write_file_atomic(dir / "trials" / "reach-II-T1-op01-r01.csv.partial", "# pcavr study trial reach-II-T1");
  if (!fs::exists(dir / "trials" / "free-I-op02-r01.csv")) {
    std::ofstream cut(dir / "trials" / "free-I-op02-r01.csv");
    cut << "# pcavr study trial free-I-op02-r01 spec 0\ntrial_id,task";
  }
  const StudyRunReport r = run_study(s, dir, quiet(1));
  EXPECT_EQ(r.skipped, before);
  EXPECT_EQ(r.ran, 8u - before);
  EXPECT_TRUE(r.assembled);
  for (const char* f : kOutputs) EXPECT_EQ(read_text_file(dir / f), read_text_file(*ref_ / f)) << f;
  // A rerun of a finished study runs nothing.
  const StudyRunReport again = run_study(s, dir, quiet(1));
  EXPECT_EQ(again.ran, 0u);
  EXPECT_EQ(again.skipped, 8u);
  fs::remove_all(dir);
}

TEST_F(StudyTest, CheckHoldsTheSummaryToTheStudysExpectBlock) {
  const ScenarioCheck pass = check_study(*ref_);
  EXPECT_TRUE(pass.error.empty()) << pass.error;
  ASSERT_EQ(pass.lines.size(), 2u);
  EXPECT_TRUE(pass.pass());
  const ScenarioCheck fail = check_study(*ref_, "tests/teleop/data/study_small_failing.yaml");
  EXPECT_TRUE(fail.error.empty()) << fail.error;
  ASSERT_EQ(fail.lines.size(), 1u);
  EXPECT_FALSE(fail.pass());
  const ScenarioCheck none = check_study(temp_dir("nothing"));
  EXPECT_NE(none.error.find("study.yaml"), std::string::npos) << none.error;
}

TEST(StudySeeds, TrialSeedDependsOnOperatorAndRepetitionOnly) {
  const StudySpec one = load_study(kStudy);
  // More repetitions and targets (not more operators: the profiles split over the count).
  const StudySpec three = load_study(kStudy, {"repetitions=3", "tasks.reach.targets=[target_T1, target_T2]"});
  const auto a = enumerate_trials(one);
  const auto b = enumerate_trials(three);
  ASSERT_EQ(a.size(), 8u);
  ASSERT_EQ(b.size(), 2u * 2u * 2u * 3u + 2u * 2u * 3u);
  std::map<std::string, const Trial*> by_id;
  for (const auto& t : b) by_id[t.id] = &t;
  for (const auto& t : a) {
    // Same trial in a bigger study: same seed, same overrides, same spec (so results carry over).
    ASSERT_TRUE(by_id.count(t.id)) << t.id;
    EXPECT_EQ(by_id[t.id]->seed, t.seed) << t.id;
    EXPECT_EQ(by_id[t.id]->spec_hash, t.spec_hash) << t.id;
  }
  std::set<int> seeds;
  for (const auto& t : b) {
    EXPECT_EQ(t.seed, trial_seed(7, t.operator_index, t.repetition));
    seeds.insert(t.seed);
  }
  EXPECT_EQ(seeds.size(), 2u * 3u) << "every operator x repetition has its own seed";
}

TEST(StudyFile, BadStudyFilesNameFileLineAndKey) {
  try {
    load_study("tests/teleop/data/study_unknown_key.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("study_unknown_key.yaml:6"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("repetition"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_study(kStudy, {"baseline=III"}), InputError);
  EXPECT_THROW(load_study(kStudy, {"operators.profiles=[expert]"}), InputError);
  EXPECT_THROW(load_study(kStudy, {"repetitions=0"}), InputError);
  // A bad scenario override fails before any trial runs, naming the study and the trial.
  const StudySpec bad = load_study(kStudy, {"environments.II.duration_sx=3"});
  const fs::path dir = temp_dir("bad");
  try {
    run_study(bad, dir, quiet(1));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("duration_sx"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("reach-II-T1"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(StudyFile, DefaultPaperStudyHas600TaskIITrials) {
  const auto trials = enumerate_trials(load_study("config/study/paper.yaml"));
  EXPECT_EQ(trials.size(), 600u);
  std::map<std::string, int> per_profile;
  for (const auto& t : trials) {
    EXPECT_EQ(t.task, TaskKind::kReach);
    ++per_profile[t.profile];
  }
  EXPECT_EQ(per_profile["experienced"], 300);
  EXPECT_EQ(per_profile["novice"], 300);
}

}  // namespace
}  // namespace pcavr::teleop
