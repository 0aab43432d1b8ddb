// Throughput runs: Table I's 80/20 mix and the batch API's thread scaling.
#include <chrono>
#include <cmath>
#include <ctime>
#include <ostream>

#include "bench.h"
#include "loops.h"
#include "pqh/min_norm.h"
#include "pqh/objects.h"

namespace pqh::bench {
namespace {

constexpr int kContacts = 4;
constexpr double kFriction = 0.5;
constexpr int kTable1Edges = 8;    // 4 x 8 = 32 points: small enough for the oracle
// 4 x 8 grasps as in Table I: 4 x 32 ones take 0.5 s of qhull each, too slow for rounds of hundreds.
constexpr int kBatchEdges = 8;
constexpr double kForceClosureShare = 0.8;  // Table I: 79.0 % to 81.5 % force closure
// Candidates tried per mix slot before giving up: force closure is far from rare on the bar.
constexpr int kCandidatesPerSlot = 50;

CaseInput grasp_input(std::string_view experiment, int edges, std::int64_t index, std::uint64_t base) {
  CaseInput input;
  input.group = "k=" + std::to_string(edges);
  input.group_value = edges;
  input.seed = case_seed(base, experiment, index);
  input.points = bar_grasp_points(kContacts, edges, kFriction, input.seed);
  input.recipe = "pqh grasp --object bar --contacts 4 --edges " + std::to_string(edges) + " --friction 0.5 --seed " +
                 std::to_string(input.seed);
  return input;
}

}  // namespace

std::vector<CaseInput> table1_mix(const Plan& plan, Experiment& experiment) {
  const Sizes sizes = sizes_for(plan);
  const int fc_quota = static_cast<int>(std::lround(kForceClosureShare * sizes.table1_mix));
  const int nfc_quota = sizes.table1_mix - fc_quota;

  // Pre-sort candidates by Wolfe's min-norm point (no hull, microseconds); the oracle then checks
  // every member of the mix in run_cases(), and the share reported is the checked one.
  std::vector<CaseInput> fc;
  std::vector<CaseInput> nfc;
  std::int64_t tried = 0;
  const std::int64_t give_up = std::int64_t{kCandidatesPerSlot} * sizes.table1_mix;
  while ((static_cast<int>(fc.size()) < fc_quota || static_cast<int>(nfc.size()) < nfc_quota) && tried < give_up) {
    CaseInput input = grasp_input("table1", kTable1Edges, tried++, plan.seed);
    const MinNormResult nearest = min_norm_point(input.points);
    const bool separated = nearest.status == Status::ok && nearest.distance > nearest.error_bound;
    std::vector<CaseInput>& side = separated ? nfc : fc;
    if (static_cast<int>(side.size()) < (separated ? nfc_quota : fc_quota)) side.push_back(std::move(input));
  }
  if (static_cast<int>(fc.size()) < fc_quota || static_cast<int>(nfc.size()) < nfc_quota) {
    experiment.failures.push_back(experiment.name + ": " + std::to_string(tried) + " candidates did not fill the mix");
    return {};
  }
  // The mix: a seeded shuffle, so force closure and not alternate as a planner's queries would.
  std::vector<CaseInput> mix;
  for (CaseInput& input : fc) mix.push_back(std::move(input));
  for (CaseInput& input : nfc) mix.push_back(std::move(input));
  Random shuffle(case_seed(plan.seed, "table1/mix", 0));
  for (std::size_t i = mix.size(); i > 1; --i) std::swap(mix[i - 1], mix[shuffle.next() % i]);
  for (std::size_t i = 0; i < mix.size(); ++i) mix[i].index = static_cast<int>(i);
  experiment.parameters = {{"seed", plan.seed}, {"contacts", kContacts}, {"edges", kTable1Edges},
                           {"friction", kFriction}, {"mix", sizes.table1_mix}, {"force_closure_presorted", fc_quota},
                           {"candidates_drawn", tried}, {"rounds", sizes.table1_rounds}};
  return mix;
}

Experiment run_table1(const Plan& plan, ThreadPool& pool) {
  const Sizes sizes = sizes_for(plan);
  Experiment experiment;
  experiment.name = "table1";
  experiment.title = "throughput on an 80/20 force-closure mix of 4-contact, 8-edge bar grasps";
  experiment.x_label = "k (cone edges)";
  experiment.per_input = false;
  experiment.split_by_closure = true;
  experiment.algorithms = plan.algorithms;
  if (plan.log) *plan.log << "table1: " << experiment.title << ", " << sizes.table1_mix << " grasps" << '\n' << std::flush;
  std::vector<CaseInput> mix = table1_mix(plan, experiment);
  if (mix.empty()) return experiment;

  // Every input once, checked against qhull, each other and the oracle; then the timed rounds.
  Plan checked = plan;
  checked.timing = Timing{0.0, 1};
  run_cases(experiment, mix, checked, pool);
  int checked_fc = 0;
  for (const Case& c : experiment.cases) checked_fc += c.closure == "fc" ? 1 : 0;
  experiment.parameters["force_closure_checked"] = checked_fc;
  const std::size_t count = plan.algorithms.size();
  std::vector<std::vector<Round>> rounds(count);
  for (int round = 0; round < sizes.table1_rounds; ++round) {
    for (std::size_t position = 0; position < count; ++position) {
      const std::size_t slot = (static_cast<std::size_t>(round) + position) % count;
      std::vector<Result> answers(mix.size());
      rounds[slot].push_back(timed([&] {
        for (std::size_t i = 0; i < mix.size(); ++i) answers[i] = evaluate(mix[i].points, plan.algorithms[slot], plan.options);
      }));
      for (std::size_t i = 0; i < mix.size(); ++i) {
        compare_answers(experiment, experiment.cases[i], slot, answers[i], "in round " + std::to_string(round));
      }
    }
  }
  experiment.throughput = throughput_of("80/20 mix of 4 x 8 bar grasps", plan.algorithms, rounds,
                                        static_cast<std::int64_t>(mix.size()), 1);
  return experiment;
}

Experiment run_batch(const Plan& plan) {
  const Sizes sizes = sizes_for(plan);
  Experiment experiment;
  experiment.name = "batch";
  experiment.title = "evaluate_batch() on 4-contact, 8-edge bar grasps, 1 to " + std::to_string(plan.threads) +
                     " threads";
  experiment.x_label = "threads";
  experiment.per_input = false;
  experiment.tabulate_cases = false;
  experiment.split_by_closure = true;
  experiment.algorithms = plan.algorithms;
  experiment.parameters = {{"seed", plan.seed}, {"contacts", kContacts}, {"edges", kBatchEdges},
                           {"friction", kFriction}, {"inputs", sizes.batch_inputs}, {"rounds", sizes.batch_rounds},
                           {"threads", plan.threads}};
  if (plan.log) *plan.log << "batch: " << experiment.title << '\n' << std::flush;
  std::vector<CaseInput> inputs;
  for (int i = 0; i < sizes.batch_inputs; ++i) {
    inputs.push_back(grasp_input("batch", kBatchEdges, i, plan.seed));
    inputs.back().index = i;
  }
  ThreadPool oracle_pool(plan.threads);
  Plan checked = plan;
  checked.timing = Timing{0.0, 1};
  run_cases(experiment, inputs, checked, oracle_pool);
  std::vector<Points> sets;
  for (const CaseInput& input : inputs) sets.push_back(input.points);

  const int max_threads = std::max(1, plan.threads);
  const std::size_t count = plan.algorithms.size();
  std::vector<std::vector<std::vector<Round>>> rounds(static_cast<std::size_t>(max_threads),
                                                      std::vector<std::vector<Round>>(count));
  for (int threads = 1; threads <= max_threads; ++threads) {
    ThreadPool pool(threads);
    for (int round = 0; round < sizes.batch_rounds; ++round) {
      for (std::size_t position = 0; position < count; ++position) {
        const std::size_t slot = (static_cast<std::size_t>(round) + position) % count;
        std::vector<Result> answers;
        rounds[static_cast<std::size_t>(threads - 1)][slot].push_back(
            timed([&] { answers = evaluate_batch(pool, sets, plan.algorithms[slot], plan.options); }));
        for (std::size_t i = 0; i < answers.size(); ++i) {
          compare_answers(experiment, experiment.cases[i], slot, answers[i],
                          "on " + std::to_string(threads) + " threads");
        }
      }
    }
    for (Throughput& entry : throughput_of("4 x 8 bar grasps", plan.algorithms,
                                           rounds[static_cast<std::size_t>(threads - 1)],
                                           static_cast<std::int64_t>(sets.size()), threads)) {
      experiment.throughput.push_back(entry);
    }
  }
  for (Throughput& entry : experiment.throughput) {
    for (const Throughput& single : experiment.throughput) {
      if (single.threads == 1 && single.algorithm == entry.algorithm) {
        entry.speedup = entry.rate.median / single.rate.median;
        entry.speedup_over = "1 thread";
      }
    }
  }
  return experiment;
}

}  // namespace pqh::bench
