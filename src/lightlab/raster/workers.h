// The pipeline's worker threads: `threads` of them counting the caller (thread 0), started at
// the first parallel step and kept until destruction. run(f) calls f(thread) on every thread and
// returns when all have returned; parallelFor splits a range of items over them in chunks.
// Private to raster/ (not installed).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <memory>

namespace lightlab::raster {

class WorkerPool;

class Workers {
 public:
  explicit Workers(int threads);
  ~Workers();
  Workers(const Workers&) = delete;
  Workers& operator=(const Workers&) = delete;

  int threads() const { return threads_; }

  // Calls f(thread) on every worker (thread 1, 2, …) and on the caller (thread 0); returns when
  // all have returned.
  template <class F>
  void run(F& f) {
    run(&invoke<F>, &f);
  }

  // Runs f(begin, end) over [0, count) in chunks (each starting at a multiple of kChunk), on
  // every thread when count ≥ `parallel`.
  // Thread k starts on the k-th of `threads` equal parts, then helps with the others' rest: the
  // steps of a draw split their vertices and triangles alike, so a thread mostly reads what it
  // wrote the step before (from its own cache, not the other core's).
  template <class F>
  void parallelFor(std::size_t count, std::size_t parallel, F&& f, std::size_t kChunk = 2048) {
    if (threads_ <= 1 || count < parallel) {
      f(std::size_t{0}, count);
      return;
    }
    // Parts of whole chunks: every chunk starts at a multiple of kChunk.
    const auto parts = std::size_t(threads_);
    const std::size_t chunks = (count + kChunk - 1) / kChunk;
    resetCursors();
    auto worker = [&](int thread) {
      for (std::size_t k = 0; k < parts; ++k) {
        const std::size_t p = (std::size_t(thread) + k) % parts;
        const std::size_t firstChunk = chunks * p / parts;
        const std::size_t size = chunks * (p + 1) / parts - firstChunk;
        for (std::size_t c; (c = cursor(p).fetch_add(1)) < size;) {
          const std::size_t begin = (firstChunk + c) * kChunk;
          f(begin, std::min(begin + kChunk, count));
        }
      }
    };
    run(worker);
  }

  // One shared counter per part (threads() of them), for work split as parallelFor splits it:
  // resetCursors sets them to 0.
  std::atomic<std::size_t>& cursor(std::size_t part) { return cursors_[part].next; }
  void resetCursors() {
    ensurePool();
    for (int p = 0; p < threads_; ++p) cursors_[p].next.store(0, std::memory_order_relaxed);
  }

 private:
  template <class F>
  static void invoke(void* f, int thread) {
    (*static_cast<F*>(f))(thread);
  }
  void run(void (*job)(void*, int), void* context);
  void ensurePool();

  struct alignas(64) Cursor {
    std::atomic<std::size_t> next{0};
  };
  int threads_;
  std::unique_ptr<WorkerPool> pool_;
  std::unique_ptr<Cursor[]> cursors_;
};

}  // namespace lightlab::raster
