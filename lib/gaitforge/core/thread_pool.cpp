#include "gaitforge/core/thread_pool.h"

#include "gaitforge/core/error.h"

namespace gaitforge {

namespace {
// The pool whose job the current thread is running, to refuse nested calls (which would
// otherwise deadlock on call_mutex_ or starve waiting for themselves).
thread_local const ThreadPool* t_running_pool = nullptr;
}  // namespace

ThreadPool::ThreadPool(int threads) {
  if (threads <= 0) threads = static_cast<int>(std::thread::hardware_concurrency());
  // hardware_concurrency() may return 0 when it cannot tell.
  size_ = threads > 0 ? threads : 1;
  threads_.reserve(static_cast<std::size_t>(size_ - 1));
  for (int worker = 1; worker < size_; ++worker) {
    threads_.emplace_back([this, worker] { workerLoop(worker); });
  }
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (auto& thread : threads_) thread.join();
}

void ThreadPool::parallelFor(std::size_t n,
                             const std::function<void(std::size_t index, int worker)>& fn) {
  GF_CHECK(t_running_pool != this, "ThreadPool::parallelFor called from inside its own job");
  if (n == 0) return;
  std::lock_guard<std::mutex> call_lock(call_mutex_);

  fn_ = &fn;
  n_ = n;
  next_.store(0);
  error_ = nullptr;
  if (!threads_.empty()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      busy_ = static_cast<int>(threads_.size());
      ++job_;
    }
    wake_.notify_all();
  }

  // Restored rather than cleared: the caller may itself be a worker of another pool.
  const ThreadPool* outer = t_running_pool;
  t_running_pool = this;
  runIndices(0);  // catches everything fn throws
  t_running_pool = outer;

  if (!threads_.empty()) {
    // Every background worker must have left runIndices before fn_ goes out of scope, even
    // one that woke too late to find an index left.
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return busy_ == 0; });
  }
  fn_ = nullptr;
  std::exception_ptr error = error_;
  error_ = nullptr;
  if (error) std::rethrow_exception(error);
}

void ThreadPool::workerLoop(int worker) {
  t_running_pool = this;
  std::uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || job_ != seen; });
      if (stopping_) return;
      seen = job_;
    }
    runIndices(worker);
    bool last = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      last = --busy_ == 0;
    }
    if (last) done_.notify_one();
  }
}

void ThreadPool::runIndices(int worker) {
  // Dynamic scheduling: evaluations differ a lot in cost (a gait that falls early ends its
  // simulation early), and results are stored by index, so who takes which does not matter.
  for (;;) {
    const std::size_t index = next_.fetch_add(1);
    if (index >= n_) return;
    try {
      (*fn_)(index, worker);
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex_);
      if (!error_) error_ = std::current_exception();
    }
  }
}

}  // namespace gaitforge
