// OptimalPath: the scenario's static world handed to the disc search.
#include <algorithm>

#include "centibug/reference.h"
#include "centibug/robot.h"

namespace centibug {
namespace {

/// Cuts `distance` metres off the end of a polyline (the last point moves back along it).
void TruncateEnd(std::vector<Vec2>& points, double distance) {
  while (distance > 0.0 && points.size() >= 2) {
    const Vec2 last = points[points.size() - 1];
    const Vec2 before = points[points.size() - 2];
    const double piece = Distance(before, last);
    if (piece > distance) {
      points.back() = last + (before - last) * (distance / piece);
      return;
    }
    distance -= piece;
    points.pop_back();
  }
}

}  // namespace

double ReferenceRadius(const ScenarioDef& scenario) { return VirtualRadius(scenario.robot.rake); }

ReferencePath OptimalPath(const ScenarioDef& scenario, const ReferenceOptions& options) {
  StaticObstacles obstacles;
  obstacles.shapes = DistinctStaticShapes(scenario);
  for (const MapDef& map : scenario.maps) obstacles.grids.push_back(map.grid);
  const double radius = options.radius < 0.0 ? ReferenceRadius(scenario) : options.radius;
  ReferencePath path =
      ShortestDiscPath(obstacles, scenario.start.position, scenario.goal, radius, options);
  if (path.found) {
    // The simulator stops a run as reached within goal_tolerance of the goal: so does the
    // reference, or a planner could score below the optimum.
    path.length_to_goal_m = path.length_m;
    path.goal_tolerance_m = std::min(scenario.goal_tolerance, path.length_m);
    path.length_m -= path.goal_tolerance_m;
    TruncateEnd(path.points, path.goal_tolerance_m);
  }
  return path;
}

}  // namespace centibug
