#include "teleop/study.hpp"

#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <new>
#include <set>
#include <sstream>

#include "core/config.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "core/json.hpp"
#include "core/rng.hpp"
#include "core/yaml.hpp"
#include "teleop/loop.hpp"
#include "teleop/scenario.hpp"
#include "teleop/study_summary.hpp"

namespace pcavr::teleop {

namespace {

// Settings blocks of a study file that are plain field lists.
struct OperatorsBlock {
  int count = 10;
  std::vector<std::string> profiles{"experienced", "novice"};
  template <class V>
  void visit(V& v) {
    v("count", count, "number of simulated operators", config::Range{1, 999});
    v("profiles", profiles, "profiles, split evenly over the operators in order");
  }
};

struct ReachBlock {
  std::vector<std::string> targets{"target_T1", "target_T2", "target_T3"};
  double duration_s = 30.0;
  template <class V>
  void visit(V& v) {
    v("targets", targets, "target bodies");
    v("duration_s", duration_s, "duration limit of a reach trial (s)", config::Range{0.01, 3600.0});
  }
};

struct FreeBlock {
  FreeTaskSettings* s;
  template <class V>
  void visit(V& v) {
    v("duration_s", s->duration_s, "fixed time of free motion (s)", config::Range{0.01, 3600.0});
    v("waypoints", s->waypoints, "random tour points", config::Range{1, 1000});
    v("speed_m_per_s", s->speed_m_per_s, "tour speed (m/s)", config::Range{1e-3, 2.0});
    v("box_min_m", s->box_min_m, "tour box corner (m, base frame)");
    v("box_max_m", s->box_max_m, "tour box corner (m, base frame)");
    v("start_m", s->start_m, "the scene's start site S (m, base frame)");
  }
};

bool safe_name(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '+')) return false;
  return true;
}

std::string emit_value(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

// {a: {b: 1}, c.d: x} -> ["a.b=1", "c.d=x"] (file order).
void flatten(const YamlNode& node, const std::string& prefix, std::vector<std::string>& out) {
  if (node.is_null()) return;
  if (!node.is_map()) node.fail("expected a mapping of scenario keys to values");
  for (const auto& k : node.keys()) {
    const YamlNode child = node.at(k);
    if (child.is_map()) flatten(child, prefix + k + ".", out);
    else out.push_back(prefix + k + "=" + emit_value(child.raw()));
  }
}

std::uint64_t fnv1a(const std::string& s, std::uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string hex16(std::uint64_t x) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(x));
  return buf;
}

std::string short_target(const std::string& body) {
  return body.rfind("target_", 0) == 0 ? body.substr(7) : body;
}

StudySpec from_node(const YamlNode& node, const std::string& file, const std::string& text) {
  if (!node.is_map()) node.fail("expected a study mapping");
  StudySpec s;
  s.file = file;
  s.text = text;
  bool tasks_given = false;
  for (const auto& key : node.keys()) {
    const YamlNode v = node.at(key);
    if (key == "name") {
      s.name = v.as_string();
      if (!safe_name(s.name)) v.fail("expected a name of letters, digits, _ and +");
    } else if (key == "seed") {
      const long long x = v.as_int();
      if (x < 0) v.fail("expected a seed >= 0");
      s.seed = static_cast<std::uint64_t>(x);
    } else if (key == "scenario") {
      s.scenario = v.as_string();
    } else if (key == "set") {
      flatten(v, "", s.set);
    } else if (key == "operators") {
      OperatorsBlock b;
      config::load_into(v, b);
      if (b.profiles.empty()) v.at("profiles").fail("expected at least one profile");
      for (const auto& p : b.profiles)
        if (p != "experienced" && p != "novice") v.at("profiles").fail("'" + p + "' is not one of: experienced, novice");
      s.operators = b.count;
      s.profiles = b.profiles;
    } else if (key == "repetitions") {
      const long long x = v.as_int();
      if (x < 1 || x > 100000) v.fail("expected repetitions in [1, 100000]");
      s.repetitions = static_cast<int>(x);
    } else if (key == "tasks") {
      tasks_given = true;
      if (!v.is_map()) v.fail("expected a mapping with reach and/or free");
      s.reach = false;
      for (const auto& t : v.keys()) {
        if (t == "reach") {
          ReachBlock b;
          config::load_into(v.at(t), b);
          if (b.targets.empty()) v.at(t).fail("expected at least one target");
          for (const auto& tg : b.targets)
            if (!safe_name(short_target(tg))) v.at(t).at("targets").fail("'" + tg + "': expected letters, digits, _ and +");
          s.reach = true;
          s.targets = b.targets;
          s.reach_duration_s = b.duration_s;
        } else if (t == "free") {
          FreeBlock b{&s.free};
          config::load_into(v.at(t), b);
          s.free.enabled = true;
          for (int i = 0; i < 3; ++i)
            if (!(s.free.box_min_m[i] < s.free.box_max_m[i])) v.at(t).fail("expected box_min_m < box_max_m on every axis");
        } else {
          v.at(t).fail("unknown task '" + t + "' (known: reach = paper 000 Task II, free = Task I)");
        }
      }
    } else if (key == "environments") {
      if (!v.is_map()) v.fail("expected a mapping of environment name to scenario overrides");
      for (const auto& e : v.keys()) {
        if (!safe_name(e)) v.at(e).fail("environment name '" + e + "': expected letters, digits, _ and +");
        StudyEnvironment env;
        env.name = e;
        flatten(v.at(e), "", env.overrides);
        s.environments.push_back(env);
      }
    } else if (key == "baseline") {
      s.baseline = v.as_string();
    } else if (key == "expect") {
      if (!v.is_map()) v.fail("expected a mapping of summary metric: bound");
      YAML::Emitter out;
      out << v.raw();
      s.expect_yaml = out.c_str();
    } else {
      v.fail("unknown key '" + key +
             "' (known keys: name, seed, scenario, set, operators, repetitions, tasks, environments, baseline, expect)");
    }
  }
  if (s.scenario.empty()) throw InputError(file + ": scenario: the base scenario file is required");
  if (s.environments.empty()) throw InputError(file + ": environments: at least one environment is required");
  if (!tasks_given) s.reach = true;
  if (!s.reach && !s.free.enabled) throw InputError(file + ": tasks: expected reach and/or free");
  bool base_found = false;
  for (const auto& e : s.environments) base_found = base_found || e.name == s.baseline;
  if (!base_found) {
    std::string names;
    for (const auto& e : s.environments) names += (names.empty() ? "" : ", ") + e.name;
    throw InputError(file + ": baseline: '" + s.baseline + "' is not one of the environments (" + names + ")");
  }
  return s;
}

