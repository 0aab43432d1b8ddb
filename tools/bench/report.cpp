// CSV and JSON writers, and the files of a run.
#include "report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <stdexcept>

namespace pqh::bench {
namespace {

// Numbers as CSV fields: shortest text that reads back to the same double; empty when not finite,
// which both gnuplot and spreadsheet readers take as a missing value.
std::string field(double value) {
  if (!std::isfinite(value)) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  for (int digits = 6; digits < 17; ++digits) {
    char shorter[32];
    std::snprintf(shorter, sizeof shorter, "%.*g", digits, value);
    if (std::strtod(shorter, nullptr) == value) return shorter;
  }
  return text;
}

// Text as a CSV field (RFC 4180): quoted when it holds a comma, a quote or a line break.
std::string field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + '"';
}

std::string name_of(Algorithm algorithm) { return std::string(to_string(algorithm)); }

const Run* peer_run(const Case& c) {
  for (const Run& run : c.runs) {
    if (run.algorithm == kPeer) return &run;
  }
  return nullptr;
}

double json_number(double value) { return std::isfinite(value) ? value : NAN; }

nlohmann::json spread_json(const Spread& s) {
  return {{"min", json_number(s.min)}, {"q1", json_number(s.q1)}, {"median", json_number(s.median)},
          {"q3", json_number(s.q3)}, {"max", json_number(s.max)}, {"count", s.count}};
}

constexpr const char* kSpreadParts[] = {"min", "q1", "median", "q3", "max"};

void spread_fields(std::ostream& out, const Spread& s) {
  for (const double value : {s.min, s.q1, s.median, s.q3, s.max}) out << ',' << field(value);
}

}  // namespace

void write_cases_csv(const Experiment& experiment, std::ostream& out) {
  out << "index,group,group_value,closure,seed,points,scale,oracle,exact_quality";
  for (const Algorithm algorithm : experiment.algorithms) {
    const std::string a = name_of(algorithm);
    out << ',' << a << "_quality," << a << "_status," << a << "_points_added," << a << "_hyperplanes_created," << a
        << "_seconds," << a << "_cpu_seconds," << a << "_repeats";
    if (algorithm != kPeer) out << ',' << a << "_ratio_seconds," << a << "_ratio_points_added," << a << "_ratio_hyperplanes";
  }
  out << '\n';
  for (const Case& c : experiment.cases) {
    out << c.index << ',' << field(c.group) << ',' << field(c.group_value) << ',' << c.closure << ',' << c.seed << ','
        << c.points << ',' << field(c.scale) << ',' << (c.oracle_checked ? 1 : 0) << ','
        << (c.oracle_checked ? field(c.exact_quality) : std::string());
    const Run* peer = peer_run(c);
    for (const Run& run : c.runs) {
      const Stats& stats = run.result.stats;
      const bool usable = is_usable(run.result.status);
      const auto measure = [&](double value) { return usable ? value : NAN; };
      out << ',' << (usable ? field(run.result.quality) : std::string()) << ',' << to_string(run.result.status) << ','
          << field(measure(static_cast<double>(stats.points_added))) << ','
          << field(measure(static_cast<double>(stats.hyperplanes_created))) << ',' << field(measure(run.seconds))
          << ',' << field(measure(run.cpu_seconds)) << ',' << run.repeats;
      if (run.algorithm == kPeer) continue;
      const bool comparable = peer != nullptr && usable && is_usable(peer->result.status);
      const auto against = [&](double theirs, double ours) { return comparable ? ratio(theirs, ours) : NAN; };
      out << ',' << field(against(peer->seconds, run.seconds)) << ','
          << field(against(static_cast<double>(peer->result.stats.points_added),
                           static_cast<double>(stats.points_added)))
          << ','
          << field(against(static_cast<double>(peer->result.stats.hyperplanes_created),
                           static_cast<double>(stats.hyperplanes_created)));
    }
    out << '\n';
  }
}

