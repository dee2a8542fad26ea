#include "core/worker_pool.hpp"

#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <vector>

#include "core/error.hpp"

namespace pcavr {

SharedMemory::SharedMemory(std::size_t bytes) : bytes_(std::max<std::size_t>(bytes, 1)) {
  p_ = ::mmap(nullptr, bytes_, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (p_ == MAP_FAILED) {
    p_ = nullptr;
    throw RuntimeError("cannot map shared memory for worker processes");
  }
}

SharedMemory::~SharedMemory() {
  if (p_) ::munmap(p_, bytes_);
}

namespace {

[[noreturn]] void worker_main(std::size_t n, const std::function<void(std::size_t)>& job, const WorkerPoolOptions& opt,
                              std::atomic<std::size_t>& next) {
  int code = 0;
  try {
    if (opt.init) opt.init();
    for (std::size_t k = next.fetch_add(1); k < n; k = next.fetch_add(1)) job(k);
  } catch (const std::exception& e) {
    code = opt.on_error ? opt.on_error(e) : 3;
  } catch (...) {
    code = 3;
  }
  std::fflush(nullptr);
  ::_exit(code);
}

}  // namespace

WorkerPoolResult run_worker_pool(std::size_t n, const std::function<void(std::size_t)>& job, const WorkerPoolOptions& opt) {
  static_assert(std::atomic<std::size_t>::is_always_lock_free);
  WorkerPoolResult res;
  const int workers = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(std::max(opt.workers, 0)), n));
  if (workers == 0) return res;
  SharedBlock<std::atomic<std::size_t>> next;
  const pid_t parent = ::getpid();
  std::fflush(nullptr);  // nothing buffered is written twice
  std::vector<pid_t> pids;
  for (int w = 0; w < workers; ++w) {
    const pid_t pid = ::fork();
    if (pid < 0) {
      for (pid_t p : pids) ::kill(p, SIGKILL);
      for (pid_t p : pids) ::waitpid(p, nullptr, 0);
      throw RuntimeError("cannot start a worker process");
    }
    if (pid == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(3);  // the parent died before the line above
      worker_main(n, job, opt, *next);
    }
    pids.push_back(pid);
  }
  for (pid_t p : pids) {
    int status = 0;
    while (::waitpid(p, &status, 0) < 0 && errno == EINTR) {
    }
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? 128 + WTERMSIG(status) : 3;
    res.worst_exit = std::max(res.worst_exit, code);
    res.failed += code != 0 ? 1 : 0;
  }
  return res;
}

}  // namespace pcavr
