// pqh quality: the quality of point sets or grasp files, one JSON line each (DESIGN.md keys), in
// input order; `--threads N` spreads them over the batch pool, `--stream` reads many sets per input.
//
// Exit codes: 0 when every input ends ok or not_full_dimensional; 1 when some input ends with
// iteration_limit or numerical_failure (its JSON line is still printed, with "message", and one line
// goes to stderr); 2 on bad input or usage (one line on stderr, nothing more is processed), which
// includes a point matrix the core itself rejects as invalid_input.
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "batch.h"
#include "cli.h"
#include "cone_json.h"
#include "grasp_json.h"
#include "pqh/quality.h"

namespace pqh::cli {
namespace {

nlohmann::json to_json(const Result& result) {
  nlohmann::json json;
  json["quality"] = result.quality;
  json["force_closure"] = result.force_closure;
  json["status"] = std::string(to_string(result.status));
  json["algorithm"] = std::string(to_string(result.algorithm));
  json["dimension"] = result.dimension;
  json["points"] = result.points;
  json["points_added"] = result.stats.points_added;
  json["hyperplanes_created"] = result.stats.hyperplanes_created;
  json["distance_tests"] = result.stats.distance_tests;
  json["iterations"] = result.stats.iterations;
  json["terminated_early"] = result.stats.terminated_early;
  json["error_bound"] = result.error_bound;
  json["certified"] = result.certified;
  json["lower_bound"] = result.lower_bound;
  json["upper_bound"] = result.upper_bound;
  json["nearest_facet"] = result.nearest_facet;
  json["definition4_distance"] = result.definition4_distance;
  json["seconds"] = result.stats.seconds;
  if (result.status != Status::ok) json["message"] = result.message;
  if (!result.witness_indices.empty()) {
    json["witness_indices"] = result.witness_indices;
    json["witness_weights"] = result.witness_weights;
  }
  if (!result.skipped_points.empty()) json["skipped_points"] = result.skipped_points;
  if (!result.coned_dents.empty()) json["coned_dents"] = result.coned_dents;
  if (!std::isnan(result.threshold)) {
    json["threshold"] = result.threshold;
    json["above"] = result.above.has_value() ? nlohmann::json(*result.above) : nlohmann::json(nullptr);
  }
  if (!result.stopped_by.empty()) json["stopped_by"] = result.stopped_by;
  return json;
}

// --cone-bracket: each input is a grasp JSON file, all read before any is computed; each line is
// the inscribed pyramid's (what `pqh quality FILE` prints) plus the true cones' bracket.
int print_cone_brackets(const std::vector<std::string>& paths, Algorithm algorithm) {
  std::vector<Grasp> grasps;
  for (const std::string& path : paths) {
    const std::string text = read_text(path);
    if (!io::looks_like_json(text)) throw InputError(path + ": --cone-bracket needs a grasp JSON file, not points");
    const io::GraspFile file = io::parse_grasp_json(text);
    if (!file.outcome.is_ok()) throw InputError(path + ": " + file.outcome.message);
    const Outcome valid = validate_grasp(file.grasp);
    if (!valid.is_ok()) throw InputError(path + ": " + valid.message);
    grasps.push_back(file.grasp);
  }
  int exit_code = kExitOk;
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    const ConeBracket bracket = checked_cone_bracket(grasps[i], algorithm, paths[i] + ": ");
    nlohmann::json line = to_json(bracket.inscribed);
    line["true_cone_lower"] = bracket.true_cone_lower;
    line["true_cone_upper"] = bracket.true_cone_upper;
    line["true_cone_certified"] = bracket.certified;
    print_json(line);
    if (report_cone_outcome(bracket, paths[i] + ": ") != kExitOk) exit_code = kExitDisagree;
  }
  return exit_code;
}

}  // namespace

void add_quality(CLI::App& app, int& exit_code) {
  auto paths = std::make_shared<std::vector<std::string>>();
  auto algorithm_name = std::make_shared<std::string>("pqh-fast");  // DESIGN.md's default
  auto threads = std::make_shared<int>(1);
  auto stream = std::make_shared<bool>(false);
  auto options = std::make_shared<Options>();
  auto cone = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand(
      "quality", "Compute the quality of point sets or grasp files (FILE... or - for stdin), one JSON line each");
  add_algorithm_option(command, *algorithm_name);
  command->add_option("--threads", *threads, "Evaluate the inputs on this many threads (output stays in input order)")
      ->check(CLI::Range(1, 256));
  command->add_flag("--stream", *stream,
                    "Each input holds many qhull-format point sets back to back; one JSON line per set");
  CLI::Option* threshold = command->add_option("--threshold", options->threshold,
                      "Answer \"is Q > q?\" (\"above\"), stopping as soon as the proved bracket excludes q")
      ->check(CLI::Number);
  command->add_option("--max-expansions", options->max_expansions,
                      "Stop after N expansions and report the bracket proved so far")
      ->check(CLI::NonNegativeNumber);
  command->add_flag("--cone-bracket", *cone,
                    "Grasp JSON inputs only: add true_cone_lower/true_cone_upper, the quality of the true friction "
                    "cones bracketed by the inscribed and circumscribed pyramids (one input at a time)")
      ->excludes("--stream")
      ->excludes(threshold);
  command->add_option("input", *paths, "FILE..., or - for standard input")->required();
  command->callback([paths, algorithm_name, threads, stream, options, threshold, cone, &exit_code] {
    if (threshold->count() > 0 && !std::isfinite(options->threshold)) {
      throw InputError("--threshold must be a finite number");
    }
    const Algorithm algorithm = algorithm_named(*algorithm_name);
    if (algorithm == Algorithm::qhull && (threshold->count() > 0 || options->max_expansions >= 0)) {
      throw InputError("--threshold and --max-expansions need a core algorithm; qhull computes the whole hull");
    }
    if (*cone) {
      if (options->max_expansions >= 0) throw InputError("--cone-bracket computes both pyramids in full: drop --max-expansions");
      exit_code = print_cone_brackets(*paths, algorithm);
      return;
    }
    exit_code = kExitOk;
    // Everything is read (and every parse error reported) before anything is computed.
    std::vector<Input> inputs;
    for (const std::string& path : *paths) {
      if (*stream) {
        for (Input& set : load_stream(path)) inputs.push_back(std::move(set));
      } else {
        inputs.push_back(load_input(path));
      }
    }
    std::vector<Points> sets;
    sets.reserve(inputs.size());
    for (Input& input : inputs) sets.push_back(std::move(input.points));
    // One quality() per set on the pool; each worker writes only its own result slots.
    const std::vector<Result> results = bench::evaluate_batch(sets, algorithm, *options, *threads);
    for (std::size_t i = 0; i < results.size(); ++i) {
      const Result& result = results[i];
      if (result.status == Status::invalid_input) throw InputError(inputs[i].name + ": " + result.message);
      print_json(to_json(result));
      if (result.status == Status::iteration_limit || result.status == Status::numerical_failure) {
        std::cerr << "pqh: " << inputs[i].name << ": " << to_string(result.status) << ": " << result.message << '\n';
        exit_code = kExitDisagree;
      }
    }
  });
}

}  // namespace pqh::cli
