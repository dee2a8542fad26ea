// WorkerThread: every job runs on the same long-lived thread (not one per job), in the order
// submitted; what a job throws reaches its future; destruction runs what is queued.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/worker_thread.hpp"

namespace pcavr {
namespace {

TEST(WorkerThread, EveryJobRunsOnTheSameThreadNotTheCallers) {
  WorkerThread w;
  std::vector<std::future<std::thread::id>> ids;
  for (int i = 0; i < 50; ++i) ids.push_back(w.submit([] { return std::this_thread::get_id(); }));
  const std::thread::id first = ids[0].get();
  EXPECT_NE(first, std::this_thread::get_id());
  for (std::size_t i = 1; i < ids.size(); ++i) EXPECT_EQ(ids[i].get(), first) << "job " << i;
}

TEST(WorkerThread, JobsRunInTheOrderSubmitted) {
  std::vector<int> order;  // written by the worker only
  std::vector<std::future<void>> done;
  {
    WorkerThread w;
    for (int i = 0; i < 100; ++i) done.push_back(w.submit([&order, i] { order.push_back(i); }));
    for (auto& d : done) d.get();
  }
  ASSERT_EQ(order.size(), 100u);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(order[static_cast<std::size_t>(i)], i);
}

TEST(WorkerThread, WhatAJobThrowsReachesItsFutureAndTheThreadGoesOn) {
  WorkerThread w;
  auto bad = w.submit([]() -> int { throw std::runtime_error("frame failed"); });
  auto good = w.submit([] { return 7; });
  EXPECT_THROW(bad.get(), std::runtime_error);
  EXPECT_EQ(good.get(), 7);
}

TEST(WorkerThread, DestructionRunsTheJobsStillQueued) {
  std::atomic<int> ran{0};
  {
    WorkerThread w;
    for (int i = 0; i < 20; ++i) w.submit([&ran] {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      ++ran;
    });
  }
  EXPECT_EQ(ran.load(), 20);
}

}  // namespace
}  // namespace pcavr
