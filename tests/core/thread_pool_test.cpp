#include "gaitforge/core/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "gaitforge/core/error.h"

namespace gaitforge {
namespace {

TEST(ThreadPool, SizeIsAsRequestedOrHardware) {
  EXPECT_EQ(ThreadPool(1).size(), 1);
  EXPECT_EQ(ThreadPool(3).size(), 3);
  const int hardware = static_cast<int>(std::thread::hardware_concurrency());
  EXPECT_EQ(ThreadPool(0).size(), hardware > 0 ? hardware : 1);
  EXPECT_EQ(ThreadPool(-2).size(), hardware > 0 ? hardware : 1);
}

TEST(ThreadPool, EachIndexExactlyOnceWithWorkerInRange) {
  for (int threads : {1, 2, 4, 7}) {
    ThreadPool pool(threads);
    // Several jobs on one pool: workers must pick up each new job, not only the first.
    for (std::size_t n : {0u, 1u, 3u, 1000u, 17u}) {
      std::vector<std::atomic<int>> hits(n);
      std::vector<std::atomic<int>> worker_of(n);
      pool.parallelFor(n, [&](std::size_t i, int worker) {
        hits[i].fetch_add(1);
        worker_of[i].store(worker);
      });
      for (std::size_t i = 0; i < n; ++i) {
        ASSERT_EQ(hits[i].load(), 1) << "index " << i << ", " << threads << " threads";
        ASSERT_GE(worker_of[i].load(), 0);
        ASSERT_LT(worker_of[i].load(), threads);
      }
    }
  }
}

TEST(ThreadPool, RunsInParallelWithDistinctWorkers) {
  ThreadPool pool(4);
  std::vector<int> worker_of(8, -1);
  std::vector<std::thread::id> thread_of(8);
  // Each index waits a little, so one worker cannot take them all before the others wake.
  pool.parallelFor(8, [&](std::size_t i, int worker) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    worker_of[i] = worker;
    thread_of[i] = std::this_thread::get_id();
  });
  std::set<int> workers(worker_of.begin(), worker_of.end());
  EXPECT_GE(workers.size(), 2u);
  // A worker id always names the same thread, so it can own a per-worker resource.
  for (std::size_t i = 0; i < 8; ++i) {
    for (std::size_t j = 0; j < 8; ++j) {
      if (worker_of[i] == worker_of[j]) {
        EXPECT_EQ(thread_of[i], thread_of[j]);
      } else {
        EXPECT_NE(thread_of[i], thread_of[j]);
      }
    }
  }
}

TEST(ThreadPool, OneThreadRunsInlineAsWorkerZero) {
  ThreadPool pool(1);
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<std::size_t> order;
  pool.parallelFor(5, [&](std::size_t i, int worker) {
    EXPECT_EQ(worker, 0);
    EXPECT_EQ(std::this_thread::get_id(), caller);
    order.push_back(i);
  });
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
}

TEST(ThreadPool, ExceptionIsRethrownAfterAllIndicesRan) {
  for (int threads : {1, 3}) {
    ThreadPool pool(threads);
    std::atomic<int> ran{0};
    try {
      pool.parallelFor(50, [&](std::size_t i, int) {
        ran.fetch_add(1);
        if (i == 10) throw std::runtime_error("index 10 failed");
      });
      FAIL() << "no exception rethrown with " << threads << " threads";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "index 10 failed");
    }
    EXPECT_EQ(ran.load(), 50);
    // The pool stays usable after a failed job.
    std::atomic<int> again{0};
    pool.parallelFor(20, [&](std::size_t, int) { again.fetch_add(1); });
    EXPECT_EQ(again.load(), 20);
  }
}

TEST(ThreadPool, NestedCallIsAnError) {
  ThreadPool pool(2);
  EXPECT_THROW(pool.parallelFor(4, [&](std::size_t, int) {
    pool.parallelFor(1, [](std::size_t, int) {});
  }), Error);
}

}  // namespace
}  // namespace gaitforge
