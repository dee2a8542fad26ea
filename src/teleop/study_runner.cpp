#include "teleop/study_runner.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "core/json.hpp"
#include "core/worker_pool.hpp"
#include "sim/model_cache.hpp"
#include "teleop/loop.hpp"
#include "teleop/scenario.hpp"
#include "teleop/study_summary.hpp"

namespace pcavr::teleop {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Runs one trial and stores its result file; returns the wall time it took (s).
double run_and_store(const StudySpec& study, const Trial& t, const std::filesystem::path& dir) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string row = run_trial(study, t);
  write_file_atomic(trial_path(dir, t), trial_file_text(t, row));
  return seconds_since(t0);
}

void print_progress(std::size_t done, std::size_t total, const Trial& t, double wall_s) {
  std::fprintf(stderr, "  [%zu/%zu] %s (%.2f s)\n", done, total, t.id.c_str(), wall_s);
}

void check_options(const StudyRunOptions& opt) {
  if (opt.shard_n < 1 || opt.shard_k < 1 || opt.shard_k > opt.shard_n)
    throw InputError("--shard K/N: expected 1 <= K <= N, got " + std::to_string(opt.shard_k) + "/" + std::to_string(opt.shard_n));
  if (opt.jobs < 1) throw InputError("--jobs: expected at least 1");
}

// The trials of this invocation (its shard, or --trial) without a result yet; counts the
// selected and the skipped ones in `rep`.
std::vector<const Trial*> pending_trials(const std::vector<Trial>& trials, const std::filesystem::path& dir,
                                         const StudyRunOptions& opt, StudyRunReport& rep) {
  std::vector<const Trial*> pending;
  bool only_found = opt.only.empty();
  for (const auto& t : trials) {
    if (!opt.only.empty()) {
      if (t.id != opt.only) continue;
      only_found = true;
    } else if (t.index % static_cast<std::size_t>(opt.shard_n) != static_cast<std::size_t>(opt.shard_k - 1)) {
      continue;
    }
    ++rep.selected;
    if (!finished_row(trial_path(dir, t), t).empty()) ++rep.skipped;
    else pending.push_back(&t);
  }
  if (!only_found) throw InputError("--trial " + opt.only + ": the study has no such trial (see --list)");
  return pending;
}

// Loads the scenario of the first pending trial of every task and environment, so that bad
// overrides show up before any worker starts.
void check_overrides(const StudySpec& study, const std::vector<const Trial*>& pending) {
  std::set<std::string> seen;
  for (const Trial* t : pending) {
    if (!seen.insert(std::string(config::name_of(t->task)) + "/" + t->environment).second) continue;
    try {
      (void)load_scenario(resolve_data_path(study.scenario).string(), t->overrides);
    } catch (const InputError& e) {
      throw InputError(study.file + ": trial " + t->id + ": " + e.what());
    }
  }
}

// Worker processes (core/worker_pool.hpp), each with the model cache on: the scene compiled, its
// data and its cloud made once per worker. A killed study leaves only whole trial files behind.
void run_in_workers(const StudySpec& study, const std::vector<const Trial*>& pending, const std::filesystem::path& dir,
                    bool progress, int workers) {
  const std::size_t n = pending.size();
  const SharedBlock<std::atomic<std::size_t>> done;
  WorkerPoolOptions po;
  po.workers = workers;
  po.init = [] { sim::set_model_cache(true); };
  po.on_error = [](const std::exception& e) {
    std::fprintf(stderr, "pcavr study: worker (pid %d): %s\n", static_cast<int>(::getpid()), e.what());
    return 3;
  };
  const WorkerPoolResult r = run_worker_pool(
      n,
      [&](std::size_t i) {
        const double wall_s = run_and_store(study, *pending[i], dir);
        const std::size_t k = done->fetch_add(1) + 1;
        if (progress) print_progress(k, n, *pending[i], wall_s);
      },
      po);
  if (r.worst_exit != 0) throw RuntimeError("study: a worker process failed (see its message above); finished trials are kept");
}

}  // namespace

