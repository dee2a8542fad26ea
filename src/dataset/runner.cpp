#include "dataset/runner.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <opencv2/core/utility.hpp>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/json.hpp"
#include "core/worker_pool.hpp"
#include "dataset/episode.hpp"
#include "dataset/episode_file.hpp"
#include "dataset/h5.hpp"
#include "dataset/preview.hpp"
#include "dataset/tum_layout.hpp"

namespace pcavr::dataset {

namespace {

namespace fs = std::filesystem;

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// A process that still runs (a zombie, which a container's init may never reap, does not).
bool process_alive(pid_t pid) {
  if (pid <= 0) return false;
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat;
  if (!std::getline(in, stat)) return ::kill(pid, 0) == 0 || errno != ESRCH;
  const auto close = stat.rfind(')');
  const char state = close != std::string::npos && close + 2 < stat.size() ? stat[close + 2] : '?';
  return state != 'Z' && state != 'X';
}

// Temporary files and folders (.<name>.tmp.<pid>, <name>.partial-<pid>) of processes that no
// longer run: a killed run's half-written episodes, previews and TUM folders.
void remove_stale_temporaries(const fs::path& episodes) {
  if (!fs::is_directory(episodes)) return;
  for (const auto& e : fs::directory_iterator(episodes)) {
    const std::string n = e.path().filename().string();
    const auto tmp = n.rfind(".tmp."), partial = n.rfind(".partial-");
    const char* pid_text = nullptr;
    if (!n.empty() && n[0] == '.' && tmp != std::string::npos) pid_text = n.c_str() + tmp + 5;
    else if (partial != std::string::npos) pid_text = n.c_str() + partial + 9;
    if (!pid_text) continue;
    const pid_t pid = static_cast<pid_t>(std::atol(pid_text));
    if (pid > 0 && !process_alive(pid)) fs::remove_all(e.path());
  }
}

struct Shared {
  std::atomic<long> redraws{0};
  std::atomic<long> samples{0};
  std::atomic<long long> bytes{0};
  std::atomic<int> done{0};
};

// Where an episode's generated world lives while it runs: DIR/.work/<pid>_<index>.
std::string work_dir(const fs::path& dir, int index) {
  return (dir / ".work" / (std::to_string(::getpid()) + "_" + std::to_string(index))).string();
}

// Work folders of processes that no longer run.
void remove_stale_work(const fs::path& work) {
  if (!fs::is_directory(work)) return;
  for (const auto& e : fs::directory_iterator(work)) {
    const pid_t pid = static_cast<pid_t>(std::atol(e.path().filename().c_str()));
    if (pid > 0 && !process_alive(pid)) fs::remove_all(e.path());
  }
}

void run_one(const DatasetSpec& spec, const fs::path& dir, int index, Shared& sh, int n_pending, bool progress) {
  EpisodeData e = run_episode(spec, index, work_dir(dir, index));
  // The side outputs first: the episode file marks the episode done.
  if (e.has_camera && spec.record.camera.preview_mp4) {
    char name[40];
    std::snprintf(name, sizeof name, "demo_%06d.mp4", index);
    write_preview_mp4(dir / "previews" / name, e.camera, spec.record.camera.rate_hz);
  }
  if (e.has_camera && spec.record.camera.tum) write_tum_episode(dir / "tum" / demo_name(index), e.camera);
  const fs::path path = episode_path(dir, index);
  write_episode_file(path, spec, e);
  if (e.has_camera) recycle_camera_data(std::move(e.camera));
  sh.redraws += e.world.draw.redraws;
  sh.samples += static_cast<long>(e.rows);
  sh.bytes += static_cast<long long>(fs::file_size(path));
  const int done = ++sh.done;
  if (progress)
    std::fprintf(stderr, "  [%d/%d] demo_%d %s %s %s %s: %s, %zu rows, %d redraws, %.1f s\n", done, n_pending, index, e.plan.task.c_str(),
                 e.plan.target.c_str(), e.plan.environment.c_str(), e.plan.profile.c_str(), e.success ? "success" : "no success", e.rows,
                 e.world.draw.redraws, e.wall_s);
}

// The pending episodes in worker processes (core/worker_pool.hpp): an InputError ends a worker
// with exit code 2, anything else with 3.
void run_in_workers(const DatasetSpec& spec, const fs::path& dir, const std::vector<int>& pending, Shared& sh, int workers,
                    bool progress) {
  WorkerPoolOptions po;
  po.workers = workers;
  po.on_error = [](const std::exception& e) {
    std::fprintf(stderr, "pcavr dataset: error: %s\n", e.what());
    return dynamic_cast<const InputError*>(&e) ? 2 : 3;
  };
  const int n = static_cast<int>(pending.size());
  const WorkerPoolResult r =
      run_worker_pool(pending.size(), [&](std::size_t k) { run_one(spec, dir, pending[k], sh, n, progress); }, po);
  if (r.worst_exit == 2) throw InputError(spec.file + ": an episode's input was rejected (message above); finished episodes are kept");
  if (r.worst_exit != 0) throw RuntimeError("dataset: a worker process failed (message above); finished episodes are kept");
}

// A shard's preview and TUM folder of episode `index`, when it has them (before the episode file).
void copy_side_outputs(const fs::path& from, const fs::path& to, int index) {
  char name[40];
  std::snprintf(name, sizeof name, "demo_%06d.mp4", index);
  const fs::path mp4 = from / "previews" / name;
  if (fs::exists(mp4)) {
    fs::create_directories(to / "previews");
    const fs::path tmp = temporary_path(to / "previews" / name);
    fs::copy_file(mp4, tmp, fs::copy_options::overwrite_existing);
    fs::rename(tmp, to / "previews" / name);
  }
  const fs::path tum = from / "tum" / demo_name(index);
  if (fs::is_directory(tum)) {
    const fs::path part = (to / "tum" / demo_name(index)).string() + ".partial-" + std::to_string(::getpid());
    fs::create_directories(to / "tum");
    fs::remove_all(part);
    fs::copy(tum, part, fs::copy_options::recursive);
    fs::remove_all(to / "tum" / demo_name(index));
    fs::rename(part, to / "tum" / demo_name(index));
  }
}

}  // namespace

void claim_output_dir(const fs::path& dir, const DatasetSpec& spec) {
  const fs::path yaml = dir / "dataset.yaml";
  if (fs::exists(yaml)) {
    if (read_text_file(yaml) != spec.text)
      throw InputError(dir.string() + ": holds another dataset (its dataset.yaml differs from " + spec.file +
                       " as run); use a new --out folder, or the same spec and options to resume");
  } else if (fs::exists(dir)) {
    if (!fs::is_directory(dir)) throw InputError(dir.string() + ": exists and is not a folder");
    if (!fs::is_empty(dir)) throw InputError(dir.string() + ": is not empty and holds no dataset.yaml; use a new --out folder");
  }
  make_output_dir(dir / "episodes");
  write_shared_file_atomic(yaml, spec.text);
}

void assemble_dataset(const DatasetSpec& spec, const fs::path& dir) {
  write_index_file(dir, spec);
  Json j = Json::object();
  j["name"] = spec.name;
  j["format"] = kFormat;
  j["spec_hash"] = spec_hash(spec);
  j["episodes"] = spec.episodes;
  long long total = 0, successes = 0, redraws = 0;
  Json eps = Json::array();
  for (int i = 0; i < spec.episodes; ++i) {
    const H5File f = H5File::open_read(episode_path(dir, i).string());
    const std::string g = "data/" + demo_name(i);
    const auto n = static_cast<long long>(f.attr_double(g, "num_samples"));
    const bool ok = f.attr_double(g, "success") > 0.5;
    total += n;
    successes += ok ? 1 : 0;
    redraws += static_cast<long long>(f.attr_double(g, "world_redraws"));
    Json e = Json::object();
    e["demo"] = demo_name(i);
    e["file"] = fs::relative(episode_path(dir, i), dir).string();
    e["task"] = f.attr_string(g, "task");
    e["target"] = f.attr_string(g, "target");
    e["environment"] = f.attr_string(g, "environment");
    e["operator_profile"] = f.attr_string(g, "operator_profile");
    e["num_samples"] = n;
    e["success"] = ok;
    e["world_redraws"] = static_cast<long long>(f.attr_double(g, "world_redraws"));
    eps.push_back(e);
  }
  j["total_samples"] = total;
  j["success_rate"] = spec.episodes ? static_cast<double>(successes) / spec.episodes : 0.0;
  j["world_redraws"] = redraws;
  j["list"] = eps;
  write_file_atomic(dir / "summary.json", j.dump() + "\n");
}

DatasetRunReport run_dataset(const DatasetSpec& spec, const fs::path& dir, const DatasetRunOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  if (opt.jobs < 1) throw InputError("--jobs: expected at least 1");
  if (opt.shard_n < 1 || opt.shard_k < 1 || opt.shard_k > opt.shard_n) throw InputError("--shard: expected K/N with 1 <= K <= N");
  check_episode_inputs(spec);  // bad scenario keys fail before anything is written
  claim_output_dir(dir, spec);
  for (const char* sub : {"episodes", "previews", "tum"}) remove_stale_temporaries(dir / sub);
  remove_stale_work(dir / ".work");
  DatasetRunReport rep;
  rep.total = spec.episodes;
  std::vector<int> pending;
  for (int i = 0; i < spec.episodes; ++i) {
    if (i % opt.shard_n != opt.shard_k - 1) continue;
    ++rep.selected;
    if (episode_file_valid(episode_path(dir, i), spec, i)) ++rep.skipped;
    else pending.push_back(i);
  }
  static_assert(std::atomic<long long>::is_always_lock_free);
  const SharedBlock<Shared> sh;  // the workers' counters
  const int workers = std::min<int>(opt.jobs, static_cast<int>(pending.size()));
  // OpenCV's own threads (the marker detection, colour conversions) hand work off and spin beside
  // each episode's: about 1 % more CPU in a camera dataset. Its parallelism is the workers'.
  // The same results; a thread count the user set (OPENCV_FOR_THREADS_NUM) is kept.
  if (!std::getenv("OPENCV_FOR_THREADS_NUM")) cv::setNumThreads(1);
  if (workers <= 1) {
    for (int i : pending) run_one(spec, dir, i, *sh, static_cast<int>(pending.size()), opt.progress);
  } else {
    run_in_workers(spec, dir, pending, *sh, workers, opt.progress);
  }
  rep.ran = sh->done.load();
  rep.redraws = sh->redraws.load();
  rep.samples = sh->samples.load();
  rep.bytes = static_cast<std::uintmax_t>(sh->bytes.load());
  for (int i = 0; i < spec.episodes; ++i) rep.complete += fs::exists(episode_path(dir, i)) ? 1 : 0;
  if (rep.complete == rep.total) {
    assemble_dataset(spec, dir);
    rep.assembled = true;
  }
  std::error_code ec;
  if (fs::is_directory(dir / ".work") && fs::is_empty(dir / ".work", ec)) fs::remove(dir / ".work", ec);
  rep.wall_s = since(t0);
  return rep;
}

DatasetRunReport merge_datasets(const std::vector<fs::path>& dirs, const fs::path& out) {
  const auto t0 = std::chrono::steady_clock::now();
  if (dirs.empty()) throw InputError("merge: expected one or more dataset folders");
  std::string text;
  for (const auto& d : dirs) {
    const fs::path y = d / "dataset.yaml";
    if (!fs::exists(y)) throw InputError(d.string() + ": not a dataset folder (no dataset.yaml)");
    const std::string t = read_text_file(y);
    if (!text.empty() && t != text) throw InputError(d.string() + ": holds another dataset than " + dirs.front().string() + " (dataset.yaml differs)");
    text = t;
  }
  const DatasetSpec spec = parse_dataset_spec(text, (dirs.front() / "dataset.yaml").string());
  DatasetSpec as_run = spec;
  as_run.text = text;
  claim_output_dir(out, as_run);
  DatasetRunReport rep;
  rep.total = spec.episodes;
  for (int i = 0; i < spec.episodes; ++i) {
    const fs::path dst = episode_path(out, i);
    if (episode_file_valid(dst, as_run, i)) continue;
    for (const auto& d : dirs) {
      const fs::path src = episode_path(d, i);
      if (!episode_file_valid(src, as_run, i)) continue;
      const fs::path tmp = temporary_path(dst);
      copy_side_outputs(d, out, i);
      fs::copy_file(src, tmp, fs::copy_options::overwrite_existing);
      fs::rename(tmp, dst);
      ++rep.ran;
      break;
    }
  }
  for (int i = 0; i < spec.episodes; ++i) rep.complete += fs::exists(episode_path(out, i)) ? 1 : 0;
  if (rep.complete == rep.total) {
    assemble_dataset(as_run, out);
    rep.assembled = true;
  }
  rep.wall_s = since(t0);
  return rep;
}

}  // namespace pcavr::dataset
