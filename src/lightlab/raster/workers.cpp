#include "lightlab/raster/workers.h"

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace lightlab::raster {

// Worker threads that live as long as the pipeline: run(f) calls f on every worker and on the
// caller, and returns when all have returned. A frame runs hundreds of short parallel steps, so
// both sides spin for a few tens of microseconds before they sleep on a condition variable
// (waking a sleeping thread costs more than many of the steps).
class WorkerPool {
 public:
  explicit WorkerPool(int workers) {
    for (int i = 0; i < workers; ++i) threads_.emplace_back([this, i] { loop(i + 1); });
  }
  ~WorkerPool() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      stop_.store(true);
    }
    wake_.notify_all();
    for (std::thread& t : threads_) t.join();
  }
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Calls job(context, thread) on every worker (thread 1, 2, …) and on the caller (thread 0);
  // returns when all have returned.
  void run(void (*job)(void*, int), void* context) {
    job_ = job;
    context_ = context;
    running_.store(int(threads_.size()), std::memory_order_relaxed);
    {
      // Under the mutex, so that a worker about to sleep sees the new generation.
      const std::lock_guard<std::mutex> lock(mutex_);
      generation_.fetch_add(1, std::memory_order_release);
    }
    wake_.notify_all();
    job(context, 0);
    for (int i = 0; i < kSpins && running_.load(std::memory_order_acquire) != 0; ++i) pause();
    if (running_.load(std::memory_order_acquire) != 0) {
      std::unique_lock<std::mutex> lock(mutex_);
      done_.wait(lock, [this] { return running_.load(std::memory_order_acquire) == 0; });
    }
  }

 private:
  static constexpr int kSpins = 40000;  // about half a millisecond of pause instructions

  static void pause() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }

  void loop(int thread) {
    std::uint64_t seen = 0;
    for (;;) {
      auto changed = [&] {
        return stop_.load() || generation_.load(std::memory_order_acquire) != seen;
      };
      for (int i = 0; i < kSpins && !changed(); ++i) pause();
      if (!changed()) {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, changed);
      }
      if (stop_.load()) return;
      seen = generation_.load(std::memory_order_acquire);
      job_(context_, thread);
      if (running_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
        const std::lock_guard<std::mutex> lock(mutex_);
        done_.notify_one();
      }
    }
  }

  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  // Written by run() before the release increment of generation_ that publishes them.
  void (*job_)(void*, int) = nullptr;
  void* context_ = nullptr;
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<int> running_{0};
  std::atomic<bool> stop_{false};
};

Workers::Workers(int threads) : threads_(threads) {}

Workers::~Workers() = default;

void Workers::ensurePool() {
  if (pool_) return;
  pool_ = std::make_unique<WorkerPool>(threads_ - 1);
  cursors_ = std::make_unique<Cursor[]>(std::size_t(threads_));
}

void Workers::run(void (*job)(void*, int), void* context) {
  ensurePool();
  pool_->run(job, context);
}

}  // namespace lightlab::raster
