// pqh bench: The paper's experiments against qhull.
#include "cli.h"

namespace pqh::cli {

void add_bench(CLI::App& app, int& exit_code) {
  auto path = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand("bench", "The paper's experiments against qhull");
  command->add_option("input", *path, "FILE, or - for standard input");
  command->callback([path, &exit_code] {
    if (!path->empty()) load_input(*path);
    exit_code = kExitBadInput;
    throw InputError("bench: not available yet (issue pending)");
  });
}

}  // namespace pqh::cli
