// pqh check: Run the core and the oracle and report whether they agree.
#include "cli.h"

namespace pqh::cli {

void add_check(CLI::App& app, int& exit_code) {
  auto path = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand("check", "Run the core and the oracle and report whether they agree");
  command->add_option("input", *path, "FILE, or - for standard input");
  command->callback([path, &exit_code] {
    if (!path->empty()) load_input(*path);
    exit_code = kExitBadInput;
    throw InputError("check: not available yet (issue pending)");
  });
}

}  // namespace pqh::cli
