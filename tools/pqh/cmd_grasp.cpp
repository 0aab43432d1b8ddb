// pqh grasp: a random grasp's wrench set in qhull format, so `pqh grasp ... | qconvex s` works.
#include <iostream>
#include <sstream>

#include "cli.h"
#include "grasp_json.h"
#include "pqh/objects.h"

namespace pqh::cli {

void add_grasp(CLI::App& app, int& exit_code) {
  struct Arguments {
    std::string object{"bar"};
    int contacts{4};
    int edges{8};
    double friction{0.5};
    std::uint64_t seed{1};
    std::string wrench_set{"union"};
    bool json{false};
  };
  auto arguments = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(
      "grasp", "Sample a random grasp on an object and print its wrench set in qhull format");
  command->add_option("--object", arguments->object, "bar (1 x 0.1 x 0.1), box, cylinder or sphere")
      ->check(CLI::IsMember({"bar", "box", "cylinder", "sphere"}))
      ->capture_default_str();
  command->add_option("--contacts", arguments->contacts, "number of contacts")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  command->add_option("--edges", arguments->edges, "friction cone edges k")
      ->check(CLI::Range(3, 4096))
      ->capture_default_str();
  command->add_option("--friction", arguments->friction, "friction coefficient mu")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  command->add_option("--seed", arguments->seed, "random seed")->capture_default_str();
  command->add_option("--wrench-set", arguments->wrench_set, "union (W2, n*k points) or minkowski (W1, k^n)")
      ->check(CLI::IsMember({"union", "minkowski"}))
      ->capture_default_str();
  command->add_flag("--json", arguments->json, "print the grasp as grasp JSON instead of its wrenches");
  command->callback([arguments, &exit_code] {
    Object object{};
    parse_object(arguments->object, object);
    const WrenchSet set =
        arguments->wrench_set == "minkowski" ? WrenchSet::minkowski : WrenchSet::union_of_edges;
    const Grasp grasp = sample_grasp(object, arguments->contacts, arguments->edges,
                                     arguments->friction, arguments->seed, set);
    if (arguments->json) {
      std::cout << io::write_grasp_json(grasp);
      exit_code = kExitOk;
      return;
    }
    const WrenchResult wrenches = build_wrenches(grasp);
    if (!wrenches.outcome.is_ok()) throw InputError(wrenches.outcome.message);
    std::ostringstream comment;
    comment << "pqh grasp --object " << arguments->object << " --contacts " << arguments->contacts
            << " --edges " << arguments->edges << " --friction " << arguments->friction
            << " --seed " << arguments->seed << " --wrench-set " << arguments->wrench_set;
    std::cout << write_qhull(wrenches.wrenches, comment.str());
    exit_code = kExitOk;
  });
}

}  // namespace pqh::cli