std::string run_trial(const StudySpec& study, const Trial& t) {
  const std::string base = resolve_data_path(study.scenario).string();
  Scenario sc;
  try {
    sc = load_scenario(base, t.overrides);
  } catch (const InputError& e) {
    throw InputError(study.file + ": trial " + t.id + ": " + e.what());
  }
  RunOptions opt;
  opt.record = false;
  const RunMetrics m = run_scenario(sc, opt).metrics;
  const bool timed = t.task == TaskKind::kReach && m.reached;
  std::ostringstream o;
  o << t.id << ',' << config::name_of(t.task) << ',' << t.environment << ',' << t.target << ',' << t.operator_name << ',' << t.profile << ','
    << t.repetition << ',' << t.seed << ',' << (m.reached ? 1 : 0) << ',' << (timed ? format_double(m.proxy_time_to_target_s) : "") << ','
    << (timed ? format_double(m.time_to_target_s) : "")
    << ',' << m.collisions << ',' << m.link_collisions << ',' << format_double(m.path_length_m) << ','
    << format_double(m.max_force_N) << ',' << format_double(m.hand_effort_Ns) << ',' << m.submovements << ','
    << format_double(m.final_distance_m) << ',' << format_double(m.duration_s) << ','
    << (m.primary_reach_s >= 0 ? format_double(m.primary_reach_s) : "");
  return o.str();
}

StudyRunReport run_study(const StudySpec& study, const std::filesystem::path& dir, const StudyRunOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  check_options(opt);
  const std::vector<Trial> trials = enumerate_trials(study);
  make_output_dir(dir / "trials");
  write_shared_file_atomic(dir / "study.yaml", study.text);

  StudyRunReport rep;
  rep.total = trials.size();
  const std::vector<const Trial*> pending = pending_trials(trials, dir, opt, rep);
  check_overrides(study, pending);
  const std::size_t n = pending.size();
  const int workers = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(opt.jobs), n));
  if (workers <= 1) {
    // The scene compiled, its data and its cloud made once for the whole run (as in a worker).
    struct CacheScope {
      bool was = sim::model_cache_enabled();
      CacheScope() { sim::set_model_cache(true); }
      ~CacheScope() { sim::set_model_cache(was); }
    } cache_scope;
    for (std::size_t i = 0; i < n; ++i) {
      const double wall_s = run_and_store(study, *pending[i], dir);
      if (opt.progress) print_progress(i + 1, n, *pending[i], wall_s);
    }
  } else {
    run_in_workers(study, pending, dir, opt.progress, workers);
  }
  rep.ran = n;

  for (const auto& t : trials)
    if (!finished_row(trial_path(dir, t), t).empty()) ++rep.complete;
  if (rep.complete == rep.total) {
    assemble_study(study, dir, opt.plots);
    rep.assembled = true;
  }
  rep.wall_s = seconds_since(wall0);
  return rep;
}

void merge_studies(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out, bool plots) {
  if (dirs.empty()) throw InputError("merge: expected one or more study output directories");
  const StudySpec study = load_study_dir(dirs.front());
  for (std::size_t i = 1; i < dirs.size(); ++i) {
    const StudySpec other = load_study_dir(dirs[i]);
    if (other.text != study.text)
      throw InputError(dirs[i].string() + "/study.yaml differs from " + dirs.front().string() +
                       "/study.yaml: the directories hold different studies");
  }
  make_output_dir(out / "trials");
  write_shared_file_atomic(out / "study.yaml", study.text);
  std::error_code ec;
  for (const auto& t : enumerate_trials(study)) {
    if (!finished_row(trial_path(out, t), t).empty()) continue;
    for (const auto& d : dirs) {
      if (std::filesystem::equivalent(d, out, ec)) continue;
      const std::string row = finished_row(trial_path(d, t), t);
      if (row.empty()) continue;
      write_file_atomic(trial_path(out, t), trial_file_text(t, row));
      break;
    }
  }
  assemble_study(study, out, plots);
}

}  // namespace pcavr::teleop
