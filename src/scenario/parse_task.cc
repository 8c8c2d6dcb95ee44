// `task:` (start pose, goal), `planner:` and `sim:` sections.
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>

#include "centibug/errors.h"
#include "scenario/parse.h"
#include "scenario/ranges.h"

namespace centibug::scenario_internal {

TaskFields ParseTask(const Field& task, ScenarioDef* def) {
  task.ExpectKeys({"start", "goal", "goal_tolerance"});
  const Field start = task.Required("start");
  start.ExpectKeys({"x", "y", "heading_deg"});
  def->start.position = Vec2{start.Required("x").Number(CoordinateRange()),
                             start.Required("y").Number(CoordinateRange())};
  def->start.heading = HeadingOr(start, "heading_deg", 0.0);
  const Field goal = task.Required("goal");
  def->goal = Position(goal);
  def->goal_tolerance =
      NumberOr(task, "goal_tolerance", def->goal_tolerance, PositiveUpTo(kMaxGoalTolerance));
  return TaskFields{start, goal};
}

PlannerSpec ParsePlanner(const std::optional<Field>& planner) {
  PlannerSpec spec;
  std::optional<Field> params;
  if (planner) {
    planner->ExpectKeys({"type", "params"});
    if (const std::optional<Field> type = planner->Optional("type")) {
      spec.type = type->String();
      if (!FindPlanner(spec.type)) {
        std::string names;
        for (const PlannerInfo& info : PlannerRegistry()) {
          names += (names.empty() ? "" : ", ") + info.name;
        }
        type->Fail("unknown planner '" + ClipValue(spec.type) + "' (expected one of: " + names + ")");
      }
    }
    params = planner->Optional("params");
  }
  const PlannerInfo* info = FindPlanner(spec.type);
  if (!info) {
    // Only reachable when the default planner is missing from the registry.
    throw std::logic_error("the default planner '" + spec.type + "' is not registered");
  }
  PlannerParams given;
  if (params) {
    for (const auto& [name, value] : params->Entries()) {
      given[name] = value.IsBoolLiteral() ? (value.Bool() ? 1.0 : 0.0) : value.Number();
      // Resolve each parameter alone first so that a bad one is reported at its own line.
      try {
        ResolveParams(*info, PlannerParams{{name, given[name]}});
      } catch (const std::invalid_argument& error) {
        value.Fail(error.what());
      }
    }
  }
  try {
    spec.params = ResolveParams(*info, given);
  } catch (const std::invalid_argument& error) {
    if (params) params->Fail(error.what());
    if (planner) planner->Fail(error.what());
    throw;
  }
  return spec;
}

void ParseSim(const Field& sim, ScenarioDef* def) {
  sim.ExpectKeys({"dt", "max_time", "max_steps", "seed", "stop_on_collision", "scan_record_every"});
  def->dt = NumberOr(sim, "dt", def->dt, PositiveUpTo(kMaxStep));
  SimConfig& config = def->sim;
  config.max_time = NumberOr(sim, "max_time", config.max_time, PositiveUpTo(kMaxTime));
  if (const std::optional<Field> max_steps = sim.Optional("max_steps")) {
    config.max_steps = max_steps->Integer(1, kMaxSteps);
  }
  if (const std::optional<Field> seed = sim.Optional("seed")) {
    config.seed = seed->NonNegativeInteger();
  }
  if (const std::optional<Field> stop = sim.Optional("stop_on_collision")) {
    config.stop_on_collision = stop->Bool();
  }
  if (const std::optional<Field> every = sim.Optional("scan_record_every")) {
    config.scan_record_every = static_cast<int>(every->Integer(0, std::numeric_limits<int>::max()));
  }
}

}  // namespace centibug::scenario_internal
