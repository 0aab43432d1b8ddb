// Tests for tools/bench/batch.cpp: the pool runs every index once, and a batch gives the same bits
// as one call at a time, whatever the number of threads.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>

#include "batch.h"
#include "bench.h"

namespace pqh::bench {
namespace {

TEST(ThreadPool, RunsEveryIndexExactlyOnceOnAValidWorker) {
  for (const int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
    constexpr std::size_t kCount = 1000;
    std::vector<std::atomic<int>> calls(kCount);
    std::atomic<int> bad_worker{0};
    pool.for_each(kCount, [&](std::size_t index, int worker) {
      calls[index].fetch_add(1);
      if (worker < 0 || worker >= threads) bad_worker.fetch_add(1);
    });
    for (std::size_t i = 0; i < kCount; ++i) EXPECT_EQ(calls[i].load(), 1) << "index " << i;
    EXPECT_EQ(bad_worker.load(), 0);
  }
}

TEST(ThreadPool, RunsLoopAfterLoop) {
  ThreadPool pool(2);
  std::atomic<long> sum{0};
  for (int loop = 0; loop < 50; ++loop) {
    pool.for_each(10, [&](std::size_t index, int) { sum.fetch_add(static_cast<long>(index)); });
  }
  EXPECT_EQ(sum.load(), 50 * 45);
}

TEST(ThreadPool, ClampsToOneWorkerAndAcceptsAnEmptyLoop) {
  ThreadPool pool(0);
  EXPECT_EQ(pool.size(), 1);
  int calls = 0;
  pool.for_each(0, [&](std::size_t, int) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(ThreadPool, RethrowsTheFirstExceptionAndStaysUsable) {
  ThreadPool pool(2);
  EXPECT_THROW(pool.for_each(100,
                             [](std::size_t index, int) {
                               if (index == 7) throw std::runtime_error("seven");
                             }),
               std::runtime_error);
  std::atomic<int> calls{0};
  pool.for_each(5, [&](std::size_t, int) { calls.fetch_add(1); });
  EXPECT_EQ(calls.load(), 5);
}

std::vector<Points> mixed_sets() {
  std::vector<Points> sets;
  for (int i = 0; i < 12; ++i) {
    const auto seed = static_cast<std::uint64_t>(100 + i);
    if (i % 3 == 0) sets.push_back(cube_points(6, 300, seed));
    if (i % 3 == 1) sets.push_back(shifted_cube_points(6, 300, 0.8, seed));
    if (i % 3 == 2) sets.push_back(bar_grasp_points(4, 8, 0.5, seed));
  }
  return sets;
}

TEST(EvaluateBatch, GivesTheSameBitsAsOneCallAtATimeOnAnyThreadCount) {
  const std::vector<Points> sets = mixed_sets();
  for (const Algorithm algorithm : kAlgorithms) {
    std::vector<Result> sequential;
    for (const Points& points : sets) sequential.push_back(evaluate(points, algorithm));
    for (const int threads : {1, 2}) {
      const std::vector<Result> batch = evaluate_batch(sets, algorithm, Options{}, threads);
      ASSERT_EQ(batch.size(), sets.size());
      for (std::size_t i = 0; i < sets.size(); ++i) {
        EXPECT_EQ(batch[i].status, sequential[i].status) << to_string(algorithm) << " set " << i;
        EXPECT_EQ(batch[i].quality, sequential[i].quality) << to_string(algorithm) << " set " << i;
        EXPECT_EQ(batch[i].stats.hyperplanes_created, sequential[i].stats.hyperplanes_created);
        EXPECT_EQ(batch[i].algorithm, algorithm);
      }
    }
  }
}

TEST(Evaluate, SendsQhullToThePeerAndTheRestToTheCore) {
  const Points points = cube_points(4, 200, 3);
  EXPECT_EQ(evaluate(points, Algorithm::qhull).algorithm, Algorithm::qhull);
  EXPECT_EQ(evaluate(points, Algorithm::pqh_heap).algorithm, Algorithm::pqh_heap);
}

}  // namespace
}  // namespace pqh::bench
