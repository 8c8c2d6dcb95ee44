// Range helpers of the scenario loader (see ranges.h).
#include "scenario/ranges.h"

#include <cmath>
#include <optional>

namespace centibug::scenario_internal {

using strict_yaml::Field;
using strict_yaml::Limits;

Limits CoordinateRange() { return Symmetric(kMaxCoordinate); }
Limits PositiveUpTo(double max) { return Limits{0.0, false, max, true}; }
Limits NonNegativeUpTo(double max) { return Limits{0.0, true, max, true}; }
Limits Symmetric(double max) { return Limits{-max, true, max, true}; }

Vec2 Position(const Field& field) { return field.Point(CoordinateRange()); }

double HeadingRad(const Field& field) {
  const double degrees = field.Number(Symmetric(kMaxHeadingDeg));
  // std::remainder is exact: values already within [-180, 180] come back unchanged.
  return DegToRad(std::remainder(degrees, 360.0));
}

double HeadingOr(const Field& map, const std::string& key, double fallback_rad) {
  const std::optional<Field> field = map.Optional(key);
  return field ? HeadingRad(*field) : fallback_rad;
}

}  // namespace centibug::scenario_internal
