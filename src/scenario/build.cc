// From a validated ScenarioDef to the objects the simulator runs.
#include <cstring>
#include <string>
#include <unordered_set>
#include <variant>
#include <vector>

#include "centibug/scenario.h"

namespace centibug {
namespace {

// The exact bits of a shape: equal keys describe the same set of points.
std::string ShapeKey(const Shape& shape) {
  std::string key(1, static_cast<char>(shape.index()));
  const auto append = [&key](double value) {
    char bytes[sizeof value];
    std::memcpy(bytes, &value, sizeof value);
    key.append(bytes, sizeof bytes);
  };
  if (const auto* circle = std::get_if<Circle>(&shape)) {
    append(circle->center.x);
    append(circle->center.y);
    append(circle->radius);
  } else {
    for (const Vec2& v : std::get<Polygon>(shape).vertices) {
      append(v.x);
      append(v.y);
    }
  }
  return key;
}

}  // namespace

std::vector<Shape> DistinctStaticShapes(const ScenarioDef& scenario) {
  // An exact copy of an obstacle adds no space to the world but would be cast against by
  // every beam again: a file with 300 copies of one wall ran 300 times slower.
  std::vector<Shape> shapes;
  std::unordered_set<std::string> seen;
  for (const ObstacleDef& obstacle : scenario.obstacles) {
    if (seen.insert(ShapeKey(obstacle.shape)).second) shapes.push_back(obstacle.shape);
  }
  return shapes;
}

World BuildWorld(const ScenarioDef& scenario) {
  World world;
  for (const Shape& shape : DistinctStaticShapes(scenario)) world.AddStatic(shape);
  for (const MapDef& map : scenario.maps) world.AddGrid(map.grid);
  for (const MovingObstacleDef& moving : scenario.moving) {
    world.AddMoving(moving.local_shape, moving.motion);
  }
  return world;
}

Problem BuildProblem(const ScenarioDef& scenario) {
  Problem problem;
  problem.start = scenario.start.position;
  problem.start_heading = scenario.start.heading;
  problem.goal = scenario.goal;
  problem.goal_tolerance = scenario.goal_tolerance;
  problem.chain = scenario.robot;
  problem.sensor = scenario.sensor;
  problem.dt = scenario.dt;
  return problem;
}

void CheckRunnable(const ScenarioDef& scenario) {
  const World world = BuildWorld(scenario);
  const Simulator simulator(world, BuildProblem(scenario), scenario.sim,
                            MakePlanner(scenario.planner.type, scenario.planner.params));
}

Trace RunScenario(const ScenarioDef& scenario, const World& world) {
  Simulator simulator(world, BuildProblem(scenario), scenario.sim,
                      MakePlanner(scenario.planner.type, scenario.planner.params));
  return simulator.Run();
}

}  // namespace centibug
