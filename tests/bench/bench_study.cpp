// The default study's Task II (config/study/paper.yaml: 10 operators x 3 targets x 2
// environments x 10 repetitions = 600 trials) on all cores, from an empty output directory.
// Target (issue 7): <= 3 minutes on the 2-core machine. One iteration (it takes minutes):
//
//   build/tests/bench/bench_study                       # the whole 600-trial study
//   PCAVR_BENCH_STUDY_SET="repetitions=1" build/tests/bench/bench_study   # 60 trials
//
// Counters: trials, trials_per_s, and wall seconds per trial per worker.
#include <benchmark/benchmark.h>

#include "bench/bench_main.hpp"
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <thread>

#include "teleop/study_runner.hpp"

namespace {

std::vector<std::string> extra_set() {
  std::vector<std::string> out;
  if (const char* env = std::getenv("PCAVR_BENCH_STUDY_SET")) {
    std::istringstream in(env);
    for (std::string s; in >> s;) out.push_back(s);
  }
  return out;
}

void BM_PaperStudyTaskII(benchmark::State& state) {
  using namespace pcavr::teleop;
  const StudySpec study = load_study("config/study/paper.yaml", extra_set());
  const int jobs = static_cast<int>(state.range(0));
  std::size_t trials = 0;
  for (auto _ : state) {
    const auto dir = std::filesystem::temp_directory_path() / ("pcavr_bench_study_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    StudyRunOptions opt;
    opt.jobs = jobs;
    opt.plots = false;
    opt.progress = false;
    const StudyRunReport r = run_study(study, dir, opt);
    trials = r.ran;
    if (!r.assembled) state.SkipWithError("the study did not complete");
    std::filesystem::remove_all(dir);
  }
  state.counters["trials"] = static_cast<double>(trials);
  state.counters["trials_per_s"] = benchmark::Counter(static_cast<double>(trials), benchmark::Counter::kIsRate);
  state.counters["jobs"] = jobs;
}

BENCHMARK(BM_PaperStudyTaskII)
    ->Arg(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())))
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace

PCAVR_BENCHMARK_MAIN()
