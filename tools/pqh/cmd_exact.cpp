// pqh exact: the exact quality by the CGAL/GMP oracle, one JSON line per input (DESIGN.md keys
// "quality", "sign", "squared_distance", "force_closure", "seconds", then details).
//
// Exit codes: 0 when every input ends ok or not_full_dimensional; 1 when the oracle itself fails
// (iteration_limit or numerical_failure: an oracle bug, reported on stderr); 2 on bad input.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli.h"
#include "oracle_json.h"
#include "pqh/oracle.h"

namespace pqh::cli {

void add_exact(CLI::App& app, int& exit_code) {
  auto paths = std::make_shared<std::vector<std::string>>();
  CLI::App* command = app.add_subcommand(
      "exact", "Exact quality by the CGAL/GMP oracle (FILE... or - for stdin), one JSON line each");
  command->add_option("input", *paths, "FILE..., or - for standard input")->required();
  command->callback([paths, &exit_code] {
    exit_code = kExitOk;
    for (const std::string& path : *paths) {
      const Input input = load_input(path);
      const oracle::ExactResult exact = oracle::exact_quality(input.points);
      if (exact.status == Status::invalid_input) throw InputError(path + ": " + exact.message);
      print_json(to_json(exact));
      if (exact.status != Status::ok && exact.status != Status::not_full_dimensional) {
        std::cerr << "pqh: " << path << ": oracle " << to_string(exact.status) << ": " << exact.message << '\n';
        exit_code = kExitDisagree;
      }
    }
  });
}

}  // namespace pqh::cli
