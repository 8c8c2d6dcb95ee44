// The beam direction table of a scan layout (issue 10 item 7; issue 5's speed notes): the
// sensor-frame unit vector of every beam is computed once per layout, and a scan rotates
// the table by its heading (one cos/sin per scan instead of one per beam).
#pragma once

#include <cstddef>
#include <vector>

#include "centibug/geometry.h"

namespace centibug::sensor_internal {

/// UnitFromAngle(angle_min + i * increment) for i < beams: the sensor-frame unit vectors of
/// a LaserScan layout. Kept per thread for the last layout asked for (a run senses with one
/// layout), so the reference stays valid until this thread asks for another layout.
const std::vector<Vec2>& LayoutDirections(double angle_min, double increment, std::size_t beams);

/// `local` (sensor frame) in the world frame of a sensor whose heading has the unit vector
/// `heading_unit` = UnitFromAngle(heading). Scan::BeamDirection and Sense both use it.
constexpr Vec2 RotateBy(Vec2 local, Vec2 heading_unit) {
  return {heading_unit.x * local.x - heading_unit.y * local.y,
          heading_unit.y * local.x + heading_unit.x * local.y};
}

}  // namespace centibug::sensor_internal
