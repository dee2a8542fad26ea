#pragma once
// A pool of forked worker processes for independent jobs 0 .. n-1 (dataset episodes, study
// trials). Processes, not threads: MuJoCo's XML loader keeps global state. Each worker takes the
// next index from a counter in shared memory until none is left, so the jobs spread over the
// workers whatever each one costs; a worker dies with its parent (PR_SET_PDEATHSIG), so a killed
// run leaves only what the jobs finished. Jobs report through their own files or a SharedBlock.
#include <sys/types.h>

#include <cstddef>
#include <exception>
#include <functional>
#include <new>

namespace pcavr {

// A T in anonymous shared memory, visible to the parent and every worker forked after it was made
// (for counters: use lock-free std::atomic members).
class SharedMemory {
 public:
  explicit SharedMemory(std::size_t bytes);  // RuntimeError when the mapping fails
  SharedMemory(const SharedMemory&) = delete;
  SharedMemory& operator=(const SharedMemory&) = delete;
  ~SharedMemory();
  void* get() const { return p_; }

 private:
  void* p_ = nullptr;
  std::size_t bytes_ = 0;
};

template <class T>
class SharedBlock {
 public:
  SharedBlock() : mem_(sizeof(T)), t_(new (mem_.get()) T()) {}
  ~SharedBlock() { t_->~T(); }
  T& operator*() const { return *t_; }
  T* operator->() const { return t_; }

 private:
  SharedMemory mem_;
  T* t_;
};

struct WorkerPoolOptions {
  int workers = 2;
  std::function<void()> init;                          // run once in each worker before its first job
  std::function<int(const std::exception&)> on_error;  // a job threw: report it, return the worker's exit code (default: 3)
};

struct WorkerPoolResult {
  int worst_exit = 0;      // largest exit code of the workers; a worker ended by signal s counts as 128 + s
  std::size_t failed = 0;  // workers with a non-zero exit
};

// Runs job(k) for every k in [0, n) in options.workers forked processes (at most n) and waits for
// them. A job that throws ends its worker (the other workers go on with the remaining jobs).
// RuntimeError when no worker can be started.
WorkerPoolResult run_worker_pool(std::size_t n, const std::function<void(std::size_t)>& job, const WorkerPoolOptions& options);

}  // namespace pcavr
