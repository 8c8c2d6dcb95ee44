// Section parsers of the scenario loader (internal). Each reads one top-level section of
// the file into ScenarioDef, checking keys, types and ranges; see docs/scenario-format.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "centibug/scenario.h"
#include "yaml/strict_yaml.h"

namespace centibug::scenario_internal {

// The strict YAML reader is shared by every input format (src/yaml); the scenario parsers
// use it unqualified.
using strict_yaml::AtLeast;
using strict_yaml::Between;
using strict_yaml::DegreesOr;
using strict_yaml::Field;
using strict_yaml::FormatNumber;
using strict_yaml::Limits;
using strict_yaml::LoadYamlText;
using strict_yaml::NumberOr;
using strict_yaml::Positive;
using strict_yaml::RootField;

/// Where a file path written in a scenario points: `data:` paths resolve against
/// options.data_dir (itself against the current directory when relative), other relative
/// paths against `base_dir` (the scenario file's folder).
std::string ResolvePath(const std::string& file, const std::string& base_dir,
                        const LoadOptions& options);

/// A size [length, width], both > 0.
Vec2 PositiveSize(const Field& field);
/// Polygon vertices (>= 3, simple, non-zero area), returned counter-clockwise.
Polygon ParsePolygonVertices(const Field& vertices);
/// Resolves `file` (see ResolvePath) and fails at it with "<kind> file not found" unless it
/// is a regular file.
std::string ExistingFile(const Field& file, const std::string& base_dir, const LoadOptions& options,
                         const std::string& kind);

/// One `world.moving` entry: `shape` (local frame) and `motion`.
MovingObstacleDef ParseMovingObstacle(const Field& entry);
/// One `world.crowds` entry: reads the track file and appends its pedestrians to `moving`.
CrowdDef ParseCrowd(const Field& crowd, const std::string& base_dir, const LoadOptions& options,
                    std::vector<MovingObstacleDef>* moving);

/// `world:` obstacles, maps, moving obstacles and crowds (files are read from disk here).
void ParseWorld(const Field& world, const std::string& base_dir, const LoadOptions& options,
                ScenarioDef* def);
ChainDef ParseRobot(const Field& robot);
RangeSensorDef ParseSensor(const Field& sensor);
/// `task:`; returns the fields of start and goal for the placement checks.
struct TaskFields {
  Field start;
  Field goal;
};
TaskFields ParseTask(const Field& task, ScenarioDef* def);
/// `planner` may be absent (the defaults: mcsb with its default parameters).
PlannerSpec ParsePlanner(const std::optional<Field>& planner);
void ParseSim(const Field& sim, ScenarioDef* def);

/// Rejects a start whose chain overlaps an obstacle and a goal inside one.
void CheckPlacement(const ScenarioDef& def, const TaskFields& task);

}  // namespace centibug::scenario_internal
