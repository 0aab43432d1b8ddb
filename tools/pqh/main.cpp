// pqh: Ferrari-Canny grasp quality by Partial QuickHull, checked against an exact oracle.
#include <exception>
#include <iostream>

#include "cli.h"

int main(int argc, char** argv) {
  using namespace pqh::cli;
  CLI::App app{"pqh: Ferrari-Canny grasp quality by Partial QuickHull, with an exact CGAL oracle.\n"
               "JSON goes to stdout, one object per input; messages go to stderr."};
  app.require_subcommand(1);
  int exit_code = kExitOk;
  add_quality(app, exit_code);
  add_exact(app, exit_code);
  add_check(app, exit_code);
  add_grasp(app, exit_code);
  add_bench(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "pqh: " << e.what() << " (see pqh --help)\n";
    return kExitBadInput;
  } catch (const InputError& e) {
    std::cerr << "pqh: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << "pqh: out of memory\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "pqh: internal error: " << e.what() << '\n';
    return kExitBadInput;
  }
  return exit_code;
}
