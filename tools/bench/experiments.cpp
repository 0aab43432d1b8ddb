// The experiments of the paper's Sec. V (Figs. 3-7), as lists of inputs for run_cases().
#include <chrono>
#include <cmath>
#include <ostream>
#include <stdexcept>

#include "bench.h"
#include "pqh/min_norm.h"

namespace pqh::bench {
namespace {

constexpr int kDimension = 6;         // wrench space
constexpr int kContacts = 4;          // Figs. 6 and 7, Table I
constexpr double kFriction = 0.5;     // a typical Coulomb coefficient; the paper does not give one
constexpr int kFig6Edges = 32;

constexpr std::string_view kNames[] = {"fig3", "fig4", "fig5", "fig6", "fig7", "table1", "threshold", "batch", "meshes"};

// Each shift coordinate is uniform in [-w, w]; the origin is inside the (nearly full) shifted cube
// when every |shift_i| < 0.5, which has probability (0.5 / w)^6 = 1/2 for w = 0.5 / 2^(-1/6).
double half_inside_shift() { return 0.5 / std::pow(0.5, 1.0 / kDimension); }

std::string grasp_recipe(int edges, std::uint64_t seed) {
  return "pqh grasp --object bar --contacts " + std::to_string(kContacts) + " --edges " + std::to_string(edges) +
         " --friction 0.5 --seed " + std::to_string(seed);
}

CaseInput cube_input(const std::string& experiment, int n, int index, std::uint64_t base, double shift) {
  CaseInput input;
  input.group = "n=" + std::to_string(n);
  input.group_value = n;
  input.index = index;
  input.seed = case_seed(base, experiment + "/" + input.group, index);
  if (shift > 0.0) {
    input.points = shifted_cube_points(kDimension, n, shift, input.seed);
    input.recipe = "shifted_cube_points(6, " + std::to_string(n) + ", " + std::to_string(shift) + ", seed)";
  } else {
    input.points = cube_points(kDimension, n, input.seed);
    input.recipe = "cube_points(6, " + std::to_string(n) + ", seed)";
  }
  return input;
}

// The seed_index-th grasp of the experiment's stream for k edges, as case number `index`.
CaseInput grasp_input(const std::string& experiment, int edges, int seed_index, int index, std::uint64_t base) {
  CaseInput input;
  input.group = "k=" + std::to_string(edges);
  input.group_value = edges;
  input.index = index;
  input.seed = case_seed(base, experiment + "/" + input.group, seed_index);
  input.points = bar_grasp_points(kContacts, edges, kFriction, input.seed);
  input.recipe = grasp_recipe(edges, input.seed);
  return input;
}

Experiment start(std::string_view name, const Plan& plan) {
  Experiment experiment;
  experiment.name = name;
  experiment.algorithms = plan.algorithms;
  experiment.parameters["seed"] = plan.seed;
  experiment.parameters["dimension"] = kDimension;
  return experiment;
}

Experiment cube_experiment(std::string_view name, const Plan& plan, ThreadPool& pool) {
  const Sizes sizes = sizes_for(plan);
  Experiment experiment = start(name, plan);
  std::vector<int> points{sizes.cube_points};
  int sets = sizes.fig3_sets;
  double shift = 0.0;
  if (name == "fig3") {
    experiment.title = std::to_string(sizes.cube_points) + " points uniform in [-0.5, 0.5]^6, origin inside";
  } else if (name == "fig4") {
    experiment.title = "n points uniform in [-0.5, 0.5]^6, origin inside, by n";
    experiment.x_label = "n (points)";
    experiment.per_input = false;
    points = sizes.fig4_points;
    sets = sizes.fig4_sets;
  } else {
    shift = half_inside_shift();
    experiment.title = std::to_string(sizes.cube_points) + " points of a randomly shifted cube: the origin may be outside";
    experiment.split_by_closure = true;
    sets = sizes.fig5_sets;
    experiment.parameters["shift_half_width"] = shift;
  }
  if (experiment.x_label.empty()) experiment.x_label = "input";
  experiment.parameters["points"] = points;
  experiment.parameters["sets_per_size"] = sets;
  if (plan.log) *plan.log << name << ": " << experiment.title << ", " << sets << " sets per size\n" << std::flush;
  std::vector<CaseInput> inputs;
  for (const int n : points) {
    for (int i = 0; i < sets; ++i) {
      inputs.push_back(cube_input(experiment.name, n, static_cast<int>(inputs.size()), plan.seed, shift));
    }
  }
  run_cases(experiment, inputs, plan, pool);
  return experiment;
}

Experiment grasp_start(std::string_view name, const Plan& plan, const std::vector<int>& edges) {
  Experiment experiment = start(name, plan);
  experiment.split_by_closure = true;
  experiment.parameters["contacts"] = kContacts;
  experiment.parameters["friction"] = kFriction;
  experiment.parameters["edges"] = edges;
  return experiment;
}

// Fig. 6: the paper's natural sample, force closure or not as the draw falls.
Experiment fig6(const Plan& plan, ThreadPool& pool) {
  const Sizes sizes = sizes_for(plan);
  Experiment experiment = grasp_start("fig6", plan, {kFig6Edges});
  experiment.title = "random 4-contact grasps of the bar, 32 cone edges, force closure or not";
  experiment.x_label = "input";
  experiment.parameters["grasps"] = sizes.fig6_grasps;
  if (plan.log) *plan.log << "fig6: " << experiment.title << ", " << sizes.fig6_grasps << " grasps\n" << std::flush;
  std::vector<CaseInput> inputs;
  for (int i = 0; i < sizes.fig6_grasps; ++i) inputs.push_back(grasp_input("fig6", kFig6Edges, i, i, plan.seed));
  run_cases(experiment, inputs, plan, pool);
  return experiment;
}

// Fig. 7: per k, the first fig7_per_class grasps of each kind in seed order, sorted by Wolfe's
// min-norm point (no hull). A natural sample would not do: at k = 64 a grasp that is not force
// closure costs seconds and most are not, so the budget would leave one or two force-closure
// grasps per k. The summaries use the checked decision of each case, not this pre-sort.
Experiment fig7(const Plan& plan, ThreadPool& pool) {
  // Candidates drawn per wanted grasp before giving up; 4-edge grasps are force closure 1 time in 7.
  constexpr int kCandidatesPerGrasp = 100;
  const Sizes sizes = sizes_for(plan);
  Experiment experiment = grasp_start("fig7", plan, sizes.fig7_edges);
  experiment.title = "random 4-contact grasps of the bar, by the number of cone edges k";
  experiment.x_label = "k (cone edges)";
  experiment.per_input = false;
  experiment.parameters["per_class_per_k"] = sizes.fig7_per_class;
  if (plan.log) {
    *plan.log << "fig7: " << experiment.title << ", " << sizes.fig7_per_class
              << " force-closure and as many other grasps per k\n" << std::flush;
  }
  std::vector<CaseInput> inputs;
  const int quota = sizes.fig7_per_class;
  for (const int k : sizes.fig7_edges) {
    int inside = 0;
    int outside = 0;
    for (int candidate = 0; (inside < quota || outside < quota) && candidate < kCandidatesPerGrasp * 2 * quota;
         ++candidate) {
      CaseInput input = grasp_input("fig7", k, candidate, static_cast<int>(inputs.size()), plan.seed);
      const MinNormResult nearest = min_norm_point(input.points);
      const bool separated = nearest.status == Status::ok && nearest.distance > nearest.error_bound;
      int& count = separated ? outside : inside;
      if (count >= quota) continue;
      ++count;
      inputs.push_back(std::move(input));
    }
    if (inside < quota || outside < quota) {
      experiment.notes.push_back("fig7 k=" + std::to_string(k) + ": only " + std::to_string(inside) +
                                 " force-closure and " + std::to_string(outside) + " other grasps found");
    }
  }
  run_cases(experiment, inputs, plan, pool);
  return experiment;
}

}  // namespace

Sizes sizes_for(const Plan& plan) {
  if (plan.sizes) return *plan.sizes;
  const int sets = std::max(1, plan.sets);
  Sizes sizes;
  sizes.cube_points = 10000;
  sizes.fig3_sets = sets;
  sizes.fig5_sets = sets;
  // The budget (10 minutes, 2 minutes quick, on 2 shared cores) sets the counts below. Fig. 4's
  // 40k hulls take qhull 7 s or more each, so a fifth of S per size (the paper notes that the spread
  // across sets is negligible there); 4 x 64 grasps that are not force closure take seconds each.
  sizes.fig4_sets = std::max(1, sets / 5);
  sizes.fig4_points = plan.quick ? std::vector<int>{10000, 20000} : std::vector<int>{10000, 20000, 30000, 40000};
  sizes.fig6_grasps = 10 * sets;  // the paper's 100 grasps at S = 10
  sizes.fig7_edges = {4, 8, 16, 32, 64};
  sizes.fig7_per_class = std::max(1, (sets + 1) / 2);
  sizes.table1_mix = plan.quick ? 100 : 300;  // each checked by the oracle, ~0.1 s of CGAL apiece
  sizes.table1_rounds = plan.quick ? 2 : 3;
  sizes.batch_inputs = plan.quick ? 150 : 300;
  sizes.batch_rounds = plan.quick ? 2 : 3;
  sizes.mesh_grasps = plan.quick ? 20 : 100;  // the 100 grasps per object
  sizes.mesh_edges = {8, 32};
  return sizes;
}

std::span<const std::string_view> experiment_names() { return kNames; }

Experiment run_experiment(std::string_view name, const Plan& plan) {
  const auto start_time = std::chrono::steady_clock::now();
  ThreadPool pool(plan.threads);
  Experiment experiment;
  if (name == "fig3" || name == "fig4" || name == "fig5") {
    experiment = cube_experiment(name, plan, pool);
  } else if (name == "fig6") {
    experiment = fig6(plan, pool);
  } else if (name == "fig7") {
    experiment = fig7(plan, pool);
  } else if (name == "table1") {
    experiment = run_table1(plan, pool);
  } else if (name == "threshold") {
    experiment = run_threshold(plan, pool);
  } else if (name == "batch") {
    experiment = run_batch(plan);
  } else if (name == "meshes") {
    experiment = run_meshes(plan, pool);
  } else {
    throw std::invalid_argument("unknown experiment '" + std::string(name) + "'");
  }
  experiment.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  if (plan.log) {
    *plan.log << name << ": " << experiment.cases.size() << " cases in " << experiment.seconds << " s, "
              << experiment.failures.size() << " failed checks\n" << std::flush;
  }
  return experiment;
}

}  // namespace pqh::bench
