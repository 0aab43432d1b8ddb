#pragma once
// Timed loops over a fixed list of inputs, shared by the throughput experiments (throughput.cpp,
// threshold.cpp): rounds, their rates and ratios against qhull, and the check that a timed loop
// gave the answers of the checked run.
#include <chrono>
#include <ctime>
#include <span>
#include <string>
#include <vector>

#include "bench.h"

namespace pqh::bench {

// One timed round: wall time, and the CPU time of the whole process (every thread), whose ratio
// says how many cores the round really had; on a machine shared with other jobs that can be fewer
// than the threads asked for.
struct Round {
  double wall{0.0};
  double cpu{0.0};
};

inline double process_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

template <class Body>
Round timed(Body&& body) {
  const double cpu_start = process_cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  body();
  Round round;
  round.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  round.cpu = process_cpu_seconds() - cpu_start;
  return round;
}

inline std::vector<double> walls(const std::vector<Round>& rounds) {
  std::vector<double> result;
  for (const Round& round : rounds) result.push_back(round.wall);
  return result;
}

// Per algorithm (plan order) the rounds; rates, ratios and cores used follow from them.
inline std::vector<Throughput> throughput_of(const std::string& label, std::span<const Algorithm> algorithms,
                                      const std::vector<std::vector<Round>>& rounds, std::int64_t evaluations,
                                      int threads) {
  std::vector<double> peer;
  for (std::size_t a = 0; a < algorithms.size(); ++a) {
    if (algorithms[a] == kPeer) peer = walls(rounds[a]);
  }
  std::vector<Throughput> result;
  for (std::size_t a = 0; a < algorithms.size(); ++a) {
    Throughput entry;
    entry.label = label;
    entry.algorithm = algorithms[a];
    entry.threads = threads;
    entry.evaluations = evaluations;
    std::vector<double> rates;
    std::vector<double> cores;
    for (const Round& round : rounds[a]) {
      rates.push_back(round.wall > 0.0 ? static_cast<double>(evaluations) / round.wall : NAN);
      cores.push_back(round.wall > 0.0 ? round.cpu / round.wall : NAN);
    }
    entry.rate = spread(rates);
    entry.cores_used = median(cores);
    if (!peer.empty() && algorithms[a] != kPeer) entry.ratio = spread(ratios(peer, walls(rounds[a])));
    result.push_back(entry);
  }
  return result;
}

// The answers of a timed loop must be those the checked run gave (every algorithm is deterministic).
inline void compare_answers(Experiment& experiment, const Case& c, std::size_t slot, const Result& result,
                     const std::string& when) {
  const Result& checked = c.runs[slot].result;
  if (result.status == checked.status && result.quality == checked.quality) return;
  experiment.failures.push_back(experiment.name + " #" + std::to_string(c.index) + " seed=" +
                                std::to_string(c.seed) + " [" + c.recipe + "]: " +
                                std::string(to_string(c.runs[slot].algorithm)) + " " + when +
                                " answered " + std::to_string(result.quality) + " (" +
                                std::string(to_string(result.status)) + "), the checked run " +
                                std::to_string(checked.quality));
}

}  // namespace pqh::bench
