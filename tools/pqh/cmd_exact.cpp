// pqh exact: Exact quality by the CGAL/GMP oracle.
#include "cli.h"

namespace pqh::cli {

void add_exact(CLI::App& app, int& exit_code) {
  auto path = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand("exact", "Exact quality by the CGAL/GMP oracle");
  command->add_option("input", *path, "FILE, or - for standard input");
  command->callback([path, &exit_code] {
    if (!path->empty()) load_input(*path);
    exit_code = kExitBadInput;
    throw InputError("exact: not available yet (issue pending)");
  });
}

}  // namespace pqh::cli
