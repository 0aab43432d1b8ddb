#pragma once
// Shared pieces of the pqh command line: input loading and the error that ends a command with
// exit code 2 and one line on stderr.

#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "pqh/points.h"
#include "pqh/quality.h"

namespace pqh::cli {

/// Exit codes (DESIGN.md).
inline constexpr int kExitOk = 0;
inline constexpr int kExitDisagree = 1;
inline constexpr int kExitBadInput = 2;

/// Bad input or usage: main() prints "pqh: <what>" and exits 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A loaded input: the points and where they came from.
struct Input {
  std::string name;  ///< the path, or "-" for standard input
  Points points;
};

/// Reads a file (or "-" for stdin) of either format: grasp JSON (first byte '{', turned into its
/// wrench set) or qhull points. @throws InputError with the parser's message, prefixed by the name.
Input load_input(const std::string& path);

/// Reads a stream of qhull-format point sets written back to back (each: dimension line, count
/// line, that many point lines; blank lines between sets are skipped). Each set is named
/// "PATH: set K (line L)". @throws InputError naming the first bad set, or for an empty stream.
std::vector<Input> load_stream(const std::string& path);

/// Reads a whole file or stdin as text, refusing inputs over 1 GiB. @throws InputError.
std::string read_text(const std::string& path);

/// Adds `--algorithm quickhull|pqh|pqh-heap|pqh-fast|qhull` (default pqh) to a subcommand.
void add_algorithm_option(CLI::App* command, std::string& name);

/// Parses the --algorithm value. @throws InputError for an unknown name.
Algorithm algorithm_named(const std::string& name);

/// Runs one algorithm: the core's quality(), or the qhull peer for Algorithm::qhull.
Result run_algorithm(const Points& points, Algorithm algorithm);

/// Prints one JSON object per line on stdout.
void print_json(const nlohmann::json& object);

/// Each subcommand registers itself and its callback, which returns the exit code.
void add_quality(CLI::App& app, int& exit_code);
void add_exact(CLI::App& app, int& exit_code);
void add_check(CLI::App& app, int& exit_code);
void add_grasp(CLI::App& app, int& exit_code);
void add_bench(CLI::App& app, int& exit_code);

}  // namespace pqh::cli
