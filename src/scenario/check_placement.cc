// Placement checks: a scenario whose robot starts inside an obstacle, or whose goal lies in
// one, is bad input rather than a run that ends in an immediate collision or never ends.
// Moving obstacles count at t = 0 for the start only.
#include <string>

#include "centibug/robot.h"
#include "scenario/parse.h"

namespace centibug::scenario_internal {

void CheckPlacement(const ScenarioDef& def, const TaskFields& task) {
  // The goal check is static-only: a moving obstacle over the goal at t = 0 moves away.
  World static_world;
  for (const Shape& shape : DistinctStaticShapes(def)) static_world.AddStatic(shape);
  for (const MapDef& map : def.maps) static_world.AddGrid(map.grid);
  const World world = BuildWorld(def);
  const Chain chain(def.robot, def.start);
  for (int k = 0; k < chain.size(); ++k) {
    if (static_world.Overlaps(chain.RakePolygon(k), 0.0)) {
      task.start.Fail("the robot's chain at the start overlaps an obstacle (rake " +
                      std::to_string(k) + ")");
    }
  }
  for (int k = 0; k < chain.size(); ++k) {
    if (world.Overlaps(chain.RakePolygon(k), 0.0)) {
      task.start.Fail("the robot's chain at the start overlaps a moving obstacle at t = 0 (rake " +
                      std::to_string(k) + ")");
    }
  }
  if (static_world.ContainsPoint(def.goal, 0.0)) {
    task.goal.Fail("the goal lies inside an obstacle");
  }
}

}  // namespace centibug::scenario_internal
