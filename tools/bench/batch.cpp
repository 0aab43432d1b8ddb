#include "batch.h"

#include <algorithm>
#include <utility>

#include "qhull_peer.h"

namespace pqh::bench {

Result evaluate(const Points& points, Algorithm algorithm, const Options& options) {
  if (algorithm == Algorithm::qhull) return qhull_quality(points);
  return quality(points, algorithm, options);
}

ThreadPool::ThreadPool(int threads) {
  const int count = std::max(1, threads);
  workers_.reserve(static_cast<std::size_t>(count));
  for (int worker = 0; worker < count; ++worker) workers_.emplace_back([this, worker] { work(worker); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

void ThreadPool::for_each(std::size_t count, const std::function<void(std::size_t, int)>& task) {
  if (count == 0) return;
  std::unique_lock lock(mutex_);
  task_ = &task;
  count_ = count;
  next_.store(0);
  error_ = nullptr;
  busy_ = size();
  ++generation_;
  wake_.notify_all();
  done_.wait(lock, [this] { return busy_ == 0; });
  task_ = nullptr;
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void ThreadPool::work(int worker) {
  std::size_t seen = 0;
  for (;;) {
    const std::function<void(std::size_t, int)>* task = nullptr;
    std::size_t count = 0;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
      task = task_;
      count = count_;
    }
    // Indices come from one atomic counter, so a slow input never holds up the others' share.
    for (std::size_t index = next_.fetch_add(1); index < count; index = next_.fetch_add(1)) {
      try {
        (*task)(index, worker);
      } catch (...) {
        std::lock_guard lock(mutex_);
        if (!error_) error_ = std::current_exception();
        next_.store(count);  // skip what is left
      }
    }
    std::lock_guard lock(mutex_);
    if (--busy_ == 0) done_.notify_one();
  }
}

std::vector<Result> evaluate_batch(ThreadPool& pool, std::span<const Points> sets, Algorithm algorithm,
                                   const Options& options) {
  std::vector<Result> results(sets.size());
  pool.for_each(sets.size(), [&](std::size_t index, int /*worker*/) {
    results[index] = evaluate(sets[index], algorithm, options);
  });
  return results;
}

std::vector<Result> evaluate_batch(std::span<const Points> sets, Algorithm algorithm,
                                   const Options& options, int threads) {
  ThreadPool pool(threads);
  return evaluate_batch(pool, sets, algorithm, options);
}

}  // namespace pqh::bench
