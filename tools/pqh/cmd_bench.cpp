// pqh bench: the paper's experiments (Sec. V) against qhull, every answer checked; results go to
// --out DIR (CSV, JSON, PNG, summary.md), one JSON line per experiment to stdout, progress to stderr.
#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <thread>

#include "bench.h"
#include "cli.h"
#include "qhull_peer.h"
#include "report.h"

namespace pqh::cli {
namespace {

// Defaults that keep the suite inside the budgets on a 2-core machine.
constexpr int kDefaultSets = 10;  // about 8 minutes
constexpr int kQuickSets = 2;     // about 90 seconds
constexpr int kDefaultThreads = 2;
// Wrong answers printed on stderr before the rest are only counted (the JSON keeps them all).
constexpr std::size_t kPrintedFailures = 50;

struct BenchArguments {
  bool quick{false};
  int sets{0};  // 0: the default for the mode
  std::uint64_t seed{1};
  std::string out{"pqh-bench"};
  std::vector<std::string> only;
  std::vector<std::string> algorithms;
  int threads{kDefaultThreads};
  std::string meshes{PQH_MESH_DIR};
};

std::string machine() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  std::string model = "unknown CPU";
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  }
  return std::to_string(std::thread::hardware_concurrency()) + " x " + model;
}

std::string load_average() {
  std::ifstream file("/proc/loadavg");
  std::string one, five, fifteen;
  file >> one >> five >> fifteen;
  return file ? one + " " + five + " " + fifteen : "unknown";
}

std::string command_line(const BenchArguments& a, int sets) {
  std::string command = "pqh bench --seed " + std::to_string(a.seed) + " --sets " + std::to_string(sets) +
                        " --threads " + std::to_string(a.threads) + " --out " + a.out;
  if (a.quick) command += " --quick";
  const auto joined = [](const std::vector<std::string>& items) {
    std::string text;
    for (const std::string& item : items) text += (text.empty() ? "" : ",") + item;
    return text;
  };
  if (!a.only.empty()) command += " --only " + joined(a.only);
  if (!a.algorithms.empty()) command += " --algorithms " + joined(a.algorithms);
  return command;
}

nlohmann::json brief(const bench::Experiment& e) {
  nlohmann::json ratios = nlohmann::json::object();
  for (const bench::Summary& s : e.summaries) {
    if (s.algorithm == bench::kPeer) continue;
    ratios[s.group + "/" + s.closure][std::string(to_string(s.algorithm))] = s.ratio_seconds.median;
  }
  for (const bench::Throughput& t : e.throughput) {
    if (t.algorithm == bench::kPeer) continue;
    ratios[t.label + "/threads=" + std::to_string(t.threads)][std::string(to_string(t.algorithm))] = t.ratio.median;
  }
  return {{"experiment", e.name}, {"cases", e.cases.size()}, {"failed_checks", e.failures.size()},
          {"seconds", e.seconds}, {"median_ratio_qhull_over_ours", ratios}};
}

