#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include "cli.h"
#include "grasp_json.h"
#include "qhull_peer.h"
#include "pqh/wrench.h"

namespace pqh::cli {

std::string read_text(const std::string& path) {
  constexpr std::size_t kMaxBytes = std::size_t{1} << 30;
  std::string text;
  std::istream* stream = &std::cin;
  std::ifstream file;
  if (path != "-") {
    file.open(path, std::ios::binary);
    if (!file) throw InputError(path + ": cannot open file");
    stream = &file;
  }
  char buffer[1 << 16];
  while (*stream) {
    stream->read(buffer, sizeof buffer);
    text.append(buffer, static_cast<std::size_t>(stream->gcount()));
    if (text.size() > kMaxBytes) throw InputError(path + ": input larger than 1 GiB");
  }
  if (stream->bad()) throw InputError(path + ": read error");
  return text;
}

Input load_input(const std::string& path) {
  Input input{path, {}};
  const std::string text = read_text(path);
  if (io::looks_like_json(text)) {
    const io::GraspFile grasp = io::parse_grasp_json(text);
    if (!grasp.outcome.is_ok()) throw InputError(path + ": " + grasp.outcome.message);
    WrenchResult wrenches = build_wrenches(grasp.grasp);
    if (!wrenches.outcome.is_ok()) throw InputError(path + ": " + wrenches.outcome.message);
    input.points = std::move(wrenches.wrenches);
    return input;
  }
  PointFile file = parse_qhull(text);
  if (!file.outcome.is_ok()) throw InputError(path + ": " + file.outcome.message);
  input.points = std::move(file.points);
  return input;
}

void add_algorithm_option(CLI::App* command, std::string& name) {
  command->add_option("--algorithm", name, "quickhull, pqh, pqh-heap, pqh-fast or qhull (default pqh-fast)")
      ->check(CLI::IsMember({"quickhull", "pqh", "pqh-heap", "pqh-fast", "qhull"}));
}

Algorithm algorithm_named(const std::string& name) {
  Algorithm algorithm = Algorithm::pqh;
  if (!parse_algorithm(name, algorithm)) throw InputError("unknown algorithm " + name);
  return algorithm;
}

Result run_algorithm(const Points& points, Algorithm algorithm) {
  return algorithm == Algorithm::qhull ? qhull_quality(points) : quality(points, algorithm);
}

void print_json(const nlohmann::json& object) { std::cout << object.dump() << '\n' << std::flush; }

}  // namespace pqh::cli
