#pragma once
// A fixed set of workers for evaluating a batch in parallel. Threads are created once, in the
// constructor, because a batch (one GA generation) is short and a run has hundreds of them.
// The caller takes part as worker 0, so a pool of size N starts N - 1 threads and a pool of
// size 1 runs everything inline. Each index is processed exactly once, by some worker; which
// one depends on timing, so callers store results by index and use `worker` only to pick a
// per-worker resource (its own simulation), never to decide a result.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace gaitforge {

class ThreadPool {
 public:
  // threads <= 0 means one per hardware thread (std::thread::hardware_concurrency()).
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  // Number of workers, the caller included: worker ids are 0..size()-1.
  int size() const { return size_; }

  // Calls fn(index, worker) for every index in [0, n) and returns when all have finished. If fn
  // throws, the remaining indices still run and the first exception caught is rethrown here.
  // Calls from different threads are serialized; a call from inside fn is an Error.
  void parallelFor(std::size_t n, const std::function<void(std::size_t index, int worker)>& fn);

 private:
  void workerLoop(int worker);
  void runIndices(int worker);

  int size_ = 1;
  std::vector<std::thread> threads_;

  std::mutex call_mutex_;  // one parallelFor at a time

  // The current job; written by the caller before it wakes the workers.
  const std::function<void(std::size_t, int)>* fn_ = nullptr;
  std::size_t n_ = 0;
  std::atomic<std::size_t> next_{0};
  std::exception_ptr error_;
  std::mutex error_mutex_;

  std::mutex mutex_;
  std::condition_variable wake_;  // a new job or shutdown
  std::condition_variable done_;  // the last background worker finished the job
  std::uint64_t job_ = 0;         // incremented per job, so workers can tell a new one
  int busy_ = 0;                  // background workers that have not finished the job
  bool stopping_ = false;
};

}  // namespace gaitforge
