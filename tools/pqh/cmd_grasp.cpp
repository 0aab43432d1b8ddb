// pqh grasp: a random grasp's wrench set in qhull format, so `pqh grasp ... | qconvex s` works.
// The grasp is on an analytic object (--object) or on a closed triangle mesh (--mesh FILE).
#include <iostream>
#include <sstream>

#include "cli.h"
#include "cone_json.h"
#include "grasp_json.h"
#include "mesh.h"
#include "mesh_grasp.h"
#include "pqh/objects.h"

namespace pqh::cli {
namespace {

struct Arguments {
  std::string object{"bar"};
  std::string mesh;
  std::string sampler{"area"};
  int contacts{4};
  int edges{8};
  double friction{0.5};
  std::string model{"hard"};
  double torsion{0.1};
  double torque_scale{0.0};  // 0: the default (1 for objects, the mesh's radius about its centre)
  double unit_scale{1.0};
  std::uint64_t seed{1};
  std::string wrench_set{"union"};
  bool json{false};
  bool cone_bracket{false};
  std::string algorithm{"pqh-fast"};  // DESIGN.md's default
};

ContactModel model_named(const std::string& name) {
  if (name == "frictionless") return ContactModel::frictionless;
  if (name == "soft") return ContactModel::soft;
  return ContactModel::hard;
}

std::string shortest(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// The mesh's units as the JSON and the comment line report them.
std::string units(double unit_scale) {
  return unit_scale == 1.0 ? "as in the file" : "file units x " + shortest(unit_scale);
}

Grasp mesh_grasp(const Arguments& a, std::string& comment, std::string& scale) {
  io::MeshFile file = io::read_mesh_file(a.mesh);
  if (!file.outcome.is_ok()) throw InputError(a.mesh + ": " + file.outcome.message);
  for (const std::string& note : file.mesh.notes) std::cerr << "pqh: " << a.mesh << ": " << note << '\n';
  if (a.unit_scale != 1.0) io::scale_mesh(file.mesh, a.unit_scale);
  io::MeshGraspOptions options;
  io::parse_sampler(a.sampler, options.sampler);
  options.contacts = a.contacts;
  options.edges = a.edges;
  options.friction = a.friction;
  options.model = model_named(a.model);
  options.torsion = a.torsion;
  options.torque_scale = a.torque_scale;
  options.wrench_set = a.wrench_set == "minkowski" ? WrenchSet::minkowski : WrenchSet::union_of_edges;
  options.seed = a.seed;
  const io::MeshGrasp sampled = io::sample_mesh_grasp(file.mesh, options);
  if (!sampled.outcome.is_ok()) throw InputError(a.mesh + ": " + sampled.outcome.message);
  scale = units(a.unit_scale);
  const Eigen::Vector3d& c = file.mesh.centre_of_mass;
  std::ostringstream line;
  line << "pqh grasp --mesh " << a.mesh << " --sampler " << a.sampler << " --contacts " << a.contacts << " --edges "
       << a.edges << " --friction " << a.friction << " --model " << a.model << " --seed " << a.seed
       << " --wrench-set " << a.wrench_set;
  if (a.unit_scale != 1.0) line << " --unit-scale " << a.unit_scale;
  line << "; units " << scale << ", torque_scale " << sampled.grasp.torque_scale << ", centre of mass " << c.x()
       << ' ' << c.y() << ' ' << c.z() << ", volume " << file.mesh.volume;
  comment = line.str();
  return sampled.grasp;
}

Grasp object_grasp(const Arguments& a, std::string& comment) {
  if (a.sampler != "area") throw InputError("--sampler antipodal needs --mesh");
  if (a.unit_scale != 1.0) throw InputError("--unit-scale needs --mesh");
  Object object{};
  parse_object(a.object, object);
  const WrenchSet set = a.wrench_set == "minkowski" ? WrenchSet::minkowski : WrenchSet::union_of_edges;
  Grasp grasp = sample_grasp(object, a.contacts, a.edges, a.friction, a.seed, set);
  grasp.model = model_named(a.model);
  grasp.torsion = a.torsion;
  if (a.torque_scale > 0.0) grasp.torque_scale = a.torque_scale;
  std::ostringstream line;
  line << "pqh grasp --object " << a.object << " --contacts " << a.contacts << " --edges " << a.edges
       << " --friction " << a.friction << " --seed " << a.seed << " --wrench-set " << a.wrench_set;
  if (a.model != "hard") line << " --model " << a.model;
  if (a.torque_scale > 0.0) line << " --torque-scale " << a.torque_scale;
  comment = line.str();
  return grasp;
}

}  // namespace

void add_grasp(CLI::App& app, int& exit_code) {
  auto arguments = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(
      "grasp", "Sample a random grasp on an object or a mesh and print its wrench set in qhull format");
  CLI::Option* object =
      command->add_option("--object", arguments->object, "bar (1 x 0.1 x 0.1), box, cylinder or sphere")
          ->check(CLI::IsMember({"bar", "box", "cylinder", "sphere"}))
          ->capture_default_str();
  command
      ->add_option("--mesh", arguments->mesh,
                   "a closed triangle mesh (.off, .obj, .stl, .ply): contacts on its surface, torques about "
                   "its centre of mass")
      ->excludes(object);
  command->add_option("--sampler", arguments->sampler,
                      "area (contacts uniform by area) or antipodal (pairs as Dex-Net samples them; --mesh only)")
      ->check(CLI::IsMember({"area", "antipodal"}))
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
  command->add_option("--model", arguments->model, "contact model: hard, frictionless or soft")
      ->check(CLI::IsMember({"hard", "frictionless", "soft"}))
      ->capture_default_str();
  command->add_option("--torsion", arguments->torsion, "soft model: torsional friction coefficient (a length)")
      ->check(CLI::Range(0.0, 1e300))
      ->capture_default_str();
  command->add_option("--torque-scale", arguments->torque_scale,
                      "divide torques by this length, in the units after --unit-scale (default: 1 for objects; "
                      "for meshes the largest distance from the centre of mass to a vertex)")
      ->check(CLI::PositiveNumber);
  command->add_option("--unit-scale", arguments->unit_scale,
                      "multiply the mesh's coordinates by this (e.g. 0.001 for a file in millimetres)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--seed", arguments->seed, "random seed")->capture_default_str();
  command->add_option("--wrench-set", arguments->wrench_set, "union (W2, n*k points) or minkowski (W1, k^n)")
      ->check(CLI::IsMember({"union", "minkowski"}))
      ->capture_default_str();
  CLI::Option* json =
      command->add_flag("--json", arguments->json, "print the grasp as grasp JSON instead of its wrenches");
  CLI::Option* cone =
      command
          ->add_flag("--cone-bracket", arguments->cone_bracket,
                     "print one JSON line bracketing the quality of the true friction cones between the inscribed "
                     "and circumscribed k-edge pyramids, instead of the wrenches")
          ->excludes(json);
  add_algorithm_option(command, arguments->algorithm);
  command->get_option("--algorithm")->needs(cone);
  command->callback([arguments, &exit_code] {
    const Arguments& a = *arguments;
    std::string comment;
    std::string scale;
    const Grasp grasp = a.mesh.empty() ? object_grasp(a, comment) : mesh_grasp(a, comment, scale);
    if (a.json) {
      if (scale.empty()) {
        std::cout << io::write_grasp_json(grasp);
      } else {
        nlohmann::json document = nlohmann::json::parse(io::write_grasp_json(grasp));
        document["scale"] = scale;
        std::cout << document.dump(2) << '\n';
      }
      exit_code = kExitOk;
      return;
    }
    if (a.cone_bracket) {
      const ConeBracket bracket = checked_cone_bracket(grasp, algorithm_named(a.algorithm), "");
      nlohmann::json line = to_json(bracket, grasp);
      line["grasp"] = comment;
      print_json(line);
      exit_code = report_cone_outcome(bracket, "");
      return;
    }
    const WrenchResult wrenches = build_wrenches(grasp);
    if (!wrenches.outcome.is_ok()) throw InputError(wrenches.outcome.message);
    std::cout << write_qhull(wrenches.wrenches, comment);
    exit_code = kExitOk;
  });
}

}  // namespace pqh::cli
