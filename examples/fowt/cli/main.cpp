/// @file main.cpp
/// @brief The `fowt` program: subcommands registered by the files of examples/fowt/cli/
/// (see registry.hpp). Usage: `fowt [--json] [--design FILE] <subcommand> [options]`;
/// `fowt --help` and `fowt <subcommand> --help` list everything.
///
/// Exit codes: 0 success; 2 bad input (unknown option, malformed or out-of-range design,
/// wind outside the tables, ...), with a one-line message on stderr; 1 an unexpected failure.
#include <exception>
#include <iostream>
#include <map>
#include <string>

#include <CLI/CLI.hpp>
#include <tide/core/error.hpp>

#include "registry.hpp"

int main(int argc, char** argv) {
  using fowt::cli::GlobalOptions;
  GlobalOptions global;
  CLI::App app{
      "fowt: the floating offshore wind turbine example of tide (NREL 5 MW on OC3-Hywind, "
      "reduced-order 4-DOF model). Results are SI; --json keys are documented in docs/fowt.md.",
      "fowt"};
  app.fallthrough();  // --json / --design also after the subcommand name
  app.require_subcommand(1);
  app.add_flag("--json", global.json, "print one JSON object (stable keys, SI units)");
  app.add_option("--design", global.design_file,
                 "plant design JSON file (tower and optional blade); default: the baseline");

  std::map<const CLI::App*, fowt::cli::Runner> runners;
  try {
    for (const auto& c : fowt::cli::sorted_commands()) {
      CLI::App* sub = app.add_subcommand(c.name, c.description);
      runners[sub] = c.setup(*sub, global);
    }
  } catch (const std::exception& e) {
    std::cerr << "fowt: internal error while setting up the commands: " << e.what() << "\n";
    return 1;
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints the message and usage hint on stderr
    return code == 0 ? 0 : 2;
  }

  try {
    for (const auto& [sub, run] : runners) {
      if (sub->parsed()) return run(std::cout);
    }
    std::cerr << "fowt: error: no subcommand given; see fowt --help\n";
    return 2;
  } catch (const tide::Error& e) {
    std::cerr << "fowt: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "fowt: unexpected failure: " << e.what() << "\n";
    return 1;
  }
}
