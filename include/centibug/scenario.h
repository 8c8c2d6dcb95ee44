// Scenarios in YAML (docs/scenario-format.md): world, robot, sensor, task, planner, sim.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "centibug/planner.h"
#include "centibug/simulator.h"
#include "centibug/world.h"

namespace centibug {

/// A static obstacle as written in the file (kept for rendering and round trips).
struct ObstacleDef {
  std::string type;  ///< "rectangle", "polygon" or "circle"
  Shape shape;       ///< world frame
};

/// A moving obstacle: its shape in its own frame (centred on the frame's origin) placed by
/// its motion model at each time. Crowd pedestrians are entries too (motion_type "eth").
struct MovingObstacleDef {
  std::string type;         ///< shape: "rectangle", "polygon" or "circle"
  Shape local_shape;        ///< obstacle frame (x forward along its heading)
  std::string motion_type;  ///< "constant", "waypoints", "bounce", "track" or "eth"
  std::string description;  ///< one line for renderers and logs, e.g. "bounce [1, 2] <-> [3, 2]"
  std::shared_ptr<const ObstacleMotion> motion;
};

/// A crowd entry as written in the file (its pedestrians are in ScenarioDef::moving).
struct CrowdDef {
  std::string type;      ///< "eth"
  std::string file;      ///< as written
  std::string resolved;  ///< the path actually read
  int pedestrians = 0;   ///< how many moving discs it added
};

struct MapDef {
  std::string type;      ///< "movingai" or "ros"
  std::string file;      ///< as written
  std::string resolved;  ///< the path actually read
  OccupancyGrid grid;
};

struct PlannerSpec {
  std::string type = "mcsb";
  PlannerParams params;  ///< resolved: every declared parameter
};

struct ScenarioDef {
  std::string name;
  std::string description;
  std::string source;  ///< file it was read from, or "<built-in default>"
  std::vector<ObstacleDef> obstacles;
  std::vector<MapDef> maps;
  std::vector<MovingObstacleDef> moving;  ///< world.moving, then each crowd's pedestrians
  std::vector<CrowdDef> crowds;
  ChainDef robot;
  RangeSensorDef sensor;
  Pose2 start;  ///< head centre and heading
  Vec2 goal;
  double goal_tolerance = 0.05;
  double dt = 0.05;
  PlannerSpec planner;
  SimConfig sim;
};

struct LoadOptions {
  /// Folder that `data:` paths resolve against (../shared/data by default; the CLI takes
  /// --data-dir or the CENTIBUG_DATA environment variable).
  std::string data_dir = "../shared/data";
};

/// Parses and validates a scenario file. Unknown keys, wrong types and out-of-range values
/// throw InputError with file, line and field path. Also rejects a start whose chain
/// overlaps an obstacle (moving ones as placed at t = 0 included) and a goal inside a static
/// obstacle.
ScenarioDef LoadScenario(const std::string& path, const LoadOptions& options = {});
/// The same from text (`source_name` is used in error messages; relative map paths resolve
/// against `base_dir`).
ScenarioDef ParseScenario(const std::string& yaml_text, const std::string& source_name,
                          const std::string& base_dir, const LoadOptions& options = {});
/// The built-in default scenario (compiled into the library).
ScenarioDef DefaultScenario();
const std::string& DefaultScenarioYaml();

/// The static obstacles in file order, exact duplicates (same type, same numbers) left out:
/// they add no space to the world, only work.
std::vector<Shape> DistinctStaticShapes(const ScenarioDef& scenario);

/// Static obstacles (DistinctStaticShapes), maps, then moving obstacles in
/// ScenarioDef::moving order.
World BuildWorld(const ScenarioDef& scenario);
Problem BuildProblem(const ScenarioDef& scenario);

/// Builds everything a run needs before its first step (world, planner, simulator) and
/// throws what building throws: what `centibug validate` and Python's validate() check, so
/// that a scenario that passes runs.
void CheckRunnable(const ScenarioDef& scenario);

/// Runs a scenario to completion with its planner.
Trace RunScenario(const ScenarioDef& scenario, const World& world);

}  // namespace centibug
