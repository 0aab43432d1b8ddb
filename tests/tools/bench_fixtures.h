#pragma once
// Hand-made experiments for the bench tests: known seconds and counters, no algorithm runs.
#include "bench.h"

namespace pqh::bench::testing {

inline Run fake_run(Algorithm algorithm, double quality, double seconds, std::int64_t points_added,
                    std::int64_t hyperplanes) {
  Run run;
  run.algorithm = algorithm;
  run.result.algorithm = algorithm;
  run.result.quality = quality;
  run.result.force_closure = quality > 0.0;
  run.result.stats.points_added = points_added;
  run.result.stats.hyperplanes_created = hyperplanes;
  run.result.stats.seconds = seconds;
  run.seconds = seconds;
  run.wall_seconds = seconds;
  run.repeats = 1;
  return run;
}

// Three cases of one group: pqh takes 1, 2 and 4 s, qhull 10 s each, so the ratios are 10, 5, 2.5;
// pqh adds 10, 20, 30 points (qhull 100) and creates 100, 200, 400 hyperplanes (qhull 1000).
inline Experiment fake_experiment() {
  Experiment e;
  e.name = "fig3";
  e.title = "fake, with a comma";
  e.x_label = "input";
  e.algorithms = {Algorithm::pqh, Algorithm::qhull};
  e.split_by_closure = true;
  const double pqh_seconds[] = {1.0, 2.0, 4.0};
  const char* closures[] = {"fc", "fc", "nfc"};
  for (int i = 0; i < 3; ++i) {
    Case c;
    c.group = "n=10000";
    c.group_value = 10000;
    c.index = i;
    c.seed = 1000 + static_cast<std::uint64_t>(i);
    c.recipe = "cube_points(6, 10000, seed)";
    c.points = 10000;
    c.scale = 0.5;
    c.closure = closures[i];
    const double quality = c.closure == "fc" ? 0.25 : -0.125;
    c.runs = {fake_run(Algorithm::pqh, quality, pqh_seconds[i], 10 * (i + 1), 100 << i),
              fake_run(Algorithm::qhull, quality, 10.0, 100, 1000)};
    e.cases.push_back(c);
  }
  e.cases[0].oracle_checked = true;
  e.cases[0].exact_quality = 0.25;
  e.summaries = summarize(e.cases, e.algorithms, true);
  return e;
}

}  // namespace pqh::bench::testing
