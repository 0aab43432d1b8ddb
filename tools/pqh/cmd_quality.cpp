// pqh quality: Compute the quality of a point set or grasp file (FILE or - for stdin).
#include "cli.h"

namespace pqh::cli {

void add_quality(CLI::App& app, int& exit_code) {
  auto path = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand("quality", "Compute the quality of a point set or grasp file (FILE or - for stdin)");
  command->add_option("input", *path, "FILE, or - for standard input");
  command->callback([path, &exit_code] {
    if (!path->empty()) load_input(*path);
    exit_code = kExitBadInput;
    throw InputError("quality: not available yet (issue pending)");
  });
}

}  // namespace pqh::cli