std::string fmt_coord(double x) { return format_double(std::round(x * 1e4) / 1e4); }

std::string trial_file_text(const Trial& t, const std::string& row) {
  return "# pcavr study trial " + t.id + " spec " + t.spec_hash + "\n" + trials_csv_header() + "\n" + row + "\n";
}

// The result row of a finished trial, or "" when the file is missing, half-written or stale.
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

std::filesystem::path trial_path(const std::filesystem::path& dir, const Trial& t) { return dir / "trials" / (t.id + ".csv"); }

std::string shell_quote(const std::string& s) {
  bool plain = !s.empty();
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || std::string("/._-=+:,").find(c) != std::string::npos)) plain = false;
  if (plain) return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void run_one(const StudySpec& study, const Trial& t, const std::filesystem::path& dir, bool progress, std::size_t done,
             std::size_t total) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string row = run_trial(study, t);
  write_file_atomic(trial_path(dir, t), trial_file_text(t, row));
  if (progress) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "  [%zu/%zu] %s (%.2f s)\n", done, total, t.id.c_str(), s);
  }
}

}  // namespace

StudySpec parse_study(const std::string& text, const std::string& name) {
  const YamlNode node = YamlNode::parse(text, name);
  return from_node(node, name, text);
}

StudySpec load_study(const std::string& path, const std::vector<std::string>& overrides) {
  YamlNode doc = YamlNode::load_file(path);
  if (!doc.is_map()) doc.fail("expected a study mapping");
  YAML::Node root = doc.raw();
  for (const auto& o : overrides) apply_override(root, o);
  YAML::Emitter out;
  out << root;
  return from_node(YamlNode(root, path, ""), path, std::string(out.c_str()) + "\n");
}

StudySpec load_study_dir(const std::filesystem::path& dir) {
  const auto file = dir / "study.yaml";
  if (!std::filesystem::exists(file)) throw InputError(dir.string() + ": not a study output directory (no study.yaml)");
  return parse_study(read_text_file(file), file.string());
}

int trial_seed(std::uint64_t study_seed, int op, int rep) {
  const std::uint64_t s = mix_seed(mix_seed(study_seed, 1000u + static_cast<std::uint64_t>(op)), static_cast<std::uint64_t>(rep));
  return static_cast<int>(s % 2147483647ull);
}

