// Entry points: read the text, parse the YAML (syntax errors become InputError with the
// line), then the sections in a fixed order, then the placement checks.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <system_error>

#include "centibug/errors.h"
#include "centibug/scenario.h"
#include "scenario/parse.h"

namespace centibug {

using scenario_internal::Field;

ScenarioDef ParseScenario(const std::string& yaml_text, const std::string& source_name,
                          const std::string& base_dir, const LoadOptions& options) {
  const YAML::Node root = scenario_internal::LoadYamlText(yaml_text, source_name);
  if (root.IsNull()) {
    throw InputError(source_name, 1, "", "the scenario is empty (it needs at least a task)");
  }
  const Field file = scenario_internal::RootField(root, source_name);
  file.ExpectKeys({"name", "description", "world", "robot", "sensor", "task", "planner", "sim"});

  ScenarioDef def;
  def.source = source_name;
  const std::optional<Field> name = file.Optional("name");
  if (name) {
    def.name = name->String();
    if (def.name.empty()) name->Fail("must not be empty");
    // Names go into file names, CSV rows, SVG titles and one-line messages.
    if (std::any_of(def.name.begin(), def.name.end(),
                    [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; })) {
      name->Fail("must be one line without control characters, got '" + ClipValue(def.name) + "'");
    }
  } else {
    def.name = std::filesystem::path(source_name).stem().string();
    if (def.name.empty()) def.name = "scenario";
  }
  if (const std::optional<Field> description = file.Optional("description")) {
    def.description = description->String();
  }
  if (const std::optional<Field> world = file.Optional("world")) {
    scenario_internal::ParseWorld(*world, base_dir, options, &def);
  }
  if (const std::optional<Field> robot = file.Optional("robot")) {
    def.robot = scenario_internal::ParseRobot(*robot);
  }
  if (const std::optional<Field> sensor = file.Optional("sensor")) {
    def.sensor = scenario_internal::ParseSensor(*sensor);
  }
  const scenario_internal::TaskFields task =
      scenario_internal::ParseTask(file.Required("task"), &def);
  def.planner = scenario_internal::ParsePlanner(file.Optional("planner"));
  if (const std::optional<Field> sim = file.Optional("sim")) {
    scenario_internal::ParseSim(*sim, &def);
  }
  scenario_internal::CheckPlacement(def, task);
  return def;
}

ScenarioDef LoadScenario(const std::string& path, const LoadOptions& options) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw InputError(path, 0, "", "is a directory, not a scenario file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open the scenario file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, 0, "", "cannot read the scenario file");
  std::string base_dir = std::filesystem::path(path).parent_path().string();
  if (base_dir.empty()) base_dir = ".";
  return ParseScenario(text.str(), path, base_dir, options);
}

ScenarioDef DefaultScenario() {
  return ParseScenario(DefaultScenarioYaml(), "<built-in default>", ".");
}

}  // namespace centibug