int run(const BenchArguments& a) {
  bench::Plan plan;
  plan.seed = a.seed;
  plan.quick = a.quick;
  plan.sets = a.sets > 0 ? a.sets : (a.quick ? kQuickSets : kDefaultSets);
  plan.threads = std::max(1, a.threads);
  plan.failure_dir = a.out + "/failures";
  plan.log = &std::cerr;
  plan.mesh_dir = a.meshes;
  if (!a.algorithms.empty()) {
    plan.algorithms.clear();
    for (const std::string& name : a.algorithms) {
      Algorithm algorithm;
      if (!parse_algorithm(name, algorithm)) throw InputError("bench: unknown algorithm '" + name + "'");
      plan.algorithms.push_back(algorithm);
    }
    // Every ratio and the float check are taken against qhull, so it always runs.
    if (std::find(plan.algorithms.begin(), plan.algorithms.end(), bench::kPeer) == plan.algorithms.end()) {
      plan.algorithms.push_back(bench::kPeer);
    }
  }
  std::vector<std::string> names;
  for (const std::string_view name : bench::experiment_names()) {
    if (a.only.empty() || std::find(a.only.begin(), a.only.end(), name) != a.only.end()) names.emplace_back(name);
  }
  for (const std::string& name : a.only) {
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      throw InputError("bench: unknown experiment '" + name + "' (fig3, fig4, fig5, fig6, fig7, table1, threshold, batch, meshes)");
    }
  }
  bench::RunInfo info;
  info.command = command_line(a, plan.sets);
  info.machine = machine();
  info.load = load_average();
  info.qhull_version = qhull_version();
  info.cgal_version = oracle::cgal_version();
  info.seed = plan.seed;
  info.sets = plan.sets;
  info.quick = plan.quick;
  info.threads = plan.threads;
  std::cerr << "pqh bench: seed " << plan.seed << ", S = " << plan.sets << (plan.quick ? " (quick)" : "")
            << ", machine " << info.machine << ", qhull " << info.qhull_version << '\n';
  const auto start = std::chrono::steady_clock::now();
  std::vector<bench::Experiment> experiments;
  for (const std::string& name : names) {
    experiments.push_back(bench::run_experiment(name, plan));
    print_json(brief(experiments.back()));
    std::cerr << "pqh bench: " << name << ": certified " << bench::certified_text(experiments.back()) << '\n';
  }
  info.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  bench::write_outputs(experiments, info, a.out);
  for (const std::string& line : bench::target_lines(experiments)) std::cerr << "target: " << line << '\n';
  if (!info.gnuplot.empty()) std::cerr << "pqh bench: " << info.gnuplot << '\n';
  std::size_t failures = 0;
  for (const bench::Experiment& e : experiments) {
    for (const std::string& failure : e.failures) {
      if (failures++ < kPrintedFailures) std::cerr << "FAILED " << failure << '\n';
    }
  }
  std::cerr << "pqh bench: " << info.seconds << " s, results in " << a.out << "/summary.md; ";
  if (failures > 0) {
    std::cerr << failures << " FAILED CHECKS: wrong answers or failed runs (inputs kept in " << plan.failure_dir << ")\n";
    return kExitDisagree;
  }
  std::cerr << "every answer checked, none wrong\n";
  return kExitOk;
}

}  // namespace

void add_bench(CLI::App& app, int& exit_code) {
  auto arguments = std::make_shared<BenchArguments>();
  CLI::App* command = app.add_subcommand(
      "bench", "The paper's experiments (Sec. V) against qhull, every answer checked; files go to --out DIR");
  command->add_flag("--quick", arguments->quick, "Fewer sets (S = 2) and Fig. 4 up to 20k points: under 2 minutes");
  command->add_option("--sets", arguments->sets, "S: cube sets of Figs. 3 and 5, 10 S grasps in Fig. 6; the rest scale with it (default 10, quick 2)")
      ->check(CLI::Range(1, 1000));
  command->add_option("--seed", arguments->seed, "Seed of every input (printed per case)")->capture_default_str();
  command->add_option("--out", arguments->out, "Output folder: CSV, JSON, PNG plots, summary.md")
      ->capture_default_str();
  command->add_option("--meshes", arguments->meshes, "Folder of the meshes experiment's objects")
      ->capture_default_str();
  command->add_option("--only", arguments->only, "Experiments to run: fig3,fig4,fig5,fig6,fig7,table1,threshold,batch,meshes")
      ->delimiter(',');
  command->add_option("--algorithms", arguments->algorithms, "Algorithms (default: all; qhull always runs)")
      ->delimiter(',');
  command->add_option("--threads", arguments->threads, "Threads of the batch experiment and the oracle checks")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  command->callback([arguments, &exit_code] { exit_code = run(*arguments); });
}

}  // namespace pqh::cli
