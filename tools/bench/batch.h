#pragma once
// Batch evaluation: many wrench sets over a fixed pool of threads. Each worker runs its own
// quality() calls on its own inputs and writes only its own result slots, so the workers share no
// mutable state beyond the index counter that hands out the work.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <span>
#include <thread>
#include <vector>

#include "pqh/quality.h"

namespace pqh::bench {

/// Runs one algorithm on one point set: the core's quality() for the core algorithms, the qhull
/// peer for Algorithm::qhull. Safe to call from several threads at once (libqhull_r is reentrant).
Result evaluate(const Points& points, Algorithm algorithm, const Options& options = {});

/// A fixed set of worker threads that run index-parallel loops. Not copyable; one loop at a time.
class ThreadPool {
 public:
  /// @param threads workers to start, clamped to at least 1.
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  [[nodiscard]] int size() const { return static_cast<int>(workers_.size()); }

  /// Calls task(index, worker) once for every index in [0, count), spread over the workers
  /// (worker in [0, size())), and returns when all calls have returned. If a task throws, the
  /// remaining indices are skipped and the first exception is rethrown here.
  void for_each(std::size_t count, const std::function<void(std::size_t, int)>& task);

 private:
  void work(int worker);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  const std::function<void(std::size_t, int)>* task_{nullptr};
  std::size_t count_{0};
  std::atomic<std::size_t> next_{0};  // next index to hand out
  std::size_t generation_{0};  // bumped by every for_each, so sleeping workers see new work
  int busy_{0};                // workers still inside the current loop, under mutex_
  bool stopping_{false};
  std::exception_ptr error_;
};

/// Evaluates every set with `algorithm` on the pool: result i is evaluate(sets[i], ...), and it is
/// the same bits whatever the number of threads.
std::vector<Result> evaluate_batch(ThreadPool& pool, std::span<const Points> sets, Algorithm algorithm,
                                   const Options& options = {});

/// The same on a pool of `threads` workers made for this call.
std::vector<Result> evaluate_batch(std::span<const Points> sets, Algorithm algorithm,
                                   const Options& options, int threads);

}  // namespace pqh::bench
