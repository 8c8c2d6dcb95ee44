// `centibug validate FILE...`: parse and check scenarios (including their maps) without
// simulating; one line per file.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "centibug/errors.h"
#include "centibug/scenario.h"
#include "commands.h"

namespace centibug::cli {
namespace {

struct ValidateOptions {
  std::vector<std::string> files;
  std::string data_dir;
};

/// Returns true when the file is a valid scenario; prints one line either way.
bool ValidateOne(const std::string& file, const LoadOptions& load_options) {
  try {
    const ScenarioDef scenario = LoadScenario(file, load_options);
    // Everything `run` does before its first step, so that a file that validates runs: the
    // world, the planner and the simulator are built (and thrown away).
    CheckRunnable(scenario);
    // Obstacles counts static and moving ones (crowd pedestrians included); maps are separate.
    fmt::print("ok: {} ({}, {} obstacles, {} maps, planner {})\n", file, scenario.name,
               scenario.obstacles.size() + scenario.moving.size(), scenario.maps.size(),
               scenario.planner.type);
    return true;
  } catch (const InputError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
  } catch (const std::exception& e) {
    // The loader should only throw InputError; say which file anything else came from.
    fmt::print(stderr, "error: {}: {}\n", file, e.what());
  }
  return false;
}

int Execute(const ValidateOptions& options) {
  LoadOptions load_options;
  load_options.data_dir = ResolveDataDir(options.data_dir);
  bool all_ok = true;
  for (const std::string& file : options.files) {
    // Keep going after a failure so one call reports every bad file.
    if (!ValidateOne(file, load_options)) all_ok = false;
  }
  return all_ok ? kExitOk : kExitBadInput;
}

}  // namespace

void AddValidateCommand(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<ValidateOptions>();
  CLI::App* validate = app.add_subcommand(
      "validate", "Check scenario files (syntax, fields, ranges, maps) without running them");
  validate->footer(
      "Prints `ok: FILE (NAME, N obstacles, M maps, planner X)` for each valid file, where N\n"
      "counts static and moving obstacles (crowd pedestrians included), and\n"
      "`error: FILE:LINE: FIELD: MESSAGE` on stderr for each invalid one.\n"
      "Exit code 1 if any file failed.\n"
      "Example:\n"
      "  centibug validate scenarios/*.yaml");
  validate->add_option("files", options->files, "Scenario YAML files")->required();
  validate->add_option("--data-dir", options->data_dir, kDataDirHelp);
  validate->callback([options, exit_code]() { *exit_code = Execute(*options); });
}

}  // namespace centibug::cli