std::vector<Trial> enumerate_trials(const StudySpec& study) {
  const std::string base_text = read_text_file(resolve_data_path(study.scenario));
  const int width = std::max(2, static_cast<int>(std::to_string(study.operators).size()));
  const int rwidth = std::max(2, static_cast<int>(std::to_string(study.repetitions).size()));
  auto pad = [](int x, int w) {
    std::string s = std::to_string(x);
    return std::string(static_cast<std::size_t>(std::max(0, w - static_cast<int>(s.size()))), '0') + s;
  };
  std::vector<Trial> trials;
  std::vector<std::string> tasks;
  if (study.reach) tasks.push_back("reach");
  if (study.free.enabled) tasks.push_back("free");
  for (const auto& task : tasks) {
    const std::vector<std::string> targets = task == "reach" ? study.targets : std::vector<std::string>{""};
    for (const auto& env : study.environments)
      for (const auto& target : targets)
        for (int op = 0; op < study.operators; ++op)
          for (int rep = 1; rep <= study.repetitions; ++rep) {
            Trial t;
            t.index = trials.size();
            t.task = task;
            t.environment = env.name;
            t.target = task == "reach" ? short_target(target) : "-";
            t.operator_index = op;
            t.operator_name = "op" + pad(op + 1, width);
            const std::size_t np = study.profiles.size();
            t.profile = study.profiles[static_cast<std::size_t>(op) * np / static_cast<std::size_t>(study.operators)];
            t.repetition = rep;
            t.seed = trial_seed(study.seed, op, rep);
            t.id = task + "-" + env.name + (task == "reach" ? "-" + t.target : "") + "-" + t.operator_name + "-r" + pad(rep, rwidth);
            t.overrides = study.set;
            t.overrides.insert(t.overrides.end(), env.overrides.begin(), env.overrides.end());
            t.overrides.push_back("seed=" + std::to_string(t.seed));
            t.overrides.push_back("operator.seed_offset=0");
            if (task == "reach") {
              t.overrides.push_back("task.kind=reach");
              t.overrides.push_back("task.target=" + target);
              t.overrides.push_back("operator.kind=simulated");
              t.overrides.push_back("operator.profile=" + t.profile);
              t.overrides.push_back("duration_s=" + format_double(study.reach_duration_s));
              t.overrides.push_back("stop_when_done=true");
            } else {
              // Task I: a seeded random tour through the workspace that does not avoid objects
              // (paper 000, "Task I": move freely for a fixed time), played by a scripted operator.
              Rng rng = make_rng(static_cast<std::uint64_t>(t.seed), 0xF7EEu);
              std::uniform_real_distribution<double> u(0.0, 1.0);
              const auto& f = study.free;
              std::string pts = "[" + std::string("[") + fmt_coord(study.free.start_m.x()) + "," +
                                fmt_coord(study.free.start_m.y()) + "," + fmt_coord(study.free.start_m.z()) + "]";
              for (int i = 0; i < f.waypoints; ++i) {
                Vec3 p;
                for (int a = 0; a < 3; ++a) p[a] = f.box_min_m[a] + u(rng) * (f.box_max_m[a] - f.box_min_m[a]);
                pts += ",[" + fmt_coord(p.x()) + "," + fmt_coord(p.y()) + "," + fmt_coord(p.z()) + "]";
              }
              pts += "]";
              t.overrides.push_back("task.kind=free");
              t.overrides.push_back("operator.kind=scripted");
              t.overrides.push_back("operator.profile=" + t.profile);
              t.overrides.push_back("operator.frame=world");
              t.overrides.push_back("operator.speed_m_per_s=" + format_double(f.speed_m_per_s));
              t.overrides.push_back("operator.waypoints_m=" + pts);
              t.overrides.push_back("duration_s=" + format_double(f.duration_s));
              t.overrides.push_back("stop_when_done=false");
            }
            std::string spec = base_text;
            for (const auto& o : t.overrides) spec += "\n" + o;
            t.spec_hash = hex16(fnv1a(spec));
            trials.push_back(std::move(t));
          }
  }
  return trials;
}

std::string trials_csv_header() {
  return "trial_id,task,environment,target,operator,profile,repetition,seed,reached,time_s,collisions,link_collisions,"
         "path_length_m,max_force_N,hand_effort_Ns,submovements,final_distance_m,duration_s";
}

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
  const bool timed = t.task == "reach" && m.reached;
  std::ostringstream o;
  o << t.id << ',' << t.task << ',' << t.environment << ',' << t.target << ',' << t.operator_name << ',' << t.profile << ','
    << t.repetition << ',' << t.seed << ',' << (m.reached ? 1 : 0) << ',' << (timed ? format_double(m.time_to_target_s) : "")
    << ',' << m.collisions << ',' << m.link_collisions << ',' << format_double(m.path_length_m) << ','
    << format_double(m.max_force_N) << ',' << format_double(m.hand_effort_Ns) << ',' << m.submovements << ','
    << format_double(m.final_distance_m) << ',' << format_double(m.duration_s);
  return o.str();
}

