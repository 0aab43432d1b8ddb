// The threshold experiment: "is Q > q?" (Options::threshold) on Table I's mix, against the full
// evaluation and qhull in the same run, every answer checked against the exact oracle.
#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>

#include "bench.h"
#include "loops.h"

namespace pqh::bench {
namespace {

// One threshold answer against the exact Q: the bracket holds it, a decided `above` is its side of
// q, and an undecided one has q within DESIGN.md's agreement of Q.
std::string threshold_error(const Case& c, const Result& result, double q, const Tolerance& tolerance) {
  if (!is_usable(result.status)) return "status " + std::string(to_string(result.status));
  if (!c.oracle_checked) return "";
  const double exact = c.exact_quality;
  // The oracle's Q rounded to a double is within an ulp of s of the exact one.
  const double slack = 4.0 * std::numeric_limits<double>::epsilon() * c.scale;
  if (!(result.lower_bound <= exact + slack && exact - slack <= result.upper_bound)) {
    return "bracket [" + number_text(result.lower_bound) + ", " + number_text(result.upper_bound) +
           "] excludes the exact Q " + number_text(exact);
  }
  if (result.above.has_value()) {
    const bool wrong = *result.above ? !(exact + slack > q) : !(exact - slack <= q);
    if (wrong) return std::string("above = ") + (*result.above ? "true" : "false") + " but the exact Q is " + number_text(exact);
  } else if (std::abs(exact - q) > tolerance.agreement_factor * c.scale) {
    return "undecided, with the exact Q " + number_text(exact) + " farther than the agreement from q";
  }
  return "";
}

}  // namespace

Experiment run_threshold(const Plan& plan, ThreadPool& pool) {
  const Sizes sizes = sizes_for(plan);
  Experiment experiment;
  experiment.name = "threshold";
  experiment.title = "threshold queries \"is Q > q?\" on Table I's 80/20 mix, q at the 20th, 50th and 80th "
                     "percentile of the exact Q";
  experiment.x_label = "k (cone edges)";
  experiment.per_input = false;
  experiment.split_by_closure = true;
  experiment.tabulate_cases = false;
  experiment.algorithms = {Algorithm::pqh_fast, kPeer};
  if (plan.log) *plan.log << "threshold: " << experiment.title << ", " << sizes.table1_mix << " grasps\n" << std::flush;
  std::vector<CaseInput> mix = table1_mix(plan, experiment);
  if (mix.empty()) return experiment;
  Plan checked = plan;
  checked.algorithms = experiment.algorithms;
  checked.timing = Timing{0.0, 1};
  run_cases(experiment, mix, checked, pool);
  std::vector<double> exact;
  for (const Case& c : experiment.cases) {
    if (c.oracle_checked) exact.push_back(c.exact_quality);
  }
  // The loops: the full evaluation and qhull (slots 0 and 1, checked as table1's), then one
  // threshold query per percentile, in rounds whose order rotates.
  struct Loop {
    std::string label;
    Algorithm algorithm;
    Options options;
  };
  std::vector<Loop> loops{{"full evaluation", Algorithm::pqh_fast, plan.options},
                          {"full evaluation", kPeer, plan.options}};
  for (const double p : {0.2, 0.5, 0.8}) {
    Loop loop{"", Algorithm::pqh_fast, plan.options};
    loop.options.threshold = quantile(exact, p);
    const std::string percentile = std::to_string(std::lround(100 * p));
    char q[32];
    std::snprintf(q, sizeof q, "%.4g", loop.options.threshold);
    loop.label = "threshold q = " + std::string(q) + " (" + percentile + "th percentile of Q)";
    experiment.parameters["threshold_p" + percentile] = loop.options.threshold;
    loops.push_back(loop);
  }
  const std::size_t count = loops.size();
  std::vector<std::vector<Round>> rounds(count);
  std::vector<int> decided(count, 0);
  for (int round = 0; round < sizes.table1_rounds; ++round) {
    for (std::size_t position = 0; position < count; ++position) {
      const std::size_t slot = (static_cast<std::size_t>(round) + position) % count;
      const Loop& loop = loops[slot];
      std::vector<Result> answers(mix.size());
      rounds[slot].push_back(timed([&] {
        for (std::size_t i = 0; i < mix.size(); ++i) answers[i] = evaluate(mix[i].points, loop.algorithm, loop.options);
      }));
      for (std::size_t i = 0; i < mix.size(); ++i) {
        const Case& c = experiment.cases[i];
        if (slot < 2) {
          compare_answers(experiment, c, slot, answers[i], "in round " + std::to_string(round));
          continue;
        }
        if (round == 0 && answers[i].above.has_value()) ++decided[slot];
        const std::string error = threshold_error(c, answers[i], loop.options.threshold, plan.tolerance);
        if (!error.empty()) {
          experiment.failures.push_back("threshold #" + std::to_string(c.index) + " seed=" + std::to_string(c.seed) +
                                        " [" + c.recipe + "] " + loop.label + ": " + error);
        }
      }
    }
  }
  const auto evaluations = static_cast<std::int64_t>(mix.size());
  const std::vector<double> peer = walls(rounds[1]);
  double full_rate = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t slot = 0; slot < count; ++slot) {
    const Algorithm algorithm[] = {loops[slot].algorithm};
    Throughput entry = throughput_of(loops[slot].label, algorithm, {rounds[slot]}, evaluations, 1).front();
    if (loops[slot].algorithm != kPeer) entry.ratio = spread(ratios(peer, walls(rounds[slot])));
    if (slot == 0) full_rate = entry.rate.median;
    if (slot >= 2) {
      entry.speedup = entry.rate.median / full_rate;
      entry.speedup_over = "full evaluation";
      experiment.notes.push_back(loops[slot].label + ": " + std::to_string(decided[slot]) + " of " +
                                 std::to_string(mix.size()) + " answers decided (above true or false)");
    }
    experiment.throughput.push_back(entry);
  }
  return experiment;
}

}  // namespace pqh::bench
