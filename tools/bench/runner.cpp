// Running the cases of an experiment: timed runs one at a time, checks afterwards.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <ostream>

#include "bench.h"
#include "pqh/points.h"

namespace pqh::bench {
namespace {

// CPU time of the calling thread: on a machine shared with other jobs it counts only our work.
double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

void measure(const Points& points, const Options& options, const Timing& timing, Run& run) {
  std::vector<double> compute;
  std::vector<double> wall;
  std::vector<double> cpu;
  double spent = 0.0;
  const int repeats = std::max(1, timing.max_repeats);
  for (int repeat = 0; repeat < repeats; ++repeat) {
    const double cpu_start = thread_cpu_seconds();
    const auto start = std::chrono::steady_clock::now();
    Result result = evaluate(points, run.algorithm, options);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    cpu.push_back(thread_cpu_seconds() - cpu_start);
    compute.push_back(result.stats.seconds);
    wall.push_back(elapsed);
    spent += elapsed;
    const bool failed = !is_usable(result.status);
    if (repeat == 0) {
      run.result = std::move(result);
      run.result.hull.clear();  // only kept when Options::keep_hull; never needed here
    }
    if (failed || spent >= timing.min_seconds) break;
  }
  run.repeats = static_cast<int>(compute.size());
  run.seconds = median(compute);
  run.wall_seconds = median(wall);
  run.cpu_seconds = median(cpu);
}

std::string label(const Experiment& experiment, const Case& c) {
  return experiment.name + " #" + std::to_string(c.index) + " " + c.group + " seed=" + std::to_string(c.seed) +
         " [" + c.recipe + "]";
}

// A failing input is kept in qhull format, so `pqh check FILE` and qconvex can replay it.
void keep_failing_input(const Plan& plan, const Experiment& experiment, const Case& c, const Points& points) {
  if (plan.failure_dir.empty() || points.size() == 0) return;
  std::error_code error;
  std::filesystem::create_directories(plan.failure_dir, error);
  const std::string path =
      plan.failure_dir + "/" + experiment.name + "-" + std::to_string(c.index) + "-" + std::to_string(c.seed) + ".txt";
  std::ofstream(path) << write_qhull(points, label(experiment, c));
}

void log_case(const Plan& plan, const Experiment& experiment, const Case& c) {
  if (plan.log == nullptr) return;
  *plan.log << label(experiment, c) << ':';
  for (const Run& run : c.runs) {
    char text[96];
    std::snprintf(text, sizeof text, " %s %.4gs", std::string(to_string(run.algorithm)).c_str(), run.seconds);
    *plan.log << text;
  }
  *plan.log << '\n' << std::flush;
}

}  // namespace

Case run_case(const CaseInput& input, std::span<const Algorithm> algorithms, const Options& options,
              const Timing& timing, int rotation) {
  Case c;
  c.group = input.group;
  c.group_value = input.group_value;
  c.index = input.index;
  c.seed = input.seed;
  c.recipe = input.recipe;
  c.points = input.points.cols();
  c.scale = input.points.size() > 0 ? input.points.cwiseAbs().maxCoeff() : 0.0;
  const int count = static_cast<int>(algorithms.size());
  c.runs.resize(algorithms.size());
  for (int position = 0; position < count; ++position) {
    const int slot = (std::max(rotation, 0) + position) % count;
    Run& run = c.runs[static_cast<std::size_t>(slot)];
    run.algorithm = algorithms[static_cast<std::size_t>(slot)];
    run.position = position;
    measure(input.points, options, timing, run);
  }
  return c;
}

void run_cases(Experiment& experiment, std::vector<CaseInput>& inputs, const Plan& plan, ThreadPool& pool) {
  // A case worth a progress line takes this long; faster ones (grasps) are summarized per group.
  constexpr double kLoggedCaseSeconds = 0.5;
  experiment.cases.reserve(experiment.cases.size() + inputs.size());
  const std::size_t first = experiment.cases.size();
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    experiment.cases.push_back(
        run_case(inputs[i], plan.algorithms, plan.options, plan.timing, static_cast<int>(first + i)));
    double seconds = 0.0;
    for (const Run& run : experiment.cases.back().runs) seconds += run.seconds * run.repeats;
    if (seconds >= kLoggedCaseSeconds) log_case(plan, experiment, experiment.cases.back());
  }
  // The oracle is untimed, so it may use every thread; each task writes only its own case.
  std::vector<std::size_t> small;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const auto n = inputs[i].points.cols();
    if (n > 0 && n <= plan.tolerance.oracle_max_points) small.push_back(i);
  }
  pool.for_each(small.size(), [&](std::size_t k, int /*worker*/) {
    const std::size_t i = small[k];
    const oracle::ExactResult exact = inputs[i].exact ? *inputs[i].exact : oracle::exact_quality(inputs[i].points);
    check_against_oracle(experiment.cases[first + i], inputs[i].points, exact, plan.tolerance);
  });
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    Case& c = experiment.cases[first + i];
    if (c.points == 0) c.failures.push_back("the input is empty: its generator refused the parameters");
    check_against_peer(c, plan.tolerance);
    c.closure = closure_of(c, plan.tolerance);
    for (const std::string& failure : c.failures) {
      experiment.failures.push_back(label(experiment, c) + ": " + failure);
      if (plan.log) *plan.log << "FAILED " << experiment.failures.back() << '\n' << std::flush;
    }
    for (const std::string& note : c.notes) experiment.notes.push_back(label(experiment, c) + ": " + note);
    if (!c.failures.empty()) keep_failing_input(plan, experiment, c, inputs[i].points);
  }
  experiment.summaries = summarize(experiment.cases, plan.algorithms, experiment.split_by_closure);
}

}  // namespace pqh::bench