void write_shared_file_atomic(const std::filesystem::path& path, const std::string& content) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) {
    try {
      if (read_text_file(path) == content) return;
    } catch (const InputError&) {
    }
  }
  // A temporary name of our own, so that concurrent writers never share one.
  std::filesystem::path tmp = path;
  tmp += "." + std::to_string(::getpid()) + ".tmp";
  write_file_atomic(tmp, content);
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw RuntimeError(path.string() + ": cannot move into place: " + ec.message());
  }
}

std::string trial_command(const std::string& exe, const std::string& study_file, const std::vector<std::string>& set,
                          const std::filesystem::path& dir, const Trial& trial) {
  std::string cmd = shell_quote(exe) + " study " + shell_quote(study_file) + " --out " + shell_quote(dir.string()) +
                    " --trial " + trial.id + " --no-plots --quiet";
  for (const auto& s : set) cmd += " --set " + shell_quote(s);
  return cmd;
}

StudyRunReport run_study(const StudySpec& study, const std::filesystem::path& dir, const StudyRunOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  if (opt.shard_n < 1 || opt.shard_k < 1 || opt.shard_k > opt.shard_n)
    throw InputError("--shard K/N: expected 1 <= K <= N, got " + std::to_string(opt.shard_k) + "/" + std::to_string(opt.shard_n));
  if (opt.jobs < 1) throw InputError("--jobs: expected at least 1");
  const std::vector<Trial> trials = enumerate_trials(study);
  make_output_dir(dir / "trials");
  write_shared_file_atomic(dir / "study.yaml", study.text);

  StudyRunReport rep;
  rep.total = trials.size();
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
  // Bad overrides show up here, before any worker starts.
  {
    std::set<std::string> seen;
    for (const Trial* t : pending) {
      const std::string key = t->task + "/" + t->environment;
      if (!seen.insert(key).second) continue;
      try {
        (void)load_scenario(resolve_data_path(study.scenario).string(), t->overrides);
      } catch (const InputError& e) {
        throw InputError(study.file + ": trial " + t->id + ": " + e.what());
      }
    }
  }

  const std::size_t n = pending.size();
  const int workers = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(opt.jobs), n));
  if (workers <= 1) {
    for (std::size_t i = 0; i < n; ++i) run_one(study, *pending[i], dir, opt.progress, i + 1, n);
  } else {
    // Worker processes (MuJoCo's XML loader keeps global state, so trials run in processes, not
    // threads). They take the next trial from a counter in shared memory; a worker dies with its
    // parent, so a killed study leaves only whole trial files behind.
    static_assert(std::atomic<std::size_t>::is_always_lock_free);
    void* mem = ::mmap(nullptr, 2 * sizeof(std::atomic<std::size_t>), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (mem == MAP_FAILED) throw RuntimeError("study: cannot map shared memory for the workers");
    auto* next = new (mem) std::atomic<std::size_t>(0);
    auto* done = new (static_cast<std::atomic<std::size_t>*>(mem) + 1) std::atomic<std::size_t>(0);
    const pid_t parent = ::getpid();
    std::fflush(nullptr);
    std::vector<pid_t> pids;
    for (int w = 0; w < workers; ++w) {
      const pid_t pid = ::fork();
      if (pid < 0) {
        for (pid_t p : pids) ::kill(p, SIGKILL);
        throw RuntimeError("study: cannot start a worker process");
      }
      if (pid == 0) {
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (::getppid() != parent) ::_exit(3);
        int code = 0;
        try {
          for (std::size_t i = next->fetch_add(1); i < n; i = next->fetch_add(1)) {
            const Trial& t = *pending[i];
            const auto t0 = std::chrono::steady_clock::now();
            const std::string row = run_trial(study, t);
            write_file_atomic(trial_path(dir, t), trial_file_text(t, row));
            const std::size_t k = done->fetch_add(1) + 1;
            if (opt.progress)
              std::fprintf(stderr, "  [%zu/%zu] %s (%.2f s)\n", k, n, t.id.c_str(),
                           std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
          }
        } catch (const std::exception& e) {
          std::fprintf(stderr, "pcavr study: worker %d: %s\n", w + 1, e.what());
          code = 3;
        }
        std::fflush(nullptr);
        ::_exit(code);
      }
      pids.push_back(pid);
    }
    bool failed = false;
    for (pid_t p : pids) {
      int status = 0;
      while (::waitpid(p, &status, 0) < 0 && errno == EINTR) {
      }
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) failed = true;
    }
    ::munmap(mem, 2 * sizeof(std::atomic<std::size_t>));
    if (failed) throw RuntimeError("study: a worker process failed (see its message above); finished trials are kept");
  }
  rep.ran = n;

  for (const auto& t : trials)
    if (!finished_row(trial_path(dir, t), t).empty()) ++rep.complete;
  if (rep.complete == rep.total) {
    assemble_study(study, dir, opt.plots);
    rep.assembled = true;
  }
  rep.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return rep;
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
