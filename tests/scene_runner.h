// The one way tests load and run a shipped scene (scenarios/<name>.yaml): optionally with
// another planner or other planner parameters, then the run and its metrics. Tests that need
// more (another sensor, kinematics, limits) change the loaded ScenarioDef and run that.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "centibug/metrics.h"
#include "centibug/planner.h"
#include "centibug/scenario.h"

namespace centibug_test {

inline std::string ScenariosDir() { return std::string(CENTIBUG_SOURCE_DIR) + "/scenarios/"; }

/// ctest sets CENTIBUG_DATA (CMakeLists.txt); a test binary run by hand falls back to the
/// same default, ../shared/data beside the source tree, so crowd_eth loads either way.
inline centibug::LoadOptions SceneLoadOptions() {
  centibug::LoadOptions options;
  const char* data = std::getenv("CENTIBUG_DATA");
  options.data_dir =
      data != nullptr ? std::string(data) : std::string(CENTIBUG_SOURCE_DIR) + "/../shared/data";
  return options;
}

/// The shipped scenes: the stems of scenarios/*.yaml (not the invalid/ and maps/ folders),
/// sorted.
inline std::vector<std::string> ShippedSceneNames() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(ScenariosDir())) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
      names.push_back(entry.path().stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

/// The `planner` argument of LoadScene and RunScene that keeps the scene's own planner.
inline const std::string kShippedPlanner;

/// scenarios/<scene>.yaml. With a `planner` the scene gets that planner at its defaults plus
/// `params`, as a bench suite's planner entry does (the scene's own parameters are its own
/// planner's); without one, `params` override the scene's own planner's. Unknown names and
/// bad values throw, as in a scenario file.
inline centibug::ScenarioDef LoadScene(const std::string& scene,
                                       const std::string& planner = kShippedPlanner,
                                       const centibug::PlannerParams& params = {}) {
  centibug::ScenarioDef scenario =
      centibug::LoadScenario(ScenariosDir() + scene + ".yaml", SceneLoadOptions());
  centibug::PlannerParams given = params;
  if (planner.empty()) {
    given = scenario.planner.params;
    for (const auto& [name, value] : params) given[name] = value;
  } else {
    scenario.planner.type = planner;
  }
  const centibug::PlannerInfo* info = centibug::FindPlanner(scenario.planner.type);
  if (info == nullptr) {
    throw std::invalid_argument("unknown planner '" + scenario.planner.type + "'");
  }
  scenario.planner.params = centibug::ResolveParams(*info, given);
  return scenario;
}

struct SceneRun {
  centibug::ScenarioDef scenario;
  centibug::Trace trace;
  centibug::Metrics metrics;
};

inline SceneRun RunScene(centibug::ScenarioDef scenario) {
  SceneRun run;
  run.scenario = std::move(scenario);
  const centibug::World world = centibug::BuildWorld(run.scenario);
  run.trace = centibug::RunScenario(run.scenario, world);
  run.metrics = centibug::ComputeMetrics(run.scenario, run.trace);
  return run;
}

/// LoadScene, then the run.
inline SceneRun RunScene(const std::string& scene, const std::string& planner = kShippedPlanner,
                         const centibug::PlannerParams& params = {}) {
  return RunScene(LoadScene(scene, planner, params));
}

}  // namespace centibug_test
