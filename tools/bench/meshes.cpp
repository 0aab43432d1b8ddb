// The meshes experiment: random 4-contact grasps on real object meshes (corpus/meshes/), every
// answer checked against qhull and, on sets of at most 32 points, the exact oracle; with the
// per-object table, its CSV and its plot.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <ostream>
#include <sstream>

#include "bench.h"
#include "mesh.h"
#include "mesh_grasp.h"
#include "report.h"

namespace pqh::bench {
namespace {

constexpr int kContacts = 4;
constexpr double kFriction = 0.5;  // as in fig6 and fig7

std::string group_of(std::string_view object, int edges) {
  return std::string(object) + " k=" + std::to_string(edges);
}

std::string object_of(const std::string& group) { return group.substr(0, group.rfind(" k=")); }

int edges_of(const std::string& group) { return std::stoi(group.substr(group.rfind(" k=") + 3)); }

std::string number(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

}  // namespace

Experiment run_meshes(const Plan& plan, ThreadPool& pool) {
  const Sizes sizes = sizes_for(plan);
  Experiment experiment;
  experiment.name = "meshes";
  experiment.title = "random 4-contact grasps on real object meshes, contacts uniform by area, by object and k";
  experiment.x_label = "object";
  experiment.per_input = false;
  experiment.split_by_closure = true;
  experiment.tabulate_cases = false;  // the per-object table replaces it
  experiment.algorithms = plan.algorithms;
  experiment.parameters = {{"seed", plan.seed},        {"dimension", 6},
                           {"contacts", kContacts},    {"friction", kFriction},
                           {"edges", sizes.mesh_edges}, {"grasps_per_object_and_k", sizes.mesh_grasps},
                           {"sampler", "area"},        {"mesh_dir", plan.mesh_dir}};
  nlohmann::json objects = nlohmann::json::array();
  std::vector<CaseInput> inputs;
  for (std::size_t o = 0; o < std::size(kMeshObjects); ++o) {
    const std::string object(kMeshObjects[o]);
    const std::string path = plan.mesh_dir + "/" + object;
    const io::MeshFile file = io::read_mesh_file(path);
    if (!file.outcome.is_ok()) {
      experiment.failures.push_back("meshes: " + path + ": " + file.outcome.message);
      continue;
    }
    objects.push_back({{"object", object}, {"triangles", file.mesh.triangles.cols()},
                       {"volume", file.mesh.volume}, {"torque_scale", io::default_torque_scale(file.mesh)}});
    for (const int edges : sizes.mesh_edges) {
      for (int i = 0; i < sizes.mesh_grasps; ++i) {
        CaseInput input;
        input.group = group_of(object, edges);
        input.group_value = static_cast<double>(o);
        input.index = static_cast<int>(inputs.size());
        // The same seed for every k: each k sees the same contacts.
        input.seed = case_seed(plan.seed, "meshes/" + object, i);
        io::MeshGraspOptions options;
        options.contacts = kContacts;
        options.edges = edges;
        options.friction = kFriction;
        options.seed = input.seed;
        const io::MeshGrasp grasp = io::sample_mesh_grasp(file.mesh, options);
        if (grasp.outcome.is_ok()) {
          WrenchResult wrenches = build_wrenches(grasp.grasp);
          if (wrenches.outcome.is_ok()) input.points = std::move(wrenches.wrenches);
        }
        input.recipe = "pqh grasp --mesh corpus/meshes/" + object + " --contacts " + std::to_string(kContacts) +
                       " --edges " + std::to_string(edges) + " --friction 0.5 --seed " + std::to_string(input.seed);
        inputs.push_back(std::move(input));
      }
    }
  }
  experiment.parameters["objects"] = objects;
  if (plan.log) {
    *plan.log << "meshes: " << experiment.title << ", " << sizes.mesh_grasps << " grasps per object and k, "
              << objects.size() << " objects from " << plan.mesh_dir << '\n' << std::flush;
  }
  run_cases(experiment, inputs, plan, pool);
  return experiment;
}

std::vector<MeshObjectRow> mesh_object_rows(const Experiment& experiment) {
  std::vector<MeshObjectRow> rows;
  std::map<std::string, std::size_t> row_of;
  std::map<std::string, std::vector<std::vector<double>>> ratios;  // group -> per core algorithm
  std::vector<Algorithm> core;
  for (const Algorithm algorithm : experiment.algorithms) {
    if (algorithm != kPeer) core.push_back(algorithm);
  }
  for (const Case& c : experiment.cases) {
    auto [found, added] = row_of.emplace(c.group, rows.size());
    if (added) {
      MeshObjectRow row;
      row.object = object_of(c.group);
      row.edges = edges_of(c.group);
      rows.push_back(row);
      ratios[c.group].resize(core.size());
    }
    MeshObjectRow& row = rows[found->second];
    ++row.cases;
    row.force_closure += c.closure == "fc" ? 1 : 0;
    row.oracle_checked += c.oracle_checked ? 1 : 0;
    const Run* peer = nullptr;
    for (const Run& run : c.runs) {
      if (run.algorithm == kPeer) peer = &run;
    }
    if (peer != nullptr && !is_usable(peer->result.status)) ++row.qhull_failures;
    for (const std::string& note : c.notes) row.qhull_disagreements += note.rfind("qhull disagrees", 0) == 0 ? 1 : 0;
    for (std::size_t a = 0; a < core.size(); ++a) {
      for (const Run& run : c.runs) {
        if (run.algorithm != core[a] || peer == nullptr || !is_usable(run.result.status) ||
            !is_usable(peer->result.status)) {
          continue;
        }
        ratios[c.group][a].push_back(ratio(peer->seconds, run.seconds));
      }
    }
  }
  for (MeshObjectRow& row : rows) {
    for (std::vector<double>& values : ratios[group_of(row.object, row.edges)]) {
      row.median_ratio_seconds.push_back(values.empty() ? NAN : median(values));
    }
  }
  return rows;
}

void write_mesh_objects_csv(const Experiment& experiment, std::ostream& out) {
  out << "object,edges,cases,force_closure,force_closure_share,qhull_failures,qhull_disagreements,oracle_checked";
  for (const Algorithm algorithm : experiment.algorithms) {
    if (algorithm != kPeer) out << ',' << to_string(algorithm) << "_median_ratio_seconds";
  }
  out << '\n';
  for (const MeshObjectRow& row : mesh_object_rows(experiment)) {
    out << row.object << ',' << row.edges << ',' << row.cases << ',' << row.force_closure << ','
        << number("%.4g", row.cases > 0 ? static_cast<double>(row.force_closure) / row.cases : NAN) << ','
        << row.qhull_failures << ',' << row.qhull_disagreements << ',' << row.oracle_checked;
    for (const double value : row.median_ratio_seconds) out << ',' << (std::isfinite(value) ? number("%.4g", value) : "");
    out << '\n';
  }
}

std::string mesh_objects_markdown(const Experiment& experiment) {
  std::ostringstream out;
  out << "| object | k | grasps | force closure | qhull failures | qhull disagreements | oracle-checked |";
  std::string rule = "|---|---:|---:|---:|---:|---:|---:|";
  for (const Algorithm algorithm : experiment.algorithms) {
    if (algorithm == kPeer) continue;
    out << " qhull/" << to_string(algorithm) << " time (median) |";
    rule += "---:|";
  }
  out << '\n' << rule << '\n';
  for (const MeshObjectRow& row : mesh_object_rows(experiment)) {
    const double share = row.cases > 0 ? 100.0 * row.force_closure / row.cases : NAN;
    out << "| " << row.object << " | " << row.edges << " | " << row.cases << " | " << row.force_closure << " ("
        << number("%.0f", share) << "%) | " << row.qhull_failures << " | " << row.qhull_disagreements << " | "
        << row.oracle_checked << " |";
    for (const double value : row.median_ratio_seconds) {
      out << ' ' << (std::isfinite(value) ? number("%.3g", value) + "x" : std::string("-")) << " |";
    }
    out << '\n';
  }
  return out.str();
}

std::string meshes_gnuplot_script(const Experiment& e) {
  const std::string file = "'" + e.name + "_objects.csv'";
  std::vector<int> edges;
  if (e.parameters.contains("edges")) edges = e.parameters["edges"].get<std::vector<int>>();
  if (edges.empty() || e.cases.empty()) return "";
  // The fastest core algorithm that ran, for the time panel.
  std::string fastest;
  for (const Algorithm algorithm : {Algorithm::pqh_fast, Algorithm::pqh_heap, Algorithm::pqh, Algorithm::quickhull}) {
    if (fastest.empty() && std::find(e.algorithms.begin(), e.algorithms.end(), algorithm) != e.algorithms.end()) {
      fastest = std::string(to_string(algorithm));
    }
  }
  std::ostringstream out;
  out << "# Draws " << e.name << ".png from " << e.name << "_objects.csv beside it: gnuplot " << e.name << ".gp\n"
      << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
      << "  set terminal pngcairo size 1500,700 font ',10'\n"
      << "} else {\n"
      << "  set terminal png size 1500,700\n"
      << "}\n"
      << "set output '" << e.name << ".png'\n"
      << "set datafile separator comma\n"
      << "set datafile columnheaders\n"
      << "set termoption noenhanced\n"
      << "set grid ytics\n"
      << "set key top left opaque font ',9'\n"
      << "set style data histograms\n"
      << "set style histogram clustered gap 1\n"
      << "set style fill solid 0.8 border -1\n"
      << "set xtics rotate by -35 left font ',9'\n"
      << "set bmargin 7\n"
      << "set multiplot layout 1," << (fastest.empty() ? 2 : 3) << " title '" << e.name << ": " << e.title
      << " (every answer checked)'\n";
  static const char* const kColours[] = {"#1f4fd1", "#e07b00", "#1a9a3a", "#c0392b"};
  // The rows run object by object, one row per k in the order of `edges`: `every K::j` picks k_j.
  const auto panel = [&](const std::string& column, const std::string& y_label, const std::string& title) {
    out << "set title '" << title << "'\nset ylabel '" << y_label << "'\nplot ";
    for (std::size_t j = 0; j < edges.size(); ++j) {
      out << (j ? ", \\\n     " : "") << file << " every " << edges.size() << "::" << j << " using '" << column << "'"
          << (j == 0 ? ":xtic(1)" : "") << " lc rgb '" << kColours[j % 4] << "' title 'k = " << edges[j] << "'";
    }
    out << '\n';
  };
  out << "set yrange [0:1]\n";
  panel("force_closure_share", "share of grasps", "force-closure share");
  out << "set yrange [0:*]\n";
  panel("qhull_failures", "grasps", "qhull failures");
  if (!fastest.empty()) {
    out << "set logscale y\nset yrange [*:*]\n";
    panel(fastest + "_median_ratio_seconds", "qhull time / " + fastest + " time", "median qhull / " + fastest + " time");
  }
  out << "unset multiplot\n";
  return out.str();
}

}  // namespace pqh::bench