void write_summary_csv(const Experiment& experiment, std::ostream& out) {
  out << "group,group_value,closure,algorithm,cases";
  for (const char* measure : {"seconds", "points_added", "hyperplanes_created", "ratio_seconds",
                              "ratio_points_added", "ratio_hyperplanes"}) {
    for (const char* part : kSpreadParts) out << ',' << measure << '_' << part;
  }
  out << '\n';
  // Rows of one closure class and algorithm are contiguous, so that gnuplot draws each as one line.
  std::vector<Summary> rows = experiment.summaries;
  const auto closure_rank = [](const std::string& closure) { return closure == "all" ? 0 : closure == "fc" ? 1 : 2; };
  std::stable_sort(rows.begin(), rows.end(), [&](const Summary& a, const Summary& b) {
    if (closure_rank(a.closure) != closure_rank(b.closure)) return closure_rank(a.closure) < closure_rank(b.closure);
    return static_cast<int>(a.algorithm) < static_cast<int>(b.algorithm);
  });
  for (const Summary& s : rows) {
    out << field(s.group) << ',' << field(s.group_value) << ',' << s.closure << ',' << name_of(s.algorithm) << ','
        << s.cases;
    for (const Spread* spread : {&s.seconds, &s.points_added, &s.hyperplanes_created, &s.ratio_seconds,
                                 &s.ratio_points_added, &s.ratio_hyperplanes}) {
      spread_fields(out, *spread);
    }
    out << '\n';
  }
}

void write_throughput_csv(const Experiment& experiment, std::ostream& out) {
  out << "label,algorithm,threads,evaluations";
  for (const char* measure : {"rate", "ratio"}) {
    for (const char* part : kSpreadParts) out << ',' << measure << '_' << part;
  }
  out << ",cores_used,speedup\n";
  for (const Throughput& t : experiment.throughput) {
    out << field(t.label) << ',' << name_of(t.algorithm) << ',' << t.threads << ',' << t.evaluations;
    spread_fields(out, t.rate);
    spread_fields(out, t.ratio);
    out << ',' << field(t.cores_used) << ',' << field(t.speedup) << '\n';
  }
}

nlohmann::json to_json(const Experiment& experiment) {
  nlohmann::json document;
  document["experiment"] = experiment.name;
  document["title"] = experiment.title;
  document["parameters"] = experiment.parameters;
  document["seconds"] = experiment.seconds;
  document["algorithms"] = nlohmann::json::array();
  for (const Algorithm algorithm : experiment.algorithms) document["algorithms"].push_back(name_of(algorithm));
  document["cases"] = nlohmann::json::array();
  for (const Case& c : experiment.cases) {
    nlohmann::json item = {{"index", c.index}, {"group", c.group}, {"group_value", c.group_value},
                           {"closure", c.closure}, {"seed", c.seed}, {"recipe", c.recipe},
                           {"points", c.points}, {"scale", c.scale}, {"oracle", c.oracle_checked}};
    if (c.oracle_checked) item["exact_quality"] = json_number(c.exact_quality);
    item["runs"] = nlohmann::json::object();
    for (const Run& run : c.runs) {
      const Result& r = run.result;
      item["runs"][name_of(run.algorithm)] = {
          {"status", std::string(to_string(r.status))}, {"quality", json_number(r.quality)},
          {"force_closure", r.force_closure}, {"error_bound", json_number(r.error_bound)},
          {"points_added", r.stats.points_added}, {"hyperplanes_created", r.stats.hyperplanes_created},
          {"distance_tests", r.stats.distance_tests}, {"iterations", r.stats.iterations},
          {"terminated_early", r.stats.terminated_early}, {"seconds", json_number(run.seconds)},
          {"wall_seconds", json_number(run.wall_seconds)}, {"cpu_seconds", json_number(run.cpu_seconds)},
          {"repeats", run.repeats}, {"position", run.position}};
    }
    if (!c.failures.empty()) item["failures"] = c.failures;
    if (!c.notes.empty()) item["notes"] = c.notes;
    document["cases"].push_back(item);
  }
  document["summaries"] = nlohmann::json::array();
  for (const Summary& s : experiment.summaries) {
    nlohmann::json item = {{"group", s.group}, {"group_value", s.group_value}, {"closure", s.closure},
                           {"algorithm", name_of(s.algorithm)}, {"cases", s.cases},
                           {"seconds", spread_json(s.seconds)}, {"points_added", spread_json(s.points_added)},
                           {"hyperplanes_created", spread_json(s.hyperplanes_created)}};
    if (s.algorithm != kPeer) {
      item["ratio_seconds"] = spread_json(s.ratio_seconds);
      item["ratio_points_added"] = spread_json(s.ratio_points_added);
      item["ratio_hyperplanes"] = spread_json(s.ratio_hyperplanes);
    }
    document["summaries"].push_back(item);
  }
  document["throughput"] = nlohmann::json::array();
  for (const Throughput& t : experiment.throughput) {
    document["throughput"].push_back({{"label", t.label}, {"algorithm", name_of(t.algorithm)},
                                      {"threads", t.threads}, {"evaluations", t.evaluations},
                                      {"rate", spread_json(t.rate)}, {"ratio", spread_json(t.ratio)},
                                      {"cores_used", json_number(t.cores_used)}, {"speedup", json_number(t.speedup)}});
  }
  document["failures"] = experiment.failures;
  document["notes"] = experiment.notes;
  return document;
}

