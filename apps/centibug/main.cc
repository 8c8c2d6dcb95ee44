// centibug: command-line front end. Each subcommand lives in its own *_command.cc file.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "centibug/errors.h"
#include "commands.h"

// CMakeLists.txt defines CENTIBUG_VERSION from project(VERSION): the one place it is kept.
#ifndef CENTIBUG_VERSION
#error "CENTIBUG_VERSION must be defined by the build (see CMakeLists.txt)"
#endif

int main(int argc, char** argv) {
  CLI::App app{
      "centibug: sensor-based local path planning for a multi-link (centipede) wheeled\n"
      "robot, centred on the MCSB algorithm (Das, Dutta and Debnath, 2019).",
      "centibug"};
  app.set_version_flag("--version", std::string("centibug ") + CENTIBUG_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 = success (run: goal reached), 1 = bad input, bad option or I/O error,\n"
      "2 = run finished without reaching the goal (unreachable, stuck, collision, timeout).\n"
      "Run `centibug SUBCOMMAND --help` for the options of one subcommand.");

  int exit_code = centibug::cli::kExitOk;
  centibug::cli::AddRunCommand(app, &exit_code);
  centibug::cli::AddValidateCommand(app, &exit_code);
  centibug::cli::AddListCommand(app, &exit_code);
  centibug::cli::AddOptimalCommand(app, &exit_code);
  centibug::cli::AddBenchCommand(app, &exit_code);
  centibug::cli::AddCompareCommand(app, &exit_code);

  // CLI11 would answer an unknown subcommand with "A subcommand is required".
  if (argc > 1 && argv[1][0] != '-') {
    const std::string name = argv[1];
    std::string known;
    bool found = false;
    for (const CLI::App* command : app.get_subcommands([](CLI::App*) { return true; })) {
      found = found || command->get_name() == name;
      known += (known.empty() ? "" : ", ") + command->get_name();
    }
    if (!found) {
      std::fprintf(stderr, "error: unknown subcommand '%s' (expected one of: %s)\n",
                   centibug::ClipValue(name).c_str(), known.c_str());
      return centibug::cli::kExitBadInput;
    }
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version come through here with code 0; every real parse error (CLI11
    // uses its own codes, e.g. 105 for a conversion error) becomes the bad-input code.
    const int code = app.exit(e);
    return code == 0 ? centibug::cli::kExitOk : centibug::cli::kExitBadInput;
  } catch (const std::exception& e) {
    // A subcommand callback that let something through (e.g. std::bad_alloc, a std::system_error
    // from a thread): report it instead of std::terminate.
    std::fprintf(stderr, "error: %s\n", e.what());
    return centibug::cli::kExitBadInput;
  }
  return exit_code;
}
