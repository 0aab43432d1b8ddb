// pqh check: run the core (or the qhull peer) and the exact oracle, and report whether they agree.
// Agreement is DESIGN.md's rule (oracle::compare: |quality - exact| <= 1e-9 s, the decision matching
// the exact sign beyond that, the error within the core's error_bound) and the core's certificate
// passing oracle::verify. One JSON line per file on stdout: {"file", "family", "agree", "core",
// "exact", "verify", "compare"}.
//
// A FILE (or -) that cannot be read or parsed is bad input: exit 2, as everywhere. A DIR is walked
// recursively in sorted order (names starting with '.' skipped); its unreadable or invalid files
// are both sides rejecting the input, so they count as agreeing, in a "rejected" column of the
// per-family table printed on stderr. A file's family is the first path component below DIR; for
// files directly in DIR it is the file name up to the first '-' or '_' followed by a digit
// ("cube-003.txt" -> "cube", "near-origin-on-facet-1" -> "near-origin-on-facet"), or the whole stem.
// Exit codes: 0 when everything agrees, 1 when anything disagrees, 2 on bad input or usage.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cli.h"
#include "oracle_json.h"
#include "pqh/oracle.h"
#include "pqh/quality.h"

namespace pqh::cli {
namespace {

namespace fs = std::filesystem;

nlohmann::json core_json(const Result& result) {
  nlohmann::json json;
  json["quality"] = result.quality;
  json["force_closure"] = result.force_closure;
  json["status"] = std::string(to_string(result.status));
  json["algorithm"] = std::string(to_string(result.algorithm));
  json["error_bound"] = result.error_bound;
  json["certified"] = result.certified;
  json["lower_bound"] = result.lower_bound;
  json["upper_bound"] = result.upper_bound;
  json["nearest_facet"] = result.nearest_facet;
  if (!result.witness_indices.empty()) {
    json["witness_indices"] = result.witness_indices;
    json["witness_weights"] = result.witness_weights;
  }
  json["definition4_distance"] = result.definition4_distance;
  json["seconds"] = result.stats.seconds;
  if (!result.message.empty()) json["message"] = result.message;
  return json;
}

struct CheckOutcome {
  bool agree{true};
  bool rejected{false};
  bool certified{false};  ///< the core's certify() proved a bracket within the band
  double error_over_scale{0.0};
};

struct FamilyRow {
  int cases{0};
  int agree{0};
  int rejected{0};
  int certified{0};
  double worst{0.0};
};

std::string family_of(const fs::path& root, const fs::path& file) {
  const fs::path relative = fs::relative(file, root);
  if (std::distance(relative.begin(), relative.end()) > 1) return relative.begin()->string();
  const std::string stem = file.stem().string();
  for (std::size_t i = 0; i + 1 < stem.size(); ++i) {
    if ((stem[i] == '-' || stem[i] == '_') && std::isdigit(static_cast<unsigned char>(stem[i + 1])) && i > 0) {
      return stem.substr(0, i);
    }
  }
  return stem;
}

// Checks one loaded input and prints its JSON line.
CheckOutcome check_points(const std::string& name, const std::string& family, const Points& points,
                     Algorithm algorithm) {
  const Result core = run_algorithm(points, algorithm);
  const oracle::ExactResult exact = oracle::exact_quality(points);
  const oracle::Verdict verdict = oracle::verify(points, core);
  const oracle::Agreement agreement = oracle::compare(points, core, exact);
  CheckOutcome outcome;
  outcome.agree = verdict.ok && agreement.agree;
  outcome.rejected = exact.status == Status::invalid_input && core.status == Status::invalid_input;
  outcome.certified = core.certified;
  outcome.error_over_scale = agreement.scale > 0.0 ? agreement.error / agreement.scale : agreement.error;
  nlohmann::json json;
  json["file"] = name;
  if (!family.empty()) json["family"] = family;
  json["agree"] = outcome.agree;
  json["core"] = core_json(core);
  json["exact"] = to_json(exact);
  json["verify"] = {{"ok", verdict.ok},
                    {"certificate", verdict.certificate},
                    {"lower_bound", verdict.lower_bound},
                    {"upper_bound", verdict.upper_bound},
                    {"tolerance", verdict.tolerance},
                    {"findings", to_json(verdict.findings)}};
  json["compare"] = {{"agree", agreement.agree},
                     {"error", agreement.error},
                     {"scale", agreement.scale},
                     {"tolerance", agreement.tolerance},
                     {"error_over_scale", outcome.error_over_scale},
                     {"findings", to_json(agreement.findings)}};
  print_json(json);
  return outcome;
}

std::vector<fs::path> files_under(const fs::path& root) {
  std::vector<fs::path> files;
  auto iterator = fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied);
  for (auto entry = fs::begin(iterator); entry != fs::end(iterator); ++entry) {
    if (entry->path().filename().string().rfind('.', 0) == 0) {
      if (entry->is_directory()) entry.disable_recursion_pending();
      continue;
    }
    if (entry->is_regular_file()) files.push_back(entry->path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

void print_table(const std::map<std::string, FamilyRow>& table) {
  std::fprintf(stderr, "%-28s %7s %7s %9s %18s %9s\n", "family", "cases", "agree", "rejected", "max |error|/scale",
               "certified");
  FamilyRow total;
  for (const auto& [family, row] : table) {
    std::fprintf(stderr, "%-28s %7d %7d %9d %18.3g %9d\n", family.c_str(), row.cases, row.agree, row.rejected, row.worst,
                 row.certified);
    total.cases += row.cases;
    total.agree += row.agree;
    total.rejected += row.rejected;
    total.certified += row.certified;
    total.worst = std::max(total.worst, row.worst);
  }
  std::fprintf(stderr, "%-28s %7d %7d %9d %18.3g %9d\n", "total", total.cases, total.agree, total.rejected, total.worst,
               total.certified);
}

}  // namespace

void add_check(CLI::App& app, int& exit_code) {
  auto paths = std::make_shared<std::vector<std::string>>();
  auto algorithm_name = std::make_shared<std::string>("pqh-fast");  // DESIGN.md's default
  CLI::App* command = app.add_subcommand(
      "check", "Run the core and the exact oracle on FILE..., - or DIR (recursively) and report agreement");
  add_algorithm_option(command, *algorithm_name);
  command->add_option("input", *paths, "FILE..., - for standard input, or DIR")->required();
  command->callback([paths, algorithm_name, &exit_code] {
    const Algorithm algorithm = algorithm_named(*algorithm_name);
    exit_code = kExitOk;
    std::map<std::string, FamilyRow> table;
    bool any_directory = false;
    for (const std::string& path : *paths) {
      if (path != "-" && fs::is_directory(path)) {
        any_directory = true;
        for (const fs::path& file : files_under(path)) {
          const std::string family = family_of(path, file);
          FamilyRow& row = table[family];
          ++row.cases;
          CheckOutcome outcome;
          try {
            const Input input = load_input(file.string());
            outcome = check_points(file.string(), family, input.points, algorithm);
          } catch (const InputError& error) {
            outcome.rejected = true;
            print_json({{"file", file.string()}, {"family", family}, {"agree", true}, {"status", "invalid_input"},
                        {"message", error.what()}});
          }
          row.agree += outcome.agree ? 1 : 0;
          row.rejected += outcome.rejected ? 1 : 0;
          row.certified += outcome.certified ? 1 : 0;
          row.worst = std::max(row.worst, outcome.error_over_scale);
          if (!outcome.agree) exit_code = kExitDisagree;
        }
        continue;
      }
      const Input input = load_input(path);
      if (!validate_points(input.points).is_ok()) throw InputError(path + ": " + validate_points(input.points).message);
      const CheckOutcome outcome = check_points(path, "", input.points, algorithm);
      if (!outcome.agree) {
        std::cerr << "pqh: " << path << ": the core and the oracle disagree\n";
        exit_code = kExitDisagree;
      }
    }
    if (any_directory) print_table(table);
  });
}

}  // namespace pqh::cli