void write_outputs(const std::vector<Experiment>& experiments, RunInfo& info, const std::string& dir) {
  std::filesystem::create_directories(dir);
  const auto write = [&](const std::string& name, const auto& writer) {
    std::ofstream out(dir + "/" + name);
    if (!out) throw std::runtime_error("cannot write " + dir + "/" + name);
    writer(out);
    if (!out) throw std::runtime_error("error writing " + dir + "/" + name);
  };
  const bool plotting = gnuplot_available();
  std::string plot_problems =
      plotting ? "" : "gnuplot not found, plots skipped (install gnuplot-nox; the .gp scripts are in the output folder)";
  for (const Experiment& e : experiments) {
    write(e.name + ".csv", [&](std::ostream& out) { write_cases_csv(e, out); });
    write(e.name + "_summary.csv", [&](std::ostream& out) { write_summary_csv(e, out); });
    if (!e.throughput.empty()) write(e.name + "_throughput.csv", [&](std::ostream& out) { write_throughput_csv(e, out); });
    write(e.name + ".json", [&](std::ostream& out) { out << to_json(e).dump(1) << '\n'; });
    if (e.name == "meshes") write(e.name + "_objects.csv", [&](std::ostream& out) { write_mesh_objects_csv(e, out); });
    const std::string script = e.name == "meshes" ? meshes_gnuplot_script(e) : gnuplot_script(e);
    if (script.empty()) continue;
    write(e.name + ".gp", [&](std::ostream& out) { out << script; });
    if (!plotting) continue;
    const std::string problem = draw_plot(dir, e.name);
    if (!problem.empty()) plot_problems += (plot_problems.empty() ? "" : "; ") + problem;
  }
  info.gnuplot = plot_problems;
  nlohmann::json run = {{"command", info.command}, {"machine", info.machine}, {"qhull_version", info.qhull_version},
                        {"cgal_version", info.cgal_version}, {"load", info.load}, {"seed", info.seed}, {"sets", info.sets},
                        {"quick", info.quick}, {"threads", info.threads}, {"seconds", info.seconds},
                        {"plots", info.gnuplot.empty() ? std::string("drawn") : info.gnuplot}};
  run["experiments"] = nlohmann::json::array();
  for (const Experiment& e : experiments) {
    run["experiments"].push_back({{"name", e.name}, {"command", experiment_command(e, info)},
                                  {"cases", e.cases.size()}, {"failures", e.failures.size()},
                                  {"seconds", e.seconds}});
  }
  run["targets"] = target_lines(experiments);
  write("run.json", [&](std::ostream& out) { out << run.dump(1) << '\n'; });
  write("summary.md", [&](std::ostream& out) { out << summary_markdown(experiments, info); });
}

}  // namespace pqh::bench
