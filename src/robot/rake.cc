// Rake (link) dimensions and the whole chain's length.
#include <algorithm>
#include <cmath>

#include "centibug/robot.h"

namespace centibug {

double RakeLength(const RakeDef& rake) { return rake.front + rake.rear; }

double VirtualRadius(const RakeDef& rake) {
  // Half the diagonal of the F+R by width rectangle, inflated by the safety constant.
  return rake.lambda * 0.5 * std::hypot(RakeLength(rake), rake.width);
}

double AxleToCenter(const RakeDef& rake) { return std::abs(rake.front - rake.rear) / 2.0; }

double ChainLength(const ChainDef& def) {
  return def.rakes > 1 ? static_cast<double>(def.rakes - 1) * def.hitch_spacing : 0.0;
}

namespace {

// [rad] The joint-angle grid on which LargestUsableJointAngle looks for overlaps.
constexpr double kJointGridStep = kPi / 360.0;

// Rakes `ahead` and `behind` of a rake at the origin heading +x, with their joints.
bool NeighboursOverlap(const ChainDef& def, double joint_ahead, double joint_behind) {
  const double length = RakeLength(def.rake);
  const double width = def.rake.width;
  const double h = def.hitch_spacing;
  const Polygon middle = MakeRectangle({{0.0, 0.0}, 0.0}, length, width);
  const Polygon ahead = MakeRectangle({{h, 0.0}, joint_ahead}, length, width);
  const Polygon behind =
      MakeRectangle({UnitFromAngle(-joint_behind) * -h, -joint_behind}, length, width);
  if (PolygonsOverlap(middle, ahead)) return true;
  return def.rakes >= 3 && PolygonsOverlap(ahead, behind);
}

double ComputeUsableJointAngle(const ChainDef& def) {
  const double pull_limit = kPi / 2.0;
  if (def.rakes < 2) return pull_limit;
  // Straight, neighbours must already be apart.
  if (NeighboursOverlap(def, 0.0, 0.0)) return 0.0;
  // Grow the range a grid step at a time while every pair of joints within it keeps
  // neighbours and rakes one apart clear of each other (the new rim of the square of
  // joint pairs is all that needs checking at each step).
  const int steps = static_cast<int>(std::round(pull_limit / kJointGridStep));
  for (int k = 1; k <= steps; ++k) {
    const double rim = k * kJointGridStep;
    for (int j = -k; j <= k; ++j) {
      const double other = j * kJointGridStep;
      for (const double sign : {-1.0, 1.0}) {
        if (NeighboursOverlap(def, sign * rim, other) ||
            NeighboursOverlap(def, other, sign * rim)) {
          return (k - 1) * kJointGridStep;
        }
      }
    }
  }
  return pull_limit;
}

}  // namespace

double LargestUsableJointAngle(const ChainDef& def) {
  // Every case of a suite has the same robot: remember the last answer (per thread).
  thread_local struct {
    bool valid = false;
    int rakes = 0;
    double length = 0.0, width = 0.0, spacing = 0.0, answer = 0.0;
  } last;
  const int rakes = std::min(def.rakes, 3);
  if (last.valid && last.rakes == rakes && last.length == RakeLength(def.rake) &&
      last.width == def.rake.width && last.spacing == def.hitch_spacing) {
    return last.answer;
  }
  const double answer = ComputeUsableJointAngle(def);
  last = {true, rakes, RakeLength(def.rake), def.rake.width, def.hitch_spacing, answer};
  return answer;
}

}  // namespace centibug
