// The fork-worker pool (core/worker_pool.hpp): every job runs exactly once, in a worker process
// (never the parent), spread over the workers; a job that throws ends its worker with the exit
// code on_error gives while the others finish the remaining jobs; no jobs start no worker.
#include "core/worker_pool.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <csignal>
#include <atomic>
#include <set>
#include <stdexcept>

namespace pcavr {
namespace {

constexpr std::size_t kJobs = 40;

struct Record {
  std::array<std::atomic<int>, kJobs> runs{};
  std::array<std::atomic<long>, kJobs> pid{};
  std::atomic<int> inits{0};
};

TEST(WorkerPool, EveryJobRunsExactlyOnceInAWorkerProcess) {
  const SharedBlock<Record> rec;
  WorkerPoolOptions po;
  po.workers = 3;
  po.init = [&] { ++rec->inits; };
  const WorkerPoolResult r = run_worker_pool(
      kJobs,
      [&](std::size_t k) {
        ++rec->runs[k];
        rec->pid[k] = static_cast<long>(::getpid());
        ::usleep(2000);  // long enough for every worker to take some
      },
      po);
  EXPECT_EQ(r.worst_exit, 0);
  EXPECT_EQ(r.failed, 0u);
  EXPECT_EQ(rec->inits.load(), 3);
  std::set<long> pids;
  for (std::size_t k = 0; k < kJobs; ++k) {
    EXPECT_EQ(rec->runs[k].load(), 1) << "job " << k;
    EXPECT_NE(rec->pid[k].load(), static_cast<long>(::getpid())) << "job " << k << " ran in the parent";
    pids.insert(rec->pid[k].load());
  }
  EXPECT_EQ(pids.size(), 3u);
}

TEST(WorkerPool, AThrowingJobEndsItsWorkerWithTheCodeOfOnErrorAndTheOthersFinish) {
  const SharedBlock<Record> rec;
  WorkerPoolOptions po;
  po.workers = 2;
  po.on_error = [](const std::exception& e) { return std::string(e.what()) == "job 5" ? 7 : 1; };
  const WorkerPoolResult r = run_worker_pool(
      kJobs,
      [&](std::size_t k) {
        ++rec->runs[k];
        if (k == 5) throw std::runtime_error("job 5");
        ::usleep(1000);
      },
      po);
  EXPECT_EQ(r.worst_exit, 7);
  EXPECT_EQ(r.failed, 1u);
  for (std::size_t k = 0; k < kJobs; ++k) EXPECT_EQ(rec->runs[k].load(), 1) << "job " << k;
}

TEST(WorkerPool, AWorkerKilledBySignalCountsAs128PlusTheSignal) {
  WorkerPoolOptions po;
  po.workers = 1;
  const WorkerPoolResult r = run_worker_pool(1, [](std::size_t) { ::raise(SIGKILL); }, po);
  EXPECT_EQ(r.worst_exit, 128 + SIGKILL);
}

TEST(WorkerPool, NoJobsStartNoWorker) {
  const SharedBlock<Record> rec;
  WorkerPoolOptions po;
  po.workers = 4;
  po.init = [&] { ++rec->inits; };
  const WorkerPoolResult r = run_worker_pool(0, [](std::size_t) {}, po);
  EXPECT_EQ(r.worst_exit, 0);
  EXPECT_EQ(rec->inits.load(), 0);
}

}  // namespace
}  // namespace pcavr
